#pragma once
// Contact of spheres (feet, wheels) with the ground plane y = 0, as one Simbody force. Every
// contact of our models is a sphere on flat ground, so no collision search is needed: each
// sphere's depth below the plane is read from its centre.
//
// Normal force (Hunt and Crossley 1975 on Hertz): with depth d = r - y_centre > 0,
//   f_n = k d^(3/2) (1 + 3/2 c d'),  k = 4/3 E sqrt(r),  f_n >= 0,
// E the sphere's plane-strain modulus against a rigid ground (Pa), c its dissipation (s/m).
//
// Friction: an elastic "bristle" while the contact sticks, Coulomb's limit while it slides
// (the idea of Dahl's and of the elasto-plastic friction models, and of the friction spring in
// Anderson and Pandy's contact). Each sphere carries a tangential deflection s (a state, in
// the ground plane):
//   F_t = -k_t s - c_t v_slip, limited to mu f_n, where v_slip is the velocity of the
//   sphere's material point at the contact and mu goes from mu_static at rest to mu_dynamic
//   above the slip speed;
//   s' = v_slip while |F_t| stays within the limit (sticking: a constant tangential load
//   holds the foot without creep, however light it is);
//   beyond the limit s also flows back towards it with time constant kFlowTime, so that
//   sliding never stores more than the limit;
//   out of contact s relaxes to zero with the same time constant, so a foot lands unstrained.
// Because s follows the slip of the material point, a sphere that rolls without slipping
// (a wheel, a foot turning with its leg) strains nothing. The step size this needs is set by
// k_t and c_t on the lightest body in contact, not by a regularized viscous slope under
// rest as Simbody's Stribeck model has (doc/models.md, doc/performance.md).
//
// Energy: the work the contacts take from the bodies is integrated exactly (one state), the
// normal and friction springs' stored energy is the force's potential energy, and what they
// took and no longer store was dissipated.
#include <cstddef>
#include <vector>

#include <Simbody.h>

namespace gaitforge {

struct GroundContactMaterial {
  double stiffness = 1e7;             // Pa, E / (1 - nu^2) of the sphere on a rigid ground
  double dissipation = 1.0;           // s/m, Hunt-Crossley
  double friction_static = 0.8;
  double friction_dynamic = 0.6;
  double slip_speed = 0.01;           // m/s: mu is static below, dynamic well above
  double tangential_stiffness = 2e4;  // N/m, the sticking contact's friction spring
  double tangential_damping = 20.0;   // N s/m, in parallel with it
};

// A smooth bump across the walking direction (a robustness trial's "1 cm bump"): the ground
// rises to `height` as 1 - cos over [x, x + width] in ground x and is flat in z. The contact
// force stays vertical over it: a 1 cm bump 20 cm wide slopes at most 9 degrees, and the feet
// are what meets it.
struct GroundRidge {
  double x = 0.0, width = 0.2, height = 0.01;  // m
};

class GroundContact {
 public:
  // Adds the force to `forces` (which owns it). Spheres are added before the system's
  // topology is realized.
  explicit GroundContact(SimTK::GeneralForceSubsystem& forces);

  // A sphere of `radius` centred at `p_BC` on `body`; returns its index.
  std::size_t addSphere(const SimTK::MobilizedBody& body, const SimTK::Vec3& p_BC, double radius,
                        const GroundContactMaterial& material);
  std::size_t sphereCount() const;

  // Parameters of the runs to come (as the joints' functions), not state:
  // every sphere's friction coefficients times `scale` (1 = as built; > 0);
  void setFrictionScale(double scale);
  // and the ground's bumps (none = flat). Throws gaitforge::Error for bad values.
  void setRidges(const std::vector<GroundRidge>& ridges);
  // The ground's height at x under the ridges, m.
  double groundHeight(double x) const;

  // Normal force on sphere i, N (0 out of contact). Stage::Velocity.
  double normalForce(const SimTK::State& s, std::size_t i) const;
  // Friction force on sphere i in the ground plane (x, z), N. Stage::Velocity.
  SimTK::Vec2 frictionForce(const SimTK::State& s, std::size_t i) const;
  // The friction spring's deflection of sphere i (x, z), m.
  SimTK::Vec2 deflection(const SimTK::State& s, std::size_t i) const;
  // Energy stored in the normal and friction springs, J. Stage::Position.
  double storedEnergy(const SimTK::State& s) const;
  // Work the contacts took from the bodies since the state's start and no longer store, J.
  double dissipatedEnergy(const SimTK::State& s) const;

  class Impl;

 private:
  Impl* impl_;  // owned by the force subsystem
};

}  // namespace gaitforge
