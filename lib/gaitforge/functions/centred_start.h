#pragma once
// A periodic speed moved so that the angle it drives oscillates about where it started.
//
// A joint starts every trot at its standing angle q0 and turns by the speed's integral I(t),
// so it oscillates about q0 + c, c the centre of I's range over a period. Whether c is 0
// depends on where in its cycle the speed starts: a sine started at +-pi/2 has c = 0, but a
// skewed fast-return half a period after one that does (the trot's second pair), or an elbow
// led ahead of its limb (elbow_phase_deg), does not: c = (A / omega) cos theta(phase)
// (functions/fast_return.h), up to 0.95 A / omega at a 90 degree lead. The limbs then stand
// on elbows bent by different amounts, one diagonal pair longer than the other.
//
// centredOnStart adds to the speed a single SmoothPulse over its first period, ramping up for
// half a period and down for the other half, that turns the joint by -c: from the second
// period on the angle oscillates about q0, and the speed keeps its timing and a continuous
// derivative. Where c is negligible (below 1e-6 of the swing) the speed is returned as it was.
#include <memory>

#include "gaitforge/functions/joint_function.h"

namespace gaitforge {

// The range of speed.integral over [period, 2 period] (a periodic speed's angle sweeps the
// same range every period): 2000 samples, each extreme refined by the parabola through it
// and its neighbours. period > 0 (Error otherwise).
struct AngleRange {
  double lowest = 0.0, highest = 0.0;
  double centre() const { return 0.5 * (lowest + highest); }
};
AngleRange angleRange(const JointFunction& speed, double period);

// period > 0 (Error otherwise); `speed` must be periodic with that period and zero mean.
std::unique_ptr<JointFunction> centredOnStart(std::unique_ptr<JointFunction> speed,
                                              double period);

}  // namespace gaitforge
