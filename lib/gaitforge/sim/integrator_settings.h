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
  CvodeBdf,            // SUNDIALS 6 CVODE (sim/sundials_simulation.h)
  CvodeAdams,
  // SUNDIALS 6 ARKODE's explicit Runge-Kutta methods (ERKStep), by order and embedding.
  // Not Heun-Euler: ERKStep 6.4 takes any table whose last stage is at the step's end for
  // first-same-as-last and reuses that stage as the next step's first (fixed in SUNDIALS
  // 6.7); Heun-Euler's is not, so it would integrate another, wrong method.
  ArkodeBs3,           // Bogacki-Shampine 3(2), 4 stages, first same as last
  ArkodeZonneveld4,    // Zonneveld 4(3), 5 stages
  ArkodeDp5,           // Dormand-Prince 5(4), 7 stages, first same as last
  // The classical 4th-order Runge-Kutta method with a 3rd-order embedding through a fifth,
  // first-same-as-last stage at the step's end (sim/sundials_simulation.cpp): 4 new stages
  // per step, and the classical method's stability on the imaginary axis (2.83, against
  // BS3's 1.73 for 3 stages), which is what bounds the steps on a bouncing foot.
  ArkodeRk4,
};

// How ARKODE measures a step's error estimate against the tolerances: SUNDIALS's weighted
// root mean square over all states, or the largest weighted component (as Simbody's integrators
// offer with setUseInfinityNorm). On our models a few contact states carry the error among a
// hundred, so the RMS divides it by about ten.
enum class ErrorNorm { Rms, Max };

// ARKODE's step-size controllers (ERKStepSetAdaptivityMethod), with its default parameters.
enum class StepController { Pid, Pi, I, ExplicitGustafsson };

struct IntegratorSettings {
  Integrator integrator = Integrator::RungeKuttaMerson;
  double accuracy = 1e-4;        // relative
  double output_rate_hz = 100.0; // recorded samples per simulated second
  // > 0: every step this long, the error control off (Simbody's integrators); 0 = steps chosen
  // by the error control for `accuracy`.
  double fixed_step = 0.0;       // s
  // > 0: no step longer than this (s); 0 = no limit.
  double max_step = 0.0;
  // The SUNDIALS integrators' absolute tolerance on every state; 0 = `accuracy` (their
  // default). Simbody's integrators have one accuracy and refuse it.
  double absolute_accuracy = 0.0;
  StepController step_controller = StepController::Pid;  // ARKODE only
  ErrorNorm error_norm = ErrorNorm::Rms;                  // ARKODE only
  // Budgets of one simulation, beyond which it ends as failed (sim/simulation_guard.h): a
  // study with runaway genes is scored and counted, never hung. 0 steps = automatic.
  int max_steps = 0;
  double max_wall_time = 60.0;   // s of wall time
};

const SettingsTable<IntegratorSettings>& integratorSettingsTable();

// The name a study file writes ("RungeKuttaMerson", "CVODE_BDF").
std::string integratorName(Integrator integrator);
// True for SUNDIALS CVODE's methods, ARKODE's, and either.
bool isCvodeIntegrator(Integrator integrator);
bool isArkodeIntegrator(Integrator integrator);
inline bool isSundialsIntegrator(Integrator integrator) {
  return isCvodeIntegrator(integrator) || isArkodeIntegrator(integrator);
}

// For test output: the integrator by name.
inline void PrintTo(Integrator integrator, std::ostream* os) { *os << integratorName(integrator); }

}  // namespace gaitforge
