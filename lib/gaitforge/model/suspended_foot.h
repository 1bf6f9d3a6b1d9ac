#pragma once
// A passive suspension ending in a sphere foot, as every limb of the thesis has (sections
// 2.4.3, 3.2.1): a slider along the limb's last link with a linear spring and damper across it
// and bump stops at its compressed and extended limits, carrying a sphere foot in contact with
// the ground (Mechanism::addGroundSphere). Spring length = rest length + the slider's q.
#include <string>

#include "gaitforge/sim/mechanism.h"

namespace gaitforge {

struct SuspendedFootSpec {
  double rest_length = 0.0;        // m, from the link's end to the foot's centre
  double stiffness = 0.0;          // N/m
  double damping = 0.0;            // N·s/m
  double min_fraction = 0.1;       // bump stop when compressed to this fraction of rest length
  double max_fraction = 1.5;       // and when extended to this fraction
  double foot_mass = 0.0;          // kg
  double foot_radius = 0.0;        // m
  GroundContactMaterial material;
};

// Adds the slider to `parent` at `p_end` (the link's end, parent frame), sliding along `along`,
// with the foot at rest length; registers the spring "<name>_spring" (or `spring_name`) and the
// foot in the mechanism. Returns the foot's body.
SimTK::MobilizedBody addSuspendedFoot(Mechanism& m, SimTK::MobilizedBody& parent,
                                      const SimTK::Vec3& p_end, const SimTK::UnitVec3& along,
                                      const SuspendedFootSpec& spec,
                                      const std::string& spring_name,
                                      const std::string& foot_name);

}  // namespace gaitforge
