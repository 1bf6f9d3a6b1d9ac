#pragma once
// The closed-loop trot (issue 24; doc/models.md "Closed-loop trot"): a central pattern
// generator of one clock per limb, fed back from the feet's loads and the torso's heading and
// roll. The open-loop trot drives every joint with a function of time f(t); here each limb's
// joints run the same functions of their limb's clock instead, f(tau_i), and the yaw and roll
// joints add a correction of the torso's heading and roll.
//
// Limb clock i of n (seconds, a state; 0 where every run starts):
//   dtau_i/dt = 1 + tanh(x_i / omega),
//   x_i = contact * L_i * cos(omega tau_i + o_i - contact_phase)
//         + coupling / (n - 1) * sum_{j != i} sin(omega (tau_j - tau_i)),
// L_i the foot's normal force over its share of the weight (a quarter on four legs), o_i the
// limb's place in the gait pattern (control/gait_pattern.h; in the trot 0 for front right and
// hind left, pi for the other pair). The load term is the "local load
// feedback" of Owaki et al. (2013, Sci. Rep. 3:3644) on a clock: a foot loaded where its
// cycle says it should be lifting holds its clock back, one loaded early (a touchdown before
// its time) pushes it on, which is a phase reset made continuous. The coupling term pulls the
// clocks together (the pattern kept by the oscillators, Kuramoto-style). tanh
// bounds the rate to (0, 2): a clock never runs backwards, nor more than twice real time.
// With every gain 0 the clocks are time itself and the gait is the open-loop one.
//
// Heading and roll: every yaw joint adds side * heading * S(-h), every roll joint
// side * roll * S(-r), h and r the heading and roll errors below (sin yaw and sin roll, times
// cos pitch), with S(e) = E tanh(e / E), E = 0.5 (a bounded correction), side
// of opposite signs left and right: the same correction in the ground's sense on both sides,
// as the joint frames mirror left and right (phase/quadruped/rig.h, which picks the signs that
// make positive gains corrective).
//
// Everything is a smooth function of the state, so the integrator's error control sees it
// all; the joints' speeds stay continuous and their derivatives exact (sim/prescribed_speed.h).
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include <Simbody.h>

#include "gaitforge/functions/joint_function.h"
#include "gaitforge/sim/ground_contact.h"
#include "gaitforge/sim/prescribed_speed.h"

namespace gaitforge {

struct TrotCpgGains {
  double omega = 0.0;          // rad/s, the trot's 2 pi f
  double contact = 0.0;        // rad/s per unit load
  double contact_phase = 0.0;  // rad
  double coupling = 0.0;       // rad/s
  double heading = 0.0;        // rad/s per rad of heading
  double roll = 0.0;           // rad/s per rad of roll
};

// Limbs in the body's leg order (model/legged_body.h).
class LimbClocks {
 public:
  // Adds the clocks to `forces` (which owns them); before the topology is realized.
  // `spheres`: each limb's foot among `ground`'s spheres; `offsets`: o_i above (rad), one per
  // limb; `weight_share`: N, the weight each foot carries when all stand alike.
  LimbClocks(SimTK::GeneralForceSubsystem& forces, const GroundContact& ground,
             std::vector<std::size_t> spheres, std::vector<double> offsets, double weight_share);

  void setGains(const TrotCpgGains& gains);
  // The o_i, when they are known only once the body is built (a URDF robot's, from where its
  // feet stand: phase/urdf/robot.h).
  void setOffsets(std::vector<double> offsets);
  const TrotCpgGains& gains() const;
  int limbs() const;
  double clock(const SimTK::State& s, int limb) const;  // s
  double rate(const SimTK::State& s, int limb) const;   // dtau/dt; Stage::Velocity
  void reset(SimTK::State& s) const;                    // every clock to 0
  void setClock(SimTK::State& s, int limb, double tau) const;

  class Impl;

 private:
  Impl* impl_;  // owned by the force subsystem
};

// The torso's heading (yaw of its x axis, positive from x towards -z, as sim/mechanism.h
// AttitudeBody), rad. Stage::Position.
double torsoYaw(const SimTK::MobilizedBody& torso, const SimTK::State& s);

// What the corrections feed back, smooth in every attitude (an angle from atan2 jumps at
// +-pi, and roll is undefined with the torso upright on its end, both where a fallen
// quadruped's replay goes): the heading error sin(yaw) cos(pitch), the sideways component of
// the torso's x axis, and the roll error sin(roll) cos(pitch), the height component of its z
// axis, negated; each the angle itself to second order near level. Stage::Position; with
// `rates`, their exact rates too (Stage::Velocity).
struct TorsoErrors {
  double heading = 0.0, heading_rate = 0.0, roll = 0.0, roll_rate = 0.0;
};
TorsoErrors torsoErrors(const SimTK::MobilizedBody& torso, const SimTK::State& s, bool rates);

// One joint mobility driven by the controller: `shape` (the open-loop function, or null for
// none) of limb `limb`'s clock, plus the heading or roll correction.
enum class CpgFeedback { None, Heading, Roll };
std::unique_ptr<StateSpeed> cpgJointSpeed(const LimbClocks& clocks, int limb,
                                          std::unique_ptr<JointFunction> shape,
                                          CpgFeedback feedback, double side,
                                          const SimTK::MobilizedBody& torso);

}  // namespace gaitforge
