#include "gaitforge/model/two_link.h"

#include <cmath>
#include <tuple>

#include "gaitforge/core/error.h"
#include "gaitforge/model/suspended_foot.h"

namespace gaitforge {

using namespace SimTK;

namespace {
const double kDegree = Pi / 180.0;
constexpr double kMaxExtensionFraction = 0.5;

// A slender link along -Y of its body frame, from the inboard pin at the origin.
Body::Rigid linkBody(double mass, double length, double width) {
  const Vec3 com(0, -length / 2, 0);
  const UnitInertia central = UnitInertia::brick(width / 2, length / 2, width / 2);
  return Body::Rigid(MassProperties(mass, com, central.shiftFromCentroid(-com)));
}
}  // namespace

void TwoLinkSpec::validate() const {
  GF_CHECK(upper_length > 0, "two_link: upper_length must be positive, got " << upper_length);
  GF_CHECK(lower_length > 0, "two_link: lower_length must be positive, got " << lower_length);
  GF_CHECK(link_mass > 0, "two_link: link_mass must be positive, got " << link_mass);
  GF_CHECK(link_width > 0, "two_link: link_width must be positive, got " << link_width);
  GF_CHECK(spring_rest_length > 0, "two_link: spring_rest_length must be positive");
  GF_CHECK(spring_stiffness > 0, "two_link: spring_stiffness must be positive");
  GF_CHECK(spring_damping >= 0, "two_link: spring_damping must not be negative");
  GF_CHECK(spring_min_fraction > 0 && spring_min_fraction < 1,
           "two_link: spring_min_fraction must be in (0, 1), got " << spring_min_fraction);
  GF_CHECK(foot_mass > 0, "two_link: foot_mass must be positive");
  GF_CHECK(foot_radius > 0, "two_link: foot_radius must be positive");
  contact.validate("two_link");
  GF_CHECK(supportHeight() > 0, "two_link: the initial posture puts the support below ground");
}

double TwoLinkSpec::supportHeight() const {
  const double a1 = upper_angle_deg * kDegree;
  const double a2 = (upper_angle_deg + knee_angle_deg) * kDegree;  // lower link, absolute
  return upper_length * std::cos(a1) + (lower_length + spring_rest_length) * std::cos(a2) +
         foot_radius;
}

std::unique_ptr<Mechanism> buildTwoLink(const TwoLinkSpec& spec) {
  spec.validate();
  auto m = std::make_unique<Mechanism>(spec.contact);

  // Y is up; the chain swings in the X-Y plane about Z.
  const Vec3 p_GS(0, spec.supportHeight(), 0);  // support pin in Ground
  MobilizedBody::Pin upper(m->matter.Ground(), Transform(p_GS),
                           linkBody(spec.link_mass, spec.upper_length, spec.link_width),
                           Transform());
  MobilizedBody::Pin lower(upper, Transform(Vec3(0, -spec.upper_length, 0)),
                           linkBody(spec.link_mass, spec.lower_length, spec.link_width),
                           Transform());

  // The suspension runs along the lower link (-Y of its frame) from its end.
  SuspendedFootSpec foot;
  foot.rest_length = spec.spring_rest_length;
  foot.stiffness = spec.spring_stiffness;
  foot.damping = spec.spring_damping;
  foot.min_fraction = spec.spring_min_fraction;
  foot.max_fraction = 1.0 + kMaxExtensionFraction;
  foot.foot_mass = spec.foot_mass;
  foot.foot_radius = spec.foot_radius;
  foot.material = spec.contact.material;
  addSuspendedFoot(*m, lower, Vec3(0, -spec.lower_length, 0), UnitVec3(0, -1, 0), foot,
                   "spring", "foot");

  // Drawn (replays, stick figures) as boxes along the links; the two-link cost ignores them.
  for (const auto& [name, body, length] :
       {std::tuple<const char*, MobilizedBody, double>{"upper_link", upper, spec.upper_length},
        {"lower_link", lower, spec.lower_length}})
    m->shapes.push_back({name, body, Transform(Vec3(0, -length / 2, 0)),
                         Vec3(spec.link_width / 2, length / 2, spec.link_width / 2), false});

  m->joints.push_back({"top", upper, addPrescribedSpeed(upper, 1), {"pitch"}});
  m->joints.push_back({"bottom", lower, addPrescribedSpeed(lower, 1), {"pitch"}});

  const double q_upper = spec.upper_angle_deg * kDegree;
  const double q_lower = spec.knee_angle_deg * kDegree;
  m->finalize([&](State& s) {
    upper.setOneQ(s, MobilizerQIndex(0), q_upper);
    lower.setOneQ(s, MobilizerQIndex(0), q_lower);
  });
  return m;
}

}  // namespace gaitforge
