#pragma once
// Two forelimbs on a wheeled support cart (thesis section 4.1, Figs. 4.1-4.3). The cart stands
// in for the missing hind limbs: a body of 0.14 x 0.1 x 0.02 m on four wheels (0.04 m across,
// 0.01 m wide), free to roll, skid and turn on the ground. The wheels sit on 0.05 m axle stubs
// (a 0.21 m track), not the thesis's "small gap": on a narrower track the 2 kg cart cannot
// carry the roll moment of a front standing on one foot and it tipped over (doc/models.md). A post on
// the cart carries a passive pitch hinge (the thesis's "passive rotational support"); a rigid
// torso runs forward from it to the shoulder girdle that holds the two scapula-body joints.
// The front thus stands on three points, the hinge and the two feet: it cannot tip forward or
// back, the hinge takes part of its weight onto the cart, and the torso pitches a little as
// the limbs raise the girdle (about 10 degrees from rest to the 0.24 m standing height).
// The hinge sits at the girdle's rest height, so the torso is level at the rest posture.
// (A first design with the girdle in a free vertical guide on the cart failed: a front that
// stands on one line of feet needs a pitch moment the 2 kg cart cannot give, and it tipped.)
//
// Wheels are passive or driven at a constant speed (section 5.4: 3.5 rad/s); a driven wheel
// reaches its speed over a short smooth ramp from the speed it had (a speed step would be an
// impulse) and can push only as hard as friction lets it.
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
  double wheel_gap = 0.05;         // m between the body's side and a wheel (the axle stub)
  double wheelbase = 0.1;          // m between front and rear axles
  double torso_length = 0.4;       // m from the hinge to the girdle's centre (0.24 m body + ...)
  double hinge_height = 0.0;       // m above the ground; 0 = the girdle's rest height
  double pitch_limit_deg = 45.0;   // bump stops of the hinge, nose up and down
  double girdle_mass = 0.1;        // kg (torso and girdle): with two 0.95 kg limbs the front
                                   // weighs 2 kg (section 4.1)
  double girdle_length = 0.04;     // m, along X
  double girdle_height = 0.02;     // m
  double girdle_width = 0.1;       // m between the two scapula-body joints A
  double wheel_ramp_s = 0.2;       // s for a driven wheel to reach its speed
  // Wheel-ground contact: hard rubber, stiffer than the feet, so that the wheels sink little
  // (compliant contact shortens the rolling radius by the penetration).
  // Hard rubber tyres (doc/models.md): 1e7 Pa sinks a wheel about 0.2 mm, so it rolls within
  // 1 % of omega r; 2 s/m damps its bounce on the ground (at 0.5 s/m it rang at ~76 Hz with a
  // damping ratio of 0.01, which cost the walks a third more steps).
  double wheel_contact_stiffness = 1e7;    // Pa
  double wheel_contact_dissipation = 2.0;  // s/m

  void validate() const;
  double totalMass() const;        // cart, wheels, girdle and both limbs
  double hingeHeight() const;      // hinge_height, or the girdle's rest height if 0
};

struct ForelimbCart {
  std::unique_ptr<Mechanism> mechanism;
  SimTK::MobilizedBody cart;       // free body: the cart's frame at its centre, axles' height
  SimTK::MobilizedBody girdle;     // torso and girdle, on the hinge; origin at the girdle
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
