#include "gaitforge/sim/cvode_simulation.h"
#include "gaitforge/sim/simulation_guard.h"

#include <cmath>
#include <exception>
#include <memory>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "gaitforge/core/error.h"

namespace gaitforge {

bool isCvodeIntegrator(Integrator integrator) {
  return integrator == Integrator::CvodeBdf || integrator == Integrator::CvodeAdams;
}

namespace {

// Owners of the SUNDIALS objects of one run, released in reverse order of creation.
struct SundialsRun {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector y_sample = nullptr;
  SUNMatrix jacobian = nullptr;
  SUNLinearSolver linear_solver = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  void* cvode = nullptr;

  ~SundialsRun() {
    if (cvode) CVodeFree(&cvode);
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (linear_solver) SUNLinSolFree(linear_solver);
    if (jacobian) SUNMatDestroy(jacobian);
    if (y_sample) N_VDestroy(y_sample);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }
};

// The Simbody side of the ODE: a working state whose q, u, z are CVODE's y.
struct OdeSystem {
  const SimTK::System* system = nullptr;
  SimTK::State work;  // Euler-angle layout
  int nq = 0, nu = 0, nz = 0;

  // Sets `s` to (t, y) with the prescribed speeds applied, realized to Position (prescribe()
  // leaves it there).
  void setState(double t, N_Vector y, SimTK::State& s) const {
    const double* v = N_VGetArrayPointer(y);
    s.updTime() = t;
    SimTK::Vector& q = s.updQ();
    for (int i = 0; i < nq; ++i) q[i] = v[i];
    SimTK::Vector& u = s.updU();
    for (int i = 0; i < nu; ++i) u[i] = v[nq + i];
    SimTK::Vector& z = s.updZ();
    for (int i = 0; i < nz; ++i) z[i] = v[nq + nu + i];
    system->prescribe(s);
  }
};

int rightHandSide(sunrealtype t, N_Vector y, N_Vector ydot, void* user_data) {
  auto* ode = static_cast<OdeSystem*>(user_data);
  try {
    ode->setState(t, y, ode->work);
    ode->system->realize(ode->work, SimTK::Stage::Acceleration);
    double* d = N_VGetArrayPointer(ydot);
    const SimTK::Vector& qdot = ode->work.getQDot();
    const SimTK::Vector& udot = ode->work.getUDot();
    const SimTK::Vector& zdot = ode->work.getZDot();
    for (int i = 0; i < ode->nq; ++i) d[i] = qdot[i];
    for (int i = 0; i < ode->nu; ++i) d[ode->nq + i] = udot[i];
    for (int i = 0; i < ode->nz; ++i) d[ode->nq + ode->nu + i] = zdot[i];
    for (int i = 0; i < ode->nq + ode->nu + ode->nz; ++i)
      if (!std::isfinite(d[i])) return 1;  // recoverable: CVODE retries with a smaller step
    return 0;
  } catch (const std::exception&) {
    return -1;  // unrecoverable: the run fails
  }
}

void silent(int, const char*, const char*, char*, void*) {}

// Simbody 3.7's convertToEulerAngles / convertToQuaternions convert q but leave u at zero
// (seen here: a thrown ball lost its speed). The layouts differ only in q, so u, z and the
// time are copied as they are.
void copySpeedsAndTime(const SimTK::State& from, SimTK::State& to) {
  to.updU() = from.getU();
  to.updZ() = from.getZ();
  to.updTime() = from.getTime();
}

void check(int flag, const char* what) {
  if (flag < 0) throw Error(std::string("CVODE: ") + what + " failed: " + CVodeGetReturnFlagName(flag));
}

}  // namespace

SimulationStatus simulateWithCvode(const Mechanism& mechanism, double duration,
                                   const IntegratorSettings& settings,
                                   const std::vector<SimulationObserver*>& observers,
                                   SimTK::State* final_state) {
  SimulationStatus status;
  const SimTK::MultibodySystem& system = mechanism.system;
  try {
    GF_CHECK(isCvodeIntegrator(settings.integrator), "not a CVODE integrator");
    OdeSystem ode;
    ode.system = &system;
    // (Already realized to Model: realizeModel() here would reset q and u to defaults.)
    mechanism.matter.convertToEulerAngles(mechanism.initialState(), ode.work);
    copySpeedsAndTime(mechanism.initialState(), ode.work);
    system.prescribe(ode.work);
    ode.nq = ode.work.getNQ();
    ode.nu = ode.work.getNU();
    ode.nz = ode.work.getNZ();
    const int n = ode.nq + ode.nu + ode.nz;

    SundialsRun run;
    if (SUNContext_Create(nullptr, &run.context) != 0) throw Error("CVODE: no SUNDIALS context");
    run.y = N_VNew_Serial(n, run.context);
    run.y_sample = N_VNew_Serial(n, run.context);
    {
      double* v = N_VGetArrayPointer(run.y);
      for (int i = 0; i < ode.nq; ++i) v[i] = ode.work.getQ()[i];
      for (int i = 0; i < ode.nu; ++i) v[ode.nq + i] = ode.work.getU()[i];
      for (int i = 0; i < ode.nz; ++i) v[ode.nq + ode.nu + i] = ode.work.getZ()[i];
    }
    const bool bdf = settings.integrator == Integrator::CvodeBdf;
    run.cvode = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, run.context);
    if (!run.cvode) throw Error("CVODE: CVodeCreate failed");
    const double t0 = ode.work.getTime();
    check(CVodeInit(run.cvode, rightHandSide, t0, run.y), "CVodeInit");
    check(CVodeSetUserData(run.cvode, &ode), "CVodeSetUserData");
    check(CVodeSStolerances(run.cvode, settings.accuracy, settings.accuracy), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(run.cvode, 1000000), "CVodeSetMaxNumSteps");
    // A right-hand side that keeps failing (NaN) would otherwise shrink the step until t + h
    // == t and stall there; below 1e-10 s the run fails instead.
    check(CVodeSetMinStep(run.cvode, 1e-10), "CVodeSetMinStep");
    // Failures are reported in the status, not printed.
    check(CVodeSetErrHandlerFn(run.cvode, silent, nullptr), "CVodeSetErrHandlerFn");
    check(CVodeSetMaxHnilWarns(run.cvode, -1), "CVodeSetMaxHnilWarns");
    check(CVodeSetStopTime(run.cvode, t0 + duration), "CVodeSetStopTime");
    if (bdf) {
      run.jacobian = SUNDenseMatrix(n, n, run.context);
      run.linear_solver = SUNLinSol_Dense(run.y, run.jacobian, run.context);
      check(CVodeSetLinearSolver(run.cvode, run.linear_solver, run.jacobian),
            "CVodeSetLinearSolver");
    } else {
      run.nonlinear_solver = SUNNonlinSol_FixedPoint(run.y, 0, run.context);
      check(CVodeSetNonlinearSolver(run.cvode, run.nonlinear_solver), "CVodeSetNonlinearSolver");
    }

    // The state observers see: the Euler-angle layout, realized to Velocity.
    SimTK::State seen = ode.work;
    system.realize(seen, SimTK::Stage::Velocity);
    for (auto* o : observers) { o->onStep(seen); o->onSample(seen); }

    bool sampling = false;
    for (auto* o : observers) sampling = sampling || o->wantsSamples();
    const double sample_dt = 1.0 / settings.output_rate_hz;
    long next_sample = 1;
    auto sampleTime = [&](long k) { return t0 + std::min(duration, k * sample_dt); };
    double t = t0;
    SimulationGuard guard(settings, duration);
    long calls = 0;  // one internal step each (CV_ONE_STEP)
    // CVODE stops at each of the mechanism's step breaks in turn (sim/mechanism.h).
    std::size_t next_break = 0;
    auto stopAtNextBreak = [&]() {
      const auto& breaks = mechanism.step_breaks;
      while (next_break < breaks.size() && breaks[next_break] <= t + 1e-12) ++next_break;
      const bool before_end = next_break < breaks.size() && breaks[next_break] < t0 + duration;
      check(CVodeSetStopTime(run.cvode, before_end ? breaks[next_break] : t0 + duration),
            "CVodeSetStopTime");
    };
    stopAtNextBreak();
    while (true) {
      const int flag = CVode(run.cvode, t0 + duration, run.y, &t, CV_ONE_STEP);
      if (flag == CV_TSTOP_RETURN) stopAtNextBreak();
      if (flag < 0) {
        status.outcome = SimulationOutcome::Failed;
        status.failure = std::string("CVODE: ") + CVodeGetReturnFlagName(flag);
        break;
      }
      status.failure = guard.check(++calls, t - t0);
      if (!status.failure.empty()) {
        status.outcome = SimulationOutcome::Failed;
        break;
      }
      // Samples strictly inside the step come from CVODE's interpolant.
      while (sampling && next_sample * sample_dt < duration &&
             sampleTime(next_sample) < t - 1e-12) {
        check(CVodeGetDky(run.cvode, sampleTime(next_sample), 0, run.y_sample), "CVodeGetDky");
        ode.setState(sampleTime(next_sample), run.y_sample, seen);
        system.realize(seen, SimTK::Stage::Velocity);
        for (auto* o : observers) o->onSample(seen);
        ++next_sample;
      }
      ode.setState(t, run.y, seen);
      if (!stateIsFinite(seen)) {
        status.outcome = SimulationOutcome::Failed;
        status.failure = "state became NaN or infinite";
        break;
      }
      system.realize(seen, SimTK::Stage::Velocity);
      bool stop = false;
      for (auto* o : observers) {
        o->onStep(seen);
        if (o->shouldTerminate(seen)) stop = true;
      }
      const bool at_end = t >= t0 + duration - 1e-12;
      if (std::abs(t - sampleTime(next_sample)) < 1e-12 || at_end) {
        for (auto* o : observers) o->onSample(seen);
        ++next_sample;
      }
      if (stop) { status.outcome = SimulationOutcome::Terminated; break; }
      if (at_end) break;
    }
    long steps = 0;
    CVodeGetNumSteps(run.cvode, &steps);
    status.steps = steps;
    long error_test_failures = 0;
    CVodeGetNumErrTestFails(run.cvode, &error_test_failures);
    status.rejected_steps = error_test_failures;
    long rhs_calls = 0;
    CVodeGetNumRhsEvals(run.cvode, &rhs_calls);
    status.integrator_realizations = rhs_calls;
    status.end_time = t - t0;
    if (final_state) {
      mechanism.matter.convertToQuaternions(seen, *final_state);
      copySpeedsAndTime(seen, *final_state);
      system.realize(*final_state, SimTK::Stage::Velocity);
    }
  } catch (const std::exception& e) {
    status.outcome = SimulationOutcome::Failed;
    status.failure = e.what();
  }
  return status;
}

}  // namespace gaitforge
