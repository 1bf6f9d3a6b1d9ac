#include "gaitforge/sim/sundials_simulation.h"
#include "gaitforge/sim/simulation_guard.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include "gaitforge/core/error.h"

namespace gaitforge {

namespace {

// Owners of the SUNDIALS vectors of one run, released in reverse order of creation.
struct SundialsRun {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector y_sample = nullptr;
  N_Vector y_end = nullptr;  // the last accepted step's state

  ~SundialsRun() {
    if (y_end) N_VDestroy(y_end);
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

  // True when the working state is (t, y) to the bit: the right-hand side's last call was at
  // the step's end (a first-same-as-last method's last stage, or ARKODE's derivative for the
  // interpolant), so `work` is already realized to Acceleration there.
  bool workIsAt(double t, N_Vector y) const {
    if (work.getTime() != t) return false;
    const double* v = N_VGetArrayPointer(y);
    const SimTK::Vector& q = work.getQ();
    for (int i = 0; i < nq; ++i) if (q[i] != v[i]) return false;
    const SimTK::Vector& u = work.getU();
    for (int i = 0; i < nu; ++i) if (u[i] != v[nq + i]) return false;
    const SimTK::Vector& z = work.getZ();
    for (int i = 0; i < nz; ++i) if (z[i] != v[nq + nu + i]) return false;
    return work.getSystemStage() >= SimTK::Stage::Acceleration;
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

// The largest weighted component, in place of SUNDIALS's weighted RMS (ErrorNorm::Max).
sunrealtype maxWeightedNorm(N_Vector x, N_Vector w) {
  const sunindextype n = N_VGetLength(x);
  const double* xv = N_VGetArrayPointer(x);
  const double* wv = N_VGetArrayPointer(w);
  double largest = 0.0;
  for (sunindextype i = 0; i < n; ++i) largest = std::max(largest, std::abs(xv[i] * wv[i]));
  return largest;
}

double absoluteTolerance(const IntegratorSettings& settings) {
  return settings.absolute_accuracy > 0 ? settings.absolute_accuracy : settings.accuracy;
}

// Simbody 3.7's convertToEulerAngles / convertToQuaternions convert q but leave u at zero
// (seen here: a thrown ball lost its speed). The layouts differ only in q, so u, z and the
// time are copied as they are.
void copySpeedsAndTime(const SimTK::State& from, SimTK::State& to) {
  to.updU() = from.getU();
  to.updZ() = from.getZ();
  to.updTime() = from.getTime();
}

// One SUNDIALS time stepper in one-step mode: what the simulation loop below needs of it.
class Stepper {
 public:
  enum class Result { Step, StopTime, Failed };
  virtual ~Stepper() = default;
  // One internal step towards `tout` (never past the stop time): y and t are its end.
  virtual Result step(double tout, N_Vector y, double* t) = 0;
  virtual void setStopTime(double t) = 0;
  // The interpolant at t inside the last step.
  virtual void interpolate(double t, N_Vector y) = 0;
  // Why the last step() failed.
  virtual std::string failure() const = 0;
  // Accepted and rejected steps, right-hand-side calls.
  virtual void count(SimulationStatus& status) const = 0;
};

class CvodeStepper : public Stepper {
 public:
  CvodeStepper(const IntegratorSettings& settings, OdeSystem& ode, double t0, N_Vector y,
               SUNContext context) {
    const bool bdf = settings.integrator == Integrator::CvodeBdf;
    mem_ = CVodeCreate(bdf ? CV_BDF : CV_ADAMS, context);
    if (!mem_) throw Error("CVODE: CVodeCreate failed");
    check(CVodeInit(mem_, rightHandSide, t0, y), "CVodeInit");
    check(CVodeSetUserData(mem_, &ode), "CVodeSetUserData");
    check(CVodeSStolerances(mem_, settings.accuracy, absoluteTolerance(settings)),
          "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem_, 1000000), "CVodeSetMaxNumSteps");
    // A right-hand side that keeps failing (NaN) would otherwise shrink the step until t + h
    // == t and stall there; below 1e-10 s the run fails instead.
    check(CVodeSetMinStep(mem_, 1e-10), "CVodeSetMinStep");
    if (settings.max_step > 0) check(CVodeSetMaxStep(mem_, settings.max_step), "CVodeSetMaxStep");
    // Failures are reported in the status, not printed.
    check(CVodeSetErrHandlerFn(mem_, silent, nullptr), "CVodeSetErrHandlerFn");
    check(CVodeSetMaxHnilWarns(mem_, -1), "CVodeSetMaxHnilWarns");
    const int n = static_cast<int>(N_VGetLength(y));
    if (bdf) {
      jacobian_ = SUNDenseMatrix(n, n, context);
      linear_solver_ = SUNLinSol_Dense(y, jacobian_, context);
      check(CVodeSetLinearSolver(mem_, linear_solver_, jacobian_), "CVodeSetLinearSolver");
    } else {
      nonlinear_solver_ = SUNNonlinSol_FixedPoint(y, 0, context);
      check(CVodeSetNonlinearSolver(mem_, nonlinear_solver_), "CVodeSetNonlinearSolver");
    }
  }
  ~CvodeStepper() override {
    if (mem_) CVodeFree(&mem_);
    if (nonlinear_solver_) SUNNonlinSolFree(nonlinear_solver_);
    if (linear_solver_) SUNLinSolFree(linear_solver_);
    if (jacobian_) SUNMatDestroy(jacobian_);
  }
  Result step(double tout, N_Vector y, double* t) override {
    flag_ = CVode(mem_, tout, y, t, CV_ONE_STEP);
    return flag_ < 0 ? Result::Failed : flag_ == CV_TSTOP_RETURN ? Result::StopTime : Result::Step;
  }
  void setStopTime(double t) override { check(CVodeSetStopTime(mem_, t), "CVodeSetStopTime"); }
  void interpolate(double t, N_Vector y) override { check(CVodeGetDky(mem_, t, 0, y), "CVodeGetDky"); }
  std::string failure() const override {
    return std::string("CVODE: ") + CVodeGetReturnFlagName(flag_);
  }
  void count(SimulationStatus& status) const override {
    long steps = 0, error_test_failures = 0, rhs_calls = 0;
    CVodeGetNumSteps(mem_, &steps);
    CVodeGetNumErrTestFails(mem_, &error_test_failures);
    CVodeGetNumRhsEvals(mem_, &rhs_calls);
    status.steps = steps;
    status.rejected_steps = error_test_failures;
    status.integrator_realizations = rhs_calls;
  }

 private:
  static void check(int flag, const char* what) {
    if (flag < 0)
      throw Error(std::string("CVODE: ") + what + " failed: " + CVodeGetReturnFlagName(flag));
  }
  void* mem_ = nullptr;
  SUNMatrix jacobian_ = nullptr;
  SUNLinearSolver linear_solver_ = nullptr;
  SUNNonlinearSolver nonlinear_solver_ = nullptr;
  int flag_ = 0;
};

// ARKODE_RK4's table. Stages 1-4 are the classical method (c = 0, 1/2, 1/2, 1; b = 1/6, 1/3,
// 1/3, 1/6); stage 5 is the derivative at the new solution (its row of A is b), which the next
// step reuses as its first. The embedding d = (1/6, 1/3, 1/3, 0, 1/6) meets the four
// 3rd-order conditions (sum d = 1, sum d c = 1/2, sum d c^2 = 1/3, sum d A c = 1/6) and two of
// the four of 4th order (sum d c^3 = 1/4, sum d c A c = 1/8), so the error estimate,
// h/6 (k4 - k5), the derivative at the end from the 4th stage's predictor against the one
// from the solution, is small.
ARKodeButcherTable classicalRk4WithEmbedding() {
  sunrealtype c[5] = {0.0, 0.5, 0.5, 1.0, 1.0};
  sunrealtype A[25] = {0.0,       0.0,       0.0,       0.0,       0.0,  //
                       0.5,       0.0,       0.0,       0.0,       0.0,  //
                       0.0,       0.5,       0.0,       0.0,       0.0,  //
                       0.0,       0.0,       1.0,       0.0,       0.0,  //
                       1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 0.0};
  sunrealtype b[5] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 0.0};
  sunrealtype d[5] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 0.0, 1.0 / 6.0};
  return ARKodeButcherTable_Create(5, 4, 3, c, A, b, d);
}

ARKODE_ERKTableID butcherTable(Integrator integrator) {
  switch (integrator) {
    case Integrator::ArkodeBs3: return ARKODE_BOGACKI_SHAMPINE_4_2_3;
    case Integrator::ArkodeZonneveld4: return ARKODE_ZONNEVELD_5_3_4;
    case Integrator::ArkodeDp5: return ARKODE_DORMAND_PRINCE_7_4_5;
    default: throw Error("not an ARKODE integrator: " + integratorName(integrator));
  }
}

int adaptivityMethod(StepController controller) {
  switch (controller) {
    case StepController::Pid: return ARK_ADAPT_PID;
    case StepController::Pi: return ARK_ADAPT_PI;
    case StepController::I: return ARK_ADAPT_I;
    case StepController::ExplicitGustafsson: return ARK_ADAPT_EXP_GUS;
  }
  return ARK_ADAPT_PID;
}

class ErkStepper : public Stepper {
 public:
  ErkStepper(const IntegratorSettings& settings, OdeSystem& ode, double t0, N_Vector y,
             SUNContext context) {
    // ERKStep clones its vectors from y, operations included.
    if (settings.error_norm == ErrorNorm::Max) y->ops->nvwrmsnorm = maxWeightedNorm;
    mem_ = ERKStepCreate(rightHandSide, t0, y, context);
    if (!mem_) throw Error("ARKODE: ERKStepCreate failed");
    check(ERKStepSetUserData(mem_, &ode), "ERKStepSetUserData");
    if (settings.integrator == Integrator::ArkodeRk4) {
      ARKodeButcherTable table = classicalRk4WithEmbedding();  // ERKStep keeps a copy
      const int flag = ERKStepSetTable(mem_, table);
      ARKodeButcherTable_Free(table);
      check(flag, "ERKStepSetTable");
    } else {
      check(ERKStepSetTableNum(mem_, butcherTable(settings.integrator)), "ERKStepSetTableNum");
    }
    check(ERKStepSStolerances(mem_, settings.accuracy, absoluteTolerance(settings)),
          "ERKStepSStolerances");
    // The controller's own default parameters (idefault = 1), driven by the embedding's
    // order (pq = 0), as ARKODE does unless told otherwise.
    check(ERKStepSetAdaptivityMethod(mem_, adaptivityMethod(settings.step_controller), 1, 0,
                                     nullptr),
          "ERKStepSetAdaptivityMethod");
    check(ERKStepSetMaxNumSteps(mem_, 1000000), "ERKStepSetMaxNumSteps");
    check(ERKStepSetMinStep(mem_, 1e-10), "ERKStepSetMinStep");  // as CVODE's, above
    if (settings.max_step > 0) check(ERKStepSetMaxStep(mem_, settings.max_step), "ERKStepSetMaxStep");
    check(ERKStepSetErrHandlerFn(mem_, silent, nullptr), "ERKStepSetErrHandlerFn");
    check(ERKStepSetMaxHnilWarns(mem_, -1), "ERKStepSetMaxHnilWarns");
  }
  ~ErkStepper() override {
    if (mem_) ERKStepFree(&mem_);
  }
  Result step(double tout, N_Vector y, double* t) override {
    flag_ = ERKStepEvolve(mem_, tout, y, t, ARK_ONE_STEP);
    return flag_ < 0 ? Result::Failed : flag_ == ARK_TSTOP_RETURN ? Result::StopTime : Result::Step;
  }
  void setStopTime(double t) override { check(ERKStepSetStopTime(mem_, t), "ERKStepSetStopTime"); }
  void interpolate(double t, N_Vector y) override {
    check(ERKStepGetDky(mem_, t, 0, y), "ERKStepGetDky");
  }
  std::string failure() const override {
    return std::string("ARKODE: ") + ERKStepGetReturnFlagName(flag_);
  }
  void count(SimulationStatus& status) const override {
    long steps = 0, error_test_failures = 0, rhs_calls = 0;
    ERKStepGetNumSteps(mem_, &steps);
    ERKStepGetNumErrTestFails(mem_, &error_test_failures);
    ERKStepGetNumRhsEvals(mem_, &rhs_calls);
    status.steps = steps;
    status.rejected_steps = error_test_failures;
    status.integrator_realizations = rhs_calls;
  }

 private:
  static void check(int flag, const char* what) {
    if (flag < 0)
      throw Error(std::string("ARKODE: ") + what + " failed: " + ERKStepGetReturnFlagName(flag));
  }
  void* mem_ = nullptr;
  int flag_ = 0;
};

std::unique_ptr<Stepper> makeStepper(const IntegratorSettings& settings, OdeSystem& ode,
                                     double t0, N_Vector y, SUNContext context) {
  if (isCvodeIntegrator(settings.integrator))
    return std::make_unique<CvodeStepper>(settings, ode, t0, y, context);
  return std::make_unique<ErkStepper>(settings, ode, t0, y, context);
}

}  // namespace

SimulationStatus simulateWithSundials(const Mechanism& mechanism, double duration,
                                      const IntegratorSettings& settings,
                                      const std::vector<SimulationObserver*>& observers,
                                      SimTK::State* final_state) {
  SimulationStatus status;
  const SimTK::MultibodySystem& system = mechanism.system;
  try {
    GF_CHECK(isSundialsIntegrator(settings.integrator), "not a SUNDIALS integrator");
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
    if (SUNContext_Create(nullptr, &run.context) != 0) throw Error("no SUNDIALS context");
    run.y = N_VNew_Serial(n, run.context);
    run.y_sample = N_VNew_Serial(n, run.context);
    run.y_end = N_VNew_Serial(n, run.context);
    {
      double* v = N_VGetArrayPointer(run.y);
      for (int i = 0; i < ode.nq; ++i) v[i] = ode.work.getQ()[i];
      for (int i = 0; i < ode.nu; ++i) v[ode.nq + i] = ode.work.getU()[i];
      for (int i = 0; i < ode.nz; ++i) v[ode.nq + ode.nu + i] = ode.work.getZ()[i];
    }
    const double t0 = ode.work.getTime();
    const std::unique_ptr<Stepper> stepper = makeStepper(settings, ode, t0, run.y, run.context);

    // The state observers see: the Euler-angle layout, realized to Velocity.
    SimTK::State seen = ode.work;
    system.realize(seen, SimTK::Stage::Velocity);
    for (auto* o : observers) { o->onStep(seen); o->onSample(seen); }

    bool sampling = false;
    for (auto* o : observers) sampling = sampling || o->wantsSamples();
    const double sample_dt = 1.0 / settings.output_rate_hz;
    long next_sample = 1;
    auto sampleTime = [&](long k) { return t0 + std::min(duration, k * sample_dt); };
    double t = t0, t_end = t0;
    N_VScale(1.0, run.y, run.y_end);
    SimulationGuard guard(settings, duration);
    long calls = 0;  // one internal step each (one-step mode)
    // The stepper stops at each of the mechanism's step breaks in turn (sim/mechanism.h).
    std::size_t next_break = 0;
    auto stopAtNextBreak = [&]() {
      const auto& breaks = mechanism.step_breaks;
      while (next_break < breaks.size() && breaks[next_break] <= t + 1e-12) ++next_break;
      const bool before_end = next_break < breaks.size() && breaks[next_break] < t0 + duration;
      stepper->setStopTime(before_end ? breaks[next_break] : t0 + duration);
    };
    stopAtNextBreak();
    while (true) {
      const Stepper::Result result = stepper->step(t0 + duration, run.y, &t);
      if (result == Stepper::Result::StopTime) stopAtNextBreak();
      if (result == Stepper::Result::Failed) {
        status.outcome = SimulationOutcome::Failed;
        status.failure = stepper->failure();
        break;
      }
      status.failure = guard.check(++calls, t - t0);
      if (!status.failure.empty()) {
        status.outcome = SimulationOutcome::Failed;
        break;
      }
      // Samples strictly inside the step come from the integrator's interpolant.
      while (sampling && next_sample * sample_dt < duration &&
             sampleTime(next_sample) < t - 1e-12) {
        stepper->interpolate(sampleTime(next_sample), run.y_sample);
        ode.setState(sampleTime(next_sample), run.y_sample, seen);
        system.realize(seen, SimTK::Stage::Velocity);
        for (auto* o : observers) o->onSample(seen);
        ++next_sample;
      }
      // The step's end state, realized at least to Velocity. The same numbers either way: a
      // realization is a function of (t, y), so which State holds them changes no result.
      const SimTK::State* now = &ode.work;
      if (!ode.workIsAt(t, run.y)) {
        ode.setState(t, run.y, seen);
        system.realize(seen, SimTK::Stage::Velocity);
        now = &seen;
      }
      if (!stateIsFinite(*now)) {
        status.outcome = SimulationOutcome::Failed;
        status.failure = "state became NaN or infinite";
        break;
      }
      bool stop = false;
      for (auto* o : observers) {
        o->onStep(*now);
        if (o->shouldTerminate(*now)) stop = true;
      }
      const bool at_end = t >= t0 + duration - 1e-12;
      if (std::abs(t - sampleTime(next_sample)) < 1e-12 || at_end) {
        for (auto* o : observers) o->onSample(*now);
        ++next_sample;
      }
      if (final_state) {  // kept only for the final state
        t_end = t;
        N_VScale(1.0, run.y, run.y_end);
      }
      if (stop) { status.outcome = SimulationOutcome::Terminated; break; }
      if (at_end) break;
    }
    stepper->count(status);
    status.end_time = t - t0;
    if (final_state) {
      // The last accepted step's state, set anew: a failed step has moved `work` since.
      ode.setState(t_end, run.y_end, seen);
      system.realize(seen, SimTK::Stage::Velocity);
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
