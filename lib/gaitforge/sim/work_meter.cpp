#include "gaitforge/sim/work_meter.h"

#include <algorithm>
#include <limits>

namespace gaitforge {

void WorkMeter::accumulate(const SimTK::State& s) {
  const double t = s.getTime();
  // Steps and samples arrive in time order; t = 0 and the end come as both.
  if (!records_.empty() && t <= records_.back().first) return;
  mechanism_.system.realize(s, SimTK::Stage::Acceleration);
  double power = 0.0;
  for (const auto* list : {&mechanism_.joints, &mechanism_.drives})
    for (const DrivenJoint& joint : *list)
      for (int i = 0; i < static_cast<int>(joint.axes.size()); ++i)
        power += std::max(0.0, appliedJointTorque(s, joint.mobod, i) *
                                   joint.mobod.getOneU(s, SimTK::MobilizerUIndex(i)));
  if (records_.empty()) {
    mass_ = mechanism_.matter.calcSystemMass(s);
    gravity_ = mechanism_.gravity.getMagnitude(s);
    records_.push_back({t, 0.0});
  } else {
    const auto& [t0, w0] = records_.back();
    records_.push_back({t, w0 + 0.5 * (power + last_power_) * (t - t0)});
  }
  last_power_ = power;
}

double WorkMeter::positiveWorkUpTo(double t) const { return valueUpTo(records_, t); }

double costOfTransport(double work, double mass, double gravity, double distance) {
  if (!(distance >= kLeastTransportDistance) || !(mass * gravity > 0.0))
    return std::numeric_limits<double>::infinity();
  return work / (mass * gravity * distance);
}

}  // namespace gaitforge
