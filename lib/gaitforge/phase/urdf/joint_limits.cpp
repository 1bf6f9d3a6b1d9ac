#include "gaitforge/phase/urdf/joint_limits.h"

#include <cmath>

#include <fmt/format.h>

#include "gaitforge/sim/prescribed_speed.h"

namespace gaitforge {

namespace {

// Room for the integrator's rounding: a posture clamped onto a limit stays within it.
constexpr double kLimitTolerance = 1e-9;

}  // namespace

JointLimitMonitor::JointLimitMonitor(const UrdfBody& body, bool positions, bool efforts, bool stop)
    : body_(body), positions_(positions), efforts_(efforts), stop_(stop) {
  for (const UrdfBody::Joint& j : body.joints) {
    bool driven = false;
    for (const DrivenJoint& d : body.mechanism->joints) driven = driven || d.name == j.urdf.name;
    watched_.push_back({&j, driven});
    any_effort_ = any_effort_ || (driven && j.urdf.effort > 0);
  }
}

void JointLimitMonitor::onStep(const SimTK::State& s) {
  std::string what;
  bool effort = false;
  if (any_effort_) body_.mechanism->system.realize(s, SimTK::Stage::Acceleration);
  for (const Watched& w : watched_) {
    const UrdfJoint& u = w.joint->urdf;
    const double q = w.joint->mobod.getOneQ(s, 0), v = w.joint->mobod.getOneU(s, 0);
    // A sprung joint's limits are its bump stops (model/urdf_robot.h), reached by design.
    const bool limited = u.has_position_limits && !u.spring;
    if (positions_ && what.empty()) {
      if (limited && q < u.lower - kLimitTolerance)
        what = fmt::format("joint '{}' passed its lower limit {:.4g} (at {:.4g})", u.name,
                           u.lower, q);
      else if (limited && q > u.upper + kLimitTolerance)
        what = fmt::format("joint '{}' passed its upper limit {:.4g} (at {:.4g})", u.name,
                           u.upper, q);
      else if (u.velocity > 0 && std::abs(v) > u.velocity * (1 + kLimitTolerance))
        what = fmt::format("joint '{}' passed its velocity limit {:.4g} (at {:.4g})", u.name,
                           u.velocity, v);
    }
    if (w.driven && u.effort > 0) {
      const double torque = std::abs(appliedJointTorque(s, w.joint->mobod, 0));
      peak_effort_fraction_ = std::max(peak_effort_fraction_, torque / u.effort);
      if (efforts_ && what.empty() && torque > u.effort) {
        what = fmt::format("joint '{}' needed {:.4g} past its effort {:.4g}", u.name, torque,
                           u.effort);
        effort = true;
      }
    }
  }
  if (!what.empty() && !state_) {
    state_ = s;
    effort_exceeded_ = effort;
    what_ = fmt::format("{} at {:.3f} s", what, s.getTime());
  }
}

}  // namespace gaitforge
