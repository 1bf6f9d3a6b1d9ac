#include "gaitforge/sim/ground_contact.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

using namespace SimTK;

namespace {
// The deflection states hold s in units of 0.1 mm, so that the integrator's error control,
// which takes state errors below 1 as absolute, weighs them at the scale of the friction force
// (k_t * 0.1 mm is a few newtons): in metres an error of 1e-3 would pass unseen.
constexpr double kDeflectionUnit = 1e-3;  // m
// How fast a deflection beyond the friction limit flows back to it, and one out of contact
// relaxes to zero: fast against a stride, slow against the steps the rest of the model allows.
constexpr double kFlowTime = 0.005;  // s
// The friction force follows the spring up to this fraction of the Coulomb limit, then bends
// smoothly (with a continuous slope) towards the limit: a kink there would cost the error
// control rejected steps at every start of sliding.
constexpr double kSmoothFrom = 0.8;

// `pull` limited to `limit`: itself up to kSmoothFrom * limit, then an exponential approach.
double saturated(double pull, double limit) {
  const double a = kSmoothFrom * limit, rest = limit - a;
  return pull <= a ? pull : limit - rest * std::exp(-(pull - a) / rest);
}

struct Sphere {
  MobilizedBody body;
  Vec3 p_BC;
  double radius;
  GroundContactMaterial material;
  double hertz;  // 4/3 E sqrt(r)
};

// What one sphere's contact does in a state.
struct SphereContact {
  bool touching = false;
  double depth = 0.0;                // m
  double normal = 0.0;               // N
  Vec3 p_G{0};                       // contact point, under the centre
  Vec3 force_G{0};                   // on the sphere's body, at p_G
  Vec2 deflection_rate{0};           // s', m/s
  double absorbed_power = 0.0;       // W the ground takes from the body
};

}  // namespace

class GroundContact::Impl : public Force::Custom::Implementation {
 public:
  explicit Impl(const GeneralForceSubsystem& forces) : forces_(forces) {}

  std::vector<Sphere> spheres;
  double friction_scale = 1.0;
  std::vector<GroundRidge> ridges;

  double groundHeight(double x) const {
    double h = 0.0;
    for (const GroundRidge& r : ridges)
      if (x > r.x && x < r.x + r.width)
        h += 0.5 * r.height * (1.0 - std::cos(2 * Pi * (x - r.x) / r.width));
    return h;
  }

  void realizeTopology(State& s) const override {
    // 2 deflection states per sphere, then the work taken from the bodies.
    if (!spheres.empty())
      first_z_ = s.allocateZ(forces_.getMySubsystemIndex(),
                             Vector(int(2 * spheres.size() + 1), 0.0));
  }

  Vec2 deflection(const State& s, std::size_t i) const {
    const Vector& z = forces_.getZ(s);
    return kDeflectionUnit * Vec2(z[first_z_ + int(2 * i)], z[first_z_ + int(2 * i + 1)]);
  }
  double absorbedWork(const State& s) const {
    return spheres.empty() ? 0.0 : forces_.getZ(s)[first_z_ + int(2 * spheres.size())];
  }

  SphereContact evaluate(const State& s, std::size_t i) const {
    const Sphere& sphere = spheres[i];
    const GroundContactMaterial& m = sphere.material;
    SphereContact c;
    const Vec2 deflected = deflection(s, i);
    const Vec3 centre = sphere.body.findStationLocationInGround(s, sphere.p_BC);
    const double ground = groundHeight(centre[0]);
    c.depth = sphere.radius - (centre[1] - ground);
    if (!(c.depth > 0.0)) {
      c.deflection_rate = -deflected / kFlowTime;
      return c;
    }
    c.touching = true;
    // The force acts midway through the overlap, as Simbody's compliant contact applies it: a
    // sphere then rolls on r - d/2, between the rigid sphere's r and the depth's r - d.
    c.p_G = Vec3(centre[0], ground - c.depth / 2, centre[2]);
    const Vec3 station_B = sphere.body.findStationAtGroundPoint(s, c.p_G);
    const Vec3 v_G = sphere.body.findStationVelocityInGround(s, station_B);
    const double depth_rate = -v_G[1];
    c.normal = std::max(0.0, sphere.hertz * std::pow(c.depth, 1.5) *
                                 (1.0 + 1.5 * m.dissipation * depth_rate));

    const Vec2 slip(v_G[0], v_G[2]);
    const Vec2 spring = -m.tangential_stiffness * deflected - m.tangential_damping * slip;
    const double speed = slip.norm();
    const double ratio = speed / m.slip_speed;
    const double mu = friction_scale * (m.friction_dynamic + (m.friction_static - m.friction_dynamic) *
                                                                 std::exp(-ratio * ratio));
    const double limit = mu * c.normal;
    const double pull = spring.norm();
    Vec2 friction = spring;
    c.deflection_rate = slip;
    if (pull > kSmoothFrom * limit) {
      const Vec2 along = spring / pull;
      friction = saturated(pull, limit) * along;
      // Moving s along `along` lowers the spring's pull towards the limit.
      if (pull > limit)
        c.deflection_rate += (pull - limit) / (m.tangential_stiffness * kFlowTime) * along;
    }
    c.force_G = Vec3(friction[0], c.normal, friction[1]);
    c.absorbed_power = -dot(c.force_G, v_G);
    return c;
  }

  void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                 Vector&) const override {
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const SphereContact c = evaluate(s, i);
      if (!c.touching) continue;
      spheres[i].body.applyForceToBodyPoint(
          s, spheres[i].body.findStationAtGroundPoint(s, c.p_G), c.force_G, bodyForces);
    }
  }

  Real calcPotentialEnergy(const State& s) const override {
    double energy = 0.0;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const Sphere& sphere = spheres[i];
      const Vec3 centre = sphere.body.findStationLocationInGround(s, sphere.p_BC);
      const double depth = sphere.radius - (centre[1] - groundHeight(centre[0]));
      if (depth > 0.0) energy += 0.4 * sphere.hertz * std::pow(depth, 2.5);
      energy += 0.5 * sphere.material.tangential_stiffness * deflection(s, i).normSqr();
    }
    return energy;
  }

  void realizeAcceleration(const State& s) const override {
    if (spheres.empty()) return;
    Vector& zdot = forces_.updZDot(s);
    double absorbed = 0.0;
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      const SphereContact c = evaluate(s, i);
      zdot[first_z_ + int(2 * i)] = c.deflection_rate[0] / kDeflectionUnit;
      zdot[first_z_ + int(2 * i + 1)] = c.deflection_rate[1] / kDeflectionUnit;
      absorbed += c.absorbed_power;
    }
    zdot[first_z_ + int(2 * spheres.size())] = absorbed;
  }

 private:
  const GeneralForceSubsystem& forces_;
  mutable ZIndex first_z_;
};

GroundContact::GroundContact(GeneralForceSubsystem& forces) : impl_(new Impl(forces)) {
  Force::Custom(forces, impl_);  // the subsystem takes ownership
}

std::size_t GroundContact::addSphere(const MobilizedBody& body, const Vec3& p_BC, double radius,
                                     const GroundContactMaterial& material) {
  GF_CHECK(radius > 0, "ground contact: sphere radius must be positive, got " << radius);
  GF_CHECK(material.stiffness > 0 && material.tangential_stiffness > 0,
           "ground contact: stiffnesses must be positive");
  GF_CHECK(material.dissipation >= 0 && material.tangential_damping >= 0,
           "ground contact: dissipation and damping must not be negative");
  GF_CHECK(material.friction_static >= material.friction_dynamic &&
               material.friction_dynamic >= 0,
           "ground contact: need friction_static >= friction_dynamic >= 0");
  GF_CHECK(material.slip_speed > 0, "ground contact: slip_speed must be positive");
  impl_->spheres.push_back(
      {body, p_BC, radius, material, 4.0 / 3.0 * material.stiffness * std::sqrt(radius)});
  return impl_->spheres.size() - 1;
}

std::size_t GroundContact::sphereCount() const { return impl_->spheres.size(); }

void GroundContact::setFrictionScale(double scale) {
  GF_CHECK(scale > 0 && std::isfinite(scale),
           "ground contact: the friction scale must be positive, got " << scale);
  impl_->friction_scale = scale;
}

void GroundContact::setRidges(const std::vector<GroundRidge>& ridges) {
  for (const GroundRidge& r : ridges)
    GF_CHECK(r.width > 0 && std::isfinite(r.x) && std::isfinite(r.width) &&
                 std::isfinite(r.height),
             "ground contact: a ridge needs a positive width and finite values");
  impl_->ridges = ridges;
}

double GroundContact::groundHeight(double x) const { return impl_->groundHeight(x); }

double GroundContact::normalForce(const State& s, std::size_t i) const {
  return impl_->evaluate(s, i).normal;
}

Vec2 GroundContact::frictionForce(const State& s, std::size_t i) const {
  const Vec3 f = impl_->evaluate(s, i).force_G;
  return Vec2(f[0], f[2]);
}

Vec2 GroundContact::deflection(const State& s, std::size_t i) const {
  return impl_->deflection(s, i);
}

double GroundContact::storedEnergy(const State& s) const {
  return impl_->calcPotentialEnergy(s);
}

double GroundContact::dissipatedEnergy(const State& s) const {
  return impl_->absorbedWork(s) - impl_->calcPotentialEnergy(s);
}

}  // namespace gaitforge
