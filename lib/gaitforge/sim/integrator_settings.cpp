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
          // Up to 10 kHz: a 0.1 ms grid resolves any contact event of our models; beyond it
          // a recording only grows (1e12 Hz filled memory without end).
          .number("output_rate", &IntegratorSettings::output_rate_hz,
                  SettingRange::aboveUpTo(0, 10000), "Hz",
                  "rows per simulated second in timeseries.csv")
          .number("fixed_step", &IntegratorSettings::fixed_step, SettingRange::closed(0, 0.1),
                  "s", "> 0: every step this long, error control off; 0 = steps chosen for "
                  "the accuracy")
          .integer("max_steps", &IntegratorSettings::max_steps,
                   SettingRange::closed(0, 2000000000),
                   "most integrator steps of one simulation before it fails; 0 = 20000 per "
                   "simulated second (at least 10000)")
          .number("max_wall_time", &IntegratorSettings::max_wall_time,
                  SettingRange::aboveUpTo(0, 86400), "s",
                  "most wall time of one simulation before it fails")
          .rule("fixed_step", [](const IntegratorSettings& s) {
            const bool cvode = s.integrator == Integrator::CvodeBdf ||
                               s.integrator == Integrator::CvodeAdams;
            return cvode && s.fixed_step > 0
                       ? "must be 0 with CVODE, which always chooses its own steps"
                       : "";
          });
  return table;
}

std::string integratorName(Integrator integrator) {
  for (const auto& [name, value] : integratorNames())
    if (value == integrator) return name;
  return "unknown";
}

}  // namespace gaitforge
