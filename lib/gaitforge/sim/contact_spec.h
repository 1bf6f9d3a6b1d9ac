#pragma once
// How a model's spheres (feet, wheels) meet the ground: our sphere-plane force with a friction
// spring (sim/ground_contact.h), or Simbody's CompliantContactSubsystem with its Stribeck
// friction, kept to measure the two side by side. Every model spec holds one of these.
#include "gaitforge/sim/ground_contact.h"

namespace gaitforge {

enum class ContactModel {
  FrictionSpring,    // GroundContact: Hunt-Crossley normal force, sticking friction spring
  SimbodyCompliant,  // Simbody's Hunt-Crossley on a 1e9 Pa floor, Stribeck friction
};

struct ContactSpec {
  ContactModel model = ContactModel::FrictionSpring;
  // For SimbodyCompliant: stiffness, dissipation and the friction coefficients; the tangential
  // spring and the slip speed are GroundContact's alone.
  GroundContactMaterial material;
  // SimbodyCompliant only: below this slip speed Simbody's friction is a steep viscous slope.
  double transition_speed = 0.03;  // m/s
  // SimbodyCompliant only: the floor's material, which Simbody combines with the sphere's in
  // series (a floor much stiffer than the foot leaves the foot's stiffness in charge).
  double floor_stiffness = 1e9;    // Pa
  double floor_dissipation = 0.0;  // s/m

  // Throws gaitforge::Error naming the first invalid field, prefixed by `owner`.
  void validate(const char* owner) const;
};

}  // namespace gaitforge
