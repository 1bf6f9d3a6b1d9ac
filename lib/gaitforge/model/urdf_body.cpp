#include "gaitforge/model/urdf_body.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "gaitforge/core/error.h"
#include "gaitforge/sim/prescribed_speed.h"

namespace gaitforge {

using namespace SimTK;

const Rotation& urdfToProgram() {
  static const Rotation r(-Pi / 2, XAxis);
  return r;
}

const UrdfBody::Joint& UrdfBody::joint(const std::string& name) const {
  for (const Joint& j : joints)
    if (j.urdf.name == name) return j;
  throw Error("URDF body: no moving joint '" + name + "'");
}

namespace {

Transform transformOf(const UrdfPose& p) {
  const Quaternion q(p.quaternion[0], p.quaternion[1], p.quaternion[2], p.quaternion[3]);
  return Transform(Rotation(q), Vec3(p.xyz[0], p.xyz[1], p.xyz[2]));
}

// A link's mass properties in the frame B of the body it belongs to (its frame there X_BL):
// the inertia about B's origin, so that the links merged into one body add up.
MassProperties linkMassIn(const UrdfLink& link, const Transform& X_BL) {
  if (!link.has_inertial) return MassProperties(0, Vec3(0), Inertia(0));
  const Transform X_BI = X_BL * transformOf(link.inertial_origin);
  const Inertia central_I(link.ixx, link.iyy, link.izz, link.ixy, link.ixz, link.iyz);
  const Inertia central_B = central_I.reexpress(~X_BI.R());
  return MassProperties(link.mass, X_BI.p(), central_B.shiftFromMassCenter(-X_BI.p(), link.mass));
}

// Two parts of one body as one: the masses and the inertias about the origin add.
MassProperties combined(const MassProperties& a, const MassProperties& b) {
  const double m = a.getMass() + b.getMass();
  if (m == 0.0) return a;
  return MassProperties(m, (a.getMass() * a.getMassCenter() + b.getMass() * b.getMassCenter()) / m,
                        a.getInertia() + b.getInertia());
}

// A frame whose `axis` lies along the given direction (the pin's z, the slider's x).
Rotation alongAxis(const double direction[3], CoordinateAxis axis) {
  return Rotation(UnitVec3(direction[0], direction[1], direction[2]), axis);
}

}  // namespace

UrdfBody buildUrdfBody(const UrdfRobot& robot, const UrdfBodyOptions& options) {
  for (const std::string& name : options.driven) {
    if (robot.joint(name) == nullptr || robot.joint(name)->kind == UrdfJoint::Kind::Fixed)
      throw InputError(robot.file, 0, 0,
                       "no moving joint '" + name + "' in the robot to drive");
    if (robot.joint(name)->spring)
      throw InputError(robot.file, robot.joint(name)->line, 0,
                       "joint '" + name + "' has a spring (<gaitforge_spring>): it is passive "
                       "and cannot be driven");
  }
  for (const auto& [name, value] : options.posture)
    if (robot.joint(name) == nullptr || robot.joint(name)->kind == UrdfJoint::Kind::Fixed)
      throw InputError(robot.file, 0, 0, "no moving joint '" + name + "' in the robot to pose");

  // Each link's body (the nearest link at or above it that moves) and its frame there.
  UrdfBody out;
  std::map<std::string, std::string> body_link;
  std::map<std::string, Transform> X_BL;
  std::vector<std::string> order = {robot.root};  // parents before children
  body_link[robot.root] = robot.root;
  // The root's body frame has the program's axes (see the top): the root link's URDF frame
  // sits in it turned by urdfToProgram(), and everything below follows from there.
  X_BL[robot.root] = Transform(urdfToProgram(), Vec3(0));
  for (std::size_t i = 0; i < order.size(); ++i)
    for (const UrdfJoint& j : robot.joints) {
      if (j.parent != order[i]) continue;
      order.push_back(j.child);
      if (j.kind == UrdfJoint::Kind::Fixed) {
        body_link[j.child] = body_link[j.parent];
        X_BL[j.child] = X_BL[j.parent] * transformOf(j.origin);
      } else {
        body_link[j.child] = j.child;
        X_BL[j.child] = Transform();
      }
    }
  std::map<std::string, MassProperties> mass;
  for (const std::string& name : order) {
    MassProperties& m = mass.emplace(body_link[name], MassProperties(0, Vec3(0), Inertia(0)))
                            .first->second;
    m = combined(m, linkMassIn(*robot.link(name), X_BL[name]));
    out.total_mass += robot.link(name)->mass;
  }
  if (!options.fixed_root && !(mass.at(robot.root).getMass() > 0))
    throw InputError(robot.file, robot.link(robot.root)->line, 0,
                     "link '" + robot.root + "' is the root and floats, but neither it nor a "
                     "link fixed to it has an <inertial>");

  out.mechanism = std::make_unique<Mechanism>(options.contact);
  out.contact = options.contact;
  Mechanism& m = *out.mechanism;
  std::map<std::string, MobilizedBody> bodies;
  // The root body's frame has the program's axes, so a free root's coordinates are the
  // program's (its translation y is its height) and its attitude reads as a torso's.
  const Transform X_BM;
  const Body::Rigid root_body(mass.at(robot.root));
  if (options.fixed_root)
    bodies[robot.root] = MobilizedBody::Weld(m.matter.Ground(), Transform(), root_body, X_BM);
  else
    bodies[robot.root] = MobilizedBody::Free(m.matter.Ground(), Transform(), root_body, X_BM);
  out.root = bodies[robot.root];
  if (!options.fixed_root) m.attitudes.push_back({robot.root, out.root});
  for (const std::string& name : order) {
    const UrdfJoint* j = robot.parentJoint(name);
    if (j == nullptr || j->kind == UrdfJoint::Kind::Fixed) continue;
    const std::string& parent_body = body_link[j->parent];
    const Transform X_PJ = X_BL[j->parent] * transformOf(j->origin);
    const Body::Rigid body(mass.at(name));
    MobilizedBody mobod;
    if (j->kind == UrdfJoint::Kind::Prismatic) {
      const Rotation R = alongAxis(j->axis, XAxis);
      mobod = MobilizedBody::Slider(bodies[parent_body], X_PJ * Transform(R), body, Transform(R));
    } else {
      const Rotation R = alongAxis(j->axis, ZAxis);
      mobod = MobilizedBody::Pin(bodies[parent_body], X_PJ * Transform(R), body, Transform(R));
    }
    bodies[name] = mobod;
  }
  for (const UrdfJoint& j : robot.joints)  // the file's order
    if (j.kind != UrdfJoint::Kind::Fixed) out.joints.push_back({j, bodies[j.child]});
  for (const std::string& name : order) out.links[name] = {bodies[body_link[name]], X_BL[name]};

  for (UrdfBody::Joint& j : out.joints) {
    if (std::find(options.driven.begin(), options.driven.end(), j.urdf.name) ==
        options.driven.end())
      continue;
    // One coordinate, unnamed: its channels are the joint's name ("knee_angle_rad").
    m.joints.push_back({j.urdf.name, j.mobod, addPrescribedSpeed(j.mobod, 1), {""}});
  }
  // Passive joints: their damping, and a sprung one's spring and bump stops.
  for (UrdfBody::Joint& j : out.joints) {
    bool driven = false;
    for (const DrivenJoint& d : m.joints) driven = driven || d.mobod.isSameMobilizedBody(j.mobod);
    if (driven) continue;
    if (j.urdf.damping > 0)
      Force::MobilityLinearDamper(m.forces, j.mobod, MobilizerUIndex(0), j.urdf.damping);
    if (!j.urdf.spring) continue;
    const UrdfSpring& spring = *j.urdf.spring;
    Force::MobilityLinearSpring force(m.forces, j.mobod, MobilizerQIndex(0), spring.stiffness,
                                      spring.reference);
    Force::MobilityLinearStop stop(m.forces, j.mobod, MobilizerQIndex(0), spring.stop_stiffness,
                                   spring.stop_dissipation, j.urdf.lower, j.urdf.upper);
    m.springs.push_back({j.urdf.name, j.mobod, spring.rest_length, j.urdf.damping, force, stop});
    m.stops.push_back({j.mobod, MobilizerQIndex(0), stop});
  }

  // Feet on their spheres; every other collision shape watched for touching the ground.
  const std::set<std::string> feet(options.feet.begin(), options.feet.end());
  for (const std::string& foot : options.feet) {
    const UrdfLink* link = robot.link(foot);
    if (link == nullptr)
      throw InputError(robot.file, 0, 0, "no link '" + foot + "' in the robot to be a foot");
    const UrdfCollision* sphere = nullptr;
    for (const UrdfCollision& c : link->collisions)
      if (c.kind == UrdfCollision::Kind::Sphere && sphere == nullptr) sphere = &c;
    if (sphere == nullptr)
      throw InputError(robot.file, link->line, 0,
                       "link '" + foot + "' is named as a foot but has no <collision> sphere");
    const UrdfBody::LinkFrame& frame = out.links.at(foot);
    const Vec3 p_BC = frame.X_BL * transformOf(sphere->origin).p();
    m.addGroundSphere(frame.body, p_BC, sphere->radius, options.contact.material);
    m.feet.push_back({foot, frame.body, p_BC, sphere->radius});
  }
  for (const std::string& name : order) {
    const UrdfLink& link = *robot.link(name);
    const UrdfBody::LinkFrame& frame = out.links.at(name);
    int k = 0;
    for (const UrdfCollision& c : link.collisions) {
      const bool foot_sphere = feet.count(name) && c.kind == UrdfCollision::Kind::Sphere;
      Vec3 half(0, 0, 0);
      switch (c.kind) {
        case UrdfCollision::Kind::Sphere: half = Vec3(c.radius); break;
        case UrdfCollision::Kind::Box: half = Vec3(c.size[0], c.size[1], c.size[2]) / 2; break;
        case UrdfCollision::Kind::Cylinder: half = Vec3(c.radius, c.radius, c.length / 2); break;
      }
      m.shapes.push_back({name + (k ? "_" + std::to_string(k) : ""), frame.body,
                          frame.X_BL * transformOf(c.origin), half, foot_sphere});
      ++k;
    }
  }

  if (!options.fixed_root) out.pushes.emplace(m, out.root);
  if (options.before_finalize) options.before_finalize(out);
  const MobilizedBody root = out.root;
  const std::vector<UrdfBody::Joint> joints = out.joints;
  const bool floating = !options.fixed_root;
  const double root_height = options.root_height;
  const Rotation root_attitude(options.root_pitch, ZAxis);
  const std::map<std::string, double> posture = options.posture;
  m.finalize([&m, root, joints, floating, root_height, root_attitude, posture](State& s) {
    for (const UrdfBody::Joint& j : joints) {
      const auto given = posture.find(j.urdf.name);
      if (given != posture.end()) j.mobod.setOneQ(s, 0, given->second);
    }
    if (!floating) return;
    double height = root_height;
    if (std::isnan(height)) {
      // The lowest foot on the ground: the root's height that puts it there.
      root.setQToFitTransform(s, Transform(root_attitude, Vec3(0)));
      m.system.realize(s, Stage::Position);
      double lowest = Infinity;
      for (const Foot& foot : m.feet) lowest = std::min(lowest, foot.heightAboveGround(s));
      height = m.feet.empty() ? 0.0 : -lowest;
    }
    root.setQToFitTransform(s, Transform(root_attitude, Vec3(0, height, 0)));
  });
  return out;
}

}  // namespace gaitforge
