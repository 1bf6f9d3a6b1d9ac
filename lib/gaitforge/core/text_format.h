#pragma once
// Numbers and name lists as messages show them.
#include <string>
#include <vector>

namespace gaitforge {

// Shortest text that reads back as the same double, so messages say "min (2)" and "0.1" rather
// than "2.000000" or "0.10000000000000001"; whole numbers as written (100000, not 1e+05).
std::string formatNumber(double x);
// "a, b, c", or "(none)".
std::string joinNames(const std::vector<std::string>& names);

}  // namespace gaitforge
