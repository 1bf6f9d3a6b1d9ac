#pragma once
// simulate() with SUNDIALS CVODE instead of a Simbody integrator: the Simbody system
// integrated as the ODE y' = f(t, y), y = [q, u, z].
//
// - Free mobilizers use Euler angles while CVODE runs (no quaternion normalization to
//   project); the final state handed back uses quaternions again, as every other integrator's.
// - Every right-hand side sets the state, applies the prescribed motions (the speed-controlled
//   joints' u = u(t)) and realizes Acceleration to read qdot, udot, zdot.
// - CVODE_BDF: BDF with Newton iterations on a dense Jacobian that CVODE builds by finite
//   differences (our models have no hand-written Jacobian); CVODE_Adams: Adams-Moulton with
//   fixed-point iterations (no Jacobian).
// - Tolerances: relative = absolute = settings.accuracy on every component (q in rad or m,
//   u in rad/s or m/s: all of order 0.01-10 in our models).
// - Observers see every internal step; the samples between steps are CVODE's interpolant,
//   so sampling does not shorten steps.
#include <string>
#include <vector>

#include "gaitforge/sim/simulation.h"

namespace gaitforge {

// True for the integrators this file handles.
bool isCvodeIntegrator(Integrator integrator);

SimulationStatus simulateWithCvode(const Mechanism& mechanism, double duration,
                                   const IntegratorSettings& settings,
                                   const std::vector<SimulationObserver*>& observers,
                                   SimTK::State* final_state);

}  // namespace gaitforge
