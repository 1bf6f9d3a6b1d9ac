#pragma once
// The motors' positive work over a run, for scores that weigh energy on the optimizer's runs
// (which have no Recorder): the integral of max(tau u, 0) summed over every driven mobility
// (the gait's joints and the other drives), by the trapezoid rule over the integrator's steps
// and the output samples (as the Recorder's positive_work_J, sim/recorder.h: over steps alone
// the rule is too coarse where the integrator takes long steps).
#include <utility>
#include <vector>

#include "gaitforge/sim/running_record.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {

class WorkMeter : public SimulationObserver {
 public:
  explicit WorkMeter(const Mechanism& mechanism) : mechanism_(mechanism) {}
  void onStep(const SimTK::State& s) override { accumulate(s); }
  void onSample(const SimTK::State& s) override { accumulate(s); }
  bool wantsSamples() const override { return true; }

  // Positive work up to time t (J), for a run scored where it fell while it went on.
  double positiveWorkUpTo(double t) const;
  // The model's mass (kg) and gravity (m/s^2), read at the first step.
  double mass() const { return mass_; }
  double gravity() const { return gravity_; }

 private:
  void accumulate(const SimTK::State& s);

  const Mechanism& mechanism_;
  RunningRecord records_;  // (time, positive work so far)
  double last_power_ = 0.0;
  double mass_ = 0.0, gravity_ = 0.0;
};

// Below this distance a run went nowhere (a standing phase, a gait that settles a millimetre
// forward), and a cost of transport would be a division by almost nothing.
constexpr double kLeastTransportDistance = 0.01;  // m

// The mechanical cost of transport: `work` over the weight times `distance` (doc/models.md
// "Energy"); infinite where the run went less than kLeastTransportDistance forward.
double costOfTransport(double work, double mass, double gravity, double distance);

}  // namespace gaitforge
