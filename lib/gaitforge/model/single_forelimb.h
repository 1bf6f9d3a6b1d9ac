#pragma once
// One forelimb standing up (thesis section 3.3): a support holds the limb at the scapula-body
// joint A, starting at (x0, y0) = (0, rest height). The support moves freely in the sagittal
// plane (x and y) but does not turn or move sideways, so A can rise and shift while the limb's
// orientation stays the one its joints prescribe. The support has no mass (the thesis treats
// its joints as massless): the limb's own weight rests on its foot.
#include <memory>

#include "gaitforge/model/forelimb.h"

namespace gaitforge {

struct SingleForelimb {
  std::unique_ptr<Mechanism> mechanism;
  SimTK::MobilizedBody support;   // carries A; translates in x and y
  Forelimb limb;
};

// Builds the model at the rest posture (all joint angles 0) with the foot's lowest point on the
// ground and the spring at its rest length. Throws gaitforge::Error for an invalid spec.
SingleForelimb buildSingleForelimb(const ForelimbSpec& spec);

}  // namespace gaitforge
