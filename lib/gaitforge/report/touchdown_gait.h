#pragma once
// A quadruped gait as locomotion research measures it, from footfalls rather than from the
// first harmonics of report/gait_metrics.h (whose lags are between stance centres): per foot
// its touchdowns and lift-offs, duty factor and slip; phase lags between touchdowns; stride
// period, frequency and length; heading over whole cycles and its drift; the torso's yaw,
// pitch and roll oscillation; the Froude number. Then the trot rule on touchdowns. Pure math
// on recorded channels (the Recorder's or a timeseries.csv's); no Simbody.
//
// The analysis window is gait_metrics.h's: whole periods T of the drive from start_s. A foot
// touches down where its contact goes from 0 to 1 between two samples (the later sample's
// time), and lifts off where it goes from 1 to 0; contact values are thresholded at 0.5.
//
// A lift shorter than an eighth of a cycle (kMinSwingCycles) is a bounce, not a step: the
// foot rebounds off the compliant ground just after it lands (on the hexapod 10-60 ms and
// 0-4 mm high, where its steps swing 160-420 ms and 17-120 mm), and analyseGait() counts it
// as stance, so it neither adds a touchdown nor splits a stance. An eighth is the rule's own
// lag tolerance, and a swing lasts 1 - duty of a cycle. doc/results.md, "What a footfall is",
// has the measurement.
#include <string>
#include <vector>

namespace gaitforge {

// One foot's recording: contact (0/1) and its centre's horizontal position, m.
struct FootTrack {
  std::vector<double> contact;
  std::vector<double> x;  // forward
  std::vector<double> z;  // lateral
};

// What the analysis reads, every series as long as `time`. Feet in the body's leg order (a
// quadruped's: front left, front right, hind left, hind right, which its named lags below
// take). Attitude in rad (sim/mechanism.h AttitudeBody: yaw may be wrapped to (-pi, pi]; it is
// unwrapped here).
struct GaitRecording {
  std::vector<double> time;
  std::vector<FootTrack> feet;
  std::vector<double> yaw, pitch, roll;
  std::vector<double> com_x, com_z;
};

// Touchdown and lift-off times of a contact series (see the top).
struct FootEvents {
  std::vector<double> touchdowns;
  std::vector<double> liftoffs;
};
FootEvents footEvents(const std::vector<double>& time, const std::vector<double>& contact);

// The shortest lift that counts as a swing, as a fraction of the cycle (see the top).
constexpr double kMinSwingCycles = 0.125;
// `contact` (0/1, thresholded at 0.5) with every lift shorter than min_swing_s between two
// contacts filled in as contact; a lift before the first contact or after the last is kept.
// The lift's length is from the sample where the foot is first off to the one where it is
// down again, as footEvents() times them.
std::vector<double> withoutBounces(const std::vector<double>& time,
                                   const std::vector<double>& contact, double min_swing_s);

struct FootGait {
  double duty = 0.0;                  // fraction of the window in contact
  double touchdowns_per_cycle = 0.0;  // touchdowns inside the window / its whole cycles
  // Horizontal distance the foot's centre moves during a stance (touchdown to lift-off, both
  // inside the window), m: the mean and the largest over its stances; NaN without a stance.
  // A sphere foot that rolls moves its centre too, by radius x angle (1.5 cm per radian of
  // the quadruped's 15 mm foot): slip beyond that is sliding.
  double slip_mean_m = 0.0;
  double slip_max_m = 0.0;
  // The same travel along X (forward), signed, mean over the stances, m: a foot that slides
  // forward while down is dragged (its friction brakes the body), one that slides back pushes
  // harder than its friction holds. The unsigned slip cannot tell the two apart.
  double slip_forward_mean_m = 0.0;
};

// Foot b's touchdowns against foot a's, as fractions of T: for every touchdown of a in the
// window, the first touchdown of b in [t_a, t_a + T) gives (t_b - t_a) / T in [0, 1). `mean` is
// their circular mean, `min`/`max` the extremes of their circular distances from it, signed
// (mean + min .. mean + max spans them); `cycles` how many of a's touchdowns found a partner.
// All NaN when none did.
struct TouchdownLag {
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
  int cycles = 0;
};

struct GaitReport {
  int cycles = 0;                          // whole periods in the window
  std::vector<FootGait> feet;              // in the recording's order
  // Each foot's touchdowns and the window, for lags between any two feet (touchdownLag()).
  std::vector<FootEvents> events;
  double period_s = 0.0, window_start_s = 0.0, window_end_s = 0.0;
  // Four feet only (NaN otherwise), in the quadruped's order: the diagonal partners (hind
  // after front), and right after left. `front` is also the second diagonal pair (fr, hl)
  // after the first (fl, hr): the trot rule's pair lag.
  TouchdownLag fl_hr, fr_hl;
  TouchdownLag front, hind;
  double stride_period_s = 0.0;            // median interval between a foot's touchdowns
  double stride_frequency_hz = 0.0;
  double speed_m_s = 0.0;                  // centre of mass, forward, over the window
  double stride_length_m = 0.0;            // speed x stride period
  double froude = 0.0;                     // speed^2 / (g leg length)
  double heading_deg = 0.0;                // yaw averaged over the window's whole cycles
  double heading_drift_deg = 0.0;          // last cycle's mean yaw minus the first's
  double yaw_amplitude_deg = 0.0;          // median over cycles of half the peak-to-peak
  double pitch_amplitude_deg = 0.0;
  double roll_amplitude_deg = 0.0;
};

// Throws gaitforge::Error when a series' size differs from the times', or as gaitWindow()
// does; leg_length_m (hip height, for the Froude number) must be positive.
GaitReport analyseGait(const GaitRecording& recording, double period_s, double start_s,
                       double leg_length_m);

// Foot b's touchdowns against foot a's in the report's window (see TouchdownLag).
TouchdownLag touchdownLag(const GaitReport& report, std::size_t a, std::size_t b);

// A gait pattern's rule on touchdowns, for any number of feet (issue 40): `offsets` gives each
// foot's place in the cycle (control/gait_pattern.h), feet with equal offsets form a group.
// Every foot of a group lands within 1/8 cycle of the group's first foot; each group's first
// foot lands at its offset after the first group's, within 1/8 cycle; every foot touches
// down 0.75 to 1.25 times a cycle; the duty factors lie within 0.1 of each other. "" when the
// gait keeps it, else every part it breaks, the feet named by `names`. On a quadruped's trot
// it asks what touchdownTrotProblems() asks, but for the count: 0.75-1.25 where the trot
// rule asks 0.9-1.1.
std::string patternProblems(const GaitReport& report, const std::vector<double>& offsets,
                            const std::vector<std::string>& names);

// patternProblems() graded for a search, in [0, 1], as touchdownTrotScore() grades the trot
// rule: each part 1 where it holds, falling linearly beyond (a lag to 0 at 3/8 of a cycle
// off, a foot's touchdowns per cycle to 0 at one off beyond the 0.25 it may be, the duty
// spread to 0 at 0.4). Mean: the mean of the lags', the feet's counts' and the duty's
// grades, each kind averaged first; Worst: the lowest part.
enum class TouchdownGrading { Mean, Worst };  // see touchdownTrotScore() below
double patternTouchdownScore(const GaitReport& report, const std::vector<double>& offsets,
                             TouchdownGrading grading);

// The trot rule on touchdowns (issue 24): each diagonal pair's partners land within 1/8 cycle
// of each other (circular mean of fl_hr and fr_hl within 1/8 of 0), the two pairs 0.5 +- 1/8
// apart (front: fr after fl), one touchdown per foot per cycle (each foot's count rounds to one per
// cycle, within 0.1), and the four duty factors within 0.1 of each other. "" when the gait
// passes, else every rule it breaks, with the figure.
std::string touchdownTrotProblems(const GaitReport& report);
// The same rule graded for a search, in [0, 1], from parts each 1 where its rule holds and
// falling linearly beyond it: each diagonal pair's partners' lag (to 0 at 3/8 of a cycle off),
// the pairs' lag (likewise), each foot's touchdowns per cycle (to 0 at one touchdown off), the
// duty spread (to 0 at 0.4). A lag that was not measured scores 0.
// Mean: the mean of four parts (the two partner lags averaged, the four feet averaged), so a
// foot that lands twice a cycle costs 0.9 / 16 of the term. Worst: the lowest of the eight
// parts, as the rule itself is: every part must hold, and only the worst-kept one counts.
double touchdownTrotScore(const GaitReport& report,
                          TouchdownGrading grading = TouchdownGrading::Mean);
// How firmly the feet stand, in [0, 1]: the mean over the four feet of 1 - slip_mean_m /
// stride_length_m (0 at or beyond a stride's length, and for a foot without a whole stance).
// A foot that stays where it lands scores 1; one that slides as far as the body travels in a
// cycle scores 0. Dimensionless, so the same at any speed; 0 for a stride of zero or less.
double stanceSlipScore(const GaitReport& report, double stride_length_m);

}  // namespace gaitforge
