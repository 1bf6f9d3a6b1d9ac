#pragma once
// How a phase is integrated: the integrator, its accuracy and the rate of recorded samples,
// with their study-file keys ([phase.simulation]).
#include <ostream>
#include <string>

#include "gaitforge/settings/settings_table.h"

namespace gaitforge {

enum class Integrator {
  RungeKuttaMerson,    // Simbody's default, 4th order with a 5th-order error estimate
  RungeKuttaFeldberg,
  RungeKutta3,
  SemiExplicitEuler2,
  Verlet,
  CPodes,              // Simbody's own BDF (SUNDIALS 2 inside Simbody)
  CvodeBdf,            // SUNDIALS 6 CVODE (sim/cvode_simulation.h)
  CvodeAdams,
};

struct IntegratorSettings {
  Integrator integrator = Integrator::RungeKuttaMerson;
  double accuracy = 1e-4;        // relative
  double output_rate_hz = 100.0; // recorded samples per simulated second
  // > 0: every step this long, the error control off (Simbody's integrators); 0 = steps chosen
  // by the error control for `accuracy`.
  double fixed_step = 0.0;       // s
  // Budgets of one simulation, beyond which it ends as failed (sim/simulation_guard.h): a
  // study with runaway genes is scored and counted, never hung. 0 steps = automatic.
  int max_steps = 0;
  double max_wall_time = 60.0;   // s of wall time
};

const SettingsTable<IntegratorSettings>& integratorSettingsTable();

// The name a study file writes ("RungeKuttaMerson", "CVODE_BDF").
std::string integratorName(Integrator integrator);
// For test output: the integrator by name.
inline void PrintTo(Integrator integrator, std::ostream* os) { *os << integratorName(integrator); }

}  // namespace gaitforge
