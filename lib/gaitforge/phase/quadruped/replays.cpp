#include "gaitforge/phase/quadruped/replays.h"

#include <string>
#include <utility>

#include "gaitforge/phase/quadruped/watchers.h"
#include "gaitforge/report/gait_metrics.h"

namespace gaitforge {

namespace {

void addNote(PhaseOutcome& outcome, const std::string& note) {
  outcome.note += (outcome.note.empty() ? "" : "; ") + note;
}

void addValidation(QuadrupedRig& rig, const QuadrupedPhaseSettings& settings,
                   PhaseOutcome& outcome) {
  const Quadruped& model = rig.model();
  Recorder validation(rig.mechanism());
  GroundTouchMonitor touch(rig.mechanism(), false);
  TiltMonitor tilt(model.torso, settings.max_tilt_deg, false);
  SimTK::State end;
  const SimulationStatus status = rig.simulateFromStart(
      settings.validation_duration, settings.integrator, {&touch, &tilt, &validation}, &end);
  if (status.failed()) {
    addNote(outcome, "validation replay failed: " + status.failure);
    return;
  }
  rig.mechanism().system.realize(end, SimTK::Stage::Position);
  const double lateral = model.torso.getBodyOriginLocation(end)[2];
  outcome.metrics.push_back({"validation_forward_speed_m_s", rig.speedFromStart(end)});
  outcome.metrics.push_back(
      {"validation_lateral_drift_m", lateral - model.torso.getBodyOriginLocation(rig.start())[2]});
  outcome.metrics.push_back({"validation_touched_ground", touch.touched() ? 1.0 : 0.0});
  outcome.metrics.push_back({"validation_tilted", tilt.tilted() ? 1.0 : 0.0});
  // The gait needs at least one whole cycle of the validation run.
  if (settings.validation_duration * settings.frequency_hz < 1.0) return;
  auto contact = [&](const Forelimb& limb) {
    return validation.footContact(static_cast<std::size_t>(limb.foot_index));
  };
  const QuadrupedContacts contacts{contact(model.front_left), contact(model.front_right),
                                   contact(model.hind_left), contact(model.hind_right)};
  const QuadrupedGaitMetrics gait = quadrupedGaitMetrics(
      validation.channel("time_s"), contacts, 1.0 / settings.frequency_hz);
  outcome.metrics.insert(outcome.metrics.end(),
                         {{"duty_front_left", gait.duty_front_left},
                          {"duty_front_right", gait.duty_front_right},
                          {"duty_hind_left", gait.duty_hind_left},
                          {"duty_hind_right", gait.duty_hind_right},
                          {"lag_front_left_hind_right", gait.fl_hr.lag},
                          {"lag_front_right_hind_left", gait.fr_hl.lag},
                          {"lag_front_left_right", gait.front.lag},
                          {"lag_hind_left_right", gait.hind.lag},
                          {"lag_diagonal_pairs", gait.diagonals.lag}});
}

}  // namespace

void addTrotReplayMetrics(QuadrupedRig& rig, const QuadrupedPhaseSettings& settings,
                          const std::vector<double>& genes, PhaseOutcome& outcome) {
  addValidation(rig, settings, outcome);
  using Motion = QuadrupedPhaseSettings::Motion;
  for (const auto& [motion, name] :
       std::vector<std::pair<Motion, std::string>>{{Motion::TimeReversed, "backward"},
                                                   {Motion::Negated, "negated"},
                                                   {Motion::Mirrored, "mirrored"}}) {
    // Watched, not stopped: the speed is over the whole run.
    const WatchedRun run = rig.runWatched(settings, genes, motion, false);
    if (run.status.failed()) {
      addNote(outcome, name + " replay failed: " + run.status.failure);
      continue;
    }
    outcome.metrics.insert(outcome.metrics.end(),
                           {{name + "_forward_speed_m_s", rig.speedFromStart(run.end)},
                            {name + "_touched_ground", run.touched ? 1.0 : 0.0},
                            {name + "_tilted", run.tilted ? 1.0 : 0.0}});
  }
}

}  // namespace gaitforge
