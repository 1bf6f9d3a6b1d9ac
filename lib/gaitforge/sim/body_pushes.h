#pragma once
// Pushes on one body (a robustness trial's shove on the torso, issue 24): each a force through
// the body's origin that rises and falls as a half sine over `duration`, so that its integral
// is `impulse` (N s, in the ground frame) and the integrator sees no step in the force.
// No pushes: no force (a model carries this element whether or not a run pushes).
#include <vector>

#include <Simbody.h>

#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

struct Push {
  double start = 0.0;     // s
  double duration = 0.1;  // s
  SimTK::Vec3 impulse{0}; // N s, ground frame (x forward, z to the right)
};

class BodyPushes {
 public:
  // Adds the force to `mechanism`'s forces (which own it).
  BodyPushes(Mechanism& mechanism, const SimTK::MobilizedBody& body);

  // The pushes of the runs to come (parameters, like the joints' functions), each start,
  // middle and end made one of the mechanism's step_breaks; throws gaitforge::Error for a non-positive
  // duration or a non-finite value.
  void setPushes(const std::vector<Push>& pushes);
  // The force the pushes apply at time t, N.
  SimTK::Vec3 force(double t) const;

  class Impl;

 private:
  Impl* impl_;  // owned by the force subsystem
  std::vector<double>* step_breaks_;  // the mechanism's
};

}  // namespace gaitforge
