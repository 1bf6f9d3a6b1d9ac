#include "gaitforge/sim/mechanism.h"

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
  // Tracked dissipation lets tests close the energy balance: actuator work = change in
  // mechanical energy + what damping and contact dissipate.
  contact.setTrackDissipatedEnergy(true);
}

void Mechanism::finalize(const std::function<void(SimTK::State&)>& setInitialPosture) {
  initial_state_ = system.realizeTopology();
  setInitialPosture(initial_state_);
  system.realize(initial_state_, SimTK::Stage::Position);
}

double Mechanism::springLength(const SimTK::State& s, const Suspension& spring) const {
  return spring.rest_length + spring.slider.getOneQ(s, SimTK::MobilizerQIndex(0));
}

}  // namespace gaitforge
