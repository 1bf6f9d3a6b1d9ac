// URDF robots (model/urdf_robot.h, model/urdf_body.h) against closed forms written for them:
// a double pendulum's small-angle period and its energy, a joint about an axis off the
// coordinate axes, a fixed joint's merged mass and centre of mass; and hostile files refused
// by element and line.
#include "gaitforge/model/urdf_body.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

using namespace SimTK;

// A uniform rod of `mass` and `length` hanging along -z of its link frame, radius 1 cm.
std::string rodLink(const std::string& name, double mass, double length) {
  const double r = 0.01;
  const double across = mass * length * length / 12 + mass * r * r / 4;
  const double along = mass * r * r / 2;
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"0 0 " +
         std::to_string(-length / 2) + "\"/><mass value=\"" + std::to_string(mass) +
         "\"/><inertia ixx=\"" + std::to_string(across) + "\" iyy=\"" + std::to_string(across) +
         "\" izz=\"" + std::to_string(along) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>";
}

std::string pinJoint(const std::string& name, const std::string& parent, const std::string& child,
                     const std::string& xyz, const std::string& axis) {
  return "<joint name=\"" + name + "\" type=\"continuous\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\"/><axis xyz=\"" + axis +
         "\"/></joint>";
}

constexpr double kM1 = 1.0, kL1 = 0.5, kM2 = 0.7, kL2 = 0.4;

// The pendulum: pivot 2 m above a welded root, two rods swinging about URDF's y axis.
std::string doublePendulum() {
  return "<robot name=\"pendulum\"><link name=\"world\"/>" + rodLink("upper", kM1, kL1) +
         rodLink("lower", kM2, kL2) + pinJoint("shoulder", "world", "upper", "0 0 2", "0 1 0") +
         pinJoint("elbow", "upper", "lower", "0 0 " + std::to_string(-kL1), "0 1 0") + "</robot>";
}

struct Mode {
  double omega;     // rad/s
  double v1, v2;    // the absolute angles' shape
};

// The linearised double pendulum of two rigid rods in absolute angles phi: M phi'' + K phi = 0,
// M = [I1 + m1 c1^2 + m2 l1^2, m2 l1 c2; m2 l1 c2, I2 + m2 c2^2], K = diag((m1 c1 + m2 l1) g,
// m2 c2 g); the slower of its two modes.
Mode slowMode(double g) {
  const double r = 0.01;
  const double c1 = kL1 / 2, c2 = kL2 / 2;
  const double i1 = kM1 * kL1 * kL1 / 12 + kM1 * r * r / 4;
  const double i2 = kM2 * kL2 * kL2 / 12 + kM2 * r * r / 4;
  const double m11 = i1 + kM1 * c1 * c1 + kM2 * kL1 * kL1, m12 = kM2 * kL1 * c2;
  const double m22 = i2 + kM2 * c2 * c2;
  const double k11 = (kM1 * c1 + kM2 * kL1) * g, k22 = kM2 * c2 * g;
  // det(K - lambda M) = 0.
  const double a = m11 * m22 - m12 * m12, b = -(k11 * m22 + k22 * m11), c = k11 * k22;
  const double lambda = (-b - std::sqrt(b * b - 4 * a * c)) / (2 * a);
  return {std::sqrt(lambda), lambda * m12, k11 - lambda * m11};
}

TEST(UrdfBody, ADoublePendulumSwingsAtItsSmallAnglePeriod) {
  UrdfBodyOptions options;
  options.fixed_root = true;
  const UrdfRobot robot = parseUrdfText(doublePendulum(), "pendulum.urdf");
  UrdfBody body = buildUrdfBody(robot, options);
  Mechanism& m = *body.mechanism;
  const Mode mode = slowMode(m.gravity.getDefaultMagnitude());
  // Started in the mode's shape at rest, it swings at that mode alone.
  const double scale = 0.01 / std::max(std::abs(mode.v1), std::abs(mode.v2));
  State s = m.initialState();
  body.joint("shoulder").mobod.setOneQ(s, 0, scale * mode.v1);
  body.joint("elbow").mobod.setOneQ(s, 0, scale * (mode.v2 - mode.v1));
  RungeKuttaMersonIntegrator integrator(m.system);
  integrator.setAccuracy(1e-10);
  TimeStepper stepper(m.system, integrator);
  stepper.initialize(s);
  const double period = 2 * Pi / mode.omega;
  // The times q1 crosses zero going down, interpolated between 1 ms samples.
  std::vector<double> crossings;
  double last_t = 0, last_q = scale * mode.v1;
  for (double t = 1e-3; t < 3.2 * period; t += 1e-3) {
    stepper.stepTo(t);
    const double q = body.joint("shoulder").mobod.getOneQ(stepper.getState(), 0);
    if ((last_q > 0) == (mode.v1 > 0) && (q > 0) != (mode.v1 > 0))
      crossings.push_back(last_t + (t - last_t) * last_q / (last_q - q));
    last_t = t;
    last_q = q;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured, period, 1e-4 * period) << "closed form " << period << " s";
}

TEST(UrdfBody, APassiveDoublePendulumKeepsItsEnergy) {
  UrdfBodyOptions options;
  options.fixed_root = true;
  UrdfBody body = buildUrdfBody(parseUrdfText(doublePendulum(), "pendulum.urdf"), options);
  Mechanism& m = *body.mechanism;
  State s = m.initialState();
  body.joint("shoulder").mobod.setOneQ(s, 0, 1.2);  // far from small angles
  body.joint("elbow").mobod.setOneQ(s, 0, -0.8);
  m.system.realize(s, Stage::Dynamics);
  const double e0 = m.system.calcEnergy(s);
  RungeKuttaMersonIntegrator integrator(m.system);
  integrator.setAccuracy(1e-9);
  TimeStepper stepper(m.system, integrator);
  stepper.initialize(s);
  double worst = 0;
  for (double t = 0.05; t <= 3.0; t += 0.05) {
    stepper.stepTo(t);
    m.system.realize(stepper.getState(), Stage::Dynamics);
    worst = std::max(worst, std::abs(m.system.calcEnergy(stepper.getState()) - e0));
  }
  // Against the energy the swing trades: (m1 c1 + m2 l1 + m2 c2) g of height a radian.
  EXPECT_LT(worst, 1e-6 * (kM1 * kL1 / 2 + kM2 * kL1 + kM2 * kL2 / 2) *
                       m.gravity.getDefaultMagnitude());
}

TEST(UrdfBody, AJointOffTheCoordinateAxesTurnsTheChildAboutIt) {
  const std::string urdf =
      "<robot name=\"tilt\"><link name=\"base\"/>"
      "<link name=\"arm\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
      "</inertial></link>"
      "<joint name=\"tilt\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
      "<origin xyz=\"0.1 0.2 0.3\" rpy=\"0.3 -0.2 0.5\"/><axis xyz=\"1 1 1\"/>"
      "<limit lower=\"-2\" upper=\"2\" effort=\"5\" velocity=\"3\"/></joint></robot>";
  UrdfBodyOptions options;
  options.fixed_root = true;
  UrdfBody body = buildUrdfBody(parseUrdfText(urdf, "tilt.urdf"), options);
  const UrdfBody::Joint& tilt = body.joint("tilt");
  EXPECT_EQ(tilt.urdf.effort, 5.0);
  EXPECT_EQ(tilt.urdf.lower, -2.0);
  State s = body.mechanism->initialState();
  const double theta = 0.7;
  tilt.mobod.setOneQ(s, 0, theta);
  body.mechanism->system.realize(s, Stage::Position);
  const Vec3 p_child(0.2, -0.1, 0.05);
  // URDF: the joint frame is the origin (rpy about fixed x, y, z), the child turned in it by
  // theta about the unit axis; then URDF's world into the program's.
  Rotation r_origin;
  r_origin.setRotationFromThreeAnglesThreeAxes(SpaceRotationSequence, 0.3, XAxis, -0.2, YAxis,
                                               0.5, ZAxis);
  const Vec3 p_world = Vec3(0.1, 0.2, 0.3) +
                       r_origin * (Rotation(theta, UnitVec3(1, 1, 1)) * p_child);
  const Vec3 expected = urdfToProgram() * p_world;
  const Vec3 measured = tilt.mobod.findStationLocationInGround(s, p_child);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(measured[i], expected[i], 1e-12) << i;
  // URDF's z is the program's y, its y the program's -z.
  EXPECT_NEAR((urdfToProgram() * Vec3(0, 0, 1))[1], 1.0, 1e-15);
  EXPECT_NEAR((urdfToProgram() * Vec3(0, 1, 0))[2], -1.0, 1e-15);
}

TEST(UrdfBody, AFixedJointMergesItsChildsMassAndCentreOfMass) {
  const std::string urdf =
      "<robot name=\"merge\">"
      "<link name=\"torso\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"2\"/>"
      "<inertia ixx=\"0.02\" iyy=\"0.03\" izz=\"0.04\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
      "</inertial></link>"
      "<link name=\"payload\"><inertial><origin xyz=\"0.05 0 0\"/><mass value=\"0.5\"/>"
      "<inertia ixx=\"0.001\" iyy=\"0.001\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
      "</inertial></link>"
      "<joint name=\"mount\" type=\"fixed\"><parent link=\"torso\"/><child link=\"payload\"/>"
      "<origin xyz=\"0 0.2 0.1\" rpy=\"0 0 0.3\"/></joint></robot>";
  UrdfBodyOptions options;
  options.root_height = 1.0;
  UrdfBody body = buildUrdfBody(parseUrdfText(urdf, "merge.urdf"), options);
  EXPECT_TRUE(body.joints.empty());
  EXPECT_EQ(body.links.at("payload").body.getMobilizedBodyIndex(),
            body.root.getMobilizedBodyIndex());
  const State& s = body.mechanism->initialState();
  const MassProperties mp = body.root.getBodyMassProperties(s);
  EXPECT_EQ(mp.getMass(), 2.5);
  // The payload's centre: its frame 0.2 along y and 0.1 along z, turned 0.3 about z.
  const Vec3 payload = Vec3(0, 0.2, 0.1) + Vec3(0.05 * std::cos(0.3), 0.05 * std::sin(0.3), 0);
  const Vec3 com = (2.0 * Vec3(0.1, 0, 0) + 0.5 * payload) / 2.5;
  // The root body has the program's axes: the URDF frame's com turned by urdfToProgram().
  const Vec3 com_in_body = urdfToProgram() * com;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(mp.getMassCenter()[i], com_in_body[i], 1e-15) << i;
  EXPECT_NEAR(body.mechanism->matter.calcSystemMassCenterLocationInGround(s)[1],
              1.0 + com[2], 1e-15);  // URDF z is up
}

// A 2 kg block on a sprung vertical slider (<gaitforge_spring>, model/urdf_robot.h), the root
// welded: it bobs at the closed form's period 2 pi sqrt(m / k) about its sag m g / k below the
// spring's reference, and its stops hold it at the limit when the spring is too soft to.
std::string sprungBlock(double stiffness, double lower) {
  return "<robot name=\"block\"><link name=\"world\"/><link name=\"block\"><inertial><mass "
         "value=\"2\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" "
         "iyz=\"0\"/></inertial></link><joint name=\"spring\" type=\"prismatic\"><parent "
         "link=\"world\"/><child link=\"block\"/><origin xyz=\"0 0 1\"/><axis xyz=\"0 0 1\"/>"
         "<limit lower=\"" + std::to_string(lower) + "\" upper=\"0.5\" effort=\"0\" "
         "velocity=\"0\"/><gaitforge_spring stiffness=\"" + std::to_string(stiffness) +
         "\" reference=\"0.1\" rest_length=\"0.3\" stop_stiffness=\"1e6\" "
         "stop_dissipation=\"1\"/></joint></robot>";
}

TEST(UrdfBody, ASprungJointBobsAtItsSpringsPeriodAboutItsSag) {
  constexpr double kMass = 2.0, kStiffness = 800.0;
  UrdfBodyOptions options;
  options.fixed_root = true;
  UrdfBody body = buildUrdfBody(parseUrdfText(sprungBlock(kStiffness, -0.5), "block.urdf"),
                                options);
  Mechanism& m = *body.mechanism;
  ASSERT_EQ(m.springs.size(), 1u);
  EXPECT_TRUE(m.joints.empty());  // passive: nothing drives it
  EXPECT_EQ(m.springs[0].rest_length, 0.3);
  const double g = m.gravity.getDefaultMagnitude();
  const double sag = 0.1 - kMass * g / kStiffness;  // q where the spring holds the weight
  // Released from rest at the reference: it swings between 0.1 and 0.1 - 2 m g / k.
  RungeKuttaMersonIntegrator integrator(m.system);
  integrator.setAccuracy(1e-10);
  TimeStepper stepper(m.system, integrator);
  State s = m.initialState();
  body.joint("spring").mobod.setOneQ(s, 0, 0.1);
  stepper.initialize(s);
  const double period = 2 * Pi * std::sqrt(kMass / kStiffness);
  double lowest = 1, last_t = 0, last_q = 0.1;
  std::vector<double> upward;  // the times it passes its sag going up
  for (double t = 1e-4; t < 3.2 * period; t += 1e-4) {
    stepper.stepTo(t);
    const double q = body.joint("spring").mobod.getOneQ(stepper.getState(), 0);
    lowest = std::min(lowest, q);
    if (last_q < sag && q >= sag) upward.push_back(last_t + (t - last_t) * (sag - last_q) / (q - last_q));
    last_t = t;
    last_q = q;
  }
  ASSERT_GE(upward.size(), 3u);
  EXPECT_NEAR((upward.back() - upward.front()) / (upward.size() - 1), period, 1e-5 * period);
  EXPECT_NEAR(lowest, 0.1 - 2 * kMass * g / kStiffness, 1e-6);

  // Too soft to hold it above its lower limit: the bump stop does.
  UrdfBody soft = buildUrdfBody(parseUrdfText(sprungBlock(10.0, -0.05), "block.urdf"), options);
  RungeKuttaMersonIntegrator settle(soft.mechanism->system);
  TimeStepper settled(soft.mechanism->system, settle);
  settled.initialize(soft.mechanism->initialState());
  settled.stepTo(3.0);
  const double q = soft.joint("spring").mobod.getOneQ(settled.getState(), 0);
  EXPECT_LT(q, -0.05);
  EXPECT_GT(q, -0.05 - 2 * 2.0 * g / 1e6);  // pressed in by about what its weight asks
}

void expectRefused(const std::string& urdf, int line, const std::string& needle,
                   const UrdfBodyOptions& options = {}) {
  try {
    buildUrdfBody(parseUrdfText(urdf, "robot.urdf"), options);
    ADD_FAILURE() << "accepted:\n" << urdf;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "robot.urdf");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

const std::string kArm =
    "<link name=\"arm\">\n<inertial><mass value=\"1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" "
    "izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n</link>\n";

TEST(UrdfBody, HostileFilesAreRefusedByElementAndLine) {
  expectRefused("this is not XML <", 0, "not a URDF file");  // the XML parser gives no line
  expectRefused("<robot name=\"r\">\n<link name=\"a\">\n</robot>", 3, "does not parse");
  expectRefused("<model/>", 1, "<robot>");
  // A moving link without an inertial.
  expectRefused("<robot name=\"r\">\n<link name=\"base\"/>\n<link name=\"arm\"/>\n"
                "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/>"
                "<child link=\"arm\"/></joint>\n</robot>",
                3, "link 'arm' moves (joint 'j') but has no <inertial>");
  // One link with two parents.
  expectRefused("<robot name=\"r\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n" + kArm +
                    "<joint name=\"j1\" type=\"fixed\"><parent link=\"a\"/><child link=\"arm\"/>"
                    "</joint>\n<joint name=\"j2\" type=\"fixed\"><parent link=\"b\"/>"
                    "<child link=\"arm\"/></joint>\n</robot>",
                8, "link 'arm' has two parents: joints 'j1' and 'j2'");
  // A joint naming a missing link.
  expectRefused("<robot name=\"r\">\n<link name=\"a\"/>\n<joint name=\"j\" type=\"fixed\">\n"
                "<parent link=\"a\"/>\n<child link=\"ghost\"/></joint>\n</robot>",
                5, "'ghost', which the file does not define");
  // Zero and negative masses.
  for (const char* mass : {"0", "-1"})
    expectRefused(std::string("<robot name=\"r\">\n<link name=\"a\"><inertial><mass value=\"") +
                      mass + "\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" "
                             "iyz=\"0\"/></inertial></link>\n</robot>",
                  2, "link 'a': its mass must be positive");
  // An inertia no rigid body has (a principal moment above the other two's sum).
  expectRefused("<robot name=\"r\">\n<link name=\"a\"><inertial><mass value=\"1\"/><inertia "
                "ixx=\"1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
                "</link>\n</robot>",
                2, "is not a rigid body's");
  // A joint type this program does not build.
  expectRefused("<robot name=\"r\">\n<link name=\"a\"/>\n" + kArm +
                    "<joint name=\"j\" type=\"planar\"><parent link=\"a\"/><child link=\"arm\"/>"
                    "</joint>\n</robot>",
                6, "valid: revolute, continuous, prismatic, fixed");
  // A named foot without a sphere, and a driven joint that does not exist.
  const std::string arm_on_base = "<robot name=\"r\">\n<link name=\"base\"/>\n" + kArm +
                                  "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/>"
                                  "<child link=\"arm\"/></joint>\n</robot>";
  UrdfBodyOptions foot;
  foot.fixed_root = true;
  foot.feet = {"arm"};
  expectRefused(arm_on_base, 3, "link 'arm' is named as a foot but has no <collision> sphere",
                foot);
  UrdfBodyOptions driven;
  driven.fixed_root = true;
  driven.driven = {"knee"};
  expectRefused(arm_on_base, 0, "no moving joint 'knee'", driven);
  // A spring on a joint that is not prismatic, one out of range, and one driven.
  const std::string spring = "<gaitforge_spring stiffness=\"10\" reference=\"0\" "
                             "rest_length=\"0\" stop_stiffness=\"1\" stop_dissipation=\"0\"/>";
  expectRefused("<robot name=\"r\">\n<link name=\"base\"/>\n" + kArm +
                    "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/>"
                    "<child link=\"arm\"/>\n" + spring + "</joint>\n</robot>",
                7, "a <gaitforge_spring> goes on a prismatic joint only");
  expectRefused(sprungBlock(-8, -0.5), 1,
                "<gaitforge_spring> stiffness must be a positive number, got '-8");
  UrdfBodyOptions drive_spring;
  drive_spring.fixed_root = true;
  drive_spring.driven = {"spring"};
  expectRefused(sprungBlock(800, -0.5), 1, "joint 'spring' has a spring", drive_spring);
}

}  // namespace
}  // namespace gaitforge
