#include "gaitforge/control/gait_pattern.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"

namespace gaitforge {

namespace {

// The number of rows when the legs are left-right pairs, one pair per row 0..K-1; else 0.
int pairedRows(const std::vector<LegPlace>& legs) {
  if (legs.empty() || legs.size() % 2 != 0) return 0;
  const int rows = static_cast<int>(legs.size() / 2);
  std::vector<int> left(static_cast<std::size_t>(rows), 0), right(left);
  for (const LegPlace& leg : legs) {
    if (leg.row < 0 || leg.row >= rows) return 0;
    ++(leg.right ? right : left)[static_cast<std::size_t>(leg.row)];
  }
  for (int k = 0; k < rows; ++k)
    if (left[static_cast<std::size_t>(k)] != 1 || right[static_cast<std::size_t>(k)] != 1)
      return 0;
  return rows;
}

// n / d in [0, 1), n and d small integers: exact for the halves and quarters.
double fraction(int n, int d) {
  const int m = ((n % d) + d) % d;
  return static_cast<double>(m) / d;
}

}  // namespace

std::vector<std::string> patternsFor(const std::vector<LegPlace>& legs) {
  switch (pairedRows(legs)) {
    case 0: return {};
    case 2: return {"alternating", "trot", "pace", "bound", "walk"};
    case 3: return {"alternating", "tripod", "ripple", "wave"};
    case 4: return {"alternating", "tetrapod", "wave"};
    default: return {"alternating", "pace", "wave"};
  }
}

std::vector<double> patternOffsets(const std::string& pattern, const std::vector<LegPlace>& legs) {
  const std::vector<std::string> valid = patternsFor(legs);
  GF_CHECK(std::find(valid.begin(), valid.end(), pattern) != valid.end(),
           "gait pattern '" << pattern << "' does not apply to these " << legs.size()
                            << " legs; valid: "
                            << (valid.empty() ? std::string("none (the legs are not left-right "
                                                            "pairs, one per row)")
                                              : joinNames(valid)));
  const int rows = pairedRows(legs);
  const int n = 2 * rows;
  std::vector<double> offsets;
  for (const LegPlace& leg : legs) {
    const int k = leg.row, b = rows - 1 - leg.row, s = leg.right ? 1 : 0;
    if (pattern == "alternating" || pattern == "trot" || pattern == "tripod" ||
        pattern == "tetrapod")
      offsets.push_back(fraction(k + s + 1, 2));
    else if (pattern == "pace")
      offsets.push_back(fraction(1 - s, 2));
    else if (pattern == "bound")
      offsets.push_back(fraction(k, 2));
    else if (pattern == "walk" || pattern == "wave")
      offsets.push_back(fraction(2 * b + s * n, 2 * n));  // b / N + s / 2
    else  // ripple
      offsets.push_back(fraction(b + 2 * s, 3));
  }
  return offsets;
}

std::vector<std::vector<int>> patternGroups(const std::vector<double>& offsets) {
  std::vector<std::vector<int>> groups;
  std::vector<double> group_offsets;
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    bool placed = false;
    for (std::size_t g = 0; g < groups.size() && !placed; ++g) {
      const double d = std::abs(offsets[i] - group_offsets[g]);
      if (std::min(d, 1.0 - d) < 1e-9) {
        groups[g].push_back(static_cast<int>(i));
        placed = true;
      }
    }
    if (!placed) {
      groups.push_back({static_cast<int>(i)});
      group_offsets.push_back(offsets[i]);
    }
  }
  std::vector<std::size_t> order(groups.size());
  for (std::size_t g = 0; g < order.size(); ++g) order[g] = g;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return group_offsets[a] < group_offsets[b];
  });
  std::vector<std::vector<int>> sorted;
  for (std::size_t g : order) sorted.push_back(groups[g]);
  return sorted;
}

const std::vector<std::pair<std::string, std::string>>& patternChoices() {
  static const std::vector<std::pair<std::string, std::string>> choices = [] {
    std::vector<std::pair<std::string, std::string>> c;
    for (const char* name : {"alternating", "trot", "pace", "bound", "walk", "tripod", "ripple",
                             "wave", "tetrapod"})
      c.emplace_back(name, name);
    return c;
  }();
  return choices;
}

}  // namespace gaitforge
