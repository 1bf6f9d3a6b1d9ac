#pragma once
// A body described as data (doc/bodies.md): a box torso, a free body, with any number of legs
// of the thesis's limb design (model/forelimb.h), each mounted on one side of the torso at a
// point along its length, resting in the forelimb's folded posture or the hind limb's of eq.
// 6.1-6.3, and in a group ("front", "middle", "hind") that design genes and gait patterns
// take together. The thesis quadruped is one such body (thesisQuadrupedBody(), and the body
// file studies/bodies/thesis_quadruped.toml that holds the same values).
//
// Where the thesis leaves the layout open:
// - every scapula-body joint A sits on the torso's side, at half its width from the midline
//   (the thesis's girdle joins the left and right joints) and at its centre height;
// - `position` places A along the torso, -1 at its back end to +1 at its front end, so that a
//   torso length gene moves the legs with it;
// - the torso rests at the legs' rest heights: its height and pitch are the least-squares line
//   through each A's rest height against its place along the torso (exact for legs at two
//   places, as the quadruped's; otherwise some feet start a little off the ground and settle).
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/control/gait_pattern.h"
#include "gaitforge/model/forelimb.h"
#include "gaitforge/model/hind_rest_posture.h"
#include "gaitforge/sim/body_pushes.h"

namespace gaitforge {

enum class LegPosture { Fore, Hind };

struct LegSpec {
  std::string name;                 // its joints are "<name>_scapula", ...; its foot "<name>_foot"
  std::string group = "front";      // legs a design gene or a gait pattern takes together
  int side = 1;                     // +1 right (+Z), -1 left
  double position = 1.0;            // along the torso: -1 its back end, +1 its front end
  ForelimbSpec limb;
  LegPosture posture = LegPosture::Fore;
  HindRestPostureSpec hind;         // theta_a, theta_b with posture Hind
};

struct LeggedBodySpec {
  double torso_length = 0.3;        // m, along X
  double torso_width = 0.1;         // m, along Z: the left and right joints' distance
  double torso_height = 0.02;       // m
  double torso_mass = 0.2;          // kg
  // m, every A's height above the ground at rest; 0 = the rest height of the first leg in
  // the fore posture (the hind posture is then solved to reach the ground from there).
  double hip_height = 0.0;
  // How a design gene on a length moves the masses (phase/body_description.h withDesign):
  // false, every mass stays as written; true, constant density, a link's (or the torso's)
  // mass in proportion to its length, as written at the middle of the length's range.
  bool masses_follow_lengths = false;
  std::vector<LegSpec> legs;
  // A URDF of this body (export-urdf's, or one edited from it; doc/bodies.md "From a URDF"):
  // the mechanism is built from it instead of from the values above, each leg found by the
  // names export-urdf gives its links and joints; the values above still give the legs'
  // groups, sides and rest postures, the torso's start and what the costs read. Empty = none.
  std::string urdf_file;            // for messages
  std::string urdf_text;

  // Throws gaitforge::Error naming the first invalid field, or the leg whose rest posture
  // cannot reach the ground from the hip height.
  void validate() const;
  double hipHeight() const;
  double totalMass() const;         // torso and legs
  // The leg's rest posture: the fore fold of its limb, or eq. 6.1-6.3 from the hip height.
  LimbRestPosture restPosture(const LegSpec& leg) const;
  // The legs' groups in the order they first appear.
  std::vector<std::string> groups() const;
  // Each leg's row (0 = the front-most place along the torso) and side, for its gait pattern
  // (control/gait_pattern.h).
  std::vector<LegPlace> legPlaces() const;
};

// Where the torso rests: the height of its centre and its pitch (nose up), from the least-
// squares line through each A's rest height against its place along the torso (see the top).
struct TorsoRest {
  double height = 0.0;              // m
  double pitch = 0.0;               // rad, about z
};
TorsoRest torsoRest(const LeggedBodySpec& spec);

// The thesis's quadruped (chapter 6): four legs of the forelimb design with a roll-pitch-yaw
// scapula joint, front left, front right, hind left, hind right, the front pair at the torso's
// front end in the fore posture and the hind pair at its back end in eq. 6.1-6.3's.
LeggedBodySpec thesisQuadrupedBody();

struct LeggedBody {
  LeggedBodySpec spec;              // what it was built from
  std::unique_ptr<Mechanism> mechanism;
  SimTK::MobilizedBody torso;       // free body; origin at the torso's centre
  std::vector<Forelimb> legs;       // in the spec's order
  std::optional<BodyPushes> pushes;     // on the torso; none unless a trial sets them

  // The mean height of the A joints of `group`'s legs (Stage::Position).
  double groupHeight(const SimTK::State& s, const std::string& group) const;
  SimTK::Vec3 massCenter(const SimTK::State& s) const;
};

// Builds the body at rest, every leg in its rest posture with its foot's lowest point on the
// ground and its spring at rest length (the torso as the top says), from the spec's values or
// its URDF (model/legged_body_urdf.h). `before_finalize` may add to the mechanism (the limb
// clocks) before its system is finalized; the body's handles are set by then, and the
// mechanism is the one passed (body.mechanism may not own it yet).
using BeforeFinalize = std::function<void(LeggedBody& body, Mechanism& mechanism)>;
LeggedBody buildLeggedBody(const LeggedBodySpec& spec, const BeforeFinalize& before_finalize = {});

}  // namespace gaitforge
