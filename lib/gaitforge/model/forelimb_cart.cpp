#include "gaitforge/model/forelimb_cart.h"

#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/functions/smooth_pulse.h"
#include "gaitforge/model/inertia.h"

namespace gaitforge {

using namespace SimTK;

namespace {
// A driven wheel's speed holds "for ever" after its ramp: far beyond any phase's duration.
constexpr double kForever = 1e9;  // s
// The girdle's guide has no upper limit in practice: the limbs cannot lift it this far.
constexpr double kGuideTop = 1.0;  // m above the cart's axles
constexpr double kStopStiffness = 1e5;  // N/m, girdle bump stop
constexpr double kStopDissipation = 1.0;

Body::Rigid cuboidBody(double mass, const Vec3& size) {
  return Body::Rigid(
      MassProperties(mass, Vec3(0), cuboidInertia(mass, size[0], size[1], size[2])));
}
}  // namespace

void ForelimbCartSpec::validate() const {
  limb.validate();
  for (const auto& [value, field] :
       {std::pair{body_length, "body_length"}, {body_width, "body_width"},
        {body_height, "body_height"}, {body_mass, "body_mass"}, {wheel_radius, "wheel_radius"},
        {wheel_width, "wheel_width"}, {wheel_mass, "wheel_mass"}, {wheelbase, "wheelbase"},
        {boom_length, "boom_length"}, {girdle_mass, "girdle_mass"},
        {girdle_length, "girdle_length"}, {girdle_height, "girdle_height"},
        {girdle_width, "girdle_width"}, {wheel_ramp_s, "wheel_ramp_s"},
        {wheel_contact_stiffness, "wheel_contact_stiffness"}}) {
    GF_CHECK(value > 0 && std::isfinite(value),
             "forelimb_cart: " << field << " must be positive, got " << value);
  }
  GF_CHECK(wheel_contact_dissipation >= 0,
           "forelimb_cart: wheel_contact_dissipation must not be negative");
  GF_CHECK(wheel_gap >= 0, "forelimb_cart: wheel_gap must not be negative");
  GF_CHECK(body_height / 2 < wheel_radius,
           "forelimb_cart: the body (height " << body_height << " m) would touch the ground");
  GF_CHECK(lowest_girdle > 0 && lowest_girdle < limb.restHeight(),
           "forelimb_cart: lowest_girdle must be in (0, rest height " << limb.restHeight()
                                                                      << " m)");
}

double ForelimbCartSpec::totalMass() const {
  return body_mass + 4 * wheel_mass + girdle_mass + 2 * limb.limbMass();
}

void ForelimbCart::setWheelsDriven(State& s, double speed) const {
  const double ramp = wheel_ramp_s_;
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    wheel_drives[i]->setFunction(0, std::make_unique<SmoothPulse>(speed, ramp, kForever));
    wheels[i].getMotion().enable(s);
  }
}

void ForelimbCart::setWheelsPassive(State& s) const {
  for (const auto& wheel : wheels) wheel.getMotion().disable(s);
}

Vec3 ForelimbCart::shoulderMidpoint(const State& s) const {
  return (left.jointA(s) + right.jointA(s)) / 2;
}

ForelimbCart buildForelimbCart(const ForelimbCartSpec& spec) {
  spec.validate();
  ForelimbCart model;
  model.wheel_ramp_s_ = spec.wheel_ramp_s;
  model.mechanism = std::make_unique<Mechanism>();
  Mechanism& m = *model.mechanism;
  const double r = spec.wheel_radius;

  // The cart's frame: origin at its centre, at the height of the axles.
  const Vec3 body_size(spec.body_length, spec.body_height, spec.body_width);
  model.cart = MobilizedBody::Free(m.matter.Ground(), Transform(),
                                   cuboidBody(spec.body_mass, body_size), Transform());
  m.shapes.push_back({"cart", model.cart, Transform(), body_size / 2, false});
  m.shapes.push_back({"boom", model.cart, Transform(Vec3(spec.boom_length / 2, 0, 0)),
                      Vec3(spec.boom_length / 2, 0.005, 0.005), false});

  // Wheels: pins about the lateral axis, frames turned as the limbs' so + rolls forward. The
  // contact surface is a sphere of the wheel's radius: on flat ground it touches at the same
  // point as the cylinder would, and Simbody's compliant contact handles it in closed form.
  const ContactMaterial wheel_material(spec.wheel_contact_stiffness,
                                       spec.wheel_contact_dissipation,
                                       spec.limb.friction_static, spec.limb.friction_dynamic,
                                       spec.limb.friction_viscous);
  const Rotation R_J(Pi, XAxis);
  const double z_wheel = spec.body_width / 2 + spec.wheel_gap + spec.wheel_width / 2;
  for (int i = 0; i < 4; ++i) {
    const Vec3 axle((i < 2 ? 1 : -1) * spec.wheelbase / 2, 0, (i % 2 ? 1 : -1) * z_wheel);
    Body::Rigid wheel_body(MassProperties(
        spec.wheel_mass, Vec3(0), cylinderInertia(spec.wheel_mass, r, spec.wheel_width)));
    wheel_body.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(r), wheel_material));
    MobilizedBody::Pin wheel(model.cart, Transform(R_J, axle), wheel_body, Transform(R_J));
    model.wheels.push_back(wheel);
    model.wheel_drives.push_back(addPrescribedSpeed(wheel, 1));
    m.shapes.push_back({std::string(i < 2 ? "front_" : "rear_") + (i % 2 ? "right" : "left") +
                            "_wheel",
                        wheel, Transform(), Vec3(r, r, spec.wheel_width / 2), true});
  }

  // The girdle slides along the cart's Y axis at the boom's end; q = height of its centre
  // (and of the joints A) above the axles.
  const Rotation x_to_y(Pi / 2, ZAxis);
  const Vec3 girdle_size(spec.girdle_length, spec.girdle_height, spec.girdle_width);
  model.girdle = MobilizedBody::Slider(model.cart, Transform(x_to_y, Vec3(spec.boom_length, 0, 0)),
                                       cuboidBody(spec.girdle_mass, girdle_size),
                                       Transform(x_to_y));
  m.shapes.push_back({"girdle", model.girdle, Transform(), girdle_size / 2, false});
  Force::MobilityLinearStop(m.forces, model.girdle, MobilizerQIndex(0), kStopStiffness,
                            kStopDissipation, spec.lowest_girdle - r, kGuideTop);

  model.left = addForelimb(m, model.girdle, Vec3(0, 0, -spec.girdle_width / 2), -1, "left",
                           spec.limb);
  model.right = addForelimb(m, model.girdle, Vec3(0, 0, spec.girdle_width / 2), +1, "right",
                            spec.limb);
  addFloor(m, spec.limb.friction_static, spec.limb.friction_dynamic, spec.limb.friction_viscous);

  const double girdle_q = spec.limb.restHeight() - r;
  const MobilizedBody cart = model.cart, girdle = model.girdle;
  const std::vector<MobilizedBody> wheels = model.wheels;
  m.finalize([&](State& s) {
    cart.setQToFitTranslation(s, Vec3(-spec.boom_length, r, 0));
    girdle.setOneQ(s, MobilizerQIndex(0), girdle_q);
    for (const auto& wheel : wheels) wheel.getMotion().disable(s);
  });
  return model;
}

}  // namespace gaitforge
