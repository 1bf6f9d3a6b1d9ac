#pragma once
// The energy ledger of a recorded run (sim/recorder.h channels): the mechanical energy at a
// row, for tests that close work = change in mechanical energy + dissipation.
#include <cstddef>

#include "gaitforge/sim/recorder.h"

namespace gaitforge {

inline double mechanicalEnergy(const Recorder& r, std::size_t row) {
  const auto& v = r.rows()[row];
  return v[r.column("kinetic_J")] + v[r.column("gravity_J")] + v[r.column("spring_J")] +
         v[r.column("contact_elastic_J")];
}

}  // namespace gaitforge
