#pragma once
// The benches' way of naming an integrator setting on the command line:
//
//   INTEGRATOR:ACCURACY[:KEY=VALUE...]      e.g. ARKODE_BS3:1e-3:step_controller=PI:max_step=0.01
//
// KEY is any [phase.simulation] key (doc/study-files.md); a VALUE that reads as a number is a
// number, else a choice. applyTo() writes it over a phase's settings; the phase checks them
// as it checks a study's.
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/settings/setting.h"

namespace gaitforge::bench {

struct IntegratorChoice {
  std::string integrator;
  double accuracy = 0.0;
  std::vector<std::pair<std::string, std::string>> extra;  // KEY=VALUE, in order given

  std::string label() const {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s %.0e", integrator.c_str(), accuracy);
    std::string text = buf;
    for (const auto& [key, value] : extra) text += " " + key + "=" + value;
    return text;
  }

  void applyTo(SettingValues& simulation) const {
    simulation.choices["integrator"] = integrator;
    simulation.numbers["accuracy"] = accuracy;
    for (const auto& [key, value] : extra) {
      char* end = nullptr;
      const double number = std::strtod(value.c_str(), &end);
      if (!value.empty() && end && *end == '\0') simulation.numbers[key] = number;
      else simulation.choices[key] = value;
    }
  }
};

inline IntegratorChoice parseIntegratorChoice(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() < 2 || parts[0].empty())
    throw InputError("setting '" + text + "': want INTEGRATOR:ACCURACY[:KEY=VALUE...]");
  IntegratorChoice choice{parts[0], std::atof(parts[1].c_str()), {}};
  for (std::size_t i = 2; i < parts.size(); ++i) {
    const auto eq = parts[i].find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("setting '" + text + "': '" + parts[i] + "' is not KEY=VALUE");
    choice.extra.emplace_back(parts[i].substr(0, eq), parts[i].substr(eq + 1));
  }
  return choice;
}

// A comma-separated list of settings.
inline std::vector<IntegratorChoice> parseIntegratorChoices(const std::string& text) {
  std::vector<IntegratorChoice> choices;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!item.empty()) choices.push_back(parseIntegratorChoice(item));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return choices;
}

}  // namespace gaitforge::bench
