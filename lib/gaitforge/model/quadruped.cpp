#include "gaitforge/model/quadruped.h"

#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

using namespace SimTK;

void QuadrupedSpec::validate() const {
  body.validate();
  // The quadruped phases find each leg by its place in this order (front right and hind left
  // lead the trot, phase/quadruped/rig.h) until they take any legs.
  const struct {
    const char* name;
    const char* group;
  } expected[] = {{"front_left", "front"}, {"front_right", "front"}, {"hind_left", "hind"},
                  {"hind_right", "hind"}};
  GF_CHECK(body.legs.size() == 4,
           "quadruped: the body has " << body.legs.size()
                                      << " legs; the quadruped phases take four: front_left, "
                                         "front_right, hind_left, hind_right");
  for (std::size_t i = 0; i < 4; ++i) {
    const LegSpec& leg = body.legs[i];
    GF_CHECK(leg.name == expected[i].name && leg.group == expected[i].group,
             "quadruped: leg " << i + 1 << " is '" << leg.name << "' in group '" << leg.group
                               << "'; the quadruped phases take '" << expected[i].name
                               << "' in group '" << expected[i].group << "' there");
  }
  patternOffsets();  // throws naming the patterns these legs take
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
  LeggedBody body = buildLeggedBody(spec.body, [&](LeggedBody& b) {
    if (!spec.limb_clocks) return;
    Mechanism& m = *b.mechanism;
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
