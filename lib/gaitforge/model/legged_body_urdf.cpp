#include "gaitforge/model/legged_body_urdf.h"

#include "gaitforge/core/error.h"
#include "gaitforge/model/urdf_body.h"
#include "gaitforge/model/urdf_robot.h"

namespace gaitforge {

using namespace SimTK;

namespace {

// The link a leg needs, on a body of its own (not merged into another by a fixed joint).
MobilizedBody legLink(const UrdfRobot& robot, const UrdfBody& built, const std::string& leg,
                      const std::string& name) {
  const auto found = built.links.find(name);
  if (found == built.links.end())
    throw InputError(robot.file, 0, 0, "leg '" + leg + "' needs a link '" + name + "'");
  if (robot.parentJoint(name) == nullptr ||
      robot.parentJoint(name)->kind == UrdfJoint::Kind::Fixed)
    throw InputError(robot.file, robot.link(name)->line, 0,
                     "link '" + name + "' of leg '" + leg + "' must hang on a moving joint");
  return found->second.body;
}

// The driven joint `name` as the limb's axis.
LimbAxis legAxis(const UrdfRobot& robot, const Mechanism& m, const std::string& leg,
                 const std::string& name) {
  for (std::size_t j = 0; j < m.joints.size(); ++j)
    if (m.joints[j].name == name) return {static_cast<int>(j), 0};
  throw InputError(robot.file, robot.joint(name) ? robot.joint(name)->line : 0, 0,
                   "leg '" + leg + "' needs a driven joint '" + name + "'");
}

}  // namespace

LeggedBody buildLeggedBodyFromUrdf(const LeggedBodySpec& spec,
                                   const BeforeFinalize& before_finalize) {
  const UrdfRobot robot = parseUrdfText(spec.urdf_text, spec.urdf_file);
  UrdfBodyOptions options;
  for (const LegSpec& leg : spec.legs) options.feet.push_back(leg.name + "_foot");
  for (const UrdfJoint* j : robot.drivableJoints()) options.driven.push_back(j->name);
  options.contact = spec.legs.front().limb.contact;
  const TorsoRest rest = torsoRest(spec);
  options.root_height = rest.height;
  options.root_pitch = rest.pitch;

  LeggedBody body;
  body.spec = spec;
  options.before_finalize = [&](UrdfBody& built) {
    Mechanism& m = *built.mechanism;
    body.torso = built.root;
    for (std::size_t i = 0; i < spec.legs.size(); ++i) {
      const LegSpec& leg = spec.legs[i];
      const std::string& n = leg.name;
      Forelimb limb;
      limb.name = n;
      limb.side = leg.side;
      limb.scapula = legLink(robot, built, n, n + "_scapula");
      limb.humerus = legLink(robot, built, n, n + "_humerus");
      limb.forearm = legLink(robot, built, n, n + "_forearm");
      limb.foot = legLink(robot, built, n, n + "_foot");
      if (robot.joint(n + "_scapula") != nullptr) {
        limb.scapula_pitch = legAxis(robot, m, n, n + "_scapula");
      } else {
        limb.scapula_roll = legAxis(robot, m, n, n + "_scapula_roll");
        limb.scapula_yaw = legAxis(robot, m, n, n + "_scapula_yaw");
        limb.scapula_pitch = legAxis(robot, m, n, n + "_scapula_pitch");
      }
      limb.shoulder = legAxis(robot, m, n, n + "_shoulder");
      limb.elbow = legAxis(robot, m, n, n + "_elbow");
      // The points where the URDF puts the next joints, in each link's frame.
      limb.p_scapula_B = limb.humerus.getDefaultInboardFrame().p();
      limb.p_humerus_C = limb.forearm.getDefaultInboardFrame().p();
      const Suspension* spring = nullptr;
      for (const Suspension& s : m.springs)
        if (s.slider.isSameMobilizedBody(limb.foot)) spring = &s;
      if (spring == nullptr)
        throw InputError(robot.file, robot.link(n + "_foot")->line, 0,
                         "link '" + n + "_foot' of leg '" + n +
                             "' must hang on a prismatic joint with a <gaitforge_spring>");
      const Transform& X_FS = limb.foot.getDefaultInboardFrame();  // the slide at rest length
      limb.p_forearm_E = X_FS.p() - spring->rest_length * Vec3(X_FS.R().x());
      limb.foot_index = static_cast<int>(i);  // buildUrdfBody adds the feet in options' order
      body.legs.push_back(limb);
    }
    body.pushes = std::move(built.pushes);
    if (before_finalize) before_finalize(body, m);
  };
  UrdfBody built = buildUrdfBody(robot, options);
  body.mechanism = std::move(built.mechanism);
  return body;
}

}  // namespace gaitforge
