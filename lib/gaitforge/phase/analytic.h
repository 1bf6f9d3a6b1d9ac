#pragma once
// The analytic test functions (opt/analytic.h) as a study phase: model "analytic", one cost
// per function, genes x0..x{dimension-1} given by the phase's dimension, min and max; no
// simulation.
#include "gaitforge/phase/descriptor.h"

namespace gaitforge {

PhaseDescriptor analyticDescriptor();

}  // namespace gaitforge
