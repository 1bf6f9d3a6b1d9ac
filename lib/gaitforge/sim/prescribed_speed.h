#pragma once
// Speed-controlled joints: a velocity-level Simbody Motion that drives every mobility of one
// mobilizer from a JointFunction of time. Simbody then computes the generalized force the
// motor must apply (read it with appliedJointTorque after realize(Acceleration)): a joint
// driven this way has unlimited torque, as Chrono::Engine's "speed engine" in the thesis.
//
// The functions are parameters of the built model, not state: each worker thread owns its own
// System, so a worker may swap them between evaluations (setFunction) without sharing anything.
#include <memory>
#include <vector>

#include <Simbody.h>

#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

// A speed that reads the state: a closed-loop controller's output (control/trot_cpg.h). value
// sees the state realized to Position (t, q and z); derivative, its exact time derivative, sees
// it realized to Velocity, so it may use u and anything computed from it, never accelerations.
class StateSpeed {
 public:
  virtual ~StateSpeed() = default;
  virtual double value(const SimTK::State& s) const = 0;
  virtual double derivative(const SimTK::State& s) const = 0;
  virtual std::unique_ptr<StateSpeed> clone() const = 0;
};

class PrescribedSpeed : public SimTK::Motion::Custom::Implementation {
 public:
  // One function per mobility of the mobilizer (a Pin has 1, a Gimbal 3); starts at zero speed.
  explicit PrescribedSpeed(int mobilities);

  // A function of time, or (below) of the state; setting one clears the other.
  void setFunction(int mobility, std::unique_ptr<JointFunction> function);
  void setStateSpeed(int mobility, std::unique_ptr<StateSpeed> speed);
  const JointFunction* function(int mobility) const;
  // The function of time at `mobility` removed and returned (null if none), for a controller
  // that drives the joint through it.
  std::unique_ptr<JointFunction> releaseFunction(int mobility);
  int mobilities() const { return static_cast<int>(functions_.size()); }

  Implementation* clone() const override;
  SimTK::Motion::Level getLevel(const SimTK::State&) const override {
    return SimTK::Motion::Velocity;
  }
  void calcPrescribedVelocity(const SimTK::State& s, int nu, SimTK::Real* u) const override;
  void calcPrescribedVelocityDot(const SimTK::State& s, int nu, SimTK::Real* udot) const override;

 private:
  std::vector<std::unique_ptr<JointFunction>> functions_;  // null = zero speed
  std::vector<std::unique_ptr<StateSpeed>> state_speeds_;  // null = the function of time
};

// Attaches a PrescribedSpeed for the `mobilities` speeds of `mobod` (1 for a Pin, 3 for a
// Gimbal) and returns it. Simbody owns it; the pointer stays valid as long as the System does.
PrescribedSpeed* addPrescribedSpeed(SimTK::MobilizedBody& mobod, int mobilities);

// The torque (or force, for a slider) the motor of `mobod` applies along mobility `index`.
// Simbody reports the prescribed generalized force on the left-hand side of the equations of
// motion, so the applied value is its negative. Requires Stage::Acceleration.
double appliedJointTorque(const SimTK::State& s, const SimTK::MobilizedBody& mobod, int index);

}  // namespace gaitforge
