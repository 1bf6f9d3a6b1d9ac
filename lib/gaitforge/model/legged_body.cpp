#include "gaitforge/model/legged_body.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "gaitforge/core/error.h"
#include "gaitforge/model/inertia.h"
#include "gaitforge/model/legged_body_urdf.h"

namespace gaitforge {

using namespace SimTK;

namespace {

// A's place on the torso, in the torso's frame.
Vec3 mountPoint(const LeggedBodySpec& spec, const LegSpec& leg) {
  return Vec3(leg.position * (spec.torso_length / 2), 0, leg.side * (spec.torso_width / 2));
}

}  // namespace

void LeggedBodySpec::validate() const {
  for (const auto& [value, field] :
       {std::pair{torso_length, "torso_length"}, {torso_width, "torso_width"},
        {torso_height, "torso_height"}, {torso_mass, "torso_mass"}}) {
    GF_CHECK(value > 0 && std::isfinite(value),
             "body: " << field << " must be positive, got " << value);
  }
  GF_CHECK(hip_height >= 0 && std::isfinite(hip_height),
           "body: hip_height must not be negative (0 = the first fore leg's rest height), got "
               << hip_height);
  GF_CHECK(!legs.empty(), "body: it has no legs");
  for (std::size_t i = 0; i < legs.size(); ++i) {
    const LegSpec& leg = legs[i];
    GF_CHECK(!leg.name.empty(), "body: leg " << i + 1 << " has no name");
    for (std::size_t j = 0; j < i; ++j)
      GF_CHECK(legs[j].name != leg.name, "body: leg '" << leg.name << "' is named twice");
    GF_CHECK(!leg.group.empty(), "body: leg '" << leg.name << "' has no group");
    GF_CHECK(leg.side == 1 || leg.side == -1,
             "body: leg '" << leg.name << "': side must be +1 (right) or -1 (left)");
    GF_CHECK(std::abs(leg.position) <= 1,
             "body: leg '" << leg.name << "': position must be within [-1, 1], got "
                           << leg.position);
    GF_CHECK(leg.limb.contact.model == legs.front().limb.contact.model,
             "body: leg '" << leg.name << "' has another contact model than '"
                           << legs.front().name << "': the ground takes one");
    try {
      leg.limb.validate();
      restPosture(leg);
    } catch (const Error& e) {
      throw Error("body: leg '" + leg.name + "': " + e.what());
    }
  }
}

double LeggedBodySpec::hipHeight() const {
  if (hip_height > 0) return hip_height;
  for (const LegSpec& leg : legs)
    if (leg.posture == LegPosture::Fore) return leg.limb.restHeight();
  throw Error("body: hip_height 0 takes the rest height of a fore leg, and it has none");
}

double LeggedBodySpec::totalMass() const {
  double mass = torso_mass;
  for (const LegSpec& leg : legs) mass += leg.limb.limbMass();
  return mass;
}

LimbRestPosture LeggedBodySpec::restPosture(const LegSpec& leg) const {
  if (leg.posture == LegPosture::Fore) return leg.limb.forelimbRestPosture();
  return hindRestPosture(leg.limb, hipHeight(), leg.hind).posture;
}

std::vector<std::string> LeggedBodySpec::groups() const {
  std::vector<std::string> names;
  for (const LegSpec& leg : legs) {
    bool seen = false;
    for (const std::string& n : names) seen = seen || n == leg.group;
    if (!seen) names.push_back(leg.group);
  }
  return names;
}

std::vector<LegPlace> LeggedBodySpec::legPlaces() const {
  std::vector<double> rows;  // positions, front first
  for (const LegSpec& leg : legs)
    if (std::find(rows.begin(), rows.end(), leg.position) == rows.end()) rows.push_back(leg.position);
  std::sort(rows.begin(), rows.end(), std::greater<double>());
  std::vector<LegPlace> places;
  for (const LegSpec& leg : legs) {
    const auto row = std::find(rows.begin(), rows.end(), leg.position) - rows.begin();
    places.push_back({static_cast<int>(row), leg.side > 0});
  }
  return places;
}

LeggedBodySpec thesisQuadrupedBody() {
  LeggedBodySpec spec;
  ForelimbSpec limb;
  limb.scapula_joint = ScapulaJoint::RollPitchYaw;  // 5 active joints per limb (Fig. 6.9)
  const struct {
    const char* name;
    const char* group;
    int side;
    double position;
    LegPosture posture;
  } legs[] = {{"front_left", "front", -1, 1.0, LegPosture::Fore},
              {"front_right", "front", +1, 1.0, LegPosture::Fore},
              {"hind_left", "hind", -1, -1.0, LegPosture::Hind},
              {"hind_right", "hind", +1, -1.0, LegPosture::Hind}};
  for (const auto& l : legs) {
    LegSpec leg;
    leg.name = l.name;
    leg.group = l.group;
    leg.side = l.side;
    leg.position = l.position;
    leg.limb = limb;
    leg.posture = l.posture;
    spec.legs.push_back(leg);
  }
  return spec;
}

double LeggedBody::groupHeight(const State& s, const std::string& group) const {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < legs.size(); ++i)
    if (spec.legs[i].group == group) {
      sum += legs[i].jointA(s)[1];
      ++n;
    }
  GF_CHECK(n > 0, "body: no leg in group '" << group << "'");
  return sum / n;
}

Vec3 LeggedBody::massCenter(const State& s) const {
  return mechanism->matter.calcSystemMassCenterLocationInGround(s);
}

TorsoRest torsoRest(const LeggedBodySpec& spec) {
  // Each A's rest height, averaged over the legs at one place along the torso.
  std::map<double, std::pair<double, int>> heights;  // x -> (sum, count)
  for (const LegSpec& leg : spec.legs) {
    auto& [sum, count] = heights[mountPoint(spec, leg)[0]];
    sum += leg.limb.restHeight(spec.restPosture(leg));
    ++count;
  }
  // h = h0 + x sin(pitch) (A sits at the torso's centre height, so the line is exact for a
  // rigid torso through two places).
  double x_mean = 0.0, h_mean = 0.0;
  for (const auto& [x, sum_count] : heights) {
    x_mean += x;
    h_mean += sum_count.first / sum_count.second;
  }
  x_mean /= static_cast<double>(heights.size());
  h_mean /= static_cast<double>(heights.size());
  double sxx = 0.0, sxh = 0.0;
  for (const auto& [x, sum_count] : heights) {
    sxx += (x - x_mean) * (x - x_mean);
    sxh += (x - x_mean) * (sum_count.first / sum_count.second - h_mean);
  }
  const double slope = sxx > 0 ? sxh / sxx : 0.0;
  GF_CHECK(std::abs(slope) < 1, "body: the legs' rest heights pitch the torso beyond 90 degrees");
  return {h_mean - x_mean * slope, std::asin(slope)};
}

LeggedBody buildLeggedBody(const LeggedBodySpec& spec, const BeforeFinalize& before_finalize) {
  spec.validate();
  if (!spec.urdf_text.empty()) return buildLeggedBodyFromUrdf(spec, before_finalize);
  LeggedBody body;
  body.spec = spec;
  body.mechanism = std::make_unique<Mechanism>(spec.legs.front().limb.contact);
  Mechanism& m = *body.mechanism;

  const Vec3 torso_size(spec.torso_length, spec.torso_height, spec.torso_width);
  body.torso = MobilizedBody::Free(
      m.matter.Ground(), Transform(),
      Body::Rigid(MassProperties(spec.torso_mass, Vec3(0),
                                 cuboidInertia(spec.torso_mass, torso_size[0], torso_size[1],
                                               torso_size[2]))),
      Transform());
  m.shapes.push_back({"torso", body.torso, Transform(), torso_size / 2, false});
  m.attitudes.push_back({"torso", body.torso});
  for (const LegSpec& leg : spec.legs)
    body.legs.push_back(addLimb(m, body.torso, mountPoint(spec, leg), leg.side, leg.name,
                                leg.limb, spec.restPosture(leg)));
  body.pushes.emplace(m, body.torso);
  if (before_finalize) before_finalize(body, m);

  const TorsoRest rest = torsoRest(spec);
  const MobilizedBody torso = body.torso;
  m.finalize([&](State& s) {
    torso.setQToFitTransform(s, Transform(Rotation(rest.pitch, ZAxis), Vec3(0, rest.height, 0)));
  });
  return body;
}

}  // namespace gaitforge
