#pragma once
// What the quadruped's runs watch besides the ground touch (sim/ground_touch.h): the torso's
// attitude, a tilt beyond the limit (a fall before anything touched), and each foot's contact
// after every step (the trot's pattern term needs it on the optimizer's runs, which have no
// recorder).
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/model/quadruped.h"
#include "gaitforge/report/gait_metrics.h"
#include "gaitforge/report/touchdown_gait.h"
#include "gaitforge/sim/ground_touch.h"
#include "gaitforge/sim/running_record.h"
#include "gaitforge/sim/simulation.h"

namespace gaitforge {

constexpr double kDegreesPerRadian = 57.29577951308232;  // 180 / pi

// Torso pitch (+ nose up) and roll (+ right side down), degrees. Stage::Position.
std::pair<double, double> torsoAttitude(const SimTK::MobilizedBody& torso, const SimTK::State& s);

// The torso's pitch and roll extremes, and its largest |yaw| (heading, control/trot_cpg.h),
// over every step of a run, degrees.
class AttitudeRange : public SimulationObserver {
 public:
  explicit AttitudeRange(const SimTK::MobilizedBody& torso) : torso_(torso) {}
  void onStep(const SimTK::State& s) override;
  double pitch_min = 1e9, pitch_max = -1e9, roll_min = 1e9, roll_max = -1e9;
  // The largest |yaw| up to time t (a recorded run goes on past a fall; its score stops there).
  double yawAbsMaxUpTo(double t) const;

 private:
  SimTK::MobilizedBody torso_;
  RunningRecord yaw_records_;  // (time, new largest |yaw|)
};

// The torso's yaw after every step, unwrapped, for a trial's mean over the last whole cycle
// and its largest magnitude.
class YawTrace : public SimulationObserver {
 public:
  explicit YawTrace(const SimTK::MobilizedBody& torso) : torso_(torso) {}
  void onStep(const SimTK::State& s) override;
  double largestDeg() const;
  // The time-weighted mean over [end - period, end] (all of it when shorter).
  double meanOverLastDeg(double period) const;

 private:
  SimTK::MobilizedBody torso_;
  std::vector<double> time_, yaw_;
};

// The first instant the torso's pitch or roll exceeds a limit (0 = no limit): a fall for a
// trot, though no body touched the ground yet.
class TiltMonitor : public SimulationObserver {
 public:
  TiltMonitor(const SimTK::MobilizedBody& torso, double max_tilt_deg, bool stop_on_tilt)
      : torso_(torso), max_tilt_deg_(max_tilt_deg), stop_(stop_on_tilt) {}
  void onStep(const SimTK::State& s) override;
  bool shouldTerminate(const SimTK::State&) override { return stop_ && tilted(); }
  bool tilted() const { return state_.has_value(); }
  const SimTK::State& tiltState() const { return *state_; }
  double tiltTime() const { return tilted() ? state_->getTime() : 0.0; }

 private:
  SimTK::MobilizedBody torso_;
  double max_tilt_deg_;
  bool stop_;
  std::optional<SimTK::State> state_;
};

// The first instant a joint motor needs more torque than its limit (0 = no limit): an
// actuator limit on a speed-controlled model (doc/models.md "Actuator limits"). A real motor
// would stall there and the prescribed motion no longer happen, so the run ends as a fall.
// `stalls` false is the penalty mode (settings.h torque_limit_penalty): going over is no fall
// and never stops the run; only the peak is read.
class TorqueLimitMonitor : public SimulationObserver {
 public:
  TorqueLimitMonitor(const Mechanism& mechanism, double limit_Nm, bool stop_at_limit,
                     bool stalls = true)
      : mechanism_(mechanism), limit_(limit_Nm), stop_(stop_at_limit && stalls),
        stalls_(stalls) {}
  void onStep(const SimTK::State& s) override;
  bool shouldTerminate(const SimTK::State&) override { return stop_ && exceeded(); }
  bool exceeded() const { return state_.has_value(); }
  // A motor went over the limit and, in the stop mode, stalled: a fall (scoredAt).
  bool stalled() const { return stalls_ && exceeded(); }
  const SimTK::State& exceededState() const { return *state_; }
  double exceededTime() const { return exceeded() ? state_->getTime() : 0.0; }
  const std::string& joint() const { return joint_; }  // "<joint>_<axis>" that exceeded it
  // The largest |torque| of any motor over the steps up to time t (for the penalty mode,
  // settings.h torque_limit_penalty); 0 before the first step.
  double peakUpTo(double t) const;

 private:
  const Mechanism& mechanism_;
  double limit_;
  bool stop_;
  bool stalls_;
  std::optional<SimTK::State> state_;
  std::string joint_;
  RunningRecord peak_records_;  // (time, new running peak)
};

// A fall is the earliest of a touch, a tilt and a motor over its torque limit; a run is
// scored there, or at its end.
enum class FallCause { None, Touch, Tilt, TorqueLimit };
struct ScoredAt {
  bool fell;
  FallCause cause;
  const SimTK::State* state;
};
ScoredAt scoredAt(const GroundTouchMonitor& touch, const TiltMonitor& tilt,
                  const SimTK::State& end, const TorqueLimitMonitor* torque = nullptr);
// Why a run that fell fell, for its note.
std::string fallNote(const ScoredAt& at, const GroundTouchMonitor& touch, const TiltMonitor& tilt,
                     double max_tilt_deg, const TorqueLimitMonitor* torque = nullptr);

// Each foot's contact after every step (Foot::touchesGround, as the Recorder's <foot>_contact),
// and its sphere centre's horizontal position (for the slip per stance).
class FootContactTrace : public SimulationObserver {
 public:
  explicit FootContactTrace(const LeggedBody& model);
  // Every foot of `mechanism`, in its order (a URDF robot's, phase/urdf/).
  explicit FootContactTrace(const Mechanism& mechanism);
  void onStep(const SimTK::State& s) override;
  // Drops the samples after time t.
  void truncateAfter(double t);
  // A quadruped's four series by name (the body's first four legs, in its order).
  QuadrupedContacts quadrupedContacts() const;
  std::vector<double> times;
  // Per leg in the body's order: contact (0/1), and the foot's centre forward and lateral.
  std::vector<std::vector<double>> contact, x, z;

 private:
  std::vector<const Foot*> feet_;
};

// The run's gait by touchdowns from `feet`'s contacts and positions (the heading and torso
// figures, which need the attitude, are not read), over whole cycles of `period` after the
// first.
GaitReport touchdownGaitOf(const FootContactTrace& feet, double period);

}  // namespace gaitforge
