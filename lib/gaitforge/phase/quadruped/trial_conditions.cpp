#include "gaitforge/phase/quadruped/trial_conditions.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gaitforge/phase/quadruped/watchers.h"

namespace gaitforge {

namespace {

// Gravity for a ground sloped up along x by `slope` and right side (+z) down by `cross`:
// the ground frame stays level, gravity turns, Rx(-cross) Rz(-slope) (0, -1, 0).
SimTK::UnitVec3 downOnSlope(double slope_deg, double cross_deg) {
  const double a = slope_deg / kDegreesPerRadian, b = cross_deg / kDegreesPerRadian;
  return SimTK::UnitVec3(-std::sin(a), -std::cos(a) * std::cos(b), std::cos(a) * std::sin(b));
}

}  // namespace

SimTK::State trialStart(const Mechanism& mechanism, const SimTK::State& start,
                        const TrialSpec& trial) {
  SimTK::State s = start;
  mechanism.gravity.setDownDirection(s, downOnSlope(trial.slope_deg, trial.cross_slope_deg));
  return s;
}

void measureTrial(TrialOutcome& out, const Mechanism& mechanism, const SimTK::MobilizedBody& torso,
                  const SimTK::Vec3& torso0, const SimTK::State& last, bool survived,
                  const YawTrace& yaw, double period) {
  mechanism.system.realize(last, SimTK::Stage::Position);
  out.end_time = last.getTime();
  out.survived = survived;
  const SimTK::Vec3 at = torso.getBodyOriginLocation(last);
  out.forward_speed = (at[0] - torso0[0]) / std::max(out.end_time, 1e-9);
  out.lateral_drift_m = at[2] - torso0[2];
  out.heading_deg = yaw.meanOverLastDeg(period);
  out.max_yaw_deg = yaw.largestDeg();
  out.kept_course =
      out.survived && out.forward_speed > 0 && std::abs(out.heading_deg) <= kCourseLimitDeg;
}

TrialConditions::TrialConditions(Mechanism& mechanism, BodyPushes& pushes,
                                 double friction_dynamic, const TrialSpec& trial, double start_x,
                                 double reach_m)
    : mechanism_(mechanism), pushes_(pushes) {
  if (trial.push_forward != 0.0 || trial.push_sideways != 0.0)
    pushes_.setPushes({{trial.push_time, trial.push_duration,
                               SimTK::Vec3(trial.push_forward, 0.0, trial.push_sideways)}});
  if (trial.friction > 0.0)
    mechanism_.ground.setFrictionScale(trial.friction / friction_dynamic);
  if (trial.bump_height > 0.0) {
    std::vector<GroundRidge> ridges;
    for (double x = start_x + trial.bump_start; x < start_x + reach_m && ridges.size() < 10000;
         x += trial.bump_spacing)
      ridges.push_back({x, trial.bump_width, trial.bump_height});
    mechanism_.ground.setRidges(ridges);
  }
}

TrialConditions::~TrialConditions() {
  pushes_.setPushes({});
  mechanism_.ground.setFrictionScale(1.0);
  mechanism_.ground.setRidges({});
}

}  // namespace gaitforge
