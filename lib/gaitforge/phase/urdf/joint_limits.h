#pragma once
// A URDF robot's joint limits watched over a run (doc/urdf.md "Limits"): every moving joint's
// position (revolute, prismatic; not a sprung joint's, whose limits are its bump stops) and
// velocity limit, and each driven joint's effort, the
// torque its motor applies (sim/prescribed_speed.h). The first instant one is passed is kept,
// with what was passed; the largest effort as a fraction of its limit is measured throughout.
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/model/urdf_body.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {

class JointLimitMonitor : public SimulationObserver {
 public:
  // `positions`: watch the position and velocity limits; `efforts`: the driven joints'
  // efforts; `stop`: end the run at the first one passed.
  JointLimitMonitor(const UrdfBody& body, bool positions, bool efforts, bool stop);
  void onStep(const SimTK::State& s) override;
  bool shouldTerminate(const SimTK::State&) override { return stop_ && exceeded(); }

  bool exceeded() const { return state_.has_value(); }
  const SimTK::State& exceededState() const { return *state_; }
  double exceededTime() const { return exceeded() ? state_->getTime() : 0.0; }
  bool effortExceeded() const { return effort_exceeded_; }
  // "joint 'knee' passed its upper limit 1.2 rad at 0.53 s", or "".
  const std::string& what() const { return what_; }
  // The largest |torque| / effort of any driven joint with an effort, over the steps up to the
  // last (0 before the first step or without efforts).
  double peakEffortFraction() const { return peak_effort_fraction_; }

 private:
  struct Watched {
    const UrdfBody::Joint* joint;
    bool driven;
  };
  const UrdfBody& body_;
  std::vector<Watched> watched_;
  bool positions_, efforts_, stop_;
  bool any_effort_ = false;  // a driven joint with an effort: the steps realize accelerations
  std::optional<SimTK::State> state_;
  bool effort_exceeded_ = false;
  std::string what_;
  double peak_effort_fraction_ = 0.0;
};

}  // namespace gaitforge
