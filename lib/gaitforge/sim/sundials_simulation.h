#pragma once
// simulate() with SUNDIALS 6 instead of a Simbody integrator: the Simbody system integrated
// as the ODE y' = f(t, y), y = [q, u, z], by CVODE (BDF, Adams) or by ARKODE's explicit
// Runge-Kutta methods (ERKStep).
//
// - Free mobilizers use Euler angles while SUNDIALS runs (no quaternion normalization to
//   project); the final state handed back uses quaternions again, as every other integrator's.
// - Every right-hand side sets the state, applies the prescribed motions (the speed-controlled
//   joints' u = u(t)) and realizes Acceleration to read qdot, udot, zdot.
// - CVODE_BDF: BDF with Newton iterations on a dense Jacobian that CVODE builds by finite
//   differences (our models have no hand-written Jacobian); CVODE_Adams: Adams-Moulton with
//   fixed-point iterations (no Jacobian).
// - ARKODE_*: one Butcher table each with its embedded error estimate; the step-size
//   controller is the study's `step_controller` (ARKODE's PID by default).
// - Tolerances: relative = settings.accuracy, absolute = settings.absolute_accuracy (or the
//   accuracy when that is 0) on every component (q in rad or m, u in rad/s or m/s: all of
//   order 0.01-10 in our models). A maximum step when settings.max_step > 0.
// - Observers see every internal step; the samples between steps come from the integrator's
//   interpolant, so sampling does not shorten steps.
#include <string>
#include <vector>

#include "gaitforge/sim/simulation.h"

namespace gaitforge {

SimulationStatus simulateWithSundials(const Mechanism& mechanism, double duration,
                                      const IntegratorSettings& settings,
                                      const std::vector<SimulationObserver*>& observers,
                                      SimTK::State* final_state);

}  // namespace gaitforge
