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
      {"CVODE_Adams", Integrator::CvodeAdams}};
  return names;
}
}  // namespace

const SettingsTable<IntegratorSettings>& integratorSettingsTable() {
  static const SettingsTable<IntegratorSettings> table =
      SettingsTable<IntegratorSettings>("simulation")
          .choice("integrator", &IntegratorSettings::integrator, integratorNames(),
                  "Simbody's integrators, or SUNDIALS CVODE (BDF, Adams)")
          .number("accuracy", &IntegratorSettings::accuracy, SettingRange::open(0, 1), "",
                  "the integrator's relative accuracy")
          .number("output_rate", &IntegratorSettings::output_rate_hz, SettingRange::above(0),
                  "Hz", "rows per simulated second in timeseries.csv");
  return table;
}

std::string integratorName(Integrator integrator) {
  for (const auto& [name, value] : integratorNames())
    if (value == integrator) return name;
  return "unknown";
}

}  // namespace gaitforge
