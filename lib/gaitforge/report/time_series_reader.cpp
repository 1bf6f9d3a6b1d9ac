#include "gaitforge/report/time_series_reader.h"

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"

namespace gaitforge {

TimeSeriesReader::TimeSeriesReader(const std::string& path) : csv_(path) { checkHeader(); }

TimeSeriesReader::TimeSeriesReader(std::istream& in, const std::string& where)
    : csv_(in, where) {
  checkHeader();
}

void TimeSeriesReader::checkHeader() {
  const std::vector<std::string>& header = csv_.header();
  // The recorder writes time_s; "time" is accepted too, as OpenSim names it.
  if (header.empty() || (header.front() != "time_s" && header.front() != "time"))
    throw InputError(where(), 1, 1,
                     "the first column must be 'time_s', got '" +
                         (header.empty() ? std::string() : header.front()) + "'");
}

bool TimeSeriesReader::next() {
  if (!csv_.next()) return false;
  const std::size_t n = csv_.cells().size();
  const double previous_time = rows_ > 0 ? values_.front() : 0.0;
  values_.resize(n);
  for (std::size_t c = 0; c < n; ++c) values_[c] = csv_.number(c);
  if (rows_ > 0 && !(values_.front() > previous_time))
    throw InputError(where(), csv_.line(), 1,
                     fmt::format("{} {} is not after {} on line {}: the time must increase "
                                 "from row to row",
                                 columns().front(), formatNumber(values_.front()),
                                 formatNumber(previous_time), previous_line_));
  previous_line_ = csv_.line();
  ++rows_;
  return true;
}

}  // namespace gaitforge
