#pragma once
// The thesis's quadruped (chapter 6, Figs. 6.3, 6.9): a torso and four limbs of the forelimb
// design, each with a roll-pitch-yaw scapula-body joint, shoulder and elbow pitch joints and
// the passive suspension: 20 active joints. Left and right limbs are mirror images; front and
// hind limbs are the same limb in two rest postures, the forelimbs' folded one and the hind
// limbs' dog-like one of eq. 6.1-6.3 (model/hind_rest_posture.h). The support cart is gone:
// the torso is a free body.
//
// The thesis gives no torso: ours is a box joining the four scapula-body joints, as long as
// the distance between the front and hind joints, as wide as the cart's girdle, weighing as
// much as the cart model's torso and girdle did for each pair of limbs (doc/models.md).
#include <array>
#include <memory>
#include <optional>

#include "gaitforge/control/trot_cpg.h"

#include "gaitforge/model/forelimb.h"
#include "gaitforge/model/hind_rest_posture.h"
#include "gaitforge/sim/body_pushes.h"

namespace gaitforge {

struct QuadrupedSpec {
  ForelimbSpec limb;                // all four limbs; their scapula joint is always roll-pitch-yaw
  HindRestPostureSpec hind;         // theta_a, theta_b of eq. 6.1-6.2
  double torso_length = 0.3;        // m, between the front and hind scapula-body joints
  double torso_width = 0.1;         // m, between left and right scapula-body joints
  double torso_height = 0.02;       // m
  double torso_mass = 0.2;          // kg: with four 0.95 kg limbs the quadruped weighs 4 kg
  double hip_height = 0.0;          // m, O above the ground at rest; 0 = the forelimbs' A
  // The closed-loop trot's limb clocks (control/trot_cpg.h): four more states, built only for
  // the phases that use them.
  bool limb_clocks = false;

  // Throws gaitforge::Error naming the first invalid field.
  void validate() const;
  double hipHeight() const;
  double totalMass() const;         // torso and four limbs
  HindRestPosture hindPosture() const;
};

struct Quadruped {
  std::unique_ptr<Mechanism> mechanism;
  SimTK::MobilizedBody torso;       // free body; origin at the torso's centre
  Forelimb front_left, front_right, hind_left, hind_right;
  std::optional<BodyPushes> pushes;  // on the torso; none unless a trial sets them
  std::optional<LimbClocks> clocks;  // when QuadrupedSpec::limb_clocks

  // Front left, front right, hind left, hind right.
  std::array<const Forelimb*, 4> limbs() const {
    return {&front_left, &front_right, &hind_left, &hind_right};
  }
  // Height of the torso above the ground: the mean of the four scapula-body joints' heights.
  // Stage::Position, as the rest below.
  double standingHeight(const SimTK::State& s) const;
  double frontHeight(const SimTK::State& s) const;   // mean of the front A heights
  double hindHeight(const SimTK::State& s) const;    // mean of the hind A heights
  SimTK::Vec3 massCenter(const SimTK::State& s) const;
};

// Builds the model at rest: torso level, every limb in its rest posture with its foot's lowest
// point on the ground and its spring at rest length.
Quadruped buildQuadruped(const QuadrupedSpec& spec);

}  // namespace gaitforge
