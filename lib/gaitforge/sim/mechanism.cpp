#include "gaitforge/sim/mechanism.h"

#include <algorithm>

namespace gaitforge {

namespace {
constexpr double kStandardGravity = 9.81;  // m/s², along -Y (Y is up in every model)
}

Mechanism::Mechanism()
    : matter(system),
      forces(system),
      gravity(forces, matter, -SimTK::YAxis, kStandardGravity),
      tracker(system),
      contact(system, tracker) {
  // Replays draw the shapes and feet themselves (run/replay.cpp), not Simbody's body frames.
  matter.setShowDefaultGeometry(false);
  // Tracked dissipation lets tests close the energy balance: actuator work = change in
  // mechanical energy + what damping and contact dissipate.
  contact.setTrackDissipatedEnergy(true);
}

void Mechanism::finalize(const std::function<void(SimTK::State&)>& setInitialPosture) {
  initial_state_ = system.realizeTopology();
  setInitialPosture(initial_state_);
  system.realize(initial_state_, SimTK::Stage::Position);
}

void Mechanism::setInitialState(const SimTK::State& s) {
  initial_state_ = s;
  initial_state_.setTime(0.0);
  system.realize(initial_state_, SimTK::Stage::Position);
}

double Mechanism::lowestCorner(const SimTK::State& s, const Shape& shape) const {
  const SimTK::Transform X_GS = shape.body.getBodyTransform(s) * shape.X_BS;
  double lowest = SimTK::Infinity;
  for (int i = 0; i < 8; ++i) {
    const SimTK::Vec3 corner((i & 1 ? 1 : -1) * shape.half_extents[0],
                             (i & 2 ? 1 : -1) * shape.half_extents[1],
                             (i & 4 ? 1 : -1) * shape.half_extents[2]);
    lowest = std::min(lowest, (X_GS * corner)[1]);
  }
  return lowest;
}

double Mechanism::springLength(const SimTK::State& s, const Suspension& spring) const {
  return spring.rest_length + spring.slider.getOneQ(s, SimTK::MobilizerQIndex(0));
}

}  // namespace gaitforge
