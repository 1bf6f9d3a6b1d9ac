#include "gaitforge/phase/quadruped/scores.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "gaitforge/cost/standing.h"
#include "gaitforge/cost/target_score.h"
#include "gaitforge/cost/walking.h"
#include "gaitforge/report/touchdown_gait.h"

namespace gaitforge {

namespace {

// The backward term: the same genes in settings.backward_reading, simulated from the same
// start and scored as the forward speed is (or as a requirement), a fall scaled as a fall.
// Leaves the rig's joints with the forward functions again.
double backwardTerm(QuadrupedRig& rig, const QuadrupedPhaseSettings& settings,
                    const std::vector<double>& genes) {
  const WatchedRun run = rig.runWatched(settings, genes, settings.backward_reading, true);
  if (run.status.failed()) return 0.0;
  const SimTK::State& scored = run.scored();
  const double backward_speed = -rig.speedFromStart(scored);
  const double term =
      settings.backward_required_speed > 0
          ? requiredSpeedScore(backward_speed, settings.backward_required_speed)
          : forwardSpeedScore(backward_speed, settings.reference_speed);
  return run.fall ? term * 0.5 * scored.getTime() / settings.duration : term;
}

}  // namespace

TermScore standingScore(const Quadruped& model, const ForelimbSpec& limb,
                        const SimTK::State& scored) {
  std::vector<const Forelimb*> legs;
  for (const Forelimb& leg : model.legs) legs.push_back(&leg);
  const StandingTerms terms = standingTerms(scored, legs, limb, model.massCenter(scored));
  const double level =
      targetScore(model.frontHeight(scored) - model.hindHeight(scored), 0.0, kLevelHeightScale);
  TermScore score;
  score.fitness = (4 * terms.fitness() + level) / 5;
  score.terms = {{"scapula_stretch_term", terms.scapula_stretch},
                 {"humerus_stretch_term", terms.humerus_stretch},
                 {"stillness_term", terms.stillness},
                 {"balance_term", terms.balance},
                 {"level_term", level}};
  return score;
}

namespace {

// How much of the gait pattern the feet's contacts hold (report/gait_metrics.h): the trot's
// own measure on a quadruped's trot, the pattern's for any other.
double contactPatternScore(const FootContactTrace& feet, const QuadrupedPhaseSettings& settings,
                           double period, double start) {
  if (isQuadrupedTrot(settings))
    return trotPatternScore(feet.times, feet.quadrupedContacts(), period, start);
  return patternScore(feet.times, feet.contact, settings.model.patternOffsets(), period, start);
}

// The gait's rule by touchdowns, kept (1) or not (0), and graded: the trot rule on a
// quadruped's trot, the pattern's rule (report/touchdown_gait.h) on any other.
bool keepsItsRule(const GaitReport& gait, const QuadrupedPhaseSettings& settings) {
  if (isQuadrupedTrot(settings)) return touchdownTrotProblems(gait).empty();
  std::vector<std::string> names(gait.feet.size());
  return patternProblems(gait, settings.model.patternOffsets(), names).empty();
}
double gradedRule(const GaitReport& gait, const QuadrupedPhaseSettings& settings,
                  TouchdownGrading grading) {
  if (isQuadrupedTrot(settings)) return touchdownTrotScore(gait, grading);
  return patternTouchdownScore(gait, settings.model.patternOffsets(), grading);
}

}  // namespace

TermScore trotScore(QuadrupedRig& rig, const QuadrupedPhaseSettings& settings,
                    const std::vector<double>& genes, const SimTK::State& scored, double speed,
                    bool fell, const TrotWatch& watch) {
  double height_term = 0.0;
  const std::vector<Forelimb>& legs = rig.model().legs;
  for (const Forelimb& leg : legs)
    height_term += standingHeightScore(leg.jointA(scored)[1], settings.standing_height) /
                   static_cast<double>(legs.size());
  const double speed_term = forwardSpeedScore(speed, settings.reference_speed);
  TermScore score;
  score.terms = {{"height_term", height_term}, {"speed_term", speed_term}};
  // The optional terms beside the thesis's two, a weighted mean.
  double sum = height_term + speed_term, weights = 2.0;
  const double period = 1.0 / settings.frequency_hz;
  // The gait terms' factor (settings.h gait_terms_gated); the terms are reported ungated.
  const double gate = settings.gait_terms_gated ? speed_term : 1.0;
  FootContactTrace* feet = watch.feet;
  if (feet != nullptr) feet->truncateAfter(scored.getTime());  // a recorded run went on past a fall
  if (settings.pattern_weight > 0) {
    // Over the last whole period before the scored instant; none fits in a run that fell
    // within its first period, which scores 0.
    const double pattern = scored.getTime() > period + 1e-6
                               ? contactPatternScore(*feet, settings, period,
                                                     scored.getTime() - period - 1e-9)
                               : 0.0;
    score.terms.push_back({"pattern_term", pattern});
    sum += settings.pattern_weight * gate * pattern;
    weights += settings.pattern_weight;
  }
  // The gait by touchdowns, for the touchdown term and for a front's trot rule only: whole
  // cycles after the first (the start's transient); a run without two scores 0.
  const bool whole_cycles = feet != nullptr && scored.getTime() >= 3 * period - 1e-9;
  std::optional<GaitReport> by_touchdowns;
  if (whole_cycles &&
      (settings.touchdown_weight > 0 || settings.slip_weight > 0 || settings.energyObjectives()))
    by_touchdowns = touchdownGaitOf(*feet, period);
  if (feet != nullptr && settings.energyObjectives())  // a run too short to tell is no trot
    score.trot_by_touchdowns = by_touchdowns && keepsItsRule(*by_touchdowns, settings) ? 1.0 : 0.0;
  if (settings.touchdown_weight > 0) {
    const double touchdown =
        whole_cycles ? gradedRule(*by_touchdowns, settings, settings.touchdown_grading) : 0.0;
    score.terms.push_back({"touchdown_term", touchdown});
    sum += settings.touchdown_weight * gate * touchdown;
    weights += settings.touchdown_weight;
  }
  if (settings.slip_weight > 0) {
    const double slip = whole_cycles ? stanceSlipScore(*by_touchdowns, speed * period) : 0.0;
    score.terms.push_back({"slip_term", slip});
    sum += settings.slip_weight * gate * slip;
    weights += settings.slip_weight;
  }
  if (settings.heading_weight > 0) {
    const double yaw = watch.attitude->yawAbsMaxUpTo(scored.getTime());
    const double heading = std::max(0.0, 1.0 - yaw / settings.heading_scale_deg);
    score.terms.push_back({"heading_term", heading});
    sum += settings.heading_weight * gate * heading;
    weights += settings.heading_weight;
  }
  if (settings.backward_weight > 0) {
    // The same genes run backward should walk backward; a run that fell forward already
    // scores as a fall and skips it.
    const double backward = fell ? 0.0 : backwardTerm(rig, settings, genes);
    score.terms.push_back({"backward_term", backward});
    sum += settings.backward_weight * backward;
    weights += settings.backward_weight;
  }
  // The energy term last: the gait objective is the mean of every term before it.
  const double gait = sum / weights;
  if (settings.cot_weight > 0 || settings.energyObjectives()) {
    const double time = scored.getTime();
    const double work = watch.work->positiveWorkUpTo(time);
    score.cot = costOfTransport(work, watch.work->mass(), watch.work->gravity(), speed * time);
    score.power = time > 0 ? work / time : 0.0;
    const double cot_term =
        std::isfinite(score.cot) ? std::max(0.0, 1.0 - score.cot / settings.cot_reference) : 0.0;
    score.terms.push_back({"cot_term", cot_term});
    sum += settings.cot_weight * cot_term;
    weights += settings.cot_weight;
    using Objectives = QuadrupedPhaseSettings::Objectives;
    if (settings.objectives == Objectives::GaitAndEnergy) score.objectives = {gait, cot_term};
    if (settings.objectives == Objectives::SpeedAndPower) {
      score.objectives = {std::max(0.0, speed),
                          std::max(0.0, 1.0 - score.power / settings.power_reference)};
      // The rule by its worst part: 1 exactly when every part holds. A run with parts at the
      // rule's edge that the exact rule still refuses keeps a violation, however small.
      const double graded =
          by_touchdowns ? gradedRule(*by_touchdowns, settings, TouchdownGrading::Worst) : 0.0;
      score.constraint_violation = 1.0 - graded;
      if (score.trot_by_touchdowns < 1.0 && score.constraint_violation <= 0.0)
        score.constraint_violation = 1e-9;
    }
  }
  score.fitness = sum / weights;
  return score;
}

}  // namespace gaitforge
