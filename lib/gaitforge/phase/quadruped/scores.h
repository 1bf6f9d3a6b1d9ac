#pragma once
// The quadruped's fitness, one function per task, each from the state a run is scored at
// (its end, or the instant it fell) and with its terms named for best.json:
// - Stand (section 6.2.2): the mean of five terms, the four of section 3.3 over the four limbs
//   (cost/standing.h) and front and hind at the same height (1 at zero difference, 0 at
//   kLevelHeightScale).
// - Trot (section 6.2.3): the mean of standing height (each of the four scapula-body joints
//   scored against the target on its own, the scores averaged: the mean height would let a
//   torso pitched nose down, front low and hind high, score as level; doc/models.md) and
//   forward speed against reference_speed; beside them, each with its weight, the diagonal
//   pairs' contact pattern over the last whole period (pattern_weight), the trot rule on
//   touchdowns graded over the whole cycles after the first (touchdown_weight), the largest
//   torso yaw (heading_weight), the feet's slip per stance against the stride
//   (slip_weight), these four optionally gated by the speed term (gait_terms),
//   the cost of transport (cot_weight), and the speed of the backward replay
//   (backward_weight).
// A fall is scaled by the caller (phase.h).
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/phase/quadruped/rig.h"
#include "gaitforge/phase/quadruped/watchers.h"
#include "gaitforge/sim/work_meter.h"

namespace gaitforge {

constexpr double kLevelHeightScale = 0.05;  // m, front minus hind height scoring 0 (~10 deg)

struct TermScore {
  double fitness = 0.0;
  std::vector<std::pair<std::string, double>> terms;  // <name>_term -> value
  // With settings.objectives (settings.h): gait_and_energy, the gait (the weighted mean of
  // every term but the energy one) and the energy term; speed_and_power, the forward speed and
  // the power term, and the trot rule's violation (a fall's share is added by the phase);
  // else empty and 0.
  std::vector<double> objectives;
  double constraint_violation = 0.0;
  double cot = 0.0;  // the positive-work cost of transport to the scored instant, when metered
  double power = 0.0;  // W, the motors' mean positive power to the scored instant, when metered
  // The trot rule on touchdowns over the whole cycles after the first, with
  // energy objectives and the feet watched (else -1): 1 a trot, 0 not, or a run shorter than
  // three cycles (a fall).
  double trot_by_touchdowns = -1.0;
};

// Stage::Velocity.
TermScore standingScore(const Quadruped& model, const ForelimbSpec& limb,
                        const SimTK::State& scored);

// What a trot's run watched for its optional terms: the foot contacts and positions when
// pattern_weight, touchdown_weight or slip_weight > 0, the attitude when heading_weight > 0,
// the motors' work when cot_weight > 0 or with energy objectives (else null).
struct TrotWatch {
  FootContactTrace* feet = nullptr;
  const AttitudeRange* attitude = nullptr;
  const WorkMeter* work = nullptr;  // when cot_weight > 0 or with energy objectives
};
// `speed`: the torso's mean forward speed to `scored`; `fell`: a fallen run skips the backward
// replay (0). Simulates the backward replay on `rig` when backward_weight > 0.
TermScore trotScore(QuadrupedRig& rig, const QuadrupedPhaseSettings& settings,
                    const std::vector<double>& genes, const SimTK::State& scored, double speed,
                    bool fell, const TrotWatch& watch);

}  // namespace gaitforge
