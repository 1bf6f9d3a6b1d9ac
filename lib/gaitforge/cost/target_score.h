#pragma once
// The thesis states its fitness terms as "unity when <value> is <target>" without a shape
// (section 3.3, its Fig. 3.8 is missing). We use the shape of its one explicit term, eq. 2.3:
// linear. A term is 1 at the target and falls linearly to 0 at `scale` away from it:
//   score = max(0, 1 - |value - target| / scale).
// With scale = target a length or speed scores 0 at zero and at twice the target.
#include <algorithm>
#include <cmath>

namespace gaitforge {

inline double targetScore(double value, double target, double scale) {
  if (!std::isfinite(value)) return 0.0;
  return std::max(0.0, 1.0 - std::abs(value - target) / scale);
}

}  // namespace gaitforge
