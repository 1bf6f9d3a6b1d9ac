#include "gaitforge/model/urdf_export.h"

#include <map>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/model/urdf_body.h"

namespace gaitforge {

using namespace SimTK;

namespace {

// Shortest text that reads back to the same double.
std::string number(double x) { return fmt::format("{}", x); }

std::string triple(const Vec3& v) {
  return number(v[0]) + " " + number(v[1]) + " " + number(v[2]);
}

// URDF's rpy: rotations about the fixed x, then y, then z axes.
std::string originOf(const Transform& X) {
  const Vec3 rpy = X.R().convertThreeAxesRotationToThreeAngles(SpaceRotationSequence, XAxis,
                                                                YAxis, ZAxis);
  return "<origin xyz=\"" + triple(X.p()) + "\" rpy=\"" + triple(rpy) + "\"/>";
}

std::string inertialOf(double mass, const Vec3& com, const Mat33& central) {
  return "    <inertial>\n      <origin xyz=\"" + triple(com) + "\" rpy=\"0 0 0\"/>\n" +
         "      <mass value=\"" + number(mass) + "\"/>\n      <inertia ixx=\"" +
         number(central[0][0]) + "\" ixy=\"" + number(central[0][1]) + "\" ixz=\"" +
         number(central[0][2]) + "\" iyy=\"" + number(central[1][1]) + "\" iyz=\"" +
         number(central[1][2]) + "\" izz=\"" + number(central[2][2]) + "\"/>\n    </inertial>\n";
}

std::string jointOf(const std::string& name, const std::string& type, const std::string& parent,
                    const std::string& child, const Transform& origin, const char* axis,
                    const std::string& extra = "") {
  return "  <joint name=\"" + name + "\" type=\"" + type + "\">\n    <parent link=\"" + parent +
         "\"/>\n    <child link=\"" + child + "\"/>\n    " + originOf(origin) +
         "\n    <axis xyz=\"" + axis + "\"/>\n" + extra + "  </joint>\n";
}

}  // namespace

std::string urdfOf(const Mechanism& m, const std::string& robot_name) {
  const SimbodyMatterSubsystem& matter = m.matter;
  // Names from what the model calls its bodies; a joint's from its driven joint or spring.
  std::map<MobilizedBodyIndex, std::string> link_name, joint_name;
  for (const Shape& shape : m.shapes)
    link_name.emplace(shape.body.getMobilizedBodyIndex(), shape.name);
  for (const Foot& foot : m.feet) link_name.emplace(foot.body.getMobilizedBodyIndex(), foot.name);
  std::map<MobilizedBodyIndex, std::vector<std::string>> axis_names;  // a gimbal's, x y z
  for (const DrivenJoint& joint : m.joints) {
    joint_name.emplace(joint.mobod.getMobilizedBodyIndex(), joint.name);
    if (joint.axes.size() == 3) axis_names[joint.mobod.getMobilizedBodyIndex()] = joint.axes;
  }
  for (const Suspension& spring : m.springs)
    joint_name.emplace(spring.slider.getMobilizedBodyIndex(), spring.name);
  std::map<MobilizedBodyIndex, const Suspension*> springs;
  for (const Suspension& spring : m.springs) springs[spring.slider.getMobilizedBodyIndex()] = &spring;
  std::map<MobilizedBodyIndex, std::pair<double, double>> stops;  // a slider's travel
  for (const BumpStop& stop : m.stops)
    stops[stop.mobod.getMobilizedBodyIndex()] = {stop.stop.getDefaultLowerBound(),
                                                 stop.stop.getDefaultUpperBound()};

  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<!-- Written by gaitforge export-urdf: each link's frame is "
         "its joint's at q = 0; the root's z is up. -->\n<robot name=\""
      << robot_name << "\">\n";
  std::map<MobilizedBodyIndex, Transform> X_BL;  // each body's link frame
  const int n = matter.getNumBodies();
  for (MobilizedBodyIndex i(1); i < n; ++i) {
    const MobilizedBody& body = matter.getMobilizedBody(i);
    if (!link_name.count(i)) link_name[i] = "body_" + std::to_string(int(i));
    const std::string& name = link_name[i];
    const bool root = body.getParentMobilizedBody().isGround();
    X_BL[i] = body.getDefaultOutboardFrame();
    if (root) {
      GF_CHECK(MobilizedBody::Free::isInstanceOf(body),
               "export-urdf: the root body '" << name << "' is not free");
      X_BL[i] = X_BL[i] * Transform(urdfToProgram());
    }
    // The body's mass properties in its link frame.
    const MassProperties& mp = body.getBody().getDefaultRigidBodyMassProperties();
    const Transform X_LB = ~X_BL[i];
    const Mat33 R = X_LB.R().asMat33();
    const Mat33 central_B(
        mp.getInertia().shiftToMassCenter(mp.getMassCenter(), mp.getMass()).asSymMat33());
    out << "  <link name=\"" << name << "\">\n"
        << inertialOf(mp.getMass(), X_LB * mp.getMassCenter(), R * central_B * ~R);
    for (const Foot& foot : m.feet)
      if (foot.body.getMobilizedBodyIndex() == i)
        out << "    <collision>\n      " << originOf(Transform(X_LB * foot.p_BC))
            << "\n      <geometry><sphere radius=\"" << number(foot.radius)
            << "\"/></geometry>\n    </collision>\n";
    for (const Shape& shape : m.shapes) {
      if (shape.body.getMobilizedBodyIndex() != i) continue;
      const std::string box = "      " + originOf(X_LB * shape.X_BS) +
                              "\n      <geometry><box size=\"" +
                              triple(2 * shape.half_extents) + "\"/></geometry>\n";
      out << "    <visual>\n" << box << "    </visual>\n    <collision>\n" << box
          << "    </collision>\n";
    }
    out << "  </link>\n";
    if (root) continue;

    const MobilizedBodyIndex p = body.getParentMobilizedBody().getMobilizedBodyIndex();
    const Transform origin = ~X_BL.at(p) * body.getDefaultInboardFrame();
    const std::string parent = link_name.at(p);
    const std::string joint = joint_name.count(i) ? joint_name[i] : name + "_joint";
    if (MobilizedBody::Pin::isInstanceOf(body)) {
      out << jointOf(joint, "continuous", parent, name, origin, "0 0 1");
    } else if (MobilizedBody::Slider::isInstanceOf(body)) {
      const auto travel = stops.count(i) ? stops[i] : std::pair<double, double>{0.0, 0.0};
      std::string extra = "    <limit lower=\"" + number(travel.first) + "\" upper=\"" +
                          number(travel.second) + "\" effort=\"0\" velocity=\"0\"/>\n";
      if (springs.count(i)) {
        const Suspension& s = *springs[i];
        extra += "    <dynamics damping=\"" + number(s.damping) + "\"/>\n";
        extra += "    <gaitforge_spring stiffness=\"" + number(s.spring.getDefaultStiffness()) +
                 "\" reference=\"" + number(s.spring.getDefaultQZero()) + "\" rest_length=\"" +
                 number(s.rest_length) + "\" stop_stiffness=\"" +
                 number(s.stop.getDefaultStiffness()) + "\" stop_dissipation=\"" +
                 number(s.stop.getDefaultDissipation()) + "\"/>\n";
      }
      out << jointOf(joint, "prismatic", parent, name, origin, "1 0 0", extra);
    } else if (MobilizedBody::Gimbal::isInstanceOf(body)) {
      // Body-fixed x, then y, then z, each joint named by its axis (the driven joint's: a
      // limb's roll, yaw, pitch): two light links carry the first two turns.
      const std::vector<std::string> axes = axis_names.count(i)
                                                ? axis_names[i]
                                                : std::vector<std::string>{"x", "y", "z"};
      const std::string first = name + "_" + axes[0] + "_link";
      const std::string second = name + "_" + axes[1] + "_link";
      const Mat33 light(kLightLinkInertia, 0, 0, 0, kLightLinkInertia, 0, 0, 0, kLightLinkInertia);
      for (const std::string& l : {first, second})
        out << "  <link name=\"" << l << "\">\n"
            << inertialOf(kLightLinkMass, Vec3(0), light) << "  </link>\n";
      out << jointOf(joint + "_" + axes[0], "continuous", parent, first, origin, "1 0 0")
          << jointOf(joint + "_" + axes[1], "continuous", first, second, Transform(), "0 1 0")
          << jointOf(joint + "_" + axes[2], "continuous", second, name, Transform(), "0 0 1");
    } else {
      throw Error("export-urdf: body '" + name +
                  "' hangs on a joint URDF export does not write (pins, sliders and gimbals only)");
    }
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace gaitforge
