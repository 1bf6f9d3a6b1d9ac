#pragma once
// The spec of a catalog optimizer with its default settings, as the tests that run every
// optimizer on analytic problems use it: small GA and NSGA-II populations, so that a budget of
// a few hundred evaluations spans several generations.
#include "gaitforge/run/registry.h"

namespace gaitforge::test_support {

inline study::OptimizerSpec specFor(const study::OptimizerInfo& info) {
  study::OptimizerSpec spec;
  spec.name = info.name;
  spec.algorithm = info.name;
  spec.settings = info.settings.defaults();
  if (info.name == "ga") {
    spec.settings.numbers["population"] = 20;
    spec.settings.numbers["generations"] = 0;
  }
  if (info.name == "nsga2") spec.settings.numbers["population"] = 20;
  return spec;
}

}  // namespace gaitforge::test_support
