#pragma once
// Numbers read from files and the command line (CSV cells, --genes): decimal text only, one
// grammar everywhere. strtod alone would also take "nan", "inf", hex ("0x1p3") and leading
// spaces, and turn "1e999" into infinity; a regular expression for the grammar recursed once
// per character and overflowed the stack on a value of 100 000 digits. This parser is one
// pass over the text, so no length can crash it.
#include <optional>
#include <string>
#include <string_view>

namespace gaitforge {

// What a decimal number may look like, for messages.
inline constexpr const char* kDecimalForm =
    "a decimal number such as 12, -0.25 or 1.5e-3 (no nan, inf or hex)";

// `text` as a double when it is [+-] digits [. digits] [(e|E) [+-] digits] (or [+-] . digits
// ...) and finite: a value beyond a double's range (about 1.8e308) is refused, one too small
// to tell from 0 reads as 0 or the nearest subnormal. Otherwise nullopt, with `problem` (when
// given) saying why, the text quoted (its start only when long, control characters escaped):
// "'nan' is not a decimal number ..." or "'1e999' is beyond a double's range ...".
std::optional<double> parseDecimal(std::string_view text, std::string* problem = nullptr);

}  // namespace gaitforge
