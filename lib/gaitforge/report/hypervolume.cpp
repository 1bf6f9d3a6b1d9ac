#include "gaitforge/report/hypervolume.h"

#include <algorithm>

namespace gaitforge {

double hypervolume2(std::vector<Objectives2> points, const Objectives2& reference) {
  // Only points beyond the reference in both objectives dominate any of the box.
  points.erase(std::remove_if(points.begin(), points.end(),
                              [&](const Objectives2& p) {
                                return !(p[0] > reference[0] && p[1] > reference[1]);
                              }),
               points.end());
  // Sweep from the best first objective down: each point adds the strip between its first
  // objective and the reference, as high as it rises above the highest second objective so far.
  std::sort(points.begin(), points.end(),
            [](const Objectives2& a, const Objectives2& b) { return a[0] > b[0]; });
  double area = 0.0, top = reference[1];
  for (const Objectives2& p : points) {
    if (p[1] <= top) continue;  // dominated by a point already swept
    area += (p[0] - reference[0]) * (p[1] - top);
    top = p[1];
  }
  return area;
}

}  // namespace gaitforge
