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
    std::array<std::size_t, 4> spheres{};
    for (std::size_t i = 0; i < 4; ++i) spheres[i] = static_cast<std::size_t>(b.legs[i].foot_index);
    // Front right and hind left lead the trot (phase/quadruped/rig.h): offset 0; the others pi.
    model.clocks.emplace(m.forces, m.ground, spheres, std::array<double, 4>{Pi, 0.0, 0.0, Pi},
                   spec.totalMass() * m.gravity.getDefaultMagnitude() / 4);
  });
  static_cast<LeggedBody&>(model) = std::move(body);
  return model;
}

}  // namespace gaitforge
