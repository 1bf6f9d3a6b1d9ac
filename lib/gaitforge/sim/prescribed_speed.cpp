#include "gaitforge/sim/prescribed_speed.h"

#include "gaitforge/core/error.h"

namespace gaitforge {

PrescribedSpeed::PrescribedSpeed(int mobilities) : functions_(mobilities) {}

void PrescribedSpeed::setFunction(int mobility, std::unique_ptr<JointFunction> function) {
  GF_CHECK(mobility >= 0 && mobility < mobilities(),
           "mobility " << mobility << " out of range 0.." << mobilities() - 1);
  functions_[mobility] = std::move(function);
}

const JointFunction* PrescribedSpeed::function(int mobility) const {
  return functions_.at(mobility).get();
}

SimTK::Motion::Custom::Implementation* PrescribedSpeed::clone() const {
  auto* copy = new PrescribedSpeed(mobilities());
  for (int i = 0; i < mobilities(); ++i)
    if (functions_[i]) copy->functions_[i] = functions_[i]->clone();
  return copy;
}

void PrescribedSpeed::calcPrescribedVelocity(const SimTK::State& s, int nu,
                                             SimTK::Real* u) const {
  const double t = s.getTime();
  for (int i = 0; i < nu; ++i) u[i] = functions_[i] ? functions_[i]->value(t) : 0.0;
}

void PrescribedSpeed::calcPrescribedVelocityDot(const SimTK::State& s, int nu,
                                                SimTK::Real* udot) const {
  const double t = s.getTime();
  for (int i = 0; i < nu; ++i) udot[i] = functions_[i] ? functions_[i]->derivative(t) : 0.0;
}

PrescribedSpeed* addPrescribedSpeed(SimTK::MobilizedBody& mobod, int mobilities) {
  auto* impl = new PrescribedSpeed(mobilities);
  SimTK::Motion::Custom(mobod, impl);
  return impl;
}

double appliedJointTorque(const SimTK::State& s, const SimTK::MobilizedBody& mobod, int index) {
  return -mobod.getOneTau(s, SimTK::MobilizerUIndex(index));
}

}  // namespace gaitforge
