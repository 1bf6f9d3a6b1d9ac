#pragma once
// Watches for any shape that may not touch the ground (links, cart body, girdle) dipping below
// it, over every integrator step. The models give only feet and wheels contact surfaces, so
// another body reaching the ground would pass through it: a fall, which the phases score as
// such (phase/forelimb_cart.h) and report in their metrics.
#include <optional>
#include <string>

#include "gaitforge/sim/simulation.h"

namespace gaitforge {

class GroundTouchMonitor : public SimulationObserver {
 public:
  // With `stop_on_touch` the simulation ends at the first touch (optimizing); without, it goes
  // on (a recorded replay) and only the first touch is kept.
  GroundTouchMonitor(const Mechanism& mechanism, bool stop_on_touch);

  void onStep(const SimTK::State& s) override;
  bool shouldTerminate(const SimTK::State&) override { return stop_on_touch_ && touched(); }

  bool touched() const { return touch_state_.has_value(); }
  const SimTK::State& touchState() const { return *touch_state_; }  // requires touched()
  double touchTime() const { return touched() ? touch_state_->getTime() : 0.0; }
  const std::string& touchedShape() const { return shape_; }

 private:
  const Mechanism& mechanism_;
  bool stop_on_touch_;
  std::optional<SimTK::State> touch_state_;
  std::string shape_;
};

// "<shape> touched the ground at <t> s", for a run's notes.
std::string touchNote(const GroundTouchMonitor& monitor);

}  // namespace gaitforge
