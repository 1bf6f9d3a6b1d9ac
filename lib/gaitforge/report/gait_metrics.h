#pragma once
// Gait metrics from foot-contact time series: how long each foot is down per cycle (duty
// factor) and how the feet are timed against each other (phase lag), the two numbers that tell
// a trot from a pace, a bound or a walk. Pure math: no Simbody. The inputs are what the
// Recorder writes: sample times and, per foot, its <foot>_contact channel (0/1).
//
// Conventions shared by every function below:
//  - times t[0..n-1] are strictly increasing, not necessarily uniform; n >= 2.
//  - A contact series c[0..n-1] has one value per sample, 1 = the foot touches the ground.
//    Values between 0 and 1 are allowed and weigh as such (the mean of two feet, say).
//  - The signal is piecewise constant: c(t) = c[i] on [t[i], t[i+1]). The last sample's value
//    only closes the series and never counts.
//  - The analysis window is W = [w0, w1] with w0 = max(start_s, t[0]) and w1 = w0 + k T, k the
//    largest whole number of periods T that fits before t[n-1]. The tail after w1, shorter
//    than a period, is dropped: a partial cycle over-weights whichever of stance or swing it
//    holds (60 % duty over 4.8 periods can read 0.625) and leaks into the Fourier
//    coefficient. start_s skips the transient at the beginning of a run; an interval that
//    straddles w0 counts with its part inside W.
//  - Throws gaitforge::Error when the sizes differ, n < 2, a time is not finite or not above
//    the one before, a contact value is NaN or outside [0, 1], T is not positive and finite,
//    start_s is not finite, or W cannot hold one whole period.
#include <vector>

namespace gaitforge {

// Below this first-harmonic amplitude (see ContactHarmonic) phaseLag() reports no lag. A
// square wave of duty d has amplitude (2 / pi) sin(pi d), so 0.05 is a foot lifted (or set
// down) for less than 2.5 % of the cycle: one that is always down, always up, or nearly so.
constexpr double kMinPhaseLagAmplitude = 0.05;

// The duty factor of one foot: the fraction of W it is in contact, time-weighted,
//   d = (1 / |W|) * integral over W of c(t) dt = (1 / |W|) * sum_i c[i] |[t[i], t[i+1]) within W|,
// in [0, 1]. Non-uniform sampling is weighted by the interval lengths, not by sample counts.
double dutyFactor(const std::vector<double>& times, const std::vector<double>& contact,
                  double period_s, double start_s = 0.0);

// The component of one contact signal at the gait frequency 1/T. With omega = 2 pi / T and d
// the duty factor,
//   F = integral over W of (c(t) - d) exp(-i omega t) dt,
// integrated exactly for the piecewise constant c(t) (so consistent with dutyFactor()). If
// c(t) = d + a cos(omega (t - tau)), then F = (a / 2) |W| exp(-i omega tau), and
struct ContactHarmonic {
  // a = 2 |F| / |W|: the amplitude of the best-fitting sinusoid, >= 0. A square wave of duty
  // d has (2 / pi) sin(pi d), 0.64 at d = 0.5; a constant signal (foot always down or always
  // up) has 0. A small value means there is no cycle to time, and the phase means nothing.
  double amplitude;
  // tau / T = -arg(F) / (2 pi) mod 1, in [0, 1): when, as a fraction of the period counted
  // from t = 0 (not from w0, so phases from different windows compare), the best-fitting
  // sinusoid peaks. For a square wave that is the middle of the stance.
  double phase;
};
ContactHarmonic contactHarmonic(const std::vector<double>& times,
                                const std::vector<double>& contact, double period_s,
                                double start_s = 0.0);

// The timing of foot b against foot a.
struct PhaseLag {
  // In [0, 1), as a fraction of the period: b lags a by lag * T, i.e. c_b(t) ~ c_a(t - lag T).
  // lag = (arg(F_a) - arg(F_b)) / (2 pi) mod 1 = phase_b - phase_a mod 1, the circular
  // difference of the two first harmonics' phases. 0: in phase; 0.5: half a cycle apart;
  // 0.25: b sets down a quarter cycle after a (and a three quarters after b, so swapping a
  // and b gives 1 - lag). For square waves of different duty it is the shift between the
  // stance midpoints. NaN when amplitude_a or amplitude_b is below the min_amplitude given:
  // a foot always down, always up or without a cycle at 1/T has no phase to compare.
  double lag;
  double amplitude_a;  // ContactHarmonic::amplitude of a and of b, for the caller to judge
  double amplitude_b;
};
// Throws Error as described at the top, for either series, and when min_amplitude < 0.
PhaseLag phaseLag(const std::vector<double>& times, const std::vector<double>& contact_a,
                  const std::vector<double>& contact_b, double period_s, double start_s = 0.0,
                  double min_amplitude = kMinPhaseLagAmplitude);

// The analysis window W = [w0, w1] described above, and the whole periods it holds. Throws
// Error as described at the top (times, period, start).
struct GaitWindow {
  double w0;
  double w1;
  int cycles;
};
GaitWindow gaitWindow(const std::vector<double>& times, double period_s, double start_s = 0.0);

// The distance of x from y on the circle of circumference 1: with r = (x - y) mod 1,
// min(r, 1 - r), in [0, 0.5]. x and y may be any finite reals (1.1 and 0.1 are 0 apart). For
// asserting "in phase" (circularDistance(lag, 0) small: 0.98 is 0.02 from 0) or "half a cycle
// apart" (circularDistance(lag, 0.5) small). NaN when x or y is NaN (an undefined lag is
// near nothing).
double circularDistance(double x, double y);

// The contact series of a quadruped's four feet, each as long as the times.
struct QuadrupedContacts {
  std::vector<double> front_left;
  std::vector<double> front_right;
  std::vector<double> hind_left;
  std::vector<double> hind_right;
};

// Duty factors and the lags that classify a quadruped's gait. Expected lags of ideal gaits
// (fl = front_left, fr = front_right, hl = hind_left, hr = hind_right; the walk is a lateral
// sequence one, each hind foot a quarter cycle before the front foot on its side):
//                     trot    pace    bound (front pair, then hind pair)    walk
//   fl_hr, fr_hl      0       0.5     0.5                                   0.25
//   front, hind       0.5     0.5     0                                     0.5
//   diagonals         0.5     NaN     NaN                                   0.5 (amplitude 0.7x)
struct QuadrupedGaitMetrics {
  double duty_front_left;
  double duty_front_right;
  double duty_hind_left;
  double duty_hind_right;
  PhaseLag fl_hr;  // hind_right against front_left (within one diagonal pair)
  PhaseLag fr_hl;  // hind_left against front_right (within the other)
  PhaseLag front;  // front_right against front_left
  PhaseLag hind;   // hind_right against hind_left
  // The pair (fr + hl) / 2 against the pair (fl + hr) / 2, each pair's mean contact signal
  // taken as one series. In a trot each pair moves as one and the pairs alternate: 0.5. When
  // a pair's feet are out of phase (pace, bound) their first harmonics cancel, the pair's
  // amplitude falls below min_amplitude and the lag is NaN: there are no diagonal pairs.
  PhaseLag diagonals;
};
// Throws Error as dutyFactor() and phaseLag() do, for any of the four series.
QuadrupedGaitMetrics quadrupedGaitMetrics(const std::vector<double>& times,
                                          const QuadrupedContacts& contacts, double period_s,
                                          double start_s = 0.0,
                                          double min_amplitude = kMinPhaseLagAmplitude);

// How much of a trot the four contact signals hold, in [0, 1]: the first-harmonic amplitude
// (ContactHarmonic) of the series (fl + hr - fr - hl + 2) / 4, which is 1 while only one
// diagonal pair is down, 0 while only the other is, and 1/2 when all four feet (or none) are,
// divided by 2 / pi, a square wave's amplitude at duty 0.5. So 1 for an ideal trot (each pair
// down half the cycle, the pairs alternating), less as the diagonal feet drift apart or the
// pairs' stances overlap, and 0 for standing still, a pace, a bound or a pronk, whose diagonal
// feet cancel. Linear in the four feet's harmonics: |F_fl + F_hr - F_fr - F_hl| / (4 * 2/pi).
// Throws Error as quadrupedGaitMetrics() does.
double trotPatternScore(const std::vector<double>& times, const QuadrupedContacts& contacts,
                        double period_s, double start_s = 0.0);

// The same for any number of feet and any gait pattern (control/gait_pattern.h): each foot's
// first harmonic turned back by its offset in the pattern and the N summed,
// |sum_f F_f exp(2 pi i offset_f)| / (N * 2/pi) in amplitude terms, so 1 for feet that keep
// the pattern as square waves of duty 0.5, less as they drift from it. On a quadruped's trot
// (offsets 0.5, 0, 0, 0.5) it is trotPatternScore() to rounding. Throws Error as
// contactHarmonic() does, and when the sizes differ.
double patternScore(const std::vector<double>& times,
                    const std::vector<std::vector<double>>& contacts,
                    const std::vector<double>& offsets, double period_s, double start_s = 0.0);

}  // namespace gaitforge
