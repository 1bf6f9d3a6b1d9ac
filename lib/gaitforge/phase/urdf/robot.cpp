#include "gaitforge/phase/urdf/robot.h"

#include <algorithm>
#include <numeric>

#include "gaitforge/control/gait_pattern.h"
#include "gaitforge/core/error.h"

namespace gaitforge {

std::vector<std::string> drivenJointNames(const UrdfRobot& robot, const study::RobotUse& use) {
  if (!use.driven.empty()) return use.driven;
  std::vector<std::string> names;
  for (const UrdfJoint* j : robot.movingJoints()) names.push_back(j->name);
  return names;
}

namespace {

// The offsets from where the feet stand (see the top).
std::vector<double> offsetsFromPlaces(const UrdfBody& body, const study::RobotUse& use,
                                      const std::string& pattern) {
  const Mechanism& m = *body.mechanism;
  const SimTK::State& s = m.initialState();
  const std::size_t n = m.feet.size();
  std::vector<SimTK::Vec3> at;
  for (const Foot& foot : m.feet) at.push_back(foot.body.findStationLocationInGround(s, foot.p_BC));
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return at[a][0] > at[b][0]; });
  std::vector<LegPlace> places(n);
  bool pairs = n % 2 == 0;
  for (std::size_t k = 0; pairs && k < n; k += 2) {
    const std::size_t a = order[k], b = order[k + 1];
    pairs = (at[a][2] < 0) != (at[b][2] < 0);
    places[a] = {static_cast<int>(k / 2), at[a][2] > 0};
    places[b] = {static_cast<int>(k / 2), at[b][2] > 0};
  }
  if (!pairs)
    throw InputError(use.file, 0, 0,
                     "the feet do not stand as left-right pairs, one pair behind another, so "
                     "no gait pattern places them: give [phase.robot] groups");
  try {
    return patternOffsets(pattern, places);
  } catch (const Error& e) {
    throw InputError(use.file, 0, 0, e.what());
  }
}

}  // namespace

UrdfRobotModel buildUrdfRobotModel(const study::RobotUse& use, const std::string& pattern) {
  UrdfRobotModel out;
  out.robot = parseUrdfText(use.text, use.file);
  UrdfBodyOptions options;
  options.feet = use.feet;
  options.driven = drivenJointNames(out.robot, use);
  options.fixed_root = use.fixed_root;
  options.posture = use.posture;
  // A posture outside a joint's limits would start the run past them.
  for (const auto& [name, q] : use.posture) {
    const UrdfJoint* j = out.robot.joint(name);
    if (j != nullptr && j->has_position_limits && (q < j->lower || q > j->upper))
      throw InputError(use.file, j->line, 0,
                       "joint '" + name + "': the start posture's " + std::to_string(q) +
                           " lies outside its limits [" + std::to_string(j->lower) + ", " +
                           std::to_string(j->upper) + "]");
  }
  out.body = buildUrdfBody(out.robot, options);

  for (const UrdfBody::Joint& j : out.body.joints)
    out.driven.push_back(std::find(options.driven.begin(), options.driven.end(), j.urdf.name) !=
                         options.driven.end());
  // Each driven joint's foot: the feet whose chain to the root passes through it.
  for (const DrivenJoint& joint : out.body.mechanism->joints) {
    int foot = -1, feet = 0;
    for (std::size_t f = 0; f < use.feet.size(); ++f) {
      for (const UrdfJoint* j = out.robot.parentJoint(use.feet[f]); j != nullptr;
           j = out.robot.parentJoint(j->parent))
        if (j->name == joint.name) {
          foot = static_cast<int>(f);
          ++feet;
          break;
        }
    }
    out.joint_foot.push_back(feet == 1 ? foot : -1);
  }

  if (pattern.empty()) {
    out.foot_offsets.assign(use.feet.size(), 0.0);  // no gait: the feet need no places
  } else if (use.groups.empty()) {
    out.foot_offsets = offsetsFromPlaces(out.body, use, pattern);
  } else {
    // Every foot in one group (the study reader says where; a hand-over is checked here).
    out.foot_offsets.assign(use.feet.size(), -1.0);
    for (std::size_t k = 0; k < use.groups.size(); ++k)
      for (const std::string& foot : use.groups[k]) {
        const auto at = std::find(use.feet.begin(), use.feet.end(), foot);
        if (at == use.feet.end() || out.foot_offsets[static_cast<std::size_t>(at - use.feet.begin())] >= 0)
          throw InputError(use.file, 0, 0,
                           "the groups name '" + foot + "', which is not a foot or is in two");
        out.foot_offsets[static_cast<std::size_t>(at - use.feet.begin())] = static_cast<double>(k) / static_cast<double>(use.groups.size());
      }
    for (std::size_t f = 0; f < use.feet.size(); ++f)
      if (out.foot_offsets[f] < 0)
        throw InputError(use.file, 0, 0, "foot '" + use.feet[f] + "' is in no group");
  }
  return out;
}

}  // namespace gaitforge
