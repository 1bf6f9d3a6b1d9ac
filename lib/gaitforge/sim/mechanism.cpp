#include "gaitforge/sim/mechanism.h"

#include <algorithm>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {
constexpr double kStandardGravity = 9.81;  // m/s², along -Y (Y is up in every model)
}

void ContactSpec::validate(const char* owner) const {
  GF_CHECK(material.stiffness > 0, owner << ": contact stiffness must be positive");
  GF_CHECK(material.dissipation >= 0, owner << ": contact dissipation must not be negative");
  GF_CHECK(material.friction_static >= material.friction_dynamic &&
               material.friction_dynamic >= 0,
           owner << ": need friction_static >= friction_dynamic >= 0");
  GF_CHECK(material.tangential_stiffness > 0 && material.tangential_damping >= 0 &&
               material.slip_speed > 0,
           owner << ": the friction spring needs a positive stiffness and slip speed and a "
                    "damping >= 0");
  GF_CHECK(transition_speed > 0, owner << ": contact transition_speed must be positive");
}

Mechanism::Mechanism(const ContactSpec& contact)
    : matter(system),
      forces(system),
      gravity(forces, matter, -SimTK::YAxis, kStandardGravity),
      ground(forces),
      contact_(contact) {
  // Replays draw the shapes and feet themselves (run/replay.cpp), not Simbody's body frames.
  matter.setShowDefaultGeometry(false);
  if (contact_.model == ContactModel::SimbodyCompliant) {
    tracker = std::make_unique<SimTK::ContactTrackerSubsystem>(system);
    compliant = std::make_unique<SimTK::CompliantContactSubsystem>(system, *tracker);
    compliant->setTransitionVelocity(contact.transition_speed);
    // Tracked dissipation lets tests close the energy balance: actuator work = change in
    // mechanical energy + what damping and contact dissipate.
    compliant->setTrackDissipatedEnergy(true);
  }
}

void Mechanism::addGroundSphere(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BC,
                                double radius, const GroundContactMaterial& material) {
  if (contact_.model == ContactModel::FrictionSpring) {
    ground.addSphere(body, p_BC, radius, material);
    return;
  }
  if (!floor_added_) {
    // The half-space's outward normal is -X of its frame: turn it to +Y.
    const SimTK::ContactMaterial floor(contact_.floor_stiffness, contact_.floor_dissipation,
                                       material.friction_static, material.friction_dynamic, 0.0);
    matter.Ground().updBody().addContactSurface(
        SimTK::Transform(SimTK::Rotation(-SimTK::Pi / 2, SimTK::ZAxis)),
        SimTK::ContactSurface(SimTK::ContactGeometry::HalfSpace(), floor));
    floor_added_ = true;
  }
  const SimTK::ContactMaterial sphere(material.stiffness, material.dissipation,
                                      material.friction_static, material.friction_dynamic, 0.0);
  SimTK::MobilizedBody handle = body;  // a handle: the copy refers to the same body
  handle.updBody().addContactSurface(
      SimTK::Transform(p_BC),
      SimTK::ContactSurface(SimTK::ContactGeometry::Sphere(radius), sphere));
}

double Mechanism::contactDissipatedEnergy(const SimTK::State& s) const {
  return compliant ? compliant->getDissipatedEnergy(s) : ground.dissipatedEnergy(s);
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
