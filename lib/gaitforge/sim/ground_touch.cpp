#include "gaitforge/sim/ground_touch.h"

namespace gaitforge {

GroundTouchMonitor::GroundTouchMonitor(const Mechanism& mechanism, bool stop_on_touch)
    : mechanism_(mechanism), stop_on_touch_(stop_on_touch) {}

void GroundTouchMonitor::onStep(const SimTK::State& s) {
  if (touched()) return;
  for (const Shape& shape : mechanism_.shapes) {
    if (shape.may_touch_ground) continue;
    if (mechanism_.lowestCorner(s, shape) < 0.0) {
      touch_state_ = s;
      shape_ = shape.name;
      return;
    }
  }
}

}  // namespace gaitforge
