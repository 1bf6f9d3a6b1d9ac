// QuadrupedPhase::runTrials: the gait replayed under each trial's push, slope, bumps and
// friction (study/trial_spec.h), stopped at a fall (a touch, or a tilt beyond max_tilt_deg).
#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>

#include "gaitforge/control/trot_cpg.h"
#include "gaitforge/phase/quadruped/phase.h"
#include "gaitforge/phase/quadruped/trial_conditions.h"
#include "gaitforge/phase/quadruped/watchers.h"

namespace gaitforge {

std::vector<TrialOutcome> QuadrupedPhase::runTrials(const std::vector<double>& genes,
                                                    const std::vector<TrialSpec>& trials) {
  const std::vector<double> p = taskGenes(genes);
  rig_.setJointFunctions(settings_, p);
  const Quadruped& model = rig_.model();
  Mechanism& m = rig_.mechanism();
  m.system.realize(rig_.start(), SimTK::Stage::Position);
  const SimTK::Vec3 torso0 = model.torso.getBodyOriginLocation(rig_.start());
  std::vector<TrialOutcome> outcomes;
  for (const TrialSpec& trial : trials) {
    TrialOutcome out;
    out.name = trial.name;
    try {
      // Bumps as far as the gait could go at 1 m/s (five times the reference speed).
      Quadruped& pushed = rig_.updModel();
      TrialConditions conditions(*pushed.mechanism, *pushed.pushes,
                                 settings_.model.limb().contact.material.friction_dynamic, trial,
                                 torso0[0], 1.0 * trial.duration);
      const SimTK::State start = trialStart(*model.mechanism, rig_.start(), trial);
      GroundTouchMonitor touch(m, true);
      TiltMonitor tilt(model.torso, settings_.max_tilt_deg, true);
      // A penalty-mode limit does not end a trial (settings.h torque_limit_penalty).
      TorqueLimitMonitor torque(m, settings_.torque_limit, true, !settings_.torque_limit_penalty);
      YawTrace yaw(model.torso);
      SimTK::State end;
      const SimulationStatus status =
          rig_.simulateFrom(start, trial.duration, settings_.integrator, {&touch, &tilt, &torque, &yaw},
                            &end);
      if (status.failed()) {
        out.note = "the simulation failed: " + status.failure;
        out.end_time = status.end_time;
      } else {
        const ScoredAt at = scoredAt(touch, tilt, end, &torque);
        measureTrial(out, m, model.torso, torso0, *at.state, !at.fell, yaw,
                     1.0 / settings_.frequency_hz);
        out.note = fallNote(at, touch, tilt, settings_.max_tilt_deg, &torque);
      }
    } catch (const std::exception& e) {
      out.note = std::string("the trial failed: ") + e.what();
    }
    outcomes.push_back(out);
  }
  return outcomes;
}

}  // namespace gaitforge
