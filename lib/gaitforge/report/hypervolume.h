#pragma once
// Hypervolume of a set of points in two objectives, both MAXIMIZED (as every fitness in
// gaitforge): the area of what they dominate above a reference point that every objective
// must beat to count (a point not better than the reference in both adds nothing). The
// standard quality of an approximated Pareto front (Zitzler and Thiele 1998): larger is
// better, and only a set nearer to or wider along the true front has more.
#include <array>
#include <vector>

namespace gaitforge {

using Objectives2 = std::array<double, 2>;

double hypervolume2(std::vector<Objectives2> points, const Objectives2& reference);

}  // namespace gaitforge
