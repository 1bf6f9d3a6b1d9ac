#include "gaitforge/report/gait_metrics.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <limits>
#include <string>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A window this much (relative to T) short of k whole periods still counts as k periods, so
// that times accumulated as 0.01 + 0.01 + ... reaching 4.9999999999 s hold four 1.25 s cycles.
constexpr double kWholePeriodTolerance = 1e-9;

struct Window {
  double w0;
  double w1;
};

// The times, the period and the start; returns the analysis window (see the header).
Window analysisWindow(const std::vector<double>& times, double period_s, double start_s,
                      const char* what) {
  GF_CHECK(times.size() >= 2, what << ": need at least 2 samples, got " << times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    GF_CHECK(std::isfinite(times[i]), what << ": time " << i << " is " << times[i]);
    GF_CHECK(i == 0 || times[i] > times[i - 1],
             what << ": times must be strictly increasing, but time " << i << " (" << times[i]
                  << " s) is not after time " << i - 1 << " (" << times[i - 1] << " s)");
  }
  GF_CHECK(std::isfinite(period_s) && period_s > 0.0,
           what << ": the period must be positive and finite, got " << period_s);
  GF_CHECK(std::isfinite(start_s), what << ": the window start must be finite, got " << start_s);
  const double w0 = std::max(start_s, times.front());
  const double available = times.back() - w0;
  const double periods = std::floor(available / period_s + kWholePeriodTolerance);
  GF_CHECK(periods >= 1.0, what << ": the analysis window from " << w0
                                << " s to the last sample at " << times.back()
                                << " s holds no whole period of " << period_s << " s");
  return {w0, std::min(w0 + periods * period_s, times.back())};
}

}  // namespace

GaitWindow gaitWindow(const std::vector<double>& times, double period_s, double start_s) {
  const Window w = analysisWindow(times, period_s, start_s, "gaitWindow");
  return {w.w0, w.w1, static_cast<int>(std::lround((w.w1 - w.w0) / period_s))};
}

namespace {

void checkContact(const std::vector<double>& times, const std::vector<double>& contact,
                  const char* what, const char* name) {
  GF_CHECK(contact.size() == times.size(), what << ": " << name << " has " << contact.size()
                                                << " values but there are " << times.size()
                                                << " times");
  for (std::size_t i = 0; i < contact.size(); ++i) {
    GF_CHECK(contact[i] >= 0.0 && contact[i] <= 1.0,
             what << ": " << name << " value " << i << " is " << contact[i]
                  << ", outside [0, 1]");
  }
}

// The part of [t[i], t[i+1]) inside the window, as its ends; false when there is none.
bool clippedInterval(const std::vector<double>& times, std::size_t i, const Window& window,
                     double* lo, double* hi) {
  *lo = std::max(times[i], window.w0);
  *hi = std::min(times[i + 1], window.w1);
  return *hi > *lo;
}

double duty(const std::vector<double>& times, const std::vector<double>& contact,
            const Window& window) {
  double in_contact = 0.0;
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    double lo, hi;
    if (clippedInterval(times, i, window, &lo, &hi)) in_contact += contact[i] * (hi - lo);
  }
  // Rounding may put a constant 1 a hair above 1; the range is promised.
  return std::min(1.0, std::max(0.0, in_contact / (window.w1 - window.w0)));
}

// Wraps x into [0, 1). x - floor(x) is 1 for x just below 0 (-1e-17 + 1 rounds to 1).
double wrapUnit(double x) {
  const double r = x - std::floor(x);
  return r >= 1.0 ? 0.0 : r;
}

// F of the header, summed interval by interval. On [a, b] with midpoint m and h = b - a,
//   integral of exp(-i omega t) dt = exp(-i omega m) h sin(omega h / 2) / (omega h / 2),
// which unlike the difference of the end values loses nothing for short intervals.
std::complex<double> coefficient(const std::vector<double>& times,
                                 const std::vector<double>& contact, double mean,
                                 double period_s, const Window& window) {
  const double omega = 2.0 * kPi / period_s;
  std::complex<double> sum(0.0, 0.0);
  for (std::size_t i = 0; i + 1 < times.size(); ++i) {
    double lo, hi;
    if (!clippedInterval(times, i, window, &lo, &hi)) continue;
    const double value = contact[i] - mean;
    if (value == 0.0) continue;
    const double half = 0.5 * omega * (hi - lo);
    const double weight = half > 0.0 ? (hi - lo) * std::sin(half) / half : hi - lo;
    sum += value * weight * std::polar(1.0, -omega * 0.5 * (lo + hi));
  }
  return sum;
}

ContactHarmonic harmonic(const std::vector<double>& times, const std::vector<double>& contact,
                         double period_s, const Window& window, std::complex<double>* f) {
  *f = coefficient(times, contact, duty(times, contact, window), period_s, window);
  return {2.0 * std::abs(*f) / (window.w1 - window.w0),
          wrapUnit(-std::arg(*f) / (2.0 * kPi))};
}

PhaseLag lagOf(const std::vector<double>& times, const std::vector<double>& a,
               const std::vector<double>& b, double period_s, const Window& window,
               double min_amplitude) {
  std::complex<double> fa, fb;
  const ContactHarmonic ha = harmonic(times, a, period_s, window, &fa);
  const ContactHarmonic hb = harmonic(times, b, period_s, window, &fb);
  PhaseLag result{std::numeric_limits<double>::quiet_NaN(), ha.amplitude, hb.amplitude};
  if (ha.amplitude >= min_amplitude && hb.amplitude >= min_amplitude) {
    // arg(F_a conj(F_b)) = arg(F_a) - arg(F_b), without the jump at +-pi of either.
    result.lag = wrapUnit(std::arg(fa * std::conj(fb)) / (2.0 * kPi));
  }
  return result;
}

void checkMinAmplitude(double min_amplitude, const char* what) {
  GF_CHECK(min_amplitude >= 0.0, what << ": min_amplitude must be >= 0, got " << min_amplitude);
}

}  // namespace

double dutyFactor(const std::vector<double>& times, const std::vector<double>& contact,
                  double period_s, double start_s) {
  const Window window = analysisWindow(times, period_s, start_s, "dutyFactor");
  checkContact(times, contact, "dutyFactor", "contact");
  return duty(times, contact, window);
}

ContactHarmonic contactHarmonic(const std::vector<double>& times,
                                const std::vector<double>& contact, double period_s,
                                double start_s) {
  const Window window = analysisWindow(times, period_s, start_s, "contactHarmonic");
  checkContact(times, contact, "contactHarmonic", "contact");
  std::complex<double> f;
  return harmonic(times, contact, period_s, window, &f);
}

PhaseLag phaseLag(const std::vector<double>& times, const std::vector<double>& contact_a,
                  const std::vector<double>& contact_b, double period_s, double start_s,
                  double min_amplitude) {
  const Window window = analysisWindow(times, period_s, start_s, "phaseLag");
  checkContact(times, contact_a, "phaseLag", "contact_a");
  checkContact(times, contact_b, "phaseLag", "contact_b");
  checkMinAmplitude(min_amplitude, "phaseLag");
  return lagOf(times, contact_a, contact_b, period_s, window, min_amplitude);
}

double circularDistance(double x, double y) {
  if (std::isnan(x) || std::isnan(y)) return std::numeric_limits<double>::quiet_NaN();
  const double r = wrapUnit(x - y);
  return std::min(r, 1.0 - r);
}

QuadrupedGaitMetrics quadrupedGaitMetrics(const std::vector<double>& times,
                                          const QuadrupedContacts& contacts, double period_s,
                                          double start_s, double min_amplitude) {
  const char* what = "quadrupedGaitMetrics";
  const Window window = analysisWindow(times, period_s, start_s, what);
  checkContact(times, contacts.front_left, what, "front_left");
  checkContact(times, contacts.front_right, what, "front_right");
  checkContact(times, contacts.hind_left, what, "hind_left");
  checkContact(times, contacts.hind_right, what, "hind_right");
  checkMinAmplitude(min_amplitude, what);

  std::vector<double> fl_hr(times.size());
  std::vector<double> fr_hl(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    fl_hr[i] = 0.5 * (contacts.front_left[i] + contacts.hind_right[i]);
    fr_hl[i] = 0.5 * (contacts.front_right[i] + contacts.hind_left[i]);
  }

  QuadrupedGaitMetrics m;
  m.duty_front_left = duty(times, contacts.front_left, window);
  m.duty_front_right = duty(times, contacts.front_right, window);
  m.duty_hind_left = duty(times, contacts.hind_left, window);
  m.duty_hind_right = duty(times, contacts.hind_right, window);
  m.fl_hr = lagOf(times, contacts.front_left, contacts.hind_right, period_s, window,
                  min_amplitude);
  m.fr_hl = lagOf(times, contacts.front_right, contacts.hind_left, period_s, window,
                  min_amplitude);
  m.front = lagOf(times, contacts.front_left, contacts.front_right, period_s, window,
                  min_amplitude);
  m.hind = lagOf(times, contacts.hind_left, contacts.hind_right, period_s, window,
                 min_amplitude);
  m.diagonals = lagOf(times, fl_hr, fr_hl, period_s, window, min_amplitude);
  return m;
}

double trotPatternScore(const std::vector<double>& times, const QuadrupedContacts& contacts,
                        double period_s, double start_s) {
  const char* what = "trotPatternScore";
  checkContact(times, contacts.front_left, what, "front_left");
  checkContact(times, contacts.front_right, what, "front_right");
  checkContact(times, contacts.hind_left, what, "hind_left");
  checkContact(times, contacts.hind_right, what, "hind_right");
  std::vector<double> pairs(times.size());
  for (std::size_t i = 0; i < times.size(); ++i)
    pairs[i] = 0.25 * (contacts.front_left[i] + contacts.hind_right[i] - contacts.front_right[i] -
                       contacts.hind_left[i] + 2.0);
  constexpr double kSquareWaveAmplitude = 0.6366197723675814;  // 2 / pi
  return contactHarmonic(times, pairs, period_s, start_s).amplitude / kSquareWaveAmplitude;
}

double patternScore(const std::vector<double>& times,
                    const std::vector<std::vector<double>>& contacts,
                    const std::vector<double>& offsets, double period_s, double start_s) {
  GF_CHECK(!contacts.empty() && contacts.size() == offsets.size(),
           "patternScore: " << contacts.size() << " feet and " << offsets.size() << " offsets");
  constexpr double kTwoPi = 6.283185307179586;
  std::complex<double> sum = 0.0;
  for (std::size_t f = 0; f < contacts.size(); ++f) {
    const ContactHarmonic h = contactHarmonic(times, contacts[f], period_s, start_s);
    sum += std::polar(h.amplitude, -kTwoPi * (h.phase - offsets[f]));
  }
  constexpr double kSquareWaveAmplitude = 0.6366197723675814;  // 2 / pi
  return std::abs(sum) / static_cast<double>(contacts.size()) / kSquareWaveAmplitude;
}

}  // namespace gaitforge
