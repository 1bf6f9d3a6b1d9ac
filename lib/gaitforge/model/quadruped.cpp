#include "gaitforge/model/quadruped.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

using namespace SimTK;

void QuadrupedSpec::validate() const {
  body.validate();
  if (const auto why = problem()) throw Error(why->second);
}

std::optional<std::pair<std::string, std::string>> QuadrupedSpec::problem() const {
  // The standing and level terms compare the front legs' height with the hind legs'.
  const std::vector<std::string> groups = body.groups();
  for (const char* group : {"front", "hind"})
    if (std::find(groups.begin(), groups.end(), group) == groups.end())
      return std::pair{std::string(), "legged body: no leg in group '" + std::string(group) +
                                          "' (the standing terms compare front and hind)"};
  // On four legs the quadruped's named metrics and lags read them in this order.
  if (body.legs.size() == 4) {
    const struct {
      const char* what;
      const char* group;
      int side;
    } expected[] = {{"front left", "front", -1}, {"front right", "front", +1},
                    {"hind left", "hind", -1}, {"hind right", "hind", +1}};
    for (std::size_t i = 0; i < 4; ++i) {
      const LegSpec& leg = body.legs[i];
      if (leg.group != expected[i].group || leg.side != expected[i].side)
        return std::pair{leg.name, "quadruped: leg " + std::to_string(i + 1) + " ('" + leg.name +
                                       "') must be the " + expected[i].what +
                                       " one (front left, front right, hind left, hind right)"};
    }
  }
  try {
    patternOffsets();  // throws naming the patterns these legs take
  } catch (const Error& e) {
    return std::pair{std::string(), std::string(e.what())};
  }
  return std::nullopt;
}

std::vector<double> QuadrupedSpec::patternOffsets() const {
  return gaitforge::patternOffsets(pattern, body.legPlaces());
}

double Quadruped::standingHeight(const State& s) const {
  return (frontHeight(s) + hindHeight(s)) / 2;
}

Quadruped buildQuadruped(const QuadrupedSpec& spec) {
  spec.validate();
  Quadruped model;
  LeggedBody body = buildLeggedBody(spec.body, [&](LeggedBody& b, Mechanism& m) {
    if (!spec.limb_clocks) return;
    GF_CHECK(spec.limb().contact.model == ContactModel::FrictionSpring,
             "quadruped: the limb clocks read the feet's loads from the friction-spring contact");
    std::vector<std::size_t> spheres;
    for (const Forelimb& leg : b.legs) spheres.push_back(static_cast<std::size_t>(leg.foot_index));
    // Each clock's place in the pattern (in the trot, front right and hind left lead:
    // phase/quadruped/rig.h): 0 or pi.
    std::vector<double> offsets;
    for (const double f : spec.patternOffsets()) offsets.push_back(2 * Pi * f);
    const double legs = static_cast<double>(b.legs.size());
    model.clocks.emplace(m.forces, m.ground, spheres, offsets,
                         spec.totalMass() * m.gravity.getDefaultMagnitude() / legs);
  });
  static_cast<LeggedBody&>(model) = std::move(body);
  return model;
}

}  // namespace gaitforge
