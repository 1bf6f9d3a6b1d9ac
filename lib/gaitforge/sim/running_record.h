#pragma once
// A running figure of a run (the largest |yaw| so far, the positive work so far, the largest
// motor torque so far) kept as (time, value) records in time order, read back at any instant:
// observers record every step, and a run is scored at its end or at an earlier fall.
#include <algorithm>
#include <utility>
#include <vector>

namespace gaitforge {

using RunningRecord = std::vector<std::pair<double, double>>;  // (time, value so far)

// The value of the last record at or before t; 0 before the first.
inline double valueUpTo(const RunningRecord& records, double t) {
  const auto after = std::upper_bound(records.begin(), records.end(), t,
                                      [](double time, const auto& r) { return time < r.first; });
  return after == records.begin() ? 0.0 : std::prev(after)->second;
}

}  // namespace gaitforge
