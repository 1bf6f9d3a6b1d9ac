#pragma once
// A legged body as the quadruped phases run it: a body described as data (model/legged_body.h)
// whose legs are left-right pairs, with legs in the groups "front" and "hind", four of them in
// the order front left, front right, hind left, hind right (by default thesisQuadrupedBody(),
// the thesis's quadruped of chapter 6, Figs. 6.3, 6.9:
// a torso and four limbs of the forelimb design, each with a roll-pitch-yaw scapula-body
// joint, shoulder and elbow pitch joints and the passive suspension: 20 active joints; the
// front pair in the forelimb's folded rest posture, the hind pair in the dog-like one of eq.
// 6.1-6.3). The support cart is gone: the torso is a free body.
//
// The thesis gives no torso: ours is a box joining the four scapula-body joints, as long as
// the distance between the front and hind joints, as wide as the cart's girdle, weighing as
// much as the cart model's torso and girdle did for each pair of limbs (doc/models.md).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/control/trot_cpg.h"
#include "gaitforge/model/legged_body.h"

namespace gaitforge {

struct QuadrupedSpec {
  LeggedBodySpec body = thesisQuadrupedBody();
  // The closed-loop trot's limb clocks (control/trot_cpg.h): four more states, built only for
  // the phases that use them.
  bool limb_clocks = false;
  // The gait pattern the legs keep (control/gait_pattern.h): the trot's diagonal pairs.
  std::string pattern = "alternating";

  // Throws gaitforge::Error naming the first invalid field, or what the quadruped's phases
  // need of the body and it lacks (see the top).
  void validate() const;
  // What validate() refuses beyond the body's own checks: the leg it concerns ("" = the body
  // as a whole) and why; nothing when the phases can run the body.
  std::optional<std::pair<std::string, std::string>> problem() const;
  double totalMass() const { return body.totalMass(); }
  // The limb design of every leg (the quadruped's legs share one; validate() checks it).
  const ForelimbSpec& limb() const { return body.legs.front().limb; }
  // Each leg's offset in the pattern, as a fraction of the cycle.
  std::vector<double> patternOffsets() const;
};

struct Quadruped : LeggedBody {
  std::optional<LimbClocks> clocks;  // when QuadrupedSpec::limb_clocks

  // Four legs only (QuadrupedSpec::validate orders them).
  const Forelimb& frontLeft() const { return legs[0]; }
  const Forelimb& frontRight() const { return legs[1]; }
  const Forelimb& hindLeft() const { return legs[2]; }
  const Forelimb& hindRight() const { return legs[3]; }
  // Height of the torso above the ground: the mean of the front and hind pairs' mean A
  // heights. Stage::Position, as the rest below.
  double standingHeight(const SimTK::State& s) const;
  double frontHeight(const SimTK::State& s) const { return groupHeight(s, "front"); }
  double hindHeight(const SimTK::State& s) const { return groupHeight(s, "hind"); }
};

// Builds the model at rest (buildLeggedBody), with the limb clocks when asked.
Quadruped buildQuadruped(const QuadrupedSpec& spec);

}  // namespace gaitforge
