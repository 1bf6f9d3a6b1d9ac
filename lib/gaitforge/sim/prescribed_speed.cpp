#include "gaitforge/sim/prescribed_speed.h"

#include "gaitforge/core/error.h"

namespace gaitforge {

PrescribedSpeed::PrescribedSpeed(int mobilities)
    : functions_(mobilities), state_speeds_(mobilities) {}

void PrescribedSpeed::setFunction(int mobility, std::unique_ptr<JointFunction> function) {
  GF_CHECK(mobility >= 0 && mobility < mobilities(),
           "mobility " << mobility << " out of range 0.." << mobilities() - 1);
  functions_[mobility] = std::move(function);
  state_speeds_[mobility] = nullptr;
}

void PrescribedSpeed::setStateSpeed(int mobility, std::unique_ptr<StateSpeed> speed) {
  GF_CHECK(mobility >= 0 && mobility < mobilities(),
           "mobility " << mobility << " out of range 0.." << mobilities() - 1);
  state_speeds_[mobility] = std::move(speed);
  functions_[mobility] = nullptr;
}

std::unique_ptr<JointFunction> PrescribedSpeed::releaseFunction(int mobility) {
  return std::move(functions_.at(mobility));
}

const JointFunction* PrescribedSpeed::function(int mobility) const {
  return functions_.at(mobility).get();
}

SimTK::Motion::Custom::Implementation* PrescribedSpeed::clone() const {
  auto* copy = new PrescribedSpeed(mobilities());
  for (int i = 0; i < mobilities(); ++i) {
    if (functions_[i]) copy->functions_[i] = functions_[i]->clone();
    if (state_speeds_[i]) copy->state_speeds_[i] = state_speeds_[i]->clone();
  }
  return copy;
}

void PrescribedSpeed::calcPrescribedVelocity(const SimTK::State& s, int nu,
                                             SimTK::Real* u) const {
  const double t = s.getTime();
  for (int i = 0; i < nu; ++i)
    u[i] = state_speeds_[i] ? state_speeds_[i]->value(s)
           : functions_[i]  ? functions_[i]->value(t)
                            : 0.0;
}

void PrescribedSpeed::calcPrescribedVelocityDot(const SimTK::State& s, int nu,
                                                SimTK::Real* udot) const {
  const double t = s.getTime();
  for (int i = 0; i < nu; ++i)
    udot[i] = state_speeds_[i] ? state_speeds_[i]->derivative(s)
              : functions_[i]  ? functions_[i]->derivative(t)
                               : 0.0;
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
