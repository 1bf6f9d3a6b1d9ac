#pragma once
// A URDF robot (model/urdf_robot.h) built as a Simbody MobilizedBody tree (issue 41):
// - every link that moves is a body; a link on a `fixed` joint merges into its parent (mass
//   properties combined), its frame kept so that a foot or a shape on it can still be named;
// - `revolute` and `continuous` joints are pins, `prismatic` joints sliders, about or along the
//   joint's axis in the child's frame, whatever its direction;
// - the root link floats (a free mobilizer) unless fixed_root welds it to the ground.
//
// Frames: URDF is z-up (x forward, y left); the program is y-up (x forward, z right). The one
// conversion is the root link's frame in the root body's, a rotation of -90 degrees about x
// (URDF z -> y, URDF y -> -z): the root body has the program's axes (x forward, y up, as a
// torso's attitude reads), and every link frame, origin and axis below it stays as the file
// gives it. A floating root is also the mechanism's attitude body (its yaw, pitch and roll
// recorded under the root link's name).
//
// The feet are the links `feet` names, each on its sphere collision, touching the ground with
// `material`. Every other collision shape (box, cylinder, sphere) is a Shape the ground-touch
// monitor watches: its touching the ground is a fall, as a torso's is.
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Simbody.h>

#include "gaitforge/model/urdf_robot.h"
#include "gaitforge/sim/body_pushes.h"
#include "gaitforge/sim/contact_spec.h"
#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

// The rotation from URDF's z-up frame to the program's y-up one (see the top).
const SimTK::Rotation& urdfToProgram();

struct UrdfBody;

struct UrdfBodyOptions {
  std::vector<std::string> feet;      // links, each with a sphere collision
  // Joints driven by a prescribed speed (sim/prescribed_speed.h); the others are passive.
  std::vector<std::string> driven;
  bool fixed_root = false;            // weld the root to the ground instead of floating it
  // The root's origin above the ground at the start, m; with feet and a floating root, NaN
  // (the default) puts the lowest foot on the ground instead.
  double root_height = std::numeric_limits<double>::quiet_NaN();
  double root_pitch = 0.0;            // rad, the floating root's nose up at the start (about z)
  std::map<std::string, double> posture;  // joint -> its coordinate at the start (rad or m)
  ContactSpec contact;                // the feet's ground contact
  // Called with the body built, before its mechanism is finalized: to add to it (a legged
  // body's limb clocks, model/legged_body_urdf.h).
  std::function<void(UrdfBody&)> before_finalize;
};

struct UrdfBody {
  std::unique_ptr<Mechanism> mechanism;
  SimTK::MobilizedBody root;
  // Where each link is: the body it belongs to and its frame in that body's (identity unless
  // it was merged through fixed joints).
  struct LinkFrame {
    SimTK::MobilizedBody body;
    SimTK::Transform X_BL;
  };
  std::map<std::string, LinkFrame> links;
  // Every moving joint, in the file's order: what the file says of it, and its mobilizer
  // (one coordinate).
  struct Joint {
    UrdfJoint urdf;
    SimTK::MobilizedBody mobod;
  };
  std::vector<Joint> joints;
  double total_mass = 0.0;            // kg
  std::optional<BodyPushes> pushes;   // on a floating root, for a trial's pushes (none set)
  ContactSpec contact;                // the feet's, as built

  const Joint& joint(const std::string& name) const;
};

// Throws InputError (file, the link or joint, its line) for what `options` names that the
// robot lacks (a missing joint or foot link, a foot without a sphere) or for a fixed root
// that is the only moving body, and gaitforge::Error for what Simbody refuses.
UrdfBody buildUrdfBody(const UrdfRobot& robot, const UrdfBodyOptions& options);

}  // namespace gaitforge
