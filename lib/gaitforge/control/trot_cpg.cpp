#include "gaitforge/control/trot_cpg.h"

#include <cmath>
#include <utility>

#include "gaitforge/core/error.h"

namespace gaitforge {

using namespace SimTK;

namespace {
constexpr double kCorrectionScale = 0.5;  // rad, E of S(e) = E tanh(e / E)
}  // namespace

class LimbClocks::Impl : public Force::Custom::Implementation {
 public:
  Impl(const GeneralForceSubsystem& forces, const GroundContact& ground,
       std::vector<std::size_t> spheres, std::vector<double> offsets, double weight_share)
      : forces_(forces),
        ground_(ground),
        spheres_(std::move(spheres)),
        offsets_(std::move(offsets)),
        weight_share_(weight_share) {}

  int count() const { return static_cast<int>(spheres_.size()); }

  TrotCpgGains gains;

  void realizeTopology(State& s) const override {
    first_z_ = s.allocateZ(forces_.getMySubsystemIndex(), Vector(count(), 0.0));
  }
  void calcForce(const State&, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector&) const override {}
  Real calcPotentialEnergy(const State&) const override { return 0.0; }
  void realizeAcceleration(const State& s) const override {
    Vector& zdot = forces_.updZDot(s);
    for (int i = 0; i < count(); ++i) zdot[first_z_ + i] = rate(s, i);
  }

  double clock(const State& s, int limb) const { return forces_.getZ(s)[first_z_ + limb]; }
  void setClock(State& s, int limb, double tau) const { forces_.updZ(s)[first_z_ + limb] = tau; }

  double rate(const State& s, int limb) const {
    const double w = gains.omega;
    if (w <= 0.0) return 1.0;
    const double tau = clock(s, limb);
    double x = 0.0;
    if (gains.contact != 0.0) {
      const auto i = static_cast<std::size_t>(limb);
      const double load = ground_.normalForce(s, spheres_[i]) / weight_share_;
      x += gains.contact * load * std::cos(w * tau + offsets_[i] - gains.contact_phase);
    }
    if (gains.coupling != 0.0 && count() > 1) {
      double pull = 0.0;
      for (int j = 0; j < count(); ++j)
        if (j != limb) pull += std::sin(w * (clock(s, j) - tau));
      x += gains.coupling / static_cast<double>(count() - 1) * pull;
    }
    return 1.0 + std::tanh(x / w);
  }
  void setOffsets(std::vector<double> offsets) { offsets_ = std::move(offsets); }

 private:
  const GeneralForceSubsystem& forces_;
  const GroundContact& ground_;
  std::vector<std::size_t> spheres_;
  std::vector<double> offsets_;
  double weight_share_;
  mutable ZIndex first_z_;
};

LimbClocks::LimbClocks(GeneralForceSubsystem& forces, const GroundContact& ground,
                       std::vector<std::size_t> spheres, std::vector<double> offsets,
                       double weight_share) {
  GF_CHECK(weight_share > 0, "limb clocks: the weight must be positive");
  GF_CHECK(!spheres.empty() && spheres.size() == offsets.size(),
           "limb clocks: one foot and one offset per limb, got " << spheres.size() << " and "
                                                                  << offsets.size());
  impl_ = new Impl(forces, ground, std::move(spheres), std::move(offsets), weight_share);
  Force::Custom(forces, impl_);  // the subsystem takes ownership
}

void LimbClocks::setGains(const TrotCpgGains& gains) {
  GF_CHECK(std::isfinite(gains.omega) && std::isfinite(gains.contact) &&
               std::isfinite(gains.contact_phase) && std::isfinite(gains.coupling) &&
               std::isfinite(gains.heading) && std::isfinite(gains.roll),
           "limb clocks: gains must be finite");
  impl_->gains = gains;
}
void LimbClocks::setOffsets(std::vector<double> offsets) {
  GF_CHECK(static_cast<int>(offsets.size()) == impl_->count(),
           "limb clocks: " << offsets.size() << " offsets for " << impl_->count() << " limbs");
  impl_->setOffsets(std::move(offsets));
}
const TrotCpgGains& LimbClocks::gains() const { return impl_->gains; }
int LimbClocks::limbs() const { return impl_->count(); }
double LimbClocks::clock(const State& s, int limb) const { return impl_->clock(s, limb); }
double LimbClocks::rate(const State& s, int limb) const { return impl_->rate(s, limb); }
void LimbClocks::reset(State& s) const {
  for (int i = 0; i < impl_->count(); ++i) impl_->setClock(s, i, 0.0);
}
void LimbClocks::setClock(State& s, int limb, double tau) const {
  GF_CHECK(limb >= 0 && limb < impl_->count(),
           "limb clocks: limb " << limb << " out of range 0.." << impl_->count() - 1);
  impl_->setClock(s, limb, tau);
}

double torsoYaw(const MobilizedBody& torso, const State& s) {
  const Vec3 x = torso.getBodyRotation(s).x();
  return std::atan2(-x[2], x[0]);
}

TorsoErrors torsoErrors(const MobilizedBody& torso, const State& s, bool rates) {
  const Rotation& R = torso.getBodyRotation(s);
  const Vec3 x = R.x(), z = R.z();
  TorsoErrors e;
  e.heading = -x[2];
  e.roll = -z[1];
  if (rates) {
    const Vec3 w = torso.getBodyAngularVelocity(s);
    e.heading_rate = -(w % x)[2];
    e.roll_rate = -(w % z)[1];
  }
  return e;
}

namespace {

class CpgJointSpeed : public StateSpeed {
 public:
  CpgJointSpeed(const LimbClocks& clocks, int limb, std::unique_ptr<JointFunction> shape,
                CpgFeedback feedback, double side, const MobilizedBody& torso)
      : clocks_(clocks),
        limb_(limb),
        shape_(std::move(shape)),
        feedback_(feedback),
        side_(side),
        torso_(torso) {}

  double value(const State& s) const override {
    const double base = shape_ ? shape_->value(clocks_.clock(s, limb_)) : 0.0;
    if (feedback_ == CpgFeedback::None) return base;
    const TorsoErrors t = torsoErrors(torso_, s, false);
    const double e = feedback_ == CpgFeedback::Heading ? -t.heading : -t.roll;
    return base + side_ * gain() * kCorrectionScale * std::tanh(e / kCorrectionScale);
  }

  double derivative(const State& s) const override {
    const double base =
        shape_ ? shape_->derivative(clocks_.clock(s, limb_)) * clocks_.rate(s, limb_) : 0.0;
    if (feedback_ == CpgFeedback::None) return base;
    const TorsoErrors t = torsoErrors(torso_, s, true);
    const bool heading = feedback_ == CpgFeedback::Heading;
    const double e = heading ? -t.heading : -t.roll;
    const double e_dot = heading ? -t.heading_rate : -t.roll_rate;
    const double th = std::tanh(e / kCorrectionScale);
    return base + side_ * gain() * (1.0 - th * th) * e_dot;
  }

  std::unique_ptr<StateSpeed> clone() const override {
    return std::make_unique<CpgJointSpeed>(clocks_, limb_, shape_ ? shape_->clone() : nullptr,
                                           feedback_, side_, torso_);
  }

 private:
  double gain() const {
    return feedback_ == CpgFeedback::Heading ? clocks_.gains().heading : clocks_.gains().roll;
  }

  LimbClocks clocks_;  // a handle
  int limb_;
  std::unique_ptr<JointFunction> shape_;
  CpgFeedback feedback_;
  double side_;
  MobilizedBody torso_;
};

}  // namespace

std::unique_ptr<StateSpeed> cpgJointSpeed(const LimbClocks& clocks, int limb,
                                          std::unique_ptr<JointFunction> shape,
                                          CpgFeedback feedback, double side,
                                          const MobilizedBody& torso) {
  GF_CHECK(limb >= 0 && limb < clocks.limbs(),
           "limb clocks: limb " << limb << " out of range 0.." << clocks.limbs() - 1);
  return std::make_unique<CpgJointSpeed>(clocks, limb, std::move(shape), feedback, side, torso);
}

}  // namespace gaitforge
