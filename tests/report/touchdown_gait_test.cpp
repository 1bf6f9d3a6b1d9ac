// Touchdown-based gait metrics and the trot rule (report/touchdown_gait.h) on synthetic
// footfalls whose answers are known in closed form.
#include "gaitforge/report/touchdown_gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"
#include "gaitforge/report/gait_metrics.h"

namespace gaitforge {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 0.001;   // 1 kHz, as the recorder's default
constexpr double kPeriod = 1.0;

// Four square waves of duty `duty`, each foot landing at its phase (fraction of the cycle),
// shifted by 0.1 so that no foot is down at t = 0 (a foot already down there has no
// touchdown to count);
// 4 cycles; the centre of mass moves at `speed`; each stance slips `slip` forward; the torso
// yaws `yaw_amplitude` rad around `heading` plus `drift` rad per cycle.
struct Synthetic {
  std::vector<double> phase = {0.0, 0.5, 0.5, 0.0};  // fl, fr, hl, hr: a trot
  double duty = 0.6;
  double speed = 0.2;
  double slip = 0.0;
  double yaw_amplitude = 0.0, heading = 0.0, drift = 0.0;
  // This foot lifts for `extra_lift` of a cycle from 0.3 into its stance, which lasts that
  // much longer so that its duty stays `duty`: a second step when the lift is an eighth of a
  // cycle or more, a bounce (report/touchdown_gait.h) when shorter.
  int extra_touchdown_foot = -1;
  double extra_lift = 0.15;

  GaitRecording make() const {
    GaitRecording r;
    r.feet.resize(phase.size());
    for (double t = 0.0; t <= 4.0 + 1e-9; t += kDt) {
      const double now = std::round(t / kDt) * kDt;
      r.time.push_back(now);
      for (std::size_t f = 0; f < phase.size(); ++f) {
        double u = now / kPeriod - phase[f] - 0.1;
        u -= std::floor(u);  // position in this foot's cycle, 0 = touchdown
        const bool extra = static_cast<int>(f) == extra_touchdown_foot;
        bool down = u < duty + (extra ? extra_lift : 0.0);
        if (extra && u > 0.3 && u < 0.3 + extra_lift) down = false;
        r.feet[f].contact.push_back(down ? 1.0 : 0.0);
        r.feet[f].x.push_back(down ? slip * u / duty : 0.0);
        r.feet[f].z.push_back(0.0);
      }
      r.yaw.push_back(heading + drift * now / kPeriod +
                      yaw_amplitude * std::sin(2 * kPi * now / kPeriod));
      r.pitch.push_back(0.0);
      r.roll.push_back(0.02 * std::cos(2 * kPi * now / kPeriod));
      r.com_x.push_back(speed * now);
      r.com_z.push_back(0.0);
    }
    return r;
  }
};

// Events fall on samples: a touchdown is seen at the first sample in contact, up to one
// sample (1 ms) late, so event-based figures are exact to about a sample.
constexpr double kSample = 2 * kDt;

TEST(TouchdownGait, AnIdealTrotPassesTheRuleWithItsFiguresExact) {
  Synthetic trot;
  trot.speed = 0.2;
  const GaitReport g = analyseGait(trot.make(), kPeriod, 0.0, 0.12);
  EXPECT_EQ(g.cycles, 4);
  for (const FootGait& foot : g.feet) {
    EXPECT_NEAR(foot.duty, 0.6, kSample);
    EXPECT_DOUBLE_EQ(foot.touchdowns_per_cycle, 1.0);
  }
  EXPECT_NEAR(g.fl_hr.mean, 0.0, kSample);
  EXPECT_NEAR(circularDistance(g.fr_hl.mean, 0.0), 0.0, kSample);
  EXPECT_NEAR(g.front.mean, 0.5, kSample);  // also the pairs' lag
  EXPECT_NEAR(g.hind.mean, 0.5, kSample);
  EXPECT_NEAR(g.stride_period_s, 1.0, kSample);
  EXPECT_NEAR(g.speed_m_s, 0.2, 1e-9);
  EXPECT_NEAR(g.stride_length_m, 0.2, 0.2 * kSample);
  EXPECT_NEAR(g.froude, 0.04 / (9.81 * 0.12), 1e-9);
  // Roll 0.02 cos: half its peak-to-peak, in degrees.
  EXPECT_NEAR(g.roll_amplitude_deg, 0.02 * 180 / kPi, 1e-6);
  EXPECT_EQ(touchdownTrotProblems(g), "");
}

TEST(TouchdownGait, LagsComeFromTouchdownsNotStanceCentres) {
  // Hind right lands 0.2 of a cycle after front left, with a shorter stance that ends with
  // front left's: stance centres 0.3 and 0.4 apart by 0.1, touchdowns by 0.2.
  Synthetic late;
  late.phase = {0.0, 0.5, 0.5, 0.2};
  const GaitReport g = analyseGait(late.make(), kPeriod, 0.0, 0.12);
  EXPECT_NEAR(g.fl_hr.mean, 0.2, kSample);
  EXPECT_NEAR(g.fl_hr.min, 0.0, kSample);
  EXPECT_NEAR(g.fl_hr.max, 0.0, kSample);
  EXPECT_NE(touchdownTrotProblems(g).find("hind right lands 0.20 of a cycle after front left"),
            std::string::npos)
      << touchdownTrotProblems(g);
}

TEST(TouchdownGait, APaceAndAFootThatStepsTwiceAreNotTrots) {
  Synthetic pace;
  pace.phase = {0.0, 0.5, 0.0, 0.5};  // lateral pairs
  const std::string pace_problems = touchdownTrotProblems(analyseGait(pace.make(), kPeriod, 0, 0.12));
  EXPECT_NE(pace_problems.find("hind right lands 0.50"), std::string::npos) << pace_problems;

  Synthetic twice;
  twice.extra_touchdown_foot = 0;
  const GaitReport g = analyseGait(twice.make(), kPeriod, 0.0, 0.12);
  EXPECT_DOUBLE_EQ(g.feet[0].touchdowns_per_cycle, 2.0);
  EXPECT_NE(touchdownTrotProblems(g).find("front left touches down 2.00 times per cycle"),
            std::string::npos);
}

// The graded rule: an ideal trot scores 1 either way. A front left that lands twice a cycle
// (one touchdown off, 0.9 beyond the 0.1 allowed) keeps 0.1 of its own part; the mean grading
// averages it with the other three feet and the other parts, the worst grading is that part
// alone.
TEST(TouchdownGait, TouchdownTrotScoreIsTheMeanOfTheRulesPartsOrTheWorstOne) {
  Synthetic trot;
  const GaitReport ideal = analyseGait(trot.make(), kPeriod, 0.0, 0.12);
  EXPECT_DOUBLE_EQ(touchdownTrotScore(ideal, TouchdownGrading::Mean), 1.0);
  EXPECT_DOUBLE_EQ(touchdownTrotScore(ideal, TouchdownGrading::Worst), 1.0);

  Synthetic twice;
  twice.extra_touchdown_foot = 0;
  const GaitReport g = analyseGait(twice.make(), kPeriod, 0.0, 0.12);
  ASSERT_DOUBLE_EQ(g.feet[0].touchdowns_per_cycle, 2.0);
  // The second touchdown also moves front left's lag to its partner a little past 1/8; each
  // lag's part falls to 0 at 3/8 (the header's formula). The duty factors stay within 0.1.
  auto lag_part = [](double distance) {
    return std::clamp(1.0 - (distance - 0.125) / 0.25, 0.0, 1.0);
  };
  const double fl_hr = lag_part(circularDistance(g.fl_hr.mean, 0.0));
  const double fr_hl = lag_part(circularDistance(g.fr_hl.mean, 0.0));
  const double pairs = lag_part(circularDistance(g.front.mean, 0.5));
  EXPECT_GT(fl_hr, 0.9);
  const double count_part = 1.0 - (1.0 - 0.1) / 1.0;
  EXPECT_NEAR(touchdownTrotScore(g, TouchdownGrading::Mean),
              ((fl_hr + fr_hl) / 2 + pairs + (3.0 + count_part) / 4 + 1.0) / 4, 1e-12);
  EXPECT_NEAR(touchdownTrotScore(g, TouchdownGrading::Worst), count_part, 1e-12);
}

// A lift shorter than an eighth of a cycle is a bounce: the foot keeps one touchdown a cycle,
// its stance whole (its duty counts the bounce as contact) and the trot rule holds. At an
// eighth or more it is a second step.
TEST(TouchdownGait, ABounceShorterThanAnEighthOfACycleIsNotAStep) {
  Synthetic bouncing;
  bouncing.extra_touchdown_foot = 0;
  bouncing.extra_lift = 0.1;
  const GaitReport g = analyseGait(bouncing.make(), kPeriod, 0.0, 0.12);
  EXPECT_DOUBLE_EQ(g.feet[0].touchdowns_per_cycle, 1.0);
  EXPECT_NEAR(g.feet[0].duty, 0.7, kSample);  // 0.6 + 0.1 of stance, the bounce filled in
  EXPECT_NEAR(g.fl_hr.mean, 0.0, kSample);
  EXPECT_EQ(touchdownTrotProblems(g).find("touches down"), std::string::npos)
      << touchdownTrotProblems(g);

  Synthetic stepping = bouncing;
  stepping.extra_lift = 0.13;
  EXPECT_DOUBLE_EQ(analyseGait(stepping.make(), kPeriod, 0.0, 0.12).feet[0].touchdowns_per_cycle,
                   2.0);
}

TEST(TouchdownGait, WithoutBouncesFillsOnlyShortLiftsBetweenContacts) {
  const std::vector<double> time = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9};
  // Off before the first contact; a 0.1 s lift; a 0.3 s lift; off after the last contact.
  const std::vector<double> contact = {0, 1, 0, 1, 1, 0, 0, 0, 1, 0};
  EXPECT_EQ(withoutBounces(time, contact, 0.25),
            (std::vector<double>{0, 1, 1, 1, 1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(withoutBounces(time, contact, 0.35),
            (std::vector<double>{0, 1, 1, 1, 1, 1, 1, 1, 1, 0}));
  EXPECT_EQ(withoutBounces(time, contact, 0.0), contact);
  EXPECT_THROW(withoutBounces(time, {0, 1}, 0.1), Error);
}

TEST(TouchdownGait, DutyFactorsApartAreNotATrot) {
  Synthetic t;
  t.duty = 0.6;
  GaitRecording r = t.make();
  // Hind feet down only the first 0.4 of their cycle.
  Synthetic shorter = t;
  shorter.duty = 0.4;
  const GaitRecording s = shorter.make();
  r.feet[2] = s.feet[2];
  r.feet[3] = s.feet[3];
  const std::string problems = touchdownTrotProblems(analyseGait(r, kPeriod, 0.0, 0.12));
  EXPECT_NE(problems.find("duty factors from 0.40 to 0.60"), std::string::npos) << problems;
}

TEST(TouchdownGait, HeadingIsAveragedOverWholeCyclesAndDriftIsMeasuredAcrossThem) {
  Synthetic yawing;
  yawing.yaw_amplitude = 40.0 * kPi / 180;  // the stored trot swings about this much
  yawing.heading = 0.3;                     // rad
  yawing.drift = 1.0 * kPi / 180;           // 1 degree per cycle
  const GaitReport g = analyseGait(yawing.make(), kPeriod, 0.0, 0.12);
  // Mean over cycles of 0.3 rad + drift: cycles' mean drift terms 0.5, 1.5, 2.5, 3.5 degrees.
  EXPECT_NEAR(g.heading_deg, 0.3 * 180 / kPi + 2.0, 0.01);
  EXPECT_NEAR(g.heading_drift_deg, 3.0, 0.01);
  // Within a cycle the extremes sit near a quarter and three quarters, where the drift has
  // added 1/4 and 3/4 of a degree: half the range is 40 - 1/4.
  EXPECT_NEAR(g.yaw_amplitude_deg, 40.0 - 0.25, 0.01);
}

TEST(TouchdownGait, SlipIsTheFootsTravelDuringAStance) {
  Synthetic slipping;
  slipping.slip = 0.01;
  const GaitReport g = analyseGait(slipping.make(), kPeriod, 0.0, 0.12);
  for (const FootGait& foot : g.feet) {
    EXPECT_NEAR(foot.slip_mean_m, 0.01, 2e-4);  // up to the stance's last sample
    EXPECT_NEAR(foot.slip_max_m, 0.01, 2e-4);
    EXPECT_NEAR(foot.slip_forward_mean_m, 0.01, 2e-4);  // forward: dragged
  }
  // Sliding back: the same distance, the other sign.
  slipping.slip = -0.01;
  const GaitReport back = analyseGait(slipping.make(), kPeriod, 0.0, 0.12);
  for (const FootGait& foot : back.feet) {
    EXPECT_NEAR(foot.slip_mean_m, 0.01, 2e-4);
    EXPECT_NEAR(foot.slip_forward_mean_m, -0.01, 2e-4);
  }
}

// The slip term: 1 - slip per stance / stride, the feet's mean; a foot without a whole stance
// scores 0, and so does every foot when the body goes nowhere.
TEST(TouchdownGait, StanceSlipScoreIsTheSlipAgainstTheStride) {
  Synthetic slipping;
  slipping.slip = 0.01;
  GaitReport g = analyseGait(slipping.make(), kPeriod, 0.0, 0.12);
  // Each foot's slip is 0.01 up to its stance's last sample; the term is their mean.
  auto expected = [&g](double stride, int feet) {
    double sum = 0.0;
    for (int f = 0; f < feet; ++f) sum += 1.0 - g.feet[f].slip_mean_m / stride;
    return sum / 4;
  };
  EXPECT_NEAR(stanceSlipScore(g, 0.1), expected(0.1, 4), 1e-12);
  EXPECT_NEAR(stanceSlipScore(g, 0.1), 0.9, 2e-3);
  EXPECT_NEAR(stanceSlipScore(g, 0.04), expected(0.04, 4), 1e-12);
  EXPECT_EQ(stanceSlipScore(g, 0.005), 0.0);  // sliding beyond a stride: 0, not negative
  EXPECT_EQ(stanceSlipScore(g, 0.0), 0.0);
  EXPECT_EQ(stanceSlipScore(g, -0.1), 0.0);
  // Feet that stay where they land: 1.
  EXPECT_NEAR(stanceSlipScore(analyseGait(Synthetic().make(), kPeriod, 0.0, 0.12), 0.1), 1.0,
              1e-12);
  // One foot without a stance to measure scores 0: a quarter off.
  g.feet[3].slip_mean_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NEAR(stanceSlipScore(g, 0.1), expected(0.1, 3), 1e-12);
}

TEST(TouchdownGait, YawIsUnwrappedAcrossPlusMinusPi) {
  Synthetic turning;
  turning.heading = kPi - 0.05;
  turning.yaw_amplitude = 0.2;
  GaitRecording r = turning.make();
  for (double& y : r.yaw) y = std::remainder(y, 2 * kPi);  // as the recorder writes it
  const GaitReport g = analyseGait(r, kPeriod, 0.0, 0.12);
  EXPECT_NEAR(g.yaw_amplitude_deg, 0.2 * 180 / kPi, 0.01);
}

TEST(TouchdownGait, RefusesSeriesOfTheWrongLength) {
  GaitRecording r = Synthetic().make();
  r.roll.pop_back();
  EXPECT_THROW(analyseGait(r, kPeriod, 0.0, 0.12), Error);
  EXPECT_THROW(analyseGait(Synthetic().make(), kPeriod, 0.0, 0.0), Error);
}

// The pattern rule for any number of feet (patternProblems) on footfalls made to a pattern:
// a hexapod's tripod keeps the tripod's offsets and breaks the wave's, naming the feet.
TEST(TouchdownGait, APatternRuleHoldsForTheFootfallsOfItsPattern) {
  const std::vector<std::string> names = {"l1", "r1", "l2", "r2", "l3", "r3"};
  const std::vector<double> tripod = {0.5, 0.0, 0.0, 0.5, 0.5, 0.0};
  Synthetic six;
  six.phase = tripod;
  six.duty = 0.55;
  const GaitReport g = analyseGait(six.make(), kPeriod, 0.0, 0.12);
  ASSERT_EQ(g.feet.size(), 6u);
  EXPECT_EQ(patternProblems(g, tripod, names), "");
  EXPECT_TRUE(std::isnan(g.fl_hr.mean));  // the quadruped's named lags need four feet
  EXPECT_NEAR(touchdownLag(g, 0, 3).mean, 0.0, kSample);  // l1 and r2 land together
  const std::vector<double> wave = {2.0 / 6, 5.0 / 6, 1.0 / 6, 4.0 / 6, 0.0, 0.5};
  const std::string problems = patternProblems(g, wave, names);
  EXPECT_NE(problems.find("l2 lands 0.50 of a cycle after l1 (pattern: 0.83"), std::string::npos)
      << problems;
  // One foot landing a quarter cycle late breaks its group's lag, and only that.
  six.phase[5] = 0.25;
  const std::string late = patternProblems(analyseGait(six.make(), kPeriod, 0.0, 0.12), tripod,
                                           names);
  EXPECT_NE(late.find("r3 lands 0.25 of a cycle after r1"), std::string::npos) << late;
  EXPECT_EQ(late.find("l2"), std::string::npos) << late;
}

// On a quadruped's trot the pattern rule agrees with the trot rule.
TEST(TouchdownGait, OnATrotThePatternRuleIsTheTrotRule) {
  const std::vector<std::string> names = {"fl", "fr", "hl", "hr"};
  const std::vector<double> trot = {0.5, 0.0, 0.0, 0.5};
  Synthetic ideal;
  const GaitReport g = analyseGait(ideal.make(), kPeriod, 0.0, 0.12);
  EXPECT_EQ(touchdownTrotProblems(g), "");
  EXPECT_EQ(patternProblems(g, trot, names), "");
  Synthetic pace;
  pace.phase = {0.0, 0.5, 0.0, 0.5};
  const GaitReport p = analyseGait(pace.make(), kPeriod, 0.0, 0.12);
  EXPECT_NE(touchdownTrotProblems(p), "");
  EXPECT_NE(patternProblems(p, trot, names), "");
  EXPECT_EQ(patternProblems(p, {0.5, 0.0, 0.5, 0.0}, names), "");  // a pace by the pace's offsets
}

}  // namespace
}  // namespace gaitforge
