#include "gaitforge/sim/body_pushes.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"

namespace gaitforge {

using namespace SimTK;

class BodyPushes::Impl : public Force::Custom::Implementation {
 public:
  explicit Impl(const MobilizedBody& body) : body_(body) {}

  std::vector<Push> pushes;

  Vec3 force(double t) const {
    Vec3 f(0);
    // A half sine of peak P over d has integral 2 P d / pi: P = pi J / (2 d).
    for (const Push& p : pushes)
      if (t > p.start && t < p.start + p.duration)
        f += (Pi / (2 * p.duration)) * std::sin(Pi * (t - p.start) / p.duration) * p.impulse;
    return f;
  }

  void calcForce(const State& s, Vector_<SpatialVec>& bodyForces, Vector_<Vec3>&,
                 Vector&) const override {
    if (pushes.empty()) return;
    const Vec3 f = force(s.getTime());
    if (f != Vec3(0)) body_.applyForceToBodyPoint(s, Vec3(0), f, bodyForces);
  }
  Real calcPotentialEnergy(const State&) const override { return 0.0; }
  // The force depends on time alone.
  bool dependsOnlyOnPositions() const override { return false; }

 private:
  MobilizedBody body_;
};

BodyPushes::BodyPushes(Mechanism& mechanism, const MobilizedBody& body)
    : impl_(new Impl(body)), step_breaks_(&mechanism.step_breaks) {
  Force::Custom(mechanism.forces, impl_);  // the subsystem takes ownership
}

void BodyPushes::setPushes(const std::vector<Push>& pushes) {
  for (const Push& p : pushes)
    GF_CHECK(p.duration > 0 && std::isfinite(p.duration) && std::isfinite(p.start) &&
                 p.impulse.isFinite(),
             "push: needs a positive duration and finite start and impulse");
  impl_->pushes = pushes;
  step_breaks_->clear();
  for (const Push& p : pushes) {
    // Its middle too: an implicit multistep method evaluates the force at a step's end only,
    // where a half sine from start to end is zero.
    for (double at : {0.0, 0.5, 1.0}) step_breaks_->push_back(p.start + at * p.duration);
  }
  std::sort(step_breaks_->begin(), step_breaks_->end());
}

Vec3 BodyPushes::force(double t) const { return impl_->force(t); }

}  // namespace gaitforge
