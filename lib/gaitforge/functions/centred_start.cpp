#include "gaitforge/functions/centred_start.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/functions/smooth_pulse.h"
#include "gaitforge/functions/speed_sum.h"

namespace gaitforge {

namespace {

constexpr int kSamples = 2000;
// An offset below this fraction of the swing is left alone (a microradian of a radian's
// swing): the refined extremes are accurate to about 1e-9 of it (a skewed peak is not a
// parabola), so a speed that starts mid-swing gets no pulse.
constexpr double kNegligible = 1e-6;

// The extreme of three equally spaced samples' parabola (the middle one the sampled extreme):
// it puts a smooth angle's peak far closer to the true one than the sample is.
double parabolaPeak(double before, double at, double after) {
  const double curvature = before - 2 * at + after;
  if (curvature == 0) return at;
  return at - (after - before) * (after - before) / (8 * curvature);
}

}  // namespace

AngleRange angleRange(const JointFunction& speed, double period) {
  GF_CHECK(std::isfinite(period) && period > 0,
           "angleRange: the period must be positive, got " << period);
  // One sample either side of the period, so that an extreme at its ends is refined too.
  std::vector<double> angle(kSamples + 3);
  for (int i = 0; i < kSamples + 3; ++i)
    angle[static_cast<std::size_t>(i)] =
        speed.integral(period * (1.0 + static_cast<double>(i - 1) / kSamples));
  std::size_t low = 1, high = 1;
  for (std::size_t i = 1; i <= kSamples + 1; ++i) {
    if (angle[i] < angle[low]) low = i;
    if (angle[i] > angle[high]) high = i;
  }
  return {parabolaPeak(angle[low - 1], angle[low], angle[low + 1]),
          parabolaPeak(angle[high - 1], angle[high], angle[high + 1])};
}

std::unique_ptr<JointFunction> centredOnStart(std::unique_ptr<JointFunction> speed,
                                              double period) {
  GF_CHECK(speed, "centredOnStart: no speed");
  const AngleRange range = angleRange(*speed, period);
  const double centre = range.centre();
  if (std::abs(centre) <= kNegligible * (range.highest - range.lowest)) return speed;
  // Ramps of half a period each and no plateau: the joint turns by amplitude * period / 2.
  const double half = period / 2;
  return std::make_unique<SpeedSum>(std::move(speed),
                                    std::make_unique<SmoothPulse>(-centre / half, half, half));
}

}  // namespace gaitforge
