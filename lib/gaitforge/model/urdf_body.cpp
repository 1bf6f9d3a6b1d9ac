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

// A link's mass, centre of mass and central inertia, all in some body frame B.
struct MassInB {
  double mass = 0.0;
  Vec3 com = Vec3(0, 0, 0);
  Mat33 central = Mat33(0, 0, 0, 0, 0, 0, 0, 0, 0);  // about the centre of mass, B's axes
};

MassInB linkMassIn(const UrdfLink& link, const Transform& X_BL) {
  MassInB out;
  if (!link.has_inertial) return out;
  const Transform X_BI = X_BL * transformOf(link.inertial_origin);
  const Mat33 in_I(link.ixx, link.ixy, link.ixz, link.ixy, link.iyy, link.iyz, link.ixz, link.iyz,
               link.izz);
  const Mat33 R = X_BI.R().asMat33();
  out.mass = link.mass;
  out.com = X_BI.p();
  out.central = R * in_I * ~R;
  return out;
}

// Two bodies' mass properties as one (the parallel-axis theorem about their joint centre).
MassInB combined(const MassInB& a, const MassInB& b) {
  const double m = a.mass + b.mass;
  if (m == 0.0) return a;
  MassInB out;
  out.mass = m;
  out.com = (a.mass * a.com + b.mass * b.com) / m;
  auto shifted = [&](const MassInB& part) {
    const Vec3 d = part.com - out.com;
    const Mat33 identity(1, 0, 0, 0, 1, 0, 0, 0, 1);
    return part.central + part.mass * (dot(d, d) * identity - d * ~d);
  };
  out.central = shifted(a) + shifted(b);
  return out;
}

MassProperties massPropertiesOf(const MassInB& m) {
  const Inertia central(SymMat33(m.central[0][0], m.central[1][0], m.central[1][1],
                                 m.central[2][0], m.central[2][1], m.central[2][2]));
  return MassProperties(m.mass, m.com, central.shiftFromMassCenter(-m.com, m.mass));
}

// A frame whose `axis` lies along the given direction (the pin's z, the slider's x).
Rotation alongAxis(const double direction[3], CoordinateAxis axis) {
  return Rotation(UnitVec3(direction[0], direction[1], direction[2]), axis);
}

}  // namespace

UrdfBody buildUrdfBody(const UrdfRobot& robot, const UrdfBodyOptions& options) {
  for (const std::string& name : options.driven)
    if (robot.joint(name) == nullptr || robot.joint(name)->kind == UrdfJoint::Kind::Fixed)
      throw InputError(robot.file, 0, 0,
                       "no moving joint '" + name + "' in the robot to drive");
  for (const auto& [name, value] : options.posture)
    if (robot.joint(name) == nullptr || robot.joint(name)->kind == UrdfJoint::Kind::Fixed)
      throw InputError(robot.file, 0, 0, "no moving joint '" + name + "' in the robot to pose");

  // Each link's body (the nearest link at or above it that moves) and its frame there.
  UrdfBody out;
  std::map<std::string, std::string> body_link;
  std::map<std::string, Transform> X_BL;
  std::vector<std::string> order = {robot.root};  // parents before children
  body_link[robot.root] = robot.root;
  X_BL[robot.root] = Transform();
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
  std::map<std::string, MassInB> mass;
  for (const std::string& name : order) {
    MassInB& m = mass[body_link[name]];
    m = combined(m, linkMassIn(*robot.link(name), X_BL[name]));
    out.total_mass += robot.link(name)->mass;
  }
  if (!options.fixed_root && !(mass[robot.root].mass > 0))
    throw InputError(robot.file, robot.link(robot.root)->line, 0,
                     "link '" + robot.root + "' is the root and floats, but neither it nor a "
                     "link fixed to it has an <inertial>");

  out.mechanism = std::make_unique<Mechanism>(options.contact);
  Mechanism& m = *out.mechanism;
  std::map<std::string, MobilizedBody> bodies;
  // The root's outboard frame M is the program's axes in the root (R_BM = ~R_GB at rest), so
  // that a free root's coordinates are the program's: its translation y is its height.
  const Transform X_BM(~urdfToProgram(), Vec3(0));
  const Body::Rigid root_body(massPropertiesOf(mass[robot.root]));
  if (options.fixed_root)
    bodies[robot.root] = MobilizedBody::Weld(m.matter.Ground(), Transform(), root_body, X_BM);
  else
    bodies[robot.root] = MobilizedBody::Free(m.matter.Ground(), Transform(), root_body, X_BM);
  out.root = bodies[robot.root];
  for (const std::string& name : order) {
    const UrdfJoint* j = robot.parentJoint(name);
    if (j == nullptr || j->kind == UrdfJoint::Kind::Fixed) continue;
    const std::string& parent_body = body_link[j->parent];
    const Transform X_PJ = X_BL[j->parent] * transformOf(j->origin);
    const Body::Rigid body(massPropertiesOf(mass[name]));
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
    const bool slider = j.urdf.kind == UrdfJoint::Kind::Prismatic;
    m.joints.push_back({j.urdf.name, j.mobod, addPrescribedSpeed(j.mobod, 1),
                        {slider ? "position" : "angle"}});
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

  const MobilizedBody root = out.root;
  const std::vector<UrdfBody::Joint> joints = out.joints;
  const bool floating = !options.fixed_root;
  const double root_height = options.root_height;
  const std::map<std::string, double> posture = options.posture;
  m.finalize([&m, root, joints, floating, root_height, posture](State& s) {
    for (const UrdfBody::Joint& j : joints) {
      const auto given = posture.find(j.urdf.name);
      if (given != posture.end()) j.mobod.setOneQ(s, 0, given->second);
    }
    if (!floating) return;
    double height = root_height;
    if (std::isnan(height)) {
      // The lowest foot on the ground: the root's height that puts it there.
      root.setQToFitTranslation(s, Vec3(0));
      m.system.realize(s, Stage::Position);
      double lowest = Infinity;
      for (const Foot& foot : m.feet) lowest = std::min(lowest, foot.heightAboveGround(s));
      height = m.feet.empty() ? 0.0 : -lowest;
    }
    root.setQToFitTranslation(s, Vec3(0, height, 0));
  });
  return out;
}

}  // namespace gaitforge
