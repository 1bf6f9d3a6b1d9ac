#include "gaitforge/model/single_forelimb.h"

namespace gaitforge {

using namespace SimTK;

SingleForelimb buildSingleForelimb(const ForelimbSpec& spec) {
  spec.validate();
  SingleForelimb model;
  model.mechanism = std::make_unique<Mechanism>(spec.contact);
  Mechanism& m = *model.mechanism;

  // Two massless sliders: along X from the ground, then along Y (a slider moves along its
  // frames' X axis, so the second one's frames are turned by 90 degrees about Z).
  MobilizedBody::Slider along_x(m.matter.Ground(), Transform(), Body::Massless(), Transform());
  const Rotation x_to_y(Pi / 2, ZAxis);
  model.support = MobilizedBody::Slider(along_x, Transform(x_to_y, Vec3(0, spec.restHeight(), 0)),
                                        Body::Massless(), Transform(x_to_y));
  model.limb = addForelimb(m, model.support, Vec3(0), +1, "limb", spec);
  m.finalize([](State&) {});  // q = 0 is the rest posture
  return model;
}

}  // namespace gaitforge
