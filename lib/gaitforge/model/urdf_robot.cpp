#include "gaitforge/model/urdf_robot.h"

#include <cmath>
#include <cstdlib>
#include <map>
#include <mutex>
#include <set>

#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

const UrdfLink* UrdfRobot::link(const std::string& wanted) const {
  for (const UrdfLink& l : links)
    if (l.name == wanted) return &l;
  return nullptr;
}

const UrdfJoint* UrdfRobot::joint(const std::string& wanted) const {
  for (const UrdfJoint& j : joints)
    if (j.name == wanted) return &j;
  return nullptr;
}

const UrdfJoint* UrdfRobot::parentJoint(const std::string& child) const {
  for (const UrdfJoint& j : joints)
    if (j.child == child) return &j;
  return nullptr;
}

std::vector<const UrdfJoint*> UrdfRobot::movingJoints() const {
  std::vector<const UrdfJoint*> out;
  for (const UrdfJoint& j : joints)
    if (j.kind != UrdfJoint::Kind::Fixed) out.push_back(&j);
  return out;
}

std::vector<const UrdfJoint*> UrdfRobot::drivableJoints() const {
  std::vector<const UrdfJoint*> out;
  for (const UrdfJoint* j : movingJoints())
    if (!j->spring) out.push_back(j);
  return out;
}

namespace {

// What urdfdom says while it reads (it reports through console_bridge, not its return value),
// kept for the error message instead of printed. console_bridge's handler is global, so one
// parse at a time installs it.
class CapturedLog : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

std::mutex& parseMutex() {
  static std::mutex m;
  return m;
}

std::string attribute(const TiXmlElement& e, const char* name) {
  const char* value = e.Attribute(name);
  return value ? value : "";
}

// The file's structure from its XML, with the line of each element: what urdfdom would refuse
// without saying where, or would accept but this program cannot build, refused here by name
// and line.
struct Outline {
  // name, line, in the file's order
  std::vector<std::pair<std::string, int>> links, joints;
  std::map<std::string, UrdfSpring> springs;  // joint -> its <gaitforge_spring>
};

// A joint's <gaitforge_spring> (urdf_robot.h), each attribute a finite number in its range.
UrdfSpring springOf(const TiXmlElement& e, const std::string& joint, const std::string& file) {
  UrdfSpring out;
  enum class Range { Positive, NotNegative, Any };
  const struct {
    const char* name;
    double* value;
    Range range;
  } fields[] = {{"stiffness", &out.stiffness, Range::Positive},
                {"reference", &out.reference, Range::Any},
                {"rest_length", &out.rest_length, Range::NotNegative},
                {"stop_stiffness", &out.stop_stiffness, Range::Positive},
                {"stop_dissipation", &out.stop_dissipation, Range::NotNegative}};
  for (const auto& f : fields) {
    const std::string text = attribute(e, f.name);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    const bool number = !text.empty() && *end == '\0' && std::isfinite(v);
    const bool in_range = f.range == Range::Any || (f.range == Range::Positive ? v > 0 : v >= 0);
    if (!number || !in_range)
      throw InputError(file, e.Row(), 0,
                       "joint '" + joint + "': <gaitforge_spring> " + f.name + " must be " +
                           (f.range == Range::Any        ? "a number"
                            : f.range == Range::Positive ? "a positive number"
                                                         : "a number not below 0") +
                           ", got '" + text + "'");
    *f.value = v;
  }
  return out;
}

// The name of `e`, a <kind>, refused when it has none or an earlier <kind> had it (`seen`: the
// names so far and their lines).
std::string nameOnce(const TiXmlElement& e, const std::string& kind,
                     std::map<std::string, int>& seen, const std::string& file) {
  const std::string name = attribute(e, "name");
  if (name.empty()) throw InputError(file, e.Row(), 0, "a <" + kind + "> without a name");
  const auto [first, added] = seen.emplace(name, e.Row());
  if (!added)
    throw InputError(file, e.Row(), 0, kind + " '" + name + "' is defined twice (first at line " +
                                           std::to_string(first->second) + ")");
  return name;
}

Outline outlineOf(const std::string& text, const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error())
    throw InputError(file, doc.ErrorRow(), doc.ErrorCol(),
                     std::string("not a URDF file: the XML does not parse (") + doc.ErrorDesc() +
                         ")");
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot")
    throw InputError(file, robot ? robot->Row() : 0, 0,
                     "not a URDF file: its root element must be <robot>");
  Outline out;
  std::map<std::string, int> link_lines, joint_lines;
  for (const TiXmlElement* e = robot->FirstChildElement("link"); e;
       e = e->NextSiblingElement("link"))
    out.links.emplace_back(nameOnce(*e, "link", link_lines, file), e->Row());
  if (out.links.empty()) throw InputError(file, robot->Row(), 0, "the robot has no <link>");
  std::map<std::string, std::string> parent_joint;  // child link -> its joint
  static const std::set<std::string> kTypes = {"revolute", "continuous", "prismatic", "fixed"};
  for (const TiXmlElement* e = robot->FirstChildElement("joint"); e;
       e = e->NextSiblingElement("joint")) {
    const std::string name = nameOnce(*e, "joint", joint_lines, file);
    out.joints.emplace_back(name, e->Row());
    const std::string type = attribute(*e, "type");
    if (!kTypes.count(type))
      throw InputError(file, e->Row(), 0,
                       "joint '" + name + "' is of type '" + type +
                           "'; valid: revolute, continuous, prismatic, fixed");
    for (const char* end : {"parent", "child"}) {
      const TiXmlElement* link = e->FirstChildElement(end);
      const std::string linked = link ? attribute(*link, "link") : "";
      const int line = link ? link->Row() : e->Row();
      if (linked.empty())
        throw InputError(file, line, 0, "joint '" + name + "' names no " + end + " link");
      if (!link_lines.count(linked))
        throw InputError(file, line, 0,
                         "joint '" + name + "' names the " + end + " link '" + linked +
                             "', which the file does not define");
    }
    const std::string child = attribute(*e->FirstChildElement("child"), "link");
    if (parent_joint.count(child))
      throw InputError(file, e->Row(), 0,
                       "link '" + child + "' has two parents: joints '" + parent_joint[child] +
                           "' and '" + name + "'");
    parent_joint[child] = name;
    if (const TiXmlElement* spring = e->FirstChildElement("gaitforge_spring")) {
      if (type != "prismatic")
        throw InputError(file, spring->Row(), 0,
                         "joint '" + name + "' is " + type +
                             ": a <gaitforge_spring> goes on a prismatic joint only");
      out.springs[name] = springOf(*spring, name, file);
    }
    if (child == attribute(*e->FirstChildElement("parent"), "link"))
      throw InputError(file, e->Row(), 0, "joint '" + name + "' joins link '" + child +
                                              "' to itself");
  }
  int roots = 0;
  for (const auto& [name, line] : out.links) roots += parent_joint.count(name) ? 0 : 1;
  if (roots != 1)
    throw InputError(file, robot->Row(), 0,
                     roots == 0 ? std::string("the links form a loop: no link is the root")
                                : "the robot has " + std::to_string(roots) +
                                      " links without a parent; one root is needed");
  return out;
}

UrdfPose poseOf(const urdf::Pose& p) {
  UrdfPose out;
  out.xyz[0] = p.position.x;
  out.xyz[1] = p.position.y;
  out.xyz[2] = p.position.z;
  out.quaternion[0] = p.rotation.w;
  out.quaternion[1] = p.rotation.x;
  out.quaternion[2] = p.rotation.y;
  out.quaternion[3] = p.rotation.z;
  return out;
}

// Whether the symmetric inertia matrix is one a rigid body can have: positive definite, its
// principal moments meeting the triangle inequality (each at most the sum of the other two).
bool physicalInertia(const UrdfLink& l) {
  Eigen::Matrix3d m;
  m << l.ixx, l.ixy, l.ixz, l.ixy, l.iyy, l.iyz, l.ixz, l.iyz, l.izz;
  if (!m.allFinite()) return false;
  const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
  const double sum = moments.sum();
  return moments.minCoeff() > 0 && moments.maxCoeff() <= sum - moments.maxCoeff() + 1e-9 * sum;
}

}  // namespace

UrdfRobot parseUrdfText(const std::string& text, const std::string& file) {
  const Outline outline = outlineOf(text, file);
  urdf::ModelInterfaceSharedPtr model;
  CapturedLog log;
  {
    std::lock_guard<std::mutex> lock(parseMutex());
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&log);
    try {
      model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      console_bridge::useOutputHandler(previous);
      throw InputError(file, 0, 0, std::string("not a URDF robot: ") + e.what());
    }
    console_bridge::useOutputHandler(previous);
  }
  if (!model)
    throw InputError(file, 0, 0,
                     "not a URDF robot urdfdom can read" +
                         (log.text().empty() ? std::string() : ": " + log.text()));

  UrdfRobot robot;
  robot.file = file;
  robot.name = model->getName();
  robot.root = model->getRoot()->name;
  for (const auto& [name, line] : outline.links) {
    const urdf::LinkConstSharedPtr source = model->getLink(name);
    UrdfLink l;
    l.name = name;
    l.line = line;
    auto where = [&](const std::string& what) {
      return InputError(file, line, 0, "link '" + name + "': " + what);
    };
    if (source->inertial) {
      const urdf::Inertial& in = *source->inertial;
      l.has_inertial = true;
      l.mass = in.mass;
      l.inertial_origin = poseOf(in.origin);
      l.ixx = in.ixx, l.ixy = in.ixy, l.ixz = in.ixz;
      l.iyy = in.iyy, l.iyz = in.iyz, l.izz = in.izz;
      if (!(l.mass > 0) || !std::isfinite(l.mass))
        throw where("its mass must be positive, got " + std::to_string(l.mass) + " kg");
      if (!physicalInertia(l))
        throw where("its inertia (ixx " + std::to_string(l.ixx) + ", iyy " +
                    std::to_string(l.iyy) + ", izz " + std::to_string(l.izz) +
                    ") is not a rigid body's: it must be positive definite, each principal "
                    "moment at most the sum of the other two");
    }
    for (const urdf::CollisionSharedPtr& c : source->collision_array) {
      if (!c || !c->geometry) continue;
      UrdfCollision out;
      out.origin = poseOf(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::SPHERE:
          out.kind = UrdfCollision::Kind::Sphere;
          out.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius;
          break;
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*c->geometry);
          out.kind = UrdfCollision::Kind::Box;
          out.size[0] = box.dim.x, out.size[1] = box.dim.y, out.size[2] = box.dim.z;
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*c->geometry);
          out.kind = UrdfCollision::Kind::Cylinder;
          out.radius = cylinder.radius;
          out.length = cylinder.length;
          break;
        }
        default:
          continue;  // a mesh: visual detail, ignored (doc/urdf.md)
      }
      l.collisions.push_back(out);
    }
    robot.links.push_back(std::move(l));
  }
  for (const auto& [name, line] : outline.joints) {
    const urdf::JointConstSharedPtr source = model->getJoint(name);
    UrdfJoint j;
    j.name = name;
    j.line = line;
    j.parent = source->parent_link_name;
    j.child = source->child_link_name;
    j.origin = poseOf(source->parent_to_joint_origin_transform);
    switch (source->type) {
      case urdf::Joint::REVOLUTE: j.kind = UrdfJoint::Kind::Revolute; break;
      case urdf::Joint::CONTINUOUS: j.kind = UrdfJoint::Kind::Continuous; break;
      case urdf::Joint::PRISMATIC: j.kind = UrdfJoint::Kind::Prismatic; break;
      default: j.kind = UrdfJoint::Kind::Fixed; break;  // outlineOf() let only these through
    }
    if (j.kind != UrdfJoint::Kind::Fixed) {
      const double n = std::sqrt(source->axis.x * source->axis.x +
                                 source->axis.y * source->axis.y +
                                 source->axis.z * source->axis.z);
      if (!(n > 0))
        throw InputError(file, line, 0, "joint '" + name + "': its axis has no direction");
      j.axis[0] = source->axis.x / n, j.axis[1] = source->axis.y / n;
      j.axis[2] = source->axis.z / n;
    }
    if (source->limits) {
      j.effort = source->limits->effort;
      j.velocity = source->limits->velocity;
      if (j.kind == UrdfJoint::Kind::Revolute || j.kind == UrdfJoint::Kind::Prismatic) {
        j.has_position_limits = true;
        j.lower = source->limits->lower;
        j.upper = source->limits->upper;
        if (!(j.lower <= j.upper))
          throw InputError(file, line, 0,
                           "joint '" + name + "': its lower limit " + std::to_string(j.lower) +
                               " exceeds its upper limit " + std::to_string(j.upper));
      }
      if (j.effort < 0 || j.velocity < 0)
        throw InputError(file, line, 0,
                         "joint '" + name + "': its effort and velocity limits must not be "
                                            "negative");
    }
    if (source->dynamics) j.damping = source->dynamics->damping;
    if (!(j.damping >= 0) || !std::isfinite(j.damping))
      throw InputError(file, line, 0, "joint '" + name + "': its damping must not be negative");
    if (outline.springs.count(name)) {
      if (!j.has_position_limits)
        throw InputError(file, line, 0, "joint '" + name + "': a sprung joint needs <limit> "
                                        "lower and upper, its bump stops");
      j.spring = outline.springs.at(name);
    }
    robot.joints.push_back(std::move(j));
  }

  // A link that moves must carry mass: its own or a fixed child's. The root moves too (it
  // floats) unless a study fixes it; model/urdf_body.h checks that case.
  for (const UrdfJoint* j : robot.movingJoints()) {
    double mass = 0.0;
    std::vector<std::string> todo = {j->child};
    while (!todo.empty()) {
      const std::string link = todo.back();
      todo.pop_back();
      mass += robot.link(link)->mass;
      for (const UrdfJoint& k : robot.joints)
        if (k.parent == link && k.kind == UrdfJoint::Kind::Fixed) todo.push_back(k.child);
    }
    if (!(mass > 0)) {
      const UrdfLink& child = *robot.link(j->child);
      throw InputError(file, child.line, 0,
                       "link '" + child.name + "' moves (joint '" + j->name +
                           "') but has no <inertial>, nor has any link fixed to it");
    }
  }
  return robot;
}

UrdfRobot readUrdfFile(const std::string& path) {
  return parseUrdfText(readTextFile(path, "URDF file", study::kMaxUrdfBytes), path);
}

}  // namespace gaitforge
