#include "gaitforge/sim/integrator_settings.h"

#include <utility>
#include <vector>

namespace gaitforge {

namespace {
const std::vector<std::pair<std::string, Integrator>>& integratorNames() {
  static const std::vector<std::pair<std::string, Integrator>> names = {
      {"RungeKuttaMerson", Integrator::RungeKuttaMerson},
      {"RungeKuttaFeldberg", Integrator::RungeKuttaFeldberg},
      {"RungeKutta3", Integrator::RungeKutta3},
      {"SemiExplicitEuler2", Integrator::SemiExplicitEuler2},
      {"Verlet", Integrator::Verlet},
      {"CPodes", Integrator::CPodes},
      {"CVODE_BDF", Integrator::CvodeBdf},
      {"CVODE_Adams", Integrator::CvodeAdams},
      {"ARKODE_BS3", Integrator::ArkodeBs3},
      {"ARKODE_Zonneveld4", Integrator::ArkodeZonneveld4},
      {"ARKODE_DP5", Integrator::ArkodeDp5},
      {"ARKODE_RK4", Integrator::ArkodeRk4}};
  return names;
}

const std::vector<std::pair<std::string, StepController>>& controllerNames() {
  static const std::vector<std::pair<std::string, StepController>> names = {
      {"PID", StepController::Pid},
      {"PI", StepController::Pi},
      {"I", StepController::I},
      {"ExplicitGustafsson", StepController::ExplicitGustafsson}};
  return names;
}
}  // namespace

const SettingsTable<IntegratorSettings>& integratorSettingsTable() {
  static const SettingsTable<IntegratorSettings> table =
      SettingsTable<IntegratorSettings>("simulation")
          .choice("integrator", &IntegratorSettings::integrator, integratorNames(),
                  "Simbody's integrators, SUNDIALS CVODE (BDF, Adams) or ARKODE's explicit "
                  "Runge-Kutta methods")
          .number("accuracy", &IntegratorSettings::accuracy, SettingRange::open(0, 1), "",
                  "the integrator's relative accuracy")
          // Up to 10 kHz: a 0.1 ms grid resolves any contact event of our models; beyond it
          // a recording only grows (1e12 Hz filled memory without end).
          .number("output_rate", &IntegratorSettings::output_rate_hz,
                  SettingRange::aboveUpTo(0, 10000), "Hz",
                  "rows per simulated second in timeseries.csv")
          .number("fixed_step", &IntegratorSettings::fixed_step, SettingRange::closed(0, 0.1),
                  "s", "> 0: every step this long, error control off; 0 = steps chosen for "
                  "the accuracy")
          .number("max_step", &IntegratorSettings::max_step, SettingRange::closed(0, 1), "s",
                  "> 0: no step longer than this; 0 = no limit")
          .number("absolute_accuracy", &IntegratorSettings::absolute_accuracy,
                  SettingRange::closed(0, 1), "",
                  "CVODE and ARKODE: the absolute tolerance on every state; 0 = accuracy")
          .choice("step_controller", &IntegratorSettings::step_controller, controllerNames(),
                  "ARKODE: its step-size controller")
          .choice("error_norm", &IntegratorSettings::error_norm,
                  {{"RMS", ErrorNorm::Rms}, {"max", ErrorNorm::Max}},
                  "ARKODE: the error estimate's norm, the weighted RMS over all states or the "
                  "largest weighted state")
          .integer("max_steps", &IntegratorSettings::max_steps,
                   SettingRange::closed(0, 2000000000),
                   "most integrator steps of one simulation before it fails; 0 = 20000 per "
                   "simulated second (at least 10000)")
          .number("max_wall_time", &IntegratorSettings::max_wall_time,
                  SettingRange::aboveUpTo(0, 86400), "s",
                  "most wall time of one simulation before it fails")
          .rule("fixed_step", [](const IntegratorSettings& s) {
            return isSundialsIntegrator(s.integrator) && s.fixed_step > 0
                       ? "must be 0 with CVODE and ARKODE, which always choose their own steps"
                       : "";
          })
          .rule("absolute_accuracy", [](const IntegratorSettings& s) {
            return !isSundialsIntegrator(s.integrator) && s.absolute_accuracy > 0
                       ? "is for CVODE and ARKODE; Simbody's integrators have one accuracy"
                       : "";
          })
          .rule("step_controller", [](const IntegratorSettings& s) {
            return !isArkodeIntegrator(s.integrator) && s.step_controller != StepController::Pid
                       ? "is for the ARKODE_* integrators; the others have their own"
                       : "";
          })
          .rule("error_norm", [](const IntegratorSettings& s) {
            return !isArkodeIntegrator(s.integrator) && s.error_norm != ErrorNorm::Rms
                       ? "is for the ARKODE_* integrators; the others keep their own"
                       : "";
          });
  return table;
}

bool isCvodeIntegrator(Integrator integrator) {
  return integrator == Integrator::CvodeBdf || integrator == Integrator::CvodeAdams;
}

bool isArkodeIntegrator(Integrator integrator) {
  return integrator == Integrator::ArkodeBs3 ||
         integrator == Integrator::ArkodeZonneveld4 || integrator == Integrator::ArkodeDp5 ||
         integrator == Integrator::ArkodeRk4;
}

std::string integratorName(Integrator integrator) {
  for (const auto& [name, value] : integratorNames())
    if (value == integrator) return name;
  return "unknown";
}

}  // namespace gaitforge
