#include "gaitforge/report/touchdown_gait.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/report/gait_metrics.h"

namespace gaitforge {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;
constexpr double kGravity = 9.81;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The pair rules' tolerance (an eighth of a cycle) and the duty and count tolerance.
constexpr double kLagTolerance = 0.125;
constexpr double kDutySpread = 0.1;
constexpr double kCountTolerance = 0.1;
constexpr double kPatternCountTolerance = 0.25;  // patternProblems: 0.75 to 1.25 a cycle

void checkSize(const std::vector<double>& series, std::size_t n, const char* name) {
  GF_CHECK(series.size() == n, "analyseGait: " << name << " has " << series.size()
                                               << " values but there are " << n << " times");
}

bool inside(double t, const GaitWindow& w) { return t >= w.w0 && t < w.w1; }

// A rule's part graded for a search: 1 while the error is within `tolerance`, then down to 0
// at `tolerance + fall`; an error not measured (NaN) scores 0.
double graded(double error, double tolerance, double fall) {
  return std::isnan(error) ? 0.0 : std::clamp(1.0 - (error - tolerance) / fall, 0.0, 1.0);
}

double median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// x wrapped into [-0.5, 0.5).
double wrapHalf(double x) { return x - std::floor(x + 0.5); }

TouchdownLag lagOfTouchdowns(const std::vector<double>& a, const std::vector<double>& b,
                             double period, const GaitWindow& w) {
  std::vector<double> lags;
  for (double ta : a) {
    if (!inside(ta, w)) continue;
    const auto next = std::lower_bound(b.begin(), b.end(), ta);
    if (next != b.end() && *next < ta + period) lags.push_back((*next - ta) / period);
  }
  TouchdownLag out;
  out.cycles = static_cast<int>(lags.size());
  if (lags.empty()) {
    out.mean = out.min = out.max = kNaN;
    return out;
  }
  std::complex<double> sum = 0.0;
  for (double lag : lags) sum += std::polar(1.0, 2.0 * kPi * lag);
  double mean = std::arg(sum) / (2.0 * kPi);
  mean -= std::floor(mean);
  out.mean = mean;
  out.min = out.max = wrapHalf(lags.front() - mean);
  for (double lag : lags) {
    const double d = wrapHalf(lag - mean);
    out.min = std::min(out.min, d);
    out.max = std::max(out.max, d);
  }
  return out;
}

std::vector<double> unwrapped(const std::vector<double>& angle) {
  std::vector<double> out(angle.size());
  double offset = 0.0;
  for (std::size_t i = 0; i < angle.size(); ++i) {
    if (i > 0) {
      const double jump = angle[i] - angle[i - 1];
      if (jump > kPi) offset -= 2.0 * kPi;
      if (jump < -kPi) offset += 2.0 * kPi;
    }
    out[i] = angle[i] + offset;
  }
  return out;
}

// Per whole cycle of the window: the samples' mean and half their peak-to-peak.
struct CycleStats {
  std::vector<double> mean;
  std::vector<double> half_range;
};
CycleStats perCycle(const std::vector<double>& time, const std::vector<double>& v,
                    double period, const GaitWindow& w) {
  CycleStats out;
  for (int c = 0; c < w.cycles; ++c) {
    const double lo = w.w0 + c * period, hi = lo + period;
    double sum = 0.0, min = std::numeric_limits<double>::infinity(), max = -min;
    int n = 0;
    for (std::size_t i = 0; i < time.size(); ++i) {
      if (time[i] < lo || time[i] >= hi) continue;
      sum += v[i];
      min = std::min(min, v[i]);
      max = std::max(max, v[i]);
      ++n;
    }
    if (n == 0) continue;
    out.mean.push_back(sum / n);
    out.half_range.push_back(0.5 * (max - min));
  }
  return out;
}

}  // namespace

FootEvents footEvents(const std::vector<double>& time, const std::vector<double>& contact) {
  GF_CHECK(contact.size() == time.size(), "footEvents: " << contact.size()
                                                         << " contact values for "
                                                         << time.size() << " times");
  FootEvents out;
  for (std::size_t i = 1; i < time.size(); ++i) {
    const bool was = contact[i - 1] >= 0.5, is = contact[i] >= 0.5;
    if (!was && is) out.touchdowns.push_back(time[i]);
    if (was && !is) out.liftoffs.push_back(time[i]);
  }
  return out;
}

std::vector<double> withoutBounces(const std::vector<double>& time,
                                   const std::vector<double>& contact, double min_swing_s) {
  GF_CHECK(contact.size() == time.size(), "withoutBounces: " << contact.size()
                                                             << " contact values for "
                                                             << time.size() << " times");
  std::vector<double> out(contact.size());
  for (std::size_t i = 0; i < contact.size(); ++i) out[i] = contact[i] >= 0.5 ? 1.0 : 0.0;
  std::size_t i = 1;
  while (i < out.size()) {
    if (!(out[i - 1] == 1.0 && out[i] == 0.0)) {
      ++i;
      continue;
    }
    std::size_t j = i;  // the lift: samples i .. j-1 off, j down again
    while (j < out.size() && out[j] == 0.0) ++j;
    if (j < out.size() && time[j] - time[i] < min_swing_s)
      std::fill(out.begin() + static_cast<std::ptrdiff_t>(i),
                out.begin() + static_cast<std::ptrdiff_t>(j), 1.0);
    i = j;
  }
  return out;
}

GaitReport analyseGait(const GaitRecording& r, double period, double start_s,
                       double leg_length_m) {
  const std::size_t n = r.time.size();
  for (const FootTrack& foot : r.feet) {
    checkSize(foot.contact, n, "a foot's contact");
    checkSize(foot.x, n, "a foot's x");
    checkSize(foot.z, n, "a foot's z");
  }
  checkSize(r.yaw, n, "yaw");
  checkSize(r.pitch, n, "pitch");
  checkSize(r.roll, n, "roll");
  checkSize(r.com_x, n, "com_x");
  checkSize(r.com_z, n, "com_z");
  GF_CHECK(leg_length_m > 0.0, "analyseGait: the leg length must be positive, got "
                                   << leg_length_m);
  const GaitWindow w = gaitWindow(r.time, period, start_s);

  GaitReport out;
  out.cycles = w.cycles;
  out.period_s = period;
  out.window_start_s = w.w0;
  out.window_end_s = w.w1;
  const std::size_t feet = r.feet.size();
  out.feet.resize(feet);
  std::vector<FootEvents>& events = out.events;
  events.resize(feet);
  std::vector<double> intervals;
  for (std::size_t f = 0; f < feet; ++f) {
    const FootTrack& foot = r.feet[f];
    const std::vector<double> contact = withoutBounces(r.time, foot.contact,
                                                       kMinSwingCycles * period);
    events[f] = footEvents(r.time, contact);
    FootGait& g = out.feet[f];
    g.duty = dutyFactor(r.time, contact, period, start_s);
    int count = 0;
    std::vector<double> slips, forward_slips;
    const auto& td = events[f].touchdowns;
    for (std::size_t k = 0; k < td.size(); ++k) {
      if (!inside(td[k], w)) continue;
      ++count;
      if (k + 1 < td.size() && inside(td[k + 1], w)) intervals.push_back(td[k + 1] - td[k]);
      // The stance from this touchdown to the next lift-off, both inside the window: the
      // centre's samples at the touchdown and at the stance's last sample.
      const auto off = std::upper_bound(events[f].liftoffs.begin(), events[f].liftoffs.end(),
                                        td[k]);
      if (off == events[f].liftoffs.end() || !(*off <= w.w1)) continue;
      const auto i = static_cast<std::size_t>(
          std::lower_bound(r.time.begin(), r.time.end(), td[k]) - r.time.begin());
      const auto j = static_cast<std::size_t>(
          std::lower_bound(r.time.begin(), r.time.end(), *off) - r.time.begin()) - 1;
      slips.push_back(std::hypot(foot.x[j] - foot.x[i], foot.z[j] - foot.z[i]));
      forward_slips.push_back(foot.x[j] - foot.x[i]);
    }
    g.touchdowns_per_cycle = static_cast<double>(count) / w.cycles;
    g.slip_mean_m = slips.empty() ? kNaN : 0.0;
    g.slip_max_m = slips.empty() ? kNaN : 0.0;
    g.slip_forward_mean_m = slips.empty() ? kNaN : 0.0;
    for (std::size_t k = 0; k < slips.size(); ++k) {
      g.slip_mean_m += slips[k] / static_cast<double>(slips.size());
      g.slip_max_m = std::max(g.slip_max_m, slips[k]);
      g.slip_forward_mean_m += forward_slips[k] / static_cast<double>(slips.size());
    }
  }
  if (feet == 4) {
    const auto& fl = events[0].touchdowns;
    const auto& fr = events[1].touchdowns;
    const auto& hl = events[2].touchdowns;
    const auto& hr = events[3].touchdowns;
    out.fl_hr = lagOfTouchdowns(fl, hr, period, w);
    out.fr_hl = lagOfTouchdowns(fr, hl, period, w);
    out.front = lagOfTouchdowns(fl, fr, period, w);
    out.hind = lagOfTouchdowns(hl, hr, period, w);
  } else {
    out.fl_hr = out.fr_hl = out.front = out.hind = {kNaN, kNaN, kNaN, 0};
  }

  out.stride_period_s = median(intervals);
  out.stride_frequency_hz = 1.0 / out.stride_period_s;
  const auto i0 = static_cast<std::size_t>(
      std::lower_bound(r.time.begin(), r.time.end(), w.w0) - r.time.begin());
  const auto i1 = static_cast<std::size_t>(
      std::upper_bound(r.time.begin(), r.time.end(), w.w1) - r.time.begin()) - 1;
  out.speed_m_s = i1 > i0 ? (r.com_x[i1] - r.com_x[i0]) / (r.time[i1] - r.time[i0]) : kNaN;
  out.stride_length_m = out.speed_m_s * out.stride_period_s;
  out.froude = out.speed_m_s * out.speed_m_s / (kGravity * leg_length_m);

  const CycleStats yaw = perCycle(r.time, unwrapped(r.yaw), period, w);
  const CycleStats pitch = perCycle(r.time, r.pitch, period, w);
  const CycleStats roll = perCycle(r.time, r.roll, period, w);
  double heading = 0.0;
  for (double m : yaw.mean) heading += m / static_cast<double>(yaw.mean.size());
  out.heading_deg = yaw.mean.empty() ? kNaN : heading * kDeg;
  out.heading_drift_deg = yaw.mean.empty() ? kNaN : (yaw.mean.back() - yaw.mean.front()) * kDeg;
  out.yaw_amplitude_deg = median(yaw.half_range) * kDeg;
  out.pitch_amplitude_deg = median(pitch.half_range) * kDeg;
  out.roll_amplitude_deg = median(roll.half_range) * kDeg;
  return out;
}

TouchdownLag touchdownLag(const GaitReport& report, std::size_t a, std::size_t b) {
  GF_CHECK(a < report.events.size() && b < report.events.size(),
           "touchdownLag: feet " << a << " and " << b << " of " << report.events.size());
  const GaitWindow w{report.window_start_s, report.window_end_s, report.cycles};
  return lagOfTouchdowns(report.events[a].touchdowns, report.events[b].touchdowns,
                         report.period_s, w);
}

namespace {

// What the pattern rule checks of one foot's landing: its lag after `from` (its group's first
// foot, or the first group's for a group's first foot) and the lag the pattern wants. The
// pattern's very first foot has none.
struct PatternLag {
  std::size_t foot, from;
  double lag, want;
  bool in_group;
};

std::vector<PatternLag> patternLags(const GaitReport& g, const std::vector<double>& offsets) {
  GF_CHECK(offsets.size() == g.feet.size(),
           "the gait pattern has " << offsets.size() << " offsets for " << g.feet.size()
                                   << " feet");
  // The groups: feet of equal offset, in order of first appearance.
  std::vector<std::size_t> leaders;  // each group's first foot
  std::vector<std::size_t> leader_of(offsets.size());
  for (std::size_t f = 0; f < offsets.size(); ++f) {
    std::size_t found = leaders.size();
    for (std::size_t k = 0; k < leaders.size(); ++k)
      if (circularDistance(offsets[f], offsets[leaders[k]]) < 1e-9) found = k;
    if (found == leaders.size()) leaders.push_back(f);
    leader_of[f] = leaders[found];
  }
  std::vector<PatternLag> lags;
  for (std::size_t f = 0; f < offsets.size(); ++f) {
    const std::size_t lead = leader_of[f];
    if (lead != f) {
      lags.push_back({f, lead, touchdownLag(g, lead, f).mean, 0.0, true});
    } else if (f != leaders.front()) {
      const double expected = offsets[f] - offsets[leaders.front()];
      lags.push_back({f, leaders.front(), touchdownLag(g, leaders.front(), f).mean,
                      expected - std::floor(expected), false});
    }
  }
  return lags;
}

}  // namespace

std::string patternProblems(const GaitReport& g, const std::vector<double>& offsets,
                            const std::vector<std::string>& names) {
  GF_CHECK(names.size() == g.feet.size(),
           "patternProblems: " << g.feet.size() << " feet, " << names.size() << " names");
  std::vector<std::string> problems;
  for (const PatternLag& p : patternLags(g, offsets)) {
    if (!std::isnan(p.lag) && circularDistance(p.lag, p.want) <= kLagTolerance) continue;
    if (p.in_group)
      problems.push_back(fmt::format("{} lands {:.2f} of a cycle after {}, its group's first "
                                     "(within {})", names[p.foot], p.lag, names[p.from],
                                     kLagTolerance));
    else
      problems.push_back(fmt::format("{} lands {:.2f} of a cycle after {} (pattern: {:.2f} +- {})",
                                     names[p.foot], p.lag, names[p.from], p.want,
                                     kLagTolerance));
  }
  double duty_min = 1.0, duty_max = 0.0;
  for (std::size_t f = 0; f < g.feet.size(); ++f) {
    const FootGait& foot = g.feet[f];
    if (!(std::abs(foot.touchdowns_per_cycle - 1.0) <= kPatternCountTolerance))
      problems.push_back(fmt::format("{} touches down {:.2f} times per cycle (0.75 to 1.25)",
                                     names[f], foot.touchdowns_per_cycle));
    duty_min = std::min(duty_min, foot.duty);
    duty_max = std::max(duty_max, foot.duty);
  }
  if (duty_max - duty_min > kDutySpread)
    problems.push_back(fmt::format("duty factors from {:.2f} to {:.2f} (within {})", duty_min,
                                   duty_max, kDutySpread));
  std::string out;
  for (const auto& p : problems) out += (out.empty() ? "" : "; ") + p;
  return out;
}

double patternTouchdownScore(const GaitReport& g, const std::vector<double>& offsets,
                             TouchdownGrading grading) {
  double worst = 1.0, lags = 0.0, counts = 0.0;
  const std::vector<PatternLag> pattern = patternLags(g, offsets);
  for (const PatternLag& p : pattern) {
    const double part =
        std::isnan(p.lag) ? 0.0 : graded(circularDistance(p.lag, p.want), kLagTolerance, 0.25);
    lags += part / static_cast<double>(pattern.size());
    worst = std::min(worst, part);
  }
  double duty_min = 1.0, duty_max = 0.0;
  for (const FootGait& foot : g.feet) {
    const double count =
        graded(std::abs(foot.touchdowns_per_cycle - 1.0), kPatternCountTolerance, 1.0);
    counts += count / static_cast<double>(g.feet.size());
    worst = std::min(worst, count);
    duty_min = std::min(duty_min, foot.duty);
    duty_max = std::max(duty_max, foot.duty);
  }
  const double duty = graded(duty_max - duty_min, kDutySpread, 0.3);
  worst = std::min(worst, duty);
  if (grading == TouchdownGrading::Worst) return worst;
  return ((pattern.empty() ? 1.0 : lags) + counts + duty) / 3;
}

std::string touchdownTrotProblems(const GaitReport& g) {
  std::vector<std::string> problems;
  auto near = [](double lag, double target) {
    return !std::isnan(lag) && circularDistance(lag, target) <= kLagTolerance;
  };
  if (!near(g.fl_hr.mean, 0.0))
    problems.push_back(fmt::format("hind right lands {:.2f} of a cycle after front left "
                                   "(trot: within {})", g.fl_hr.mean, kLagTolerance));
  if (!near(g.fr_hl.mean, 0.0))
    problems.push_back(fmt::format("hind left lands {:.2f} of a cycle after front right "
                                   "(trot: within {})", g.fr_hl.mean, kLagTolerance));
  // The second pair after the first: front right after front left.
  if (!near(g.front.mean, 0.5))
    problems.push_back(fmt::format("the pairs land {:.2f} of a cycle apart (trot: 0.5 +- {})",
                                   g.front.mean, kLagTolerance));
  static const char* const kFeet[] = {"front left", "front right", "hind left", "hind right"};
  GF_CHECK(g.feet.size() == 4, "the trot rule takes four feet, got " << g.feet.size());
  double duty_min = 1.0, duty_max = 0.0;
  for (std::size_t f = 0; f < 4; ++f) {
    const FootGait& foot = g.feet[f];
    if (std::abs(foot.touchdowns_per_cycle - 1.0) > kCountTolerance)
      problems.push_back(fmt::format("{} touches down {:.2f} times per cycle (trot: 1)",
                                     kFeet[f], foot.touchdowns_per_cycle));
    duty_min = std::min(duty_min, foot.duty);
    duty_max = std::max(duty_max, foot.duty);
  }
  if (duty_max - duty_min > kDutySpread)
    problems.push_back(fmt::format("duty factors from {:.2f} to {:.2f} (trot: within {})",
                                   duty_min, duty_max, kDutySpread));
  std::string out;
  for (const auto& p : problems) out += (out.empty() ? "" : "; ") + p;
  return out;
}

double touchdownTrotScore(const GaitReport& g, TouchdownGrading grading) {
  auto lag = [&](double lag, double target) {
    return std::isnan(lag) ? 0.0 : graded(circularDistance(lag, target), kLagTolerance, 0.25);
  };
  const double fl_hr = lag(g.fl_hr.mean, 0.0), fr_hl = lag(g.fr_hl.mean, 0.0);
  const double pairs = lag(g.front.mean, 0.5);
  double touchdowns = 0.0, worst_foot = 1.0, duty_min = 1.0, duty_max = 0.0;
  for (const FootGait& foot : g.feet) {
    const double count = graded(std::abs(foot.touchdowns_per_cycle - 1.0), kCountTolerance, 1.0);
    touchdowns += count / static_cast<double>(g.feet.size());
    worst_foot = std::min(worst_foot, count);
    duty_min = std::min(duty_min, foot.duty);
    duty_max = std::max(duty_max, foot.duty);
  }
  const double duty = graded(duty_max - duty_min, kDutySpread, 0.3);
  if (grading == TouchdownGrading::Worst)
    return std::min({fl_hr, fr_hl, pairs, worst_foot, duty});
  return ((fl_hr + fr_hl) / 2 + pairs + touchdowns + duty) / 4;
}

double stanceSlipScore(const GaitReport& report, double stride_length_m) {
  if (!(stride_length_m > 0.0)) return 0.0;
  double sum = 0.0;
  for (const FootGait& foot : report.feet)
    if (std::isfinite(foot.slip_mean_m))
      sum += std::max(0.0, 1.0 - foot.slip_mean_m / stride_length_m);
  return sum / static_cast<double>(report.feet.size());
}

}  // namespace gaitforge
