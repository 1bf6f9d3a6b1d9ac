#pragma once
// Numbers, names and name lists as messages show them.
#include <string>
#include <string_view>
#include <vector>

namespace gaitforge {

// Shortest text that reads back as the same double, so messages say "min (2)" and "0.1" rather
// than "2.000000" or "0.10000000000000001"; whole numbers as written (100000, not 1e+05).
std::string formatNumber(double x);
// "a, b, c", or "(none)".
std::string joinNames(const std::vector<std::string>& names);
// `text` with every control character written as an escape, for a name or key read from a
// file that a message quotes: a newline would split the message over lines, and an escape
// sequence (ESC, or the C1 control CSI) would reach the terminal as a command. \n, \r, \t
// and \xNN for the other C0 controls and DEL; \u0080 to \u009f for the C1 controls; \xNN
// for each byte that is not UTF-8. Everything else, other letters included, stays as written.
std::string escapeControls(std::string_view text);

}  // namespace gaitforge
