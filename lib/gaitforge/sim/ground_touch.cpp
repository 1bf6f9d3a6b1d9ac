#include "gaitforge/sim/ground_touch.h"

#include <cstdio>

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

std::string touchNote(const GroundTouchMonitor& monitor) {
  if (!monitor.touched()) return "";
  char time[32];
  std::snprintf(time, sizeof time, "%.3f", monitor.touchTime());
  return monitor.touchedShape() + " touched the ground at " + time + " s";
}

}  // namespace gaitforge
