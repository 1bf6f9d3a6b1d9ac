#pragma once
// The quadruped as each of its phases runs it: the model built from the settings, the state
// every evaluation starts from (where the hand-over's earlier phases ended, time reset to 0),
// the joints given a task's speed functions, and runs simulated from that start.
//
// Joint functions (thesis sections 6.2.1-6.2.3):
// - Stand: smooth speed pulses on the three pitch joints; the forelimbs run the settings'
//   front pulses, the hind limbs the genes, left and right alike; roll and yaw held still.
// - Trot: 0.8 Hz speeds on all 20 joints, diagonal pairs together: front right and hind left
//   run the functions from phase 0, front left and hind right half a period later. The
//   directions of Table 6.1 fix each joint's sign (the "support" half of the cycle comes
//   first): scapula pitch back, elbow pitch back in front and forward behind (the fast-return
//   function), roll with the foot inward, yaw back. Only the shoulder's direction is "not
//   determined": its gene is signed. Left and right share the amplitudes, mirrored by the
//   joint frames. Settings beyond the thesis: joint_start, elbow_phase_deg, and the
//   backward readings of `motion` (settings.h).
//
// - TrotClosedLoop: the trot's functions, each run on its limb's clock instead of time, and
//   the heading and roll corrections on the yaw and roll joints (control/trot_cpg.h).
//
// Roll and yaw "act as passive joints" while standing (6.2.1). A Simbody Motion drives all
// mobilities of its mobilizer, and the scapula-body joint is one Gimbal; leaving two of its
// three free would take three pins and two massless bodies per limb, 1.7 times the cost per
// realization (engine-notes), in every phase. Here they are held at their rest angle.
#include <optional>
#include <vector>

#include "gaitforge/phase/descriptor.h"
#include "gaitforge/phase/quadruped/settings.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {

using QuadrupedPrelude = PreludeStep<QuadrupedPhaseSettings>;

// A run from the rig's start, watched for a touch (a body other than a foot on the ground) and
// a torso tilt beyond the settings' limit.
struct WatchedRun {
  SimulationStatus status;
  SimTK::State end;
  bool touched = false, tilted = false;
  std::optional<SimTK::State> fall;  // the earlier of the touch and the tilt, if any
  const SimTK::State& scored() const { return fall ? *fall : end; }
};

class QuadrupedRig {
 public:
  // Throws gaitforge::Error if a prelude step fails to simulate.
  QuadrupedRig(const QuadrupedSpec& spec, const std::vector<QuadrupedPrelude>& prelude);

  const Quadruped& model() const { return model_; }
  Quadruped& updModel() { return model_; }  // for a trial's pushes
  Mechanism& mechanism() { return *model_.mechanism; }
  const SimTK::State& start() const { return start_; }

  // Gives every joint its function for `settings`' task and motion; `genes` canonical.
  void setJointFunctions(const QuadrupedPhaseSettings& settings, const std::vector<double>& genes);
  // Simulates from start() for `duration` with the functions set; fills `end`.
  SimulationStatus simulateFromStart(double duration, const IntegratorSettings& integrator,
                                     const std::vector<SimulationObserver*>& observers,
                                     SimTK::State* end);
  // The same from another start (start() with a trial's gravity, say).
  SimulationStatus simulateFrom(const SimTK::State& start, double duration,
                                const IntegratorSettings& integrator,
                                const std::vector<SimulationObserver*>& observers,
                                SimTK::State* end);
  // `genes` run for settings.duration with the joints moving in `motion` (a backward reading,
  // settings.h), stopping at a fall when `stop_at_fall`; the joints are left with settings'
  // own functions.
  WatchedRun runWatched(const QuadrupedPhaseSettings& settings, const std::vector<double>& genes,
                        QuadrupedPhaseSettings::Motion motion, bool stop_at_fall);
  // The torso's mean forward speed from start() to `s` (realized here to Position).
  double speedFromStart(const SimTK::State& s) const;

 private:
  // TrotClosedLoop: every limb's joints driven through its clock (control/trot_cpg.h), the
  // functions setJointFunctions set becoming the clocks' shapes.
  void closeTheLoop(const QuadrupedPhaseSettings& settings, const CpgGeneGains& genes);
  // Whether leg `leg` rests in the fore posture (and so runs the front genes).
  bool foreLeg(std::size_t leg) const;

  Quadruped model_;
  SimTK::State start_;
};

}  // namespace gaitforge
