#pragma once
// A robot described in URDF (issue 41), read through urdfdom (Debian's liburdfdom-dev) and
// checked before anything is built: the links' inertials, the joints' types, origins, axes and
// limits, the collision shapes. URDF is z-up; these values stay in URDF's frames, and
// model/urdf_body.h turns them into the program's y-up frame once, at the root.
//
// A file that is not a robot this program can build is an InputError naming the file, the
// element (`link 'thigh'`, `joint 'knee'`) and, where the XML gives it, its line: not XML,
// two elements of one name, a joint naming a missing link, a link with two parents, no single
// root, a moving link without mass, a mass or inertia that is not positive, a joint type
// other than revolute, continuous, prismatic or fixed. Meshes are visual only and ignored.
#include <optional>
#include <string>
#include <vector>

namespace gaitforge {

// An origin: its position xyz and its rotation, as urdfdom gives the file's rpy (roll about
// x, then pitch about y, then yaw about z, fixed axes): a unit quaternion w, x, y, z.
struct UrdfPose {
  double xyz[3] = {0, 0, 0};
  double quaternion[4] = {1, 0, 0, 0};
};

// A collision shape on a link: a sphere, a box (full sizes) or a cylinder along its z.
struct UrdfCollision {
  enum class Kind { Sphere, Box, Cylinder };
  Kind kind = Kind::Sphere;
  UrdfPose origin;
  double radius = 0.0;             // sphere, cylinder
  double size[3] = {0, 0, 0};      // box
  double length = 0.0;             // cylinder
};

struct UrdfLink {
  std::string name;
  int line = 0;                    // of its <link> element
  bool has_inertial = false;
  double mass = 0.0;               // kg
  UrdfPose inertial_origin;        // the centre of mass and the inertia's axes
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;  // about the centre of mass
  std::vector<UrdfCollision> collisions;
};

// A spring on a prismatic joint, which URDF itself cannot state: this program's own element
// <gaitforge_spring> inside the <joint> (other readers ignore it), written by export-urdf for a
// suspension (model/urdf_export.h):
//   <gaitforge_spring stiffness="5000" reference="0" rest_length="0.02"
//                     stop_stiffness="500000" stop_dissipation="1"/>
// A force -stiffness (q - reference), N/m; the joint's limits are bump stops of
// stop_stiffness (N/m) and Hunt-Crossley dissipation (s/m); rest_length, m, is the spring's
// length at q = 0 (what the recorder reports as its length). The joint is passive: a study
// cannot drive it. Its <dynamics damping> is the damper beside the spring.
struct UrdfSpring {
  double stiffness = 0.0;
  double reference = 0.0;
  double rest_length = 0.0;
  double stop_stiffness = 0.0;
  double stop_dissipation = 0.0;
};

struct UrdfJoint {
  enum class Kind { Revolute, Continuous, Prismatic, Fixed };
  std::string name;
  int line = 0;
  Kind kind = Kind::Fixed;
  std::string parent, child;
  UrdfPose origin;                 // the child's frame in the parent's at q = 0
  double axis[3] = {1, 0, 0};      // unit, in the child's (joint's) frame
  // <limit>: revolute and prismatic have all four; continuous may give effort and velocity
  // (0 = not given).
  bool has_position_limits = false;
  double lower = 0, upper = 0;     // rad or m
  double effort = 0;               // N·m or N
  double velocity = 0;             // rad/s or m/s
  // <dynamics damping>, N·s/m or N·m·s/rad: a damper on the joint while it is passive (a
  // driven joint's motor takes it up).
  double damping = 0;
  std::optional<UrdfSpring> spring;  // <gaitforge_spring>: prismatic joints with limits only
};

struct UrdfRobot {
  std::string file;                // as given, for messages
  std::string name;
  std::string root;                // the one link without a parent
  std::vector<UrdfLink> links;     // in the file's order
  std::vector<UrdfJoint> joints;   // in the file's order

  const UrdfLink* link(const std::string& name) const;
  const UrdfJoint* joint(const std::string& name) const;
  // The joint whose child is `link`; null for the root.
  const UrdfJoint* parentJoint(const std::string& link) const;
  // The joints that move (every one but the fixed), in the file's order.
  std::vector<const UrdfJoint*> movingJoints() const;
  // Those a study may drive: the moving joints without a spring.
  std::vector<const UrdfJoint*> drivableJoints() const;
};

// `text` as the URDF robot of `file_name` (used in messages). Throws InputError.
UrdfRobot parseUrdfText(const std::string& text, const std::string& file_name);
// The file at `path` (at most 16 MiB). Throws InputError.
UrdfRobot readUrdfFile(const std::string& path);

}  // namespace gaitforge
