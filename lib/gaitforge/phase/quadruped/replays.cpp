#include "gaitforge/phase/quadruped/replays.h"

#include <string>
#include <utility>

#include "gaitforge/phase/quadruped/watchers.h"
#include "gaitforge/report/gait_metrics.h"
#include "gaitforge/report/touchdown_gait.h"

namespace gaitforge {

namespace {

void addNote(PhaseOutcome& outcome, const std::string& note) {
  outcome.note += (outcome.note.empty() ? "" : "; ") + note;
}

// The validation run's gait by footfalls (report/touchdown_gait.h), as td_* metrics, and the
// touchdown trot rule as td_trot (1 or 0); the lag_* metrics above are between stance centres.
void addTouchdownGait(QuadrupedRig& rig, const Recorder& validation,
                      const QuadrupedPhaseSettings& settings, PhaseOutcome& outcome) {
  const Quadruped& model = rig.model();
  GaitRecording r;
  r.time = validation.channel("time_s");
  for (const Forelimb& leg : model.legs) {
    const auto index = static_cast<std::size_t>(leg.foot_index);
    const std::string& foot = rig.mechanism().feet.at(index).name;
    r.feet.push_back({validation.footContact(index), validation.channel(foot + "_x_m"),
                      validation.channel(foot + "_z_m")});
  }
  r.yaw = validation.channel("torso_yaw_rad");
  r.pitch = validation.channel("torso_pitch_rad");
  r.roll = validation.channel("torso_roll_rad");
  r.com_x = validation.channel("com_x_m");
  r.com_z = validation.channel("com_z_m");
  // Hip height for the Froude number: the girdles' mean height where the run starts.
  const double leg = 0.5 * (model.frontHeight(rig.start()) + model.hindHeight(rig.start()));
  const GaitReport g = analyseGait(r, 1.0 / settings.frequency_hz, 0.0, leg);
  const bool quadruped = model.legs.size() == 4;  // the named lags and the trot rule
  std::vector<std::string> names;
  for (const Forelimb& leg : model.legs) names.push_back(leg.name);
  for (std::size_t f = 0; f < names.size(); ++f) {
    const std::string& foot = names[f];
    outcome.metrics.insert(outcome.metrics.end(),
                           {{"td_touchdowns_per_cycle_" + foot, g.feet[f].touchdowns_per_cycle},
                            {"td_slip_mean_m_" + foot, g.feet[f].slip_mean_m},
                            {"td_slip_max_m_" + foot, g.feet[f].slip_max_m},
                            {"td_slip_forward_mean_m_" + foot, g.feet[f].slip_forward_mean_m}});
  }
  if (quadruped) {
    outcome.metrics.insert(outcome.metrics.end(),
                           {{"td_lag_front_left_hind_right", g.fl_hr.mean},
                            {"td_lag_front_left_hind_right_min", g.fl_hr.mean + g.fl_hr.min},
                            {"td_lag_front_left_hind_right_max", g.fl_hr.mean + g.fl_hr.max},
                            {"td_lag_front_right_hind_left", g.fr_hl.mean},
                            {"td_lag_front_right_hind_left_min", g.fr_hl.mean + g.fr_hl.min},
                            {"td_lag_front_right_hind_left_max", g.fr_hl.mean + g.fr_hl.max},
                            {"td_lag_front_left_right", g.front.mean},
                            {"td_lag_hind_left_right", g.hind.mean}});
  } else {  // each foot's touchdowns after the first leg's
    for (std::size_t f = 1; f < names.size(); ++f)
      outcome.metrics.push_back({"td_lag_" + names.front() + "_" + names[f],
                                 touchdownLag(g, 0, f).mean});
  }
  outcome.metrics.insert(
      outcome.metrics.end(),
      {{"td_stride_period_s", g.stride_period_s},
       {"td_stride_frequency_hz", g.stride_frequency_hz},
       {"td_stride_length_m", g.stride_length_m},
       {"td_speed_m_s", g.speed_m_s},
       {"td_froude", g.froude},
       {"td_heading_deg", g.heading_deg},
       {"td_heading_drift_deg", g.heading_drift_deg},
       {"td_yaw_amplitude_deg", g.yaw_amplitude_deg},
       {"td_pitch_amplitude_deg", g.pitch_amplitude_deg},
       {"td_roll_amplitude_deg", g.roll_amplitude_deg}});
  if (quadruped) {
    const std::string problems = touchdownTrotProblems(g);
    outcome.metrics.push_back({"td_trot", problems.empty() ? 1.0 : 0.0});
    if (!problems.empty()) addNote(outcome, "not a trot by touchdowns: " + problems);
  }
  // The gait pattern's rule for any number of feet (report/touchdown_gait.h patternProblems).
  const std::string off_pattern = patternProblems(g, settings.model.patternOffsets(), names);
  outcome.metrics.push_back({"td_pattern", off_pattern.empty() ? 1.0 : 0.0});
  // (On four legs the alternating pattern is the trot, whose note is above.)
  if (!off_pattern.empty() && !isQuadrupedTrot(settings))
    addNote(outcome, "off the " + settings.model.pattern + " pattern by touchdowns: " + off_pattern);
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
  outcome.metrics.push_back({"validation_peak_torque_Nm", peakTorque(validation)});
  // The gait needs at least one whole cycle of the validation run.
  if (settings.validation_duration * settings.frequency_hz < 1.0) return;
  auto contact = [&](const Forelimb& limb) {
    return validation.footContact(static_cast<std::size_t>(limb.foot_index));
  };
  const std::vector<double> times = validation.channel("time_s");
  const double period = 1.0 / settings.frequency_hz;
  if (model.legs.size() != 4) {  // the stance-centre lags below are a quadruped's
    for (const Forelimb& leg : model.legs)
      outcome.metrics.push_back({"duty_" + leg.name, dutyFactor(times, contact(leg), period)});
  } else {
    const QuadrupedContacts contacts{contact(model.frontLeft()), contact(model.frontRight()),
                                     contact(model.hindLeft()), contact(model.hindRight())};
    const QuadrupedGaitMetrics gait = quadrupedGaitMetrics(times, contacts, period);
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
  addTouchdownGait(rig, validation, settings, outcome);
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
