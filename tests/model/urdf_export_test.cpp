// A body of this program written as URDF (model/urdf_export.h) and read back (model/urdf_body.h)
// is the same robot: the thesis quadruped's feet sit where they sat in the torso's frame, its
// mass is the body's plus the gimbals' light links, every joint is there.
#include "gaitforge/model/urdf_export.h"

#include <string>

#include <gtest/gtest.h>

#include "gaitforge/model/legged_body.h"
#include "gaitforge/model/urdf_body.h"

namespace gaitforge {
namespace {

using namespace SimTK;

TEST(UrdfExport, TheThesisQuadrupedComesBackAsTheSameRobot) {
  const LeggedBody original = buildLeggedBody(thesisQuadrupedBody());
  const Mechanism& m = *original.mechanism;
  const std::string urdf = urdfOf(m, "thesis_quadruped");
  const UrdfRobot robot = parseUrdfText(urdf, "thesis_quadruped.urdf");
  EXPECT_EQ(robot.root, "torso");

  UrdfBodyOptions options;
  for (const Foot& foot : m.feet) options.feet.push_back(foot.name);
  const UrdfBody back = buildUrdfBody(robot, options);

  // Every mobility comes back: a gimbal as three joints, each pin and slider as one.
  int gimbals = 0, mobilities = 0;
  for (MobilizedBodyIndex i(2); i < m.matter.getNumBodies(); ++i) {
    const MobilizedBody& body = m.matter.getMobilizedBody(i);
    gimbals += MobilizedBody::Gimbal::isInstanceOf(body) ? 1 : 0;
    mobilities += body.getNumU(m.initialState());
  }
  EXPECT_EQ(static_cast<int>(back.joints.size()), mobilities);
  EXPECT_GT(gimbals, 0);  // the thesis's roll-pitch-yaw scapulas
  EXPECT_NEAR(back.total_mass, thesisQuadrupedBody().totalMass() + 2 * gimbals * kLightLinkMass,
              1e-12);

  // At q = 0 in both, each foot's centre in the torso's frame: the URDF root body has the
  // program's axes, as the torso has.
  State s = m.initialState();
  for (MobilizedBodyIndex i(2); i < m.matter.getNumBodies(); ++i)
    m.matter.getMobilizedBody(i).setQToFitTransform(s, Transform());
  m.system.realize(s, Stage::Position);
  const State& t = back.mechanism->initialState();
  ASSERT_EQ(back.mechanism->feet.size(), m.feet.size());
  for (std::size_t f = 0; f < m.feet.size(); ++f) {
    const Foot& a = m.feet[f];
    const Foot& b = back.mechanism->feet[f];
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.radius, b.radius);
    const Vec3 p_a = a.body.findStationLocationInAnotherBody(s, a.p_BC, original.torso);
    const Vec3 p_b = b.body.findStationLocationInAnotherBody(t, b.p_BC, back.root);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p_a[k], p_b[k], 1e-12) << a.name << " " << k;
  }
  // The whole body's centre of mass in the torso's frame, the light links aside.
  const Vec3 com_a =
      ~original.torso.getBodyTransform(s) * m.matter.calcSystemMassCenterLocationInGround(s);
  const Vec3 com_b = ~back.root.getBodyTransform(t) *
                     back.mechanism->matter.calcSystemMassCenterLocationInGround(t);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(com_a[k], com_b[k], 1e-6) << k;
}

}  // namespace
}  // namespace gaitforge
