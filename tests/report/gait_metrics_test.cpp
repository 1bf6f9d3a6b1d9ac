#include "gaitforge/report/gait_metrics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kPeriod = 1.25;  // the joint functions' 0.8 Hz
// At 100 Hz a stance edge lands up to one sample (0.01 s = 0.008 of a period) off.
constexpr double kSampleResolution = 0.01 / kPeriod;

std::vector<double> uniformTimes(double end_s, double dt_s) {
  const int n = static_cast<int>(std::lround(end_s / dt_s)) + 1;
  std::vector<double> times(n);
  for (int i = 0; i < n; ++i) times[i] = i * dt_s;
  return times;
}

// 1 while the foot is in stance: from onset (a fraction of the period) for duty of a period,
// every period.
std::vector<double> squareWave(const std::vector<double>& times, double duty, double onset,
                               double period_s = kPeriod) {
  std::vector<double> contact;
  for (double t : times) {
    const double cycle = t / period_s - onset;
    contact.push_back(cycle - std::floor(cycle) < duty ? 1.0 : 0.0);
  }
  return contact;
}

// 1 while t is in one of the [on, off) stance intervals.
std::vector<double> fromStances(const std::vector<double>& times,
                                const std::vector<std::pair<double, double>>& stances) {
  std::vector<double> contact;
  for (double t : times) {
    bool down = false;
    for (const auto& stance : stances) down = down || (t >= stance.first && t < stance.second);
    contact.push_back(down ? 1.0 : 0.0);
  }
  return contact;
}

std::string errorMessage(void (*call)()) {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// ---- duty factor ----

TEST(GaitMetricsDutyFactor, SquareWaveOverWholePeriods) {
  // 6 s is 4.8 periods: the window is the first 4 (to 5 s). Over all 6 s the partial last
  // cycle, in stance for 0.75 of its 1 s, would make it (4 * 0.75 + 0.75) / 6 = 0.625.
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  EXPECT_NEAR(dutyFactor(times, squareWave(times, 0.6, 0.0), kPeriod), 0.6, kSampleResolution);
  EXPECT_NEAR(dutyFactor(times, squareWave(times, 0.6, 0.37), kPeriod), 0.6, kSampleResolution);
  EXPECT_NEAR(dutyFactor(times, squareWave(times, 0.25, 0.8), kPeriod), 0.25,
              kSampleResolution);
}

TEST(GaitMetricsDutyFactor, IsTimeWeightedByTheIntervalAtItsStart) {
  // Two of four samples are in contact, but only [0, 0.2) of the window [0, 1] is. The last
  // sample's value never counts.
  const std::vector<double> times = {0.0, 0.1, 0.2, 1.0};
  EXPECT_DOUBLE_EQ(dutyFactor(times, {1, 1, 0, 0}, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(dutyFactor(times, {1, 1, 0, 1}, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(dutyFactor(times, {0, 0, 1, 1}, 1.0), 0.8);
}

TEST(GaitMetricsDutyFactor, FractionalValuesWeighAsSuch) {
  EXPECT_DOUBLE_EQ(dutyFactor({0.0, 0.5, 1.0}, {0.5, 1.0, 0.0}, 1.0), 0.75);
}

TEST(GaitMetricsDutyFactor, ConstantContact) {
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  EXPECT_DOUBLE_EQ(dutyFactor(times, std::vector<double>(times.size(), 1.0), kPeriod), 1.0);
  EXPECT_DOUBLE_EQ(dutyFactor(times, std::vector<double>(times.size(), 0.0), kPeriod), 0.0);
}

TEST(GaitMetricsDutyFactor, NonUniformSamplingGivesTheSameDuty) {
  // Stance 0.75 s of every 1.25 s, sampled 60 times in stance and 4 times in swing, at random
  // times but with the edges on samples. Counting samples would give 60 / 64 = 0.94.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> times;
  std::vector<std::pair<double, double>> stances;
  for (int k = 0; k < 5; ++k) {
    const double on = k * kPeriod;
    const double off = on + 0.75;
    stances.push_back({on, off});
    times.push_back(on);
    for (int j = 0; j < 59; ++j) times.push_back(on + 0.75 * unit(rng));
    times.push_back(off);
    for (int j = 0; j < 3; ++j) times.push_back(off + 0.5 * unit(rng));
  }
  times.push_back(5 * kPeriod);
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  const std::vector<double> contact = fromStances(times, stances);
  EXPECT_NEAR(dutyFactor(times, contact, kPeriod), 0.6, 1e-12);

  const std::vector<double> uniform = uniformTimes(5 * kPeriod, 0.01);
  EXPECT_NEAR(dutyFactor(uniform, fromStances(uniform, stances), kPeriod), 0.6,
              kSampleResolution);
}

TEST(GaitMetricsDutyFactor, WindowStartExcludesTheTransient) {
  // Standing on the foot for the first two periods (2.5 s), then 50 % duty for four.
  const std::vector<double> times = uniformTimes(7.5, 0.01);
  std::vector<double> contact = squareWave(times, 0.5, 0.0);
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < 2.5) contact[i] = 1.0;
  }
  EXPECT_NEAR(dutyFactor(times, contact, kPeriod, 2.5), 0.5, kSampleResolution);
  EXPECT_NEAR(dutyFactor(times, contact, kPeriod), (2.0 + 4 * 0.5) / 6.0, kSampleResolution);
}

TEST(GaitMetricsDutyFactor, WindowClipsTheIntervalAtItsStart) {
  // Window [0.5, 2.0] (one period of 1.5 s; the tail to 3 s is dropped): [0.5, 1) is down.
  EXPECT_DOUBLE_EQ(dutyFactor({0, 1, 2, 3}, {1, 0, 1, 0}, 1.5, 0.5), 1.0 / 3.0);
  // Window [0.5, 2.5], two periods of 1 s: [0.5, 1) and [2, 2.5) are down.
  EXPECT_DOUBLE_EQ(dutyFactor({0, 1, 2, 3}, {1, 0, 1, 0}, 1.0, 0.5), 0.5);
  // A start before the first sample is the first sample.
  EXPECT_DOUBLE_EQ(dutyFactor({1, 2, 3}, {1, 0, 1}, 1.0, -5.0), 0.5);
}

// ---- first harmonic ----

TEST(GaitMetricsContactHarmonic, SinusoidHasItsAmplitudeAndPeakTime) {
  // c(t) = 0.5 + 0.5 cos(2 pi (t - 0.2) / T): amplitude 0.5, peak at 0.2 s = 0.16 of a period.
  const std::vector<double> times = uniformTimes(5.0, 0.001);
  std::vector<double> contact;
  for (double t : times) contact.push_back(0.5 + 0.5 * std::cos(2 * kPi * (t - 0.2) / kPeriod));
  const ContactHarmonic h = contactHarmonic(times, contact, kPeriod);
  EXPECT_NEAR(h.amplitude, 0.5, 1e-3);
  EXPECT_NEAR(h.phase, 0.16, 1e-3);
}

TEST(GaitMetricsContactHarmonic, SquareWaveAmplitudeAndStanceMiddle) {
  // Duty d: amplitude (2 / pi) sin(pi d). Stance from 0.1 to 0.5 of the period: middle 0.3.
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  const ContactHarmonic h = contactHarmonic(times, squareWave(times, 0.4, 0.1), kPeriod);
  EXPECT_NEAR(h.amplitude, 2.0 / kPi * std::sin(0.4 * kPi), 0.01);
  EXPECT_NEAR(h.phase, 0.3, kSampleResolution);
  // Stance across the start of the period, 0.9 to 1.3: middle 0.1.
  EXPECT_NEAR(contactHarmonic(times, squareWave(times, 0.4, 0.9), kPeriod).phase, 0.1,
              kSampleResolution);
  const ContactHarmonic half = contactHarmonic(times, squareWave(times, 0.5, 0.0), kPeriod);
  EXPECT_NEAR(half.amplitude, 2.0 / kPi, 0.01);
}

TEST(GaitMetricsContactHarmonic, ConstantContactHasNoAmplitude) {
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  EXPECT_LT(contactHarmonic(times, std::vector<double>(times.size(), 1.0), kPeriod).amplitude,
            1e-12);
  EXPECT_LT(contactHarmonic(times, std::vector<double>(times.size(), 0.0), kPeriod).amplitude,
            1e-12);
}

// ---- phase lag ----

TEST(GaitMetricsPhaseLag, QuarterPeriodShiftAndItsReverse) {
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  const std::vector<double> a = squareWave(times, 0.6, 0.0);
  const std::vector<double> b = squareWave(times, 0.6, 0.25);  // sets down a quarter later
  const PhaseLag ab = phaseLag(times, a, b, kPeriod);
  EXPECT_NEAR(ab.lag, 0.25, kSampleResolution);
  EXPECT_NEAR(ab.amplitude_a, 2.0 / kPi * std::sin(0.6 * kPi), 0.01);
  EXPECT_NEAR(ab.amplitude_b, 2.0 / kPi * std::sin(0.6 * kPi), 0.01);
  EXPECT_NEAR(phaseLag(times, b, a, kPeriod).lag, 0.75, kSampleResolution);
}

TEST(GaitMetricsPhaseLag, HalfPeriodShift) {
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  const std::vector<double> a = squareWave(times, 0.6, 0.1);
  const std::vector<double> b = squareWave(times, 0.6, 0.6);
  EXPECT_NEAR(phaseLag(times, a, b, kPeriod).lag, 0.5, kSampleResolution);
  EXPECT_NEAR(phaseLag(times, b, a, kPeriod).lag, 0.5, kSampleResolution);
}

TEST(GaitMetricsPhaseLag, IdenticalFeetAreInPhase) {
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  const std::vector<double> a = squareWave(times, 0.7, 0.4);
  const double lag = phaseLag(times, a, a, kPeriod).lag;
  EXPECT_GE(lag, 0.0);
  EXPECT_LT(lag, 1.0);
  EXPECT_LT(circularDistance(lag, 0.0), 1e-12);
}

TEST(GaitMetricsPhaseLag, SmallShiftEitherWayStaysInRange) {
  // b a little ahead of a: just below 1, not negative.
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  const double lag =
      phaseLag(times, squareWave(times, 0.5, 0.3), squareWave(times, 0.5, 0.28), kPeriod).lag;
  EXPECT_NEAR(lag, 0.98, kSampleResolution);
}

TEST(GaitMetricsPhaseLag, DifferentDutiesAlignTheStanceMiddles) {
  // a: stance 0 to 0.6 (middle 0.3); b: stance 0.2 to 0.6 (middle 0.4).
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  EXPECT_NEAR(
      phaseLag(times, squareWave(times, 0.6, 0.0), squareWave(times, 0.4, 0.2), kPeriod).lag,
      0.1, kSampleResolution);
}

TEST(GaitMetricsPhaseLag, ExactOnNonUniformSamplesHoldingTheEdges) {
  // Both square waves are exact when every edge is a sample: the lag is 0.25 to rounding.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 5 * kPeriod);
  std::vector<double> times;
  for (int j = 0; j < 300; ++j) times.push_back(unit(rng));
  for (int k = 0; k <= 5; ++k) {
    for (double edge : {0.0, 0.6, 0.25, 0.85}) times.push_back((k + edge) * kPeriod);
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  times.erase(std::remove_if(times.begin(), times.end(), [](double t) { return t > 6.25; }),
              times.end());
  std::vector<std::pair<double, double>> stances_a, stances_b;
  for (int k = 0; k < 5; ++k) {
    stances_a.push_back({k * kPeriod, (k + 0.6) * kPeriod});
    stances_b.push_back({(k + 0.25) * kPeriod, (k + 0.85) * kPeriod});
  }
  const PhaseLag p = phaseLag(times, fromStances(times, stances_a),
                              fromStances(times, stances_b), kPeriod);
  EXPECT_NEAR(p.lag, 0.25, 1e-9);
  EXPECT_NEAR(p.amplitude_a, 2.0 / kPi * std::sin(0.6 * kPi), 1e-9);
}

TEST(GaitMetricsPhaseLag, FootWithoutACycleHasNoLag) {
  const std::vector<double> times = uniformTimes(6.0, 0.01);
  const std::vector<double> walking = squareWave(times, 0.6, 0.0);
  const std::vector<double> down(times.size(), 1.0);
  const std::vector<double> up(times.size(), 0.0);
  const PhaseLag p = phaseLag(times, walking, down, kPeriod);
  EXPECT_TRUE(std::isnan(p.lag));
  EXPECT_NEAR(p.amplitude_a, 2.0 / kPi * std::sin(0.6 * kPi), 0.01);
  EXPECT_LT(p.amplitude_b, 1e-12);
  EXPECT_TRUE(std::isnan(phaseLag(times, down, walking, kPeriod).lag));
  EXPECT_TRUE(std::isnan(phaseLag(times, up, walking, kPeriod).lag));
  EXPECT_TRUE(std::isnan(phaseLag(times, down, up, kPeriod).lag));
  EXPECT_TRUE(std::isnan(circularDistance(p.lag, 0.0)));
}

TEST(GaitMetricsPhaseLag, MinAmplitudeDecides) {
  // Duty 0.98: amplitude (2 / pi) sin(0.02 pi) = 0.040, under the default 0.05.
  const std::vector<double> times = uniformTimes(6.0, 0.001);
  const std::vector<double> a = squareWave(times, 0.98, 0.0);
  const std::vector<double> b = squareWave(times, 0.98, 0.25);
  const PhaseLag by_default = phaseLag(times, a, b, kPeriod);
  EXPECT_TRUE(std::isnan(by_default.lag));
  EXPECT_NEAR(by_default.amplitude_a, 2.0 / kPi * std::sin(0.02 * kPi), 2e-3);
  EXPECT_NEAR(phaseLag(times, a, b, kPeriod, 0.0, 0.01).lag, 0.25, 0.002);
}

TEST(GaitMetricsPhaseLag, WindowStartExcludesTheTransient) {
  // b moves in phase with a for two periods, then settles a quarter period behind.
  const std::vector<double> times = uniformTimes(7.5, 0.01);
  const std::vector<double> a = squareWave(times, 0.5, 0.0);
  std::vector<double> b = squareWave(times, 0.5, 0.25);
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times[i] < 2.5) b[i] = a[i];
  }
  EXPECT_NEAR(phaseLag(times, a, b, kPeriod, 2.5).lag, 0.25, kSampleResolution);
  EXPECT_GT(circularDistance(phaseLag(times, a, b, kPeriod).lag, 0.25), 0.05);
}

// ---- circular distance ----

TEST(GaitMetricsCircularDistance, ShorterWayRound) {
  EXPECT_NEAR(circularDistance(0.1, 0.9), 0.2, 1e-15);
  EXPECT_NEAR(circularDistance(0.9, 0.1), 0.2, 1e-15);
  EXPECT_NEAR(circularDistance(0.25, 0.75), 0.5, 1e-15);
  EXPECT_NEAR(circularDistance(0.999, 0.0), 0.001, 1e-12);
  EXPECT_NEAR(circularDistance(0.3, 0.45), 0.15, 1e-12);
  EXPECT_DOUBLE_EQ(circularDistance(0.4, 0.4), 0.0);
  EXPECT_NEAR(circularDistance(1.1, 0.1), 0.0, 1e-12);
  EXPECT_NEAR(circularDistance(-0.2, 0.7), 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(circularDistance(kNan, 0.5)));
  EXPECT_TRUE(std::isnan(circularDistance(0.5, kNan)));
}

// ---- bad input ----

TEST(GaitMetricsBadInput, Throws) {
  const std::vector<double> times = uniformTimes(3.0, 0.01);
  const std::vector<double> c = squareWave(times, 0.5, 0.0);
  std::vector<double> shorter = c;
  shorter.pop_back();
  EXPECT_THROW(dutyFactor(times, shorter, kPeriod), Error);
  EXPECT_THROW(phaseLag(times, c, shorter, kPeriod), Error);
  EXPECT_THROW(dutyFactor({0.0}, {1.0}, kPeriod), Error);
  EXPECT_THROW(dutyFactor({}, {}, kPeriod), Error);
  EXPECT_THROW(dutyFactor({0, 1, 1, 2}, {1, 0, 1, 0}, 1.0), Error);  // repeated time
  EXPECT_THROW(dutyFactor({0, 2, 1, 3}, {1, 0, 1, 0}, 1.0), Error);  // decreasing
  EXPECT_THROW(dutyFactor({0, kNan, 2}, {1, 0, 1}, 1.0), Error);
  EXPECT_THROW(dutyFactor({0, 1, kInf}, {1, 0, 1}, 1.0), Error);
  EXPECT_THROW(dutyFactor(times, c, 0.0), Error);
  EXPECT_THROW(dutyFactor(times, c, -kPeriod), Error);
  EXPECT_THROW(dutyFactor(times, c, kNan), Error);
  EXPECT_THROW(dutyFactor(times, c, kInf), Error);
  EXPECT_THROW(dutyFactor(times, c, kPeriod, kNan), Error);
  EXPECT_THROW(dutyFactor(times, c, 3.5), Error);        // no whole period in 3 s
  EXPECT_THROW(dutyFactor(times, c, kPeriod, 2.0), Error);  // 1 s left
  EXPECT_THROW(dutyFactor(times, c, kPeriod, 5.0), Error);  // after the last sample
  EXPECT_THROW(dutyFactor({0, 1, 2}, {0, 2, 1}, 1.0), Error);
  EXPECT_THROW(dutyFactor({0, 1, 2}, {0, -0.1, 1}, 1.0), Error);
  EXPECT_THROW(dutyFactor({0, 1, 2}, {0, kNan, 1}, 1.0), Error);
  EXPECT_THROW(contactHarmonic({0, 1, 2}, {0, kNan, 1}, 1.0), Error);
  EXPECT_THROW(phaseLag(times, c, c, kPeriod, 0.0, -0.1), Error);
  EXPECT_THROW(phaseLag(times, c, c, kPeriod, 0.0, kNan), Error);
  QuadrupedContacts feet{c, c, c, shorter};
  EXPECT_THROW(quadrupedGaitMetrics(times, feet, kPeriod), Error);
}

TEST(GaitMetricsBadInput, MessagesSayWhatIsWrong) {
  EXPECT_NE(errorMessage([] { dutyFactor({0, 2, 1, 3}, {1, 0, 1, 0}, 1.0); })
                .find("strictly increasing"),
            std::string::npos);
  EXPECT_NE(errorMessage([] { dutyFactor({0, 1, 2}, {1, 0}, 1.0); }).find("3 times"),
            std::string::npos);
  EXPECT_NE(errorMessage([] { dutyFactor({0, 1, 2}, {1, 0, 1}, 5.0); }).find("whole period"),
            std::string::npos);
  EXPECT_NE(errorMessage([] {
              const std::vector<double> t = {0, 1, 2};
              const std::vector<double> ok = {1, 0, 1};
              quadrupedGaitMetrics(t, QuadrupedContacts{ok, ok, {1, 0}, ok}, 1.0);
            }).find("hind_left"),
            std::string::npos);
}

// ---- quadruped ----

// Per cycle k = 0, 1, ... and foot, stance from (k + onset + jitter) T for (0.6 + jitter) T,
// each jitter uniform in [-jitter, jitter]; and all four feet down for the first period, a
// transient to be skipped.
QuadrupedContacts syntheticGait(const std::vector<double>& times, double fl, double fr,
                                double hl, double hr, double jitter) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> noise(-jitter, jitter);
  auto foot = [&](double onset) {
    std::vector<std::pair<double, double>> stances = {{0.0, kPeriod}};
    for (int k = 0; k * kPeriod < times.back() + kPeriod; ++k) {
      const double on = (k + onset + noise(rng)) * kPeriod;
      stances.push_back({on, on + (0.6 + noise(rng)) * kPeriod});
    }
    return fromStances(times, stances);
  };
  return {foot(fl), foot(fr), foot(hl), foot(hr)};
}

TEST(GaitMetricsQuadruped, SyntheticTrot) {
  // Diagonal pairs (fl, hr) and (fr, hl) each in phase, half a period apart.
  const std::vector<double> times = uniformTimes(10.0, 0.01);
  const QuadrupedContacts trot = syntheticGait(times, 0.0, 0.5, 0.5, 0.0, 0.02);
  const QuadrupedGaitMetrics m = quadrupedGaitMetrics(times, trot, kPeriod, kPeriod);
  EXPECT_NEAR(m.duty_front_left, 0.6, 0.02);
  EXPECT_NEAR(m.duty_front_right, 0.6, 0.02);
  EXPECT_NEAR(m.duty_hind_left, 0.6, 0.02);
  EXPECT_NEAR(m.duty_hind_right, 0.6, 0.02);
  EXPECT_LT(circularDistance(m.fl_hr.lag, 0.0), 0.03);
  EXPECT_LT(circularDistance(m.fr_hl.lag, 0.0), 0.03);
  EXPECT_LT(circularDistance(m.front.lag, 0.5), 0.03);
  EXPECT_LT(circularDistance(m.hind.lag, 0.5), 0.03);
  EXPECT_LT(circularDistance(m.diagonals.lag, 0.5), 0.03);
  EXPECT_GT(m.diagonals.amplitude_a, 0.5);
  EXPECT_GT(m.diagonals.amplitude_b, 0.5);
  // The same as the pairwise primitive.
  EXPECT_DOUBLE_EQ(m.front.lag,
                   phaseLag(times, trot.front_left, trot.front_right, kPeriod, kPeriod).lag);
  EXPECT_DOUBLE_EQ(m.duty_hind_left, dutyFactor(times, trot.hind_left, kPeriod, kPeriod));
  // With the transient (all feet down) the duty factors are higher.
  EXPECT_GT(quadrupedGaitMetrics(times, trot, kPeriod).duty_front_left, 0.6 + 0.02);
}

TEST(GaitMetricsQuadruped, SyntheticPaceHasNoDiagonalPairs) {
  // Left feet together, right feet together, half a period apart.
  const std::vector<double> times = uniformTimes(10.0, 0.01);
  const QuadrupedContacts pace = syntheticGait(times, 0.0, 0.5, 0.0, 0.5, 0.01);
  const QuadrupedGaitMetrics m = quadrupedGaitMetrics(times, pace, kPeriod, kPeriod);
  EXPECT_LT(circularDistance(m.fl_hr.lag, 0.5), 0.03);
  EXPECT_LT(circularDistance(m.fr_hl.lag, 0.5), 0.03);
  EXPECT_LT(circularDistance(m.front.lag, 0.5), 0.03);
  EXPECT_LT(circularDistance(m.hind.lag, 0.5), 0.03);
  EXPECT_TRUE(std::isnan(m.diagonals.lag));
  EXPECT_LT(m.diagonals.amplitude_a, kMinPhaseLagAmplitude);
}

TEST(GaitMetricsTrotPattern, IdealTrotScoresTheSineOfItsDuty) {
  // Pairs antiphase with duty d: (fl - fr + 1) / 2 has amplitude (2 / pi) sin(pi d), so the
  // score is sin(pi d): 0.951 at the synthetic gait's 0.6.
  const std::vector<double> times = uniformTimes(10.0, 0.001);
  const QuadrupedContacts trot = syntheticGait(times, 0.0, 0.5, 0.5, 0.0, 0.0);
  EXPECT_NEAR(trotPatternScore(times, trot, kPeriod, kPeriod), std::sin(0.6 * kPi), 2e-3);
  // The first period (all four down) lowers it.
  EXPECT_LT(trotPatternScore(times, trot, kPeriod), std::sin(0.6 * kPi) - 0.02);
}

TEST(GaitMetricsTrotPattern, OtherGaitsAndStandingScoreNothing) {
  const std::vector<double> times = uniformTimes(10.0, 0.001);
  const QuadrupedContacts pace = syntheticGait(times, 0.0, 0.5, 0.0, 0.5, 0.0);
  const QuadrupedContacts bound = syntheticGait(times, 0.0, 0.0, 0.5, 0.5, 0.0);
  const QuadrupedContacts pronk = syntheticGait(times, 0.0, 0.0, 0.0, 0.0, 0.0);
  const std::vector<double> down(times.size(), 1.0);
  EXPECT_LT(trotPatternScore(times, pace, kPeriod, kPeriod), 1e-3);
  EXPECT_LT(trotPatternScore(times, bound, kPeriod, kPeriod), 1e-3);
  EXPECT_LT(trotPatternScore(times, pronk, kPeriod, kPeriod), 1e-3);
  EXPECT_EQ(trotPatternScore(times, {down, down, down, down}, kPeriod), 0.0);
  // Half a trot: one diagonal pair steps, the other stays down: half the score.
  const QuadrupedContacts half = {syntheticGait(times, 0.0, 0.5, 0.5, 0.0, 0.0).front_left, down, down,
                                  syntheticGait(times, 0.0, 0.5, 0.5, 0.0, 0.0).hind_right};
  EXPECT_NEAR(trotPatternScore(times, half, kPeriod, kPeriod), 0.5 * std::sin(0.6 * kPi), 2e-3);
}

}  // namespace
}  // namespace gaitforge
