#include "gaitforge/model/suspended_foot.h"

#include "gaitforge/model/inertia.h"

namespace gaitforge {

using namespace SimTK;

namespace {
// The bump stops are much stiffer than the spring, so reaching one is unmistakable in the
// spring length, and dissipative, so it does not bounce.
constexpr double kStopStiffnessFactor = 100.0;
constexpr double kStopDissipation = 1.0;  // s/m
}  // namespace

MobilizedBody addSuspendedFoot(Mechanism& m, MobilizedBody& parent, const Vec3& p_end,
                               const UnitVec3& along, const SuspendedFootSpec& spec,
                               const std::string& spring_name, const std::string& foot_name) {
  Body::Rigid foot_body(MassProperties(spec.foot_mass, Vec3(0),
                                       sphereInertia(spec.foot_mass, spec.foot_radius)));
  // The slider's X axis points along the link; q = 0 is the rest length.
  const Rotation R_slide(along, XAxis);
  const Vec3 p_rest = p_end + spec.rest_length * Vec3(along);
  MobilizedBody::Slider foot(parent, Transform(R_slide, p_rest), foot_body, Transform(R_slide));
  m.addGroundSphere(foot, Vec3(0), spec.foot_radius, spec.material);

  const double l0 = spec.rest_length;
  Force::MobilityLinearSpring spring(m.forces, foot, MobilizerQIndex(0), spec.stiffness, 0.0);
  Force::MobilityLinearDamper(m.forces, foot, MobilizerUIndex(0), spec.damping);
  Force::MobilityLinearStop stop(m.forces, foot, MobilizerQIndex(0),
                                 kStopStiffnessFactor * spec.stiffness, kStopDissipation,
                                 -(1.0 - spec.min_fraction) * l0, (spec.max_fraction - 1.0) * l0);
  m.springs.push_back({spring_name, foot, l0, spec.damping, spring, stop});
  m.stops.push_back({foot, MobilizerQIndex(0), stop});
  m.feet.push_back({foot_name, foot, Vec3(0), spec.foot_radius});
  return foot;
}

}  // namespace gaitforge
