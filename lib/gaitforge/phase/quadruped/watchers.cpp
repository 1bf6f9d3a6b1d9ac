#include "gaitforge/phase/quadruped/watchers.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/control/trot_cpg.h"

#include <fmt/format.h>

namespace gaitforge {

std::pair<double, double> torsoAttitude(const SimTK::MobilizedBody& torso, const SimTK::State& s) {
  const SimTK::Rotation& R = torso.getBodyRotation(s);
  return {std::asin(std::clamp(R.x()[1], -1.0, 1.0)) * kDegreesPerRadian,
          std::asin(std::clamp(-R.z()[1], -1.0, 1.0)) * kDegreesPerRadian};
}

void AttitudeRange::onStep(const SimTK::State& s) {
  const auto [pitch, roll] = torsoAttitude(torso_, s);
  pitch_min = std::min(pitch_min, pitch);
  pitch_max = std::max(pitch_max, pitch);
  roll_min = std::min(roll_min, roll);
  roll_max = std::max(roll_max, roll);
  const double yaw = std::abs(torsoYaw(torso_, s)) * kDegreesPerRadian;
  if (yaw_records_.empty() || yaw > yaw_records_.back().second)
    yaw_records_.push_back({s.getTime(), yaw});
}

double AttitudeRange::yawAbsMaxUpTo(double t) const { return valueUpTo(yaw_records_, t); }

void TiltMonitor::onStep(const SimTK::State& s) {
  if (tilted() || max_tilt_deg_ <= 0) return;
  const auto [pitch, roll] = torsoAttitude(torso_, s);
  if (std::abs(pitch) > max_tilt_deg_ || std::abs(roll) > max_tilt_deg_) state_ = s;
}

void TorqueLimitMonitor::onStep(const SimTK::State& s) {
  if (limit_ <= 0 || (stop_ && exceeded())) return;
  mechanism_.system.realize(s, SimTK::Stage::Acceleration);
  double peak = peak_records_.empty() ? 0.0 : peak_records_.back().second;
  const double before = peak;
  for (const DrivenJoint& joint : mechanism_.joints)
    for (int i = 0; i < static_cast<int>(joint.axes.size()); ++i) {
      const double torque = std::abs(appliedJointTorque(s, joint.mobod, i));
      peak = std::max(peak, torque);
      if (torque > limit_ && !exceeded()) {
        state_ = s;
        joint_ = joint.name + "_" + joint.axes[static_cast<std::size_t>(i)];
      }
    }
  if (peak > before) peak_records_.push_back({s.getTime(), peak});
}

double TorqueLimitMonitor::peakUpTo(double t) const { return valueUpTo(peak_records_, t); }

ScoredAt scoredAt(const GroundTouchMonitor& touch, const TiltMonitor& tilt,
                  const SimTK::State& end, const TorqueLimitMonitor* torque) {
  // The earliest of the causes that happened; on equal times touch, then tilt, then torque.
  ScoredAt at{false, FallCause::None, &end};
  auto consider = [&](bool happened, FallCause cause, const SimTK::State& s) {
    if (happened && (!at.fell || s.getTime() < at.state->getTime())) at = {true, cause, &s};
  };
  if (touch.touched()) consider(true, FallCause::Touch, touch.touchState());
  if (tilt.tilted()) consider(true, FallCause::Tilt, tilt.tiltState());
  if (torque && torque->stalled())
    consider(true, FallCause::TorqueLimit, torque->exceededState());
  return at;
}

std::string fallNote(const ScoredAt& at, const GroundTouchMonitor& touch, const TiltMonitor& tilt,
                     double max_tilt_deg, const TorqueLimitMonitor* torque) {
  switch (at.cause) {
    case FallCause::None: return "";
    case FallCause::Touch: return touchNote(touch);
    case FallCause::Tilt:
      return fmt::format("the torso tilted beyond {:g} degrees at {:.3f} s", max_tilt_deg,
                         tilt.tiltTime());
    case FallCause::TorqueLimit:
      return fmt::format("the {} motor needed more than its torque limit at {:.3f} s",
                         torque->joint(), torque->exceededTime());
  }
  return "";
}

FootContactTrace::FootContactTrace(const LeggedBody& model) {
  for (const Forelimb& leg : model.legs)
    feet_.push_back(&model.mechanism->feet.at(static_cast<std::size_t>(leg.foot_index)));
  contact.resize(feet_.size());
  x.resize(feet_.size());
  z.resize(feet_.size());
}

void YawTrace::onStep(const SimTK::State& s) {
  double yaw = torsoYaw(torso_, s);
  if (!yaw_.empty()) yaw = yaw_.back() + std::remainder(yaw - yaw_.back(), 2 * SimTK::Pi);
  time_.push_back(s.getTime());
  yaw_.push_back(yaw);
}

double YawTrace::largestDeg() const {
  double largest = 0.0;
  for (double y : yaw_) largest = std::max(largest, std::abs(y));
  return largest * kDegreesPerRadian;
}

double YawTrace::meanOverLastDeg(double period) const {
  if (time_.size() < 2) return yaw_.empty() ? 0.0 : yaw_.back() * kDegreesPerRadian;
  const double from = std::max(time_.front(), time_.back() - period);
  double area = 0.0;
  for (std::size_t i = 1; i < time_.size(); ++i) {
    if (time_[i] <= from) continue;
    const double t0 = std::max(time_[i - 1], from);
    area += 0.5 * (yaw_[i] + yaw_[i - 1]) * (time_[i] - t0);
  }
  return area / std::max(time_.back() - from, 1e-12) * kDegreesPerRadian;
}

FootContactTrace::FootContactTrace(const Mechanism& mechanism) {
  for (const Foot& foot : mechanism.feet) feet_.push_back(&foot);
  contact.resize(feet_.size());
  x.resize(feet_.size());
  z.resize(feet_.size());
}

GaitReport touchdownGaitOf(const FootContactTrace& feet, double period) {
  GaitRecording r;
  r.time = feet.times;
  const std::vector<double> zeros(feet.times.size(), 0.0);
  for (std::size_t f = 0; f < feet.contact.size(); ++f)
    r.feet.push_back({feet.contact[f], feet.x[f], feet.z[f]});
  r.yaw = r.pitch = r.roll = r.com_x = r.com_z = zeros;
  return analyseGait(r, period, period, 1.0);
}

void FootContactTrace::onStep(const SimTK::State& s) {
  if (!times.empty() && s.getTime() <= times.back()) return;  // t = 0 comes twice
  times.push_back(s.getTime());
  for (std::size_t k = 0; k < feet_.size(); ++k) {
    contact[k].push_back(feet_[k]->touchesGround(s) ? 1.0 : 0.0);
    const SimTK::Vec3 centre = feet_[k]->body.findStationLocationInGround(s, feet_[k]->p_BC);
    x[k].push_back(centre[0]);
    z[k].push_back(centre[2]);
  }
}

void FootContactTrace::truncateAfter(double t) {
  const auto n = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) -
                                          times.begin());
  times.resize(n);
  for (std::size_t k = 0; k < feet_.size(); ++k) {
    contact[k].resize(n);
    x[k].resize(n);
    z[k].resize(n);
  }
}

QuadrupedContacts FootContactTrace::quadrupedContacts() const {
  GF_CHECK(contact.size() == 4, "a quadruped's contacts need four feet, not " << contact.size());
  return {contact[0], contact[1], contact[2], contact[3]};
}

}  // namespace gaitforge
