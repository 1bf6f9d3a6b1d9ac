#include "gaitforge/model/forelimb_cart.h"

#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/functions/speed_ramp.h"
#include "gaitforge/model/inertia.h"

namespace gaitforge {

using namespace SimTK;

namespace {
constexpr double kStopStiffness = 100.0;  // N·m/rad, hinge bump stops
constexpr double kStopDissipation = 1.0;
constexpr double kPostWidth = 0.01;       // m, the hinge's post and the torso beam (drawing)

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
        {torso_length, "torso_length"}, {pitch_limit_deg, "pitch_limit_deg"},
        {girdle_mass, "girdle_mass"},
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
  GF_CHECK(hinge_height >= 0, "forelimb_cart: hinge_height must not be negative");
  GF_CHECK(hingeHeight() > wheel_radius + body_height / 2,
           "forelimb_cart: the hinge must be above the cart's body");
}

double ForelimbCartSpec::hingeHeight() const {
  return hinge_height > 0 ? hinge_height : limb.restHeight();
}

double ForelimbCartSpec::totalMass() const {
  return body_mass + 4 * wheel_mass + girdle_mass + 2 * limb.limbMass();
}

void ForelimbCart::setWheelsDriven(State& s, double speed) const {
  // Each wheel ramps from the speed it turns at in `s` (a phase may start rolling).
  for (std::size_t i = 0; i < wheels.size(); ++i) {
    const double now = wheels[i].getOneU(s, MobilizerUIndex(0));
    wheel_drives[i]->setFunction(0, std::make_unique<SpeedRamp>(now, speed, wheel_ramp_s_));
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
  model.mechanism = std::make_unique<Mechanism>(spec.limb.contact);
  Mechanism& m = *model.mechanism;
  const double r = spec.wheel_radius;

  // The cart's frame: origin at its centre, at the height of the axles.
  const Vec3 body_size(spec.body_length, spec.body_height, spec.body_width);
  model.cart = MobilizedBody::Free(m.matter.Ground(), Transform(),
                                   cuboidBody(spec.body_mass, body_size), Transform());
  m.shapes.push_back({"cart", model.cart, Transform(), body_size / 2, false});
  const double post = spec.hingeHeight() - r;  // hinge above the cart's origin
  m.shapes.push_back({"post", model.cart, Transform(Vec3(0, post / 2, 0)),
                      Vec3(kPostWidth / 2, post / 2, kPostWidth / 2), false});

  // Wheels: pins about the lateral axis, frames turned by Rx(pi) so + rolls forward. The
  // contact surface is a sphere of the wheel's radius: on flat ground it touches at the same
  // point as the cylinder would, and a sphere on the plane is closed form.
  GroundContactMaterial wheel_material = spec.limb.contact.material;
  wheel_material.stiffness = spec.wheel_contact_stiffness;
  wheel_material.dissipation = spec.wheel_contact_dissipation;
  const Rotation R_J(Pi, XAxis);
  const double z_wheel = spec.body_width / 2 + spec.wheel_gap + spec.wheel_width / 2;
  for (int i = 0; i < 4; ++i) {
    const Vec3 axle((i < 2 ? 1 : -1) * spec.wheelbase / 2, 0, (i % 2 ? 1 : -1) * z_wheel);
    Body::Rigid wheel_body(MassProperties(
        spec.wheel_mass, Vec3(0), cylinderInertia(spec.wheel_mass, r, spec.wheel_width)));
    MobilizedBody::Pin wheel(model.cart, Transform(R_J, axle), wheel_body, Transform(R_J));
    m.addGroundSphere(wheel, Vec3(0), r, wheel_material);
    model.wheels.push_back(wheel);
    model.wheel_drives.push_back(addPrescribedSpeed(wheel, 1));
    const std::string name =
        std::string(i < 2 ? "front_" : "rear_") + (i % 2 ? "right" : "left") + "_wheel";
    // Written and integrated like a joint: a driven wheel's work enters the energy ledger.
    m.drives.push_back({name, wheel, model.wheel_drives.back(), {"spin"}});
    m.shapes.push_back({name, wheel, Transform(), Vec3(r, r, spec.wheel_width / 2), true});
  }

  // Torso and girdle: one body on the hinge, its origin at the girdle's centre; q = 0 holds
  // the torso level, + pitches it nose up (the limbs' convention).
  const Vec3 girdle_size(spec.girdle_length, spec.girdle_height, spec.girdle_width);
  model.girdle = MobilizedBody::Pin(model.cart, Transform(Vec3(0, post, 0)),
                                    cuboidBody(spec.girdle_mass, girdle_size),
                                    Transform(Vec3(-spec.torso_length, 0, 0)));
  m.shapes.push_back({"girdle", model.girdle, Transform(), girdle_size / 2, false});
  m.shapes.push_back({"torso", model.girdle, Transform(Vec3(-spec.torso_length / 2, 0, 0)),
                      Vec3(spec.torso_length / 2, kPostWidth / 2, kPostWidth / 2), false});
  const double limit = spec.pitch_limit_deg * Pi / 180;
  const Force::MobilityLinearStop stop(m.forces, model.girdle, MobilizerQIndex(0), kStopStiffness,
                                      kStopDissipation, -limit, limit);
  m.stops.push_back({model.girdle, MobilizerQIndex(0), stop});

  model.left = addForelimb(m, model.girdle, Vec3(0, 0, -spec.girdle_width / 2), -1, "left",
                           spec.limb);
  model.right = addForelimb(m, model.girdle, Vec3(0, 0, spec.girdle_width / 2), +1, "right",
                            spec.limb);

  // At rest the girdle is at the limbs' rest height: with the default hinge the torso is level;
  // a higher hinge (a test lifting the limbs) lifts the whole front with it.
  const MobilizedBody cart = model.cart;
  const std::vector<MobilizedBody> wheels = model.wheels;
  m.finalize([&](State& s) {
    cart.setQToFitTranslation(s, Vec3(-spec.torso_length, r, 0));
    for (const auto& wheel : wheels) wheel.getMotion().disable(s);
  });
  return model;
}

}  // namespace gaitforge
