#pragma once
// Two forelimbs on a wheeled support cart (thesis section 4.1, Figs. 4.1-4.3). The cart stands
// in for the missing hind limbs: a body of 0.14 x 0.1 x 0.02 m on four wheels (0.04 m across,
// 0.01 m wide, a small gap from the body), free to roll, skid and turn on the ground. A boom
// carries a vertical guide ahead of the cart in which the shoulder girdle slides freely up and
// down: the girdle (with the two scapula-body joints) rises as the limbs stand up while the
// cart keeps it level and upright, as the support of chapter 3 did for one limb. The limbs'
// weight therefore rests on their feet; the cart carries only itself.
//
// Wheels are passive or driven at a constant speed (section 5.4: 3.5 rad/s); a driven wheel
// reaches its speed over a short smooth ramp (a speed step would be an impulse) and can push
// only as hard as friction lets it.
#include <memory>
#include <vector>

#include "gaitforge/model/forelimb.h"

namespace gaitforge {

struct ForelimbCartSpec {
  ForelimbSpec limb;               // both limbs (scapula_joint chooses pitch or roll-pitch-yaw)
  double body_length = 0.14;       // m, along X (section 4.1)
  double body_width = 0.1;         // m, along Z
  double body_height = 0.02;       // m
  double body_mass = 0.4;          // kg (section 4.1)
  double wheel_radius = 0.02;      // m (0.04 m diameter)
  double wheel_width = 0.01;       // m
  double wheel_mass = 0.4;         // kg each
  double wheel_gap = 0.005;        // m between the body's side and a wheel
  double wheelbase = 0.1;          // m between front and rear axles
  double boom_length = 0.2;        // m from the cart's centre forward to the girdle guide
  double girdle_mass = 0.4;        // kg: with the limbs the front weighs 2 kg (section 4.1)
  double girdle_length = 0.04;     // m, along X
  double girdle_height = 0.02;     // m
  double girdle_width = 0.1;       // m between the two scapula-body joints A
  double lowest_girdle = 0.08;     // m: a bump stop keeps A at least this high
  double wheel_ramp_s = 0.2;       // s for a driven wheel to reach its speed
  // Wheel-ground contact: hard rubber, stiffer than the feet, so that the wheels sink little
  // (compliant contact shortens the rolling radius by the penetration).
  double wheel_contact_stiffness = 3e7;  // Pa
  double wheel_contact_dissipation = 0.5;  // s/m

  void validate() const;
  double totalMass() const;        // cart, wheels, girdle and both limbs
};

struct ForelimbCart {
  std::unique_ptr<Mechanism> mechanism;
  SimTK::MobilizedBody cart;       // free body: the cart's frame at its centre, axles' height
  SimTK::MobilizedBody girdle;     // slides along the cart's vertical guide
  std::vector<SimTK::MobilizedBody> wheels;
  std::vector<PrescribedSpeed*> wheel_drives;
  Forelimb left, right;

  // Wheels driven at `speed` rad/s (positive rolls forward), or passive: changes the
  // functions of the drives and the enabled state of their Motions in `s`.
  void setWheelsDriven(SimTK::State& s, double speed) const;
  void setWheelsPassive(SimTK::State& s) const;
  // Mid-point of the two scapula-body joints (thesis Fig. 5.15's red cross). Stage::Position.
  SimTK::Vec3 shoulderMidpoint(const SimTK::State& s) const;

  double wheel_ramp_s_ = 0.2;      // from the spec
};

// Builds the model at rest: limbs in their rest posture with the feet's lowest points and the
// wheels on the ground, springs at rest length, wheels passive.
ForelimbCart buildForelimbCart(const ForelimbCartSpec& spec);

}  // namespace gaitforge
