#include "gaitforge/phase/urdf/robot.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>

#include "gaitforge/control/gait_pattern.h"
#include "gaitforge/core/error.h"

namespace gaitforge {

std::vector<std::string> UrdfRobotModel::geneJointNames() const {
  std::vector<std::string> names;
  const std::vector<DrivenJoint>& joints = body.mechanism->joints;
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (gene_joint[j] == static_cast<int>(j)) names.push_back(joints[j].name);
  return names;
}

std::vector<int> UrdfRobotModel::geneSlots() const {
  std::vector<int> slot(gene_joint.size(), -1);
  int next = 0;
  for (std::size_t j = 0; j < gene_joint.size(); ++j)
    if (gene_joint[j] == static_cast<int>(j)) slot[j] = next++;
  for (std::size_t j = 0; j < gene_joint.size(); ++j)
    slot[j] = slot[static_cast<std::size_t>(gene_joint[j])];
  return slot;
}

std::vector<std::string> drivenJointNames(const UrdfRobot& robot, const study::RobotUse& use) {
  if (!use.driven.empty()) return use.driven;
  std::vector<std::string> names;
  for (const UrdfJoint* j : robot.drivableJoints()) names.push_back(j->name);
  return names;
}

namespace {

// Each foot's row and side where it stands at the start, when the feet are left-right pairs
// one pair behind another (see the top); nothing otherwise.
std::optional<std::vector<LegPlace>> footPlaces(const UrdfBody& body) {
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
  if (n % 2 != 0) return std::nullopt;
  for (std::size_t k = 0; k < n; k += 2) {
    const std::size_t a = order[k], b = order[k + 1];
    if ((at[a][2] < 0) == (at[b][2] < 0)) return std::nullopt;
    places[a] = {static_cast<int>(k / 2), at[a][2] > 0};
    places[b] = {static_cast<int>(k / 2), at[b][2] > 0};
  }
  return places;
}

const char* const kNotPairs =
    "the feet do not stand as left-right pairs, one pair behind another";

// The offsets from where the feet stand (see the top).
std::vector<double> offsetsFromPlaces(const UrdfBody& body, const study::RobotUse& use,
                                      const std::string& pattern) {
  const auto places = footPlaces(body);
  if (!places)
    throw InputError(use.file, 0, 0, std::string(kNotPairs) +
                                         ", so no gait pattern places them: give [phase.robot] "
                                         "groups");
  try {
    return patternOffsets(pattern, *places);
  } catch (const Error& e) {
    throw InputError(use.file, 0, 0, e.what());
  }
}

// The driven joints (mechanism joints' indices) on `foot`'s chain, from the root down.
std::vector<int> drivenChain(const UrdfRobotModel& model, const std::string& foot) {
  std::vector<int> chain;
  const std::vector<DrivenJoint>& joints = model.body.mechanism->joints;
  for (const UrdfJoint* j = model.robot.parentJoint(foot); j != nullptr;
       j = model.robot.parentJoint(j->parent))
    for (std::size_t k = 0; k < joints.size(); ++k)
      if (joints[k].name == j->name) chain.insert(chain.begin(), static_cast<int>(k));
  return chain;
}

// A joint's axis in the ground frame at the start.
SimTK::UnitVec3 axisInGround(const UrdfBody::Joint& joint, const SimTK::State& s) {
  const SimTK::Transform X_GB = joint.mobod.getBodyTransform(s);
  const SimTK::Transform X_BM = joint.mobod.getOutboardFrame(s);
  const bool slider = joint.urdf.kind == UrdfJoint::Kind::Prismatic;
  return SimTK::UnitVec3((X_GB.R() * X_BM.R()).col(slider ? 0 : 2));
}

// Mirrored genes (see robot.h): each right foot's chain runs its left partner's genes.
void mirrorRightOnLeft(UrdfRobotModel& model, const study::RobotUse& use) {
  const auto places = footPlaces(model.body);
  if (!places)
    throw InputError(use.file, 0, 0, std::string(kNotPairs) +
                                         ", so the right legs cannot mirror the left "
                                         "(symmetry = \"mirrored\")");
  const Mechanism& m = *model.body.mechanism;
  const SimTK::State& s = m.initialState();
  for (std::size_t r = 0; r < places->size(); ++r) {
    if (!(*places)[r].right) continue;
    std::size_t l = 0;
    while ((*places)[l].row != (*places)[r].row || (*places)[l].right) ++l;
    const std::vector<int> left = drivenChain(model, use.feet[l]);
    const std::vector<int> right = drivenChain(model, use.feet[r]);
    if (left.size() != right.size())
      throw InputError(use.file, 0, 0,
                       "foot '" + use.feet[r] + "' has " + std::to_string(right.size()) +
                           " driven joints above it and its left partner '" + use.feet[l] +
                           "' " + std::to_string(left.size()) + ": they cannot mirror");
    for (std::size_t k = 0; k < left.size(); ++k) {
      const auto& jl = model.body.joint(m.joints[static_cast<std::size_t>(left[k])].name);
      const auto& jr = model.body.joint(m.joints[static_cast<std::size_t>(right[k])].name);
      // A rotation axis mirrored across the body's middle plane (z -> -z) flips x and y; a
      // slider's direction flips z. Same direction: the same coordinate mirrors the motion.
      const SimTK::Vec3 a = axisInGround(jl, s), b = axisInGround(jr, s);
      const bool slider = jl.urdf.kind == UrdfJoint::Kind::Prismatic;
      const SimTK::Vec3 mirrored = slider ? SimTK::Vec3(a[0], a[1], -a[2])
                                          : SimTK::Vec3(-a[0], -a[1], a[2]);
      model.gene_joint[static_cast<std::size_t>(right[k])] = left[k];
      model.gene_sign[static_cast<std::size_t>(right[k])] = ~mirrored * b >= 0 ? 1.0 : -1.0;
    }
  }
}

}  // namespace

bool UrdfRobotModel::takes(CpgFeedback kind) const {
  return std::find(feedback.begin(), feedback.end(), kind) != feedback.end();
}

UrdfRobotModel buildUrdfRobotModel(const study::RobotUse& use, const std::string& pattern,
                                   bool mirrored, bool clocks) {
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
  if (clocks) {
    if (options.contact.model != ContactModel::FrictionSpring)
      throw InputError(use.file, 0, 0, "the closed loop's limb clocks read the feet's loads from "
                                       "the friction-spring contact");
    // The offsets wait for the feet's places (below); the weight is shared by every foot.
    options.before_finalize = [&out, &use](UrdfBody& body) {
      Mechanism& m = *body.mechanism;
      std::vector<std::size_t> spheres;
      for (std::size_t f = 0; f < use.feet.size(); ++f) spheres.push_back(f);
      const double g = m.gravity.getDefaultMagnitude();
      out.clocks.emplace(m.forces, m.ground, spheres, std::vector<double>(use.feet.size(), 0.0),
                         body.total_mass * g / static_cast<double>(use.feet.size()));
    };
  }
  out.body = buildUrdfBody(out.robot, options);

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

  const std::size_t n = out.body.mechanism->joints.size();
  out.gene_sign.assign(n, 1.0);
  for (std::size_t j = 0; j < n; ++j) out.gene_joint.push_back(static_cast<int>(j));
  if (mirrored) mirrorRightOnLeft(out, use);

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
  if (out.clocks) {
    // The clocks' o_i as the joints' functions place their feet: a lag of offset cycles.
    std::vector<double> offsets;
    for (const double f : out.foot_offsets) offsets.push_back(-2 * SimTK::Pi * f);
    out.clocks->setOffsets(offsets);
  }

  // Each joint's correction from its axis in the root's frame at the start (see the top).
  const SimTK::State& s = out.body.mechanism->initialState();
  const SimTK::Rotation R_GR = out.body.root.getBodyRotation(s);
  const double within = std::cos(30 * SimTK::Pi / 180);
  for (std::size_t j = 0; j < n; ++j) {
    const DrivenJoint& driven = out.body.mechanism->joints[j];
    const UrdfBody::Joint& joint = out.body.joint(driven.name);
    CpgFeedback kind = CpgFeedback::None;
    double side = 0.0;
    if (joint.urdf.kind != UrdfJoint::Kind::Prismatic && out.joint_foot[j] >= 0) {
      const SimTK::Vec3 a = ~R_GR * axisInGround(joint, s);
      if (std::abs(a[0]) >= within) kind = CpgFeedback::Roll, side = a[0] > 0 ? 1.0 : -1.0;
      if (std::abs(a[1]) >= within) kind = CpgFeedback::Heading, side = a[1] > 0 ? 1.0 : -1.0;
    }
    out.feedback.push_back(kind);
    out.feedback_side.push_back(side);
  }
  return out;
}

}  // namespace gaitforge
