#include "gaitforge/phase/urdf/phase.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <optional>

#include <fmt/format.h>

#include "gaitforge/cost/standing.h"
#include "gaitforge/cost/target_score.h"
#include "gaitforge/cost/walking.h"
#include "gaitforge/functions/centred_start.h"
#include "gaitforge/functions/ramped_sine.h"
#include "gaitforge/functions/smooth_pulse.h"
#include "gaitforge/phase/quadruped/trial_conditions.h"
#include "gaitforge/phase/quadruped/watchers.h"
#include "gaitforge/phase/urdf/joint_limits.h"
#include "gaitforge/report/touchdown_gait.h"
#include "gaitforge/sim/ground_touch.h"
#include "gaitforge/sim/work_meter.h"

namespace gaitforge {

namespace {

constexpr double kTwoPi = 6.283185307179586;

const std::vector<std::pair<std::string, UrdfPhaseSettings::Task>>& urdfCosts() {
  static const std::vector<std::pair<std::string, UrdfPhaseSettings::Task>> costs = {
      {"stand", UrdfPhaseSettings::Task::Stand},
      {"periodic_gait", UrdfPhaseSettings::Task::Gait},
      {"closed_loop_gait", UrdfPhaseSettings::Task::GaitClosedLoop}};
  return costs;
}

// The closed loop's gains from the genes after the joints' (phase.h), 0 where the robot takes
// no such correction.
TrotCpgGains cpgGains(const UrdfRobotModel& model, const UrdfPhaseSettings& settings,
                      const std::vector<double>& p, std::size_t first) {
  TrotCpgGains gains;
  gains.omega = kTwoPi * settings.frequency_hz;
  std::size_t next = first;
  gains.contact = p.at(next++);
  gains.contact_phase = p.at(next++);
  gains.coupling = p.at(next++);
  if (model.takes(CpgFeedback::Heading)) gains.heading = p.at(next++);
  if (model.takes(CpgFeedback::Roll)) gains.roll = p.at(next++);
  return gains;
}

// The mechanism's start turned for a trial's slopes (trialStart) while it lives, then put back.
class TrialStartState {
 public:
  TrialStartState(Mechanism& m, const TrialSpec& trial) : m_(m), saved_(m.initialState()) {
    m_.setInitialState(trialStart(m_, saved_, trial));
  }
  ~TrialStartState() { m_.setInitialState(saved_); }
  TrialStartState(const TrialStartState&) = delete;
  TrialStartState& operator=(const TrialStartState&) = delete;

 private:
  Mechanism& m_;
  SimTK::State saved_;
};

// Gives every driven joint its speed for `settings`' task from `p` (canonical genes).
void setJointFunctions(UrdfRobotModel& model, const UrdfPhaseSettings& settings,
                       const std::vector<double>& p) {
  const std::vector<DrivenJoint>& joints = model.body.mechanism->joints;
  const double omega = kTwoPi * settings.frequency_hz;
  const double period = 1.0 / settings.frequency_hz;
  const std::vector<int> slots = model.geneSlots();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    // Its genes' owner's (itself, or its left mirror partner's), with the mirror's sign.
    const std::size_t g = static_cast<std::size_t>(slots[j]);
    const double sign = model.gene_sign[j];
    std::unique_ptr<JointFunction> speed;
    if (settings.task == UrdfPhaseSettings::Task::Stand) {
      const double t1 = p[3 * g + 1], t2 = p[3 * g + 2];
      speed = std::make_unique<SmoothPulse>(sign * p[3 * g], t1, t2);
    } else {
      const int foot = model.joint_foot[j];
      const double offset =
          foot < 0 ? 0.0 : model.foot_offsets[static_cast<std::size_t>(foot)];
      // Grown from rest over the first cycle (functions/ramped_sine.h), then centred on the
      // start angle from the second on.
      speed = centredOnStart(
          std::make_unique<RampedSine>(sign * p[2 * g], omega, p[2 * g + 1] - kTwoPi * offset,
                                       period),
          period);
    }
    joints[j].motion->setFunction(0, std::move(speed));
  }
  if (model.clocks) model.clocks->setGains({});
  if (settings.task != UrdfPhaseSettings::Task::GaitClosedLoop) return;
  // Each foot's joints on its clock, with their corrections (phase/urdf/robot.h).
  GF_CHECK(model.clocks, "urdf: the closed loop needs a robot built with limb clocks");
  model.clocks->setGains(cpgGains(model, settings, p, 2 * model.geneJointNames().size()));
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int foot = model.joint_foot[j];
    if (foot < 0) continue;  // a joint of no one foot keeps its function of time
    PrescribedSpeed& motion = *joints[j].motion;
    motion.setStateSpeed(0, cpgJointSpeed(*model.clocks, foot, motion.releaseFunction(0),
                                          model.feedback[j], model.feedback_side[j],
                                          model.body.root));
  }
}

// The pattern the feet are placed by: a gait's; a stand places none.
std::string patternOf(const UrdfPhaseSettings& settings) {
  return isGait(settings) ? settings.gait_pattern : "";
}


// The earliest fall of a run, and why: a touch, a tilt, or (when `limit_falls`) a limit
// passed; no state when there was none.
struct Fall {
  const SimTK::State* state = nullptr;
  std::string note;
};
Fall earliestFall(const GroundTouchMonitor& touch, const TiltMonitor& tilt,
                  const JointLimitMonitor& limits, const UrdfPhaseSettings& settings,
                  bool limit_falls) {
  Fall fall;
  auto consider = [&](const SimTK::State& s, const std::string& why) {
    if (fall.state == nullptr || s.getTime() < fall.state->getTime()) fall = {&s, why};
  };
  if (touch.touched()) consider(touch.touchState(), touchNote(touch));
  if (tilt.tilted())
    consider(tilt.tiltState(), fmt::format("the root tilted beyond {} degrees at {:.3f} s",
                                           settings.max_tilt_deg, tilt.tiltTime()));
  if (limits.exceeded() && limit_falls) consider(limits.exceededState(), limits.what());
  return fall;
}

}  // namespace

bool isGait(const UrdfPhaseSettings& settings) {
  return settings.task != UrdfPhaseSettings::Task::Stand;
}

std::vector<std::string> urdfGeneNames(UrdfPhaseSettings::Task task, const UrdfRobotModel& model) {
  std::vector<std::string> names;
  for (const std::string& j : model.geneJointNames()) {
    if (task == UrdfPhaseSettings::Task::Stand)
      for (const char* part : {"_a", "_t1", "_t2"}) names.push_back(j + part);
    else
      for (const char* part : {"_amplitude", "_phase"}) names.push_back(j + part);
  }
  if (task == UrdfPhaseSettings::Task::GaitClosedLoop) {
    for (const char* gain : {"contact_gain", "contact_phase", "coupling_gain"}) names.push_back(gain);
    if (model.takes(CpgFeedback::Heading)) names.push_back("heading_gain");
    if (model.takes(CpgFeedback::Roll)) names.push_back("roll_gain");
  }
  return names;
}

UrdfPhase::UrdfPhase(UrdfPhaseSettings settings, const std::vector<std::string>& gene_order,
                     const std::vector<UrdfPrelude>& prelude)
    : settings_(std::move(settings)),
      model_(buildUrdfRobotModel(settings_.robot, patternOf(settings_), settings_.mirrored,
                                 settings_.task == UrdfPhaseSettings::Task::GaitClosedLoop)),
      slots_(urdfGeneNames(settings_.task, model_), gene_order, "urdf") {
  Mechanism& m = *model_.body.mechanism;
  // The chain before this phase, once: its end is every evaluation's start.
  for (std::size_t i = 0; i < prelude.size(); ++i) {
    setJointFunctions(model_, prelude[i].settings, prelude[i].genes);
    SimTK::State end;
    const SimulationStatus status =
        simulate(m, prelude[i].settings.duration, prelude[i].settings.integrator, {}, &end);
    GF_CHECK(!status.failed(), "urdf: hand-over step " << i + 1 << " failed to simulate: "
                                                       << status.failure);
    m.setInitialState(end);
  }
  if (model_.clocks) {  // every run starts its clocks at 0, whatever the stand left in them
    SimTK::State start = m.initialState();
    model_.clocks->reset(start);
    m.setInitialState(start);
  }
  m.system.realize(m.initialState(), SimTK::Stage::Position);
  start_height_ = model_.body.root.getBodyOriginLocation(m.initialState())[1];
}

PhaseOutcome UrdfPhase::run(const std::vector<double>& genes, Recorder* recorder) {
  try {
    setJointFunctions(model_, settings_, slots_.canonical(genes));
  } catch (const std::exception& e) {
    return failedOutcome(failureFitness(), e.what());
  }
  PhaseOutcome outcome = runScored(recorder, nullptr);
  if (settings_.trials.empty() || outcome.evaluation.countsAsFailed()) return outcome;
  std::vector<PhaseOutcome> trials;
  for (const TrialSpec& trial : settings_.trials) trials.push_back(runScored(nullptr, &trial));
  combineWithTrials(outcome, trials, settings_.trials_worst, false, failureFitness(),
                    {"touched_ground", "tilted", "past_a_limit"});
  return outcome;
}

PhaseOutcome UrdfPhase::runScored(Recorder* recorder, const TrialSpec* trial) {
  PhaseOutcome outcome;
  try {
    Mechanism& m = *model_.body.mechanism;
    const SimTK::MobilizedBody& root = model_.body.root;
    const bool optimizing = recorder == nullptr;
    const bool gait = isGait(settings_);
    using Limit = UrdfPhaseSettings::Limit;

    GroundTouchMonitor touch(m, optimizing);
    TiltMonitor tilt(root, settings_.max_tilt_deg, optimizing);
    JointLimitMonitor limits(model_.body, settings_.joint_limits != Limit::Ignored,
                             settings_.effort_limits != Limit::Ignored, optimizing);
    AttitudeRange attitude(root);
    FootContactTrace feet(m);
    WorkMeter work(m);
    const bool metered = gait && (settings_.cot_weight > 0 || settings_.energy_objectives);
    std::vector<SimulationObserver*> observers = {&touch, &tilt, &limits, &attitude};
    if (gait) observers.push_back(&feet);
    if (metered) observers.push_back(&work);
    if (recorder) observers.push_back(recorder);
    m.system.realize(m.initialState(), SimTK::Stage::Position);
    const SimTK::Vec3 root0 = root.getBodyOriginLocation(m.initialState());
    // A trial's conditions for this run only (its duration is the phase's).
    std::optional<TrialConditions> conditions;
    std::optional<TrialStartState> turned;
    if (trial) {
      GF_CHECK(model_.body.pushes, "urdf: a robot with a fixed root has no trials");
      conditions.emplace(m, *model_.body.pushes, model_.body.contact.material.friction_dynamic,
                         *trial, root0[0], settings_.duration);
      turned.emplace(m, *trial);
    }
    SimTK::State end;
    outcome.status = simulate(m, settings_.duration, settings_.integrator, observers, &end);
    if (outcome.status.failed()) {
      outcome.evaluation = {failureFitness(), true};
      outcome.note = outcome.status.failure;
      return outcome;
    }

    // Scored at the earliest fall: a touch, a tilt, or a limit passed in the fall mode.
    const Limit limit_mode = limits.effortExceeded() ? settings_.effort_limits
                                                     : settings_.joint_limits;
    if (limits.exceeded() && limit_mode == Limit::Failed) {
      outcome.evaluation = {failureFitness(), true};
      outcome.note = limits.what();
      return outcome;
    }
    const Fall fall = earliestFall(touch, tilt, limits, settings_, limit_mode == Limit::Fall);
    const SimTK::State* scored = fall.state ? fall.state : &end;
    const std::string& note = fall.note;
    const bool fell = fall.state != nullptr;
    const double T = std::max(scored->getTime(), 1e-9);
    m.system.realize(*scored, SimTK::Stage::Velocity);
    const SimTK::Vec3 at = root.getBodyOriginLocation(*scored);
    const double target_height = settings_.standing_height > 0 ? settings_.standing_height
                                                               : start_height_;
    const double height_term = standingHeightScore(at[1], target_height);
    const auto [pitch, roll] = torsoAttitude(root, *scored);
    double fitness = 0.0;
    std::vector<std::pair<std::string, double>> terms;
    double keeps_rule = -1.0;
    std::vector<double> objectives;
    std::string rule_problems;
    if (!gait) {
      const double tilt_limit = settings_.max_tilt_deg > 0 ? settings_.max_tilt_deg : 90.0;
      const double level = targetScore(std::max(std::abs(pitch), std::abs(roll)), 0, tilt_limit);
      const double still = targetScore(root.getBodyOriginVelocity(*scored).norm(), 0,
                                       kStillSpeedScale);
      double down = 0.0;
      for (const Foot& foot : m.feet) down += foot.touchesGround(*scored) ? 1.0 : 0.0;
      down /= static_cast<double>(std::max<std::size_t>(1, m.feet.size()));
      terms = {{"height_term", height_term}, {"level_term", level}, {"stillness_term", still},
               {"feet_down_term", down}};
      fitness = (height_term + level + still + down) / 4;
    } else {
      const double speed = (at[0] - root0[0]) / T;
      const double speed_term = forwardSpeedScore(speed, settings_.reference_speed);
      terms = {{"height_term", height_term}, {"speed_term", speed_term}};
      double sum = height_term + speed_term, weights = 2.0;
      const double period = 1.0 / settings_.frequency_hz;
      feet.truncateAfter(scored->getTime());
      const bool whole_cycles = scored->getTime() >= 3 * period - 1e-9;
      if (whole_cycles) {
        const GaitReport report = touchdownGaitOf(feet, period);
        rule_problems = patternProblems(report, model_.foot_offsets, settings_.robot.feet);
        keeps_rule = rule_problems.empty() ? 1.0 : 0.0;
        if (settings_.touchdown_weight > 0) {
          const double td =
              patternTouchdownScore(report, model_.foot_offsets, TouchdownGrading::Mean);
          terms.push_back({"touchdown_term", td});
          sum += settings_.touchdown_weight * speed_term * td;
        }
      } else if (settings_.touchdown_weight > 0) {
        terms.push_back({"touchdown_term", 0.0});
      }
      weights += settings_.touchdown_weight;
      if (settings_.heading_weight > 0) {
        const double yaw = attitude.yawAbsMaxUpTo(scored->getTime());
        const double heading = std::max(0.0, 1.0 - yaw / settings_.heading_scale_deg);
        terms.push_back({"heading_term", heading});
        sum += settings_.heading_weight * speed_term * heading;
        weights += settings_.heading_weight;
      }
      // The energy term last: the gait objective is the mean of every term before it.
      const double gait_objective = sum / weights;
      if (metered) {
        const double time = scored->getTime();
        const double cot = costOfTransport(work.positiveWorkUpTo(time), work.mass(),
                                           work.gravity(), speed * time);
        const double cot_term =
            std::isfinite(cot) ? std::max(0.0, 1.0 - cot / settings_.cot_reference) : 0.0;
        terms.push_back({"cot_term", cot_term});
        outcome.metrics.push_back({"scored_cot_positive", cot});
        sum += settings_.cot_weight * cot_term;
        weights += settings_.cot_weight;
        if (settings_.energy_objectives) objectives = {gait_objective, cot_term};
      }
      fitness = sum / weights;
      outcome.metrics.push_back({"forward_speed_m_s", speed});
    }
    if (fell) {
      const double lasted = 0.5 * scored->getTime() / settings_.duration;
      fitness *= lasted;
      for (double& o : objectives) o *= lasted;  // a fall's objectives scaled as its fitness
      outcome.note = note;
    } else if (!rule_problems.empty()) {
      outcome.note = "pattern: " + rule_problems;
    }
    outcome.evaluation = {fitness, false};
    outcome.evaluation.objectives = objectives;

    const SimTK::UnitVec3 ahead = root.getBodyRotation(*scored).x();
    outcome.metrics.insert(outcome.metrics.end(), terms.begin(), terms.end());
    outcome.metrics.insert(
        outcome.metrics.end(),
        {{"root_height_m", at[1]},
         {"target_height_m", target_height},
         {"torso_pitch_deg", pitch},
         {"torso_roll_deg", roll},
         {"heading_deg", std::atan2(-ahead[2], ahead[0]) * kDegreesPerRadian},
         {"max_yaw_deg", attitude.yawAbsMaxUpTo(scored->getTime())},
         {"forward_distance_m", at[0] - root0[0]},
         {"lateral_drift_m", at[2] - root0[2]},
         {"touched_ground", touch.touched() ? 1.0 : 0.0},
         {"tilted", tilt.tilted() ? 1.0 : 0.0},
         {"past_a_limit", limits.exceeded() ? 1.0 : 0.0},
         {"limit_time_s", limits.exceededTime()},
         {"peak_effort_fraction", limits.peakEffortFraction()},
         {"simulated_s", outcome.status.end_time},
         {"integrator_steps", static_cast<double>(outcome.status.steps)}});
    if (gait) outcome.metrics.push_back({"pattern_by_touchdowns", keeps_rule});
    if (recorder) addRecordedResults(outcome, *recorder, end);
  } catch (const std::exception& e) {
    outcome = failedOutcome(failureFitness(), e.what());
  }
  return outcome;
}

std::vector<TrialOutcome> UrdfPhase::runTrials(const std::vector<double>& genes,
                                               const std::vector<TrialSpec>& trials) {
  GF_CHECK(model_.body.pushes, "urdf: a robot with a fixed root has no trials");
  setJointFunctions(model_, settings_, slots_.canonical(genes));
  Mechanism& m = *model_.body.mechanism;
  const SimTK::MobilizedBody& root = model_.body.root;
  m.system.realize(m.initialState(), SimTK::Stage::Position);
  const SimTK::Vec3 root0 = root.getBodyOriginLocation(m.initialState());
  using Limit = UrdfPhaseSettings::Limit;
  std::vector<TrialOutcome> outcomes;
  for (const TrialSpec& trial : trials) {
    TrialOutcome out;
    out.name = trial.name;
    try {
      // Bumps as far as the gait could go at 1 m/s.
      TrialConditions conditions(m, *model_.body.pushes,
                                 model_.body.contact.material.friction_dynamic, trial, root0[0],
                                 1.0 * trial.duration);
      GroundTouchMonitor touch(m, true);
      TiltMonitor tilt(root, settings_.max_tilt_deg, true);
      JointLimitMonitor limits(model_.body, settings_.joint_limits == Limit::Fall,
                               settings_.effort_limits == Limit::Fall, true);
      YawTrace yaw(root);
      const TrialStartState turned(m, trial);
      SimTK::State end;
      const SimulationStatus status =
          simulate(m, trial.duration, settings_.integrator, {&touch, &tilt, &limits, &yaw}, &end);
      if (status.failed()) {
        out.note = "the simulation failed: " + status.failure;
        out.end_time = status.end_time;
      } else {
        const Fall fall = earliestFall(touch, tilt, limits, settings_, true);
        measureTrial(out, m, root, root0, fall.state ? *fall.state : end, !fall.state, yaw,
                     1.0 / settings_.frequency_hz);
        out.note = fall.note;
      }
    } catch (const std::exception& e) {
      out.note = std::string("the trial failed: ") + e.what();
    }
    outcomes.push_back(out);
  }
  return outcomes;
}

namespace {

UrdfPhaseSettings settingsOf(const study::PhaseSpec& spec) {
  UrdfPhaseSettings settings = urdfSettingsTable().read(spec.options);
  settings.task = taskOfCost(urdfCosts(), spec);
  settings.duration = spec.duration;
  settings.integrator = integratorOf(spec);
  GF_CHECK(spec.robot, "phase '" << spec.name << "' of model 'urdf' has no robot");
  settings.robot = *spec.robot;
  settings.trials = spec.trials;
  return settings;
}

// The phase's genes in canonical order: its gene-owning joints' (phase/urdf/robot.h), the
// robot built to find them.
std::vector<std::string> canonicalGenes(const UrdfPhaseSettings& settings) {
  const UrdfRobotModel model =
      buildUrdfRobotModel(settings.robot, patternOf(settings), settings.mirrored);
  return urdfGeneNames(settings.task, model);
}

// The robots of two phases are one: the same file's text used the same way.
bool sameRobot(const study::RobotUse& a, const study::RobotUse& b) {
  return a.text == b.text && a.feet == b.feet && a.driven == b.driven &&
         a.posture == b.posture && a.fixed_root == b.fixed_root;
}

}  // namespace

PhaseDescriptor urdfDescriptor() {
  PhaseDescriptor d;
  d.info.name = "urdf";
  for (const auto& [cost, task] : urdfCosts()) d.info.costs.push_back({cost, {}, {}});
  d.info.options = urdfSettingsTable().schema();
  d.info.handover = true;
  d.info.trials = true;
  d.info.starts_from = {"urdf"};
  d.info.genes_problem = [](const study::PhaseSpec& spec) -> std::optional<std::string> {
    if (!spec.trials.empty() && spec.robot && spec.robot->fixed_root)
      return std::string("a robot with a fixed root takes no [[phase.trial]] (nothing to push "
                         "or tilt)");
    return std::nullopt;
  };
  // The genes are the robot's joints'; the robot is built here, so that a file or a name it
  // cannot build is refused before anything runs.
  d.info.robot_genes = [](const study::PhaseSpec& spec) {
    const UrdfPhaseSettings settings = settingsOf(spec);
    return study::CostInfo{spec.cost, canonicalGenes(settings), {}};
  };
  d.info.continues_problem = [](const study::PhaseSpec& spec,
                                const study::PhaseSpec& earlier) -> std::optional<std::string> {
    if (!earlier.robot)
      return fmt::format("phase '{}' records no URDF robot: a URDF phase continues on its own "
                         "robot",
                         earlier.name);
    if (!spec.robot || !sameRobot(*spec.robot, *earlier.robot))
      return fmt::format("phase '{}' ran on another robot, or drove it otherwise ([phase.robot] "
                         "differs): a hand-over continues on its own robot",
                         earlier.name);
    // The earlier phase is re-simulated on this phase's robot, its genes mapped as this one's.
    if (settingsOf(spec).mirrored != settingsOf(earlier).mirrored)
      return fmt::format("phase '{}' has another symmetry: a hand-over continues with its own",
                         earlier.name);
    return std::nullopt;
  };
  d.phases = [starts_from = d.info.starts_from](const study::PhaseSpec& spec,
                                                const std::vector<HandoverStep>& handover) {
    const UrdfPhaseSettings settings = settingsOf(spec);
    const std::vector<UrdfPrelude> prelude = preludeSteps<UrdfPhaseSettings>(
        spec, handover, starts_from, settingsOf, canonicalGenes);
    for (std::size_t i = 0; i < prelude.size(); ++i)
      GF_CHECK(sameRobot(prelude[i].settings.robot, settings.robot) &&
                   prelude[i].settings.mirrored == settings.mirrored,
               "phase '" << spec.name << "' starts from a hand-over whose step " << i + 1
                         << " ran on another robot or symmetry: a hand-over continues on its "
                            "own");
    const std::vector<std::string> genes = geneNamesOf(spec);
    return PhaseFactory([=]() -> std::unique_ptr<Phase> {
      return std::make_unique<UrdfPhase>(settings, genes, prelude);
    });
  };
  return d;
}

}  // namespace gaitforge
