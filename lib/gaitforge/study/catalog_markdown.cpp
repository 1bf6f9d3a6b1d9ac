#include "gaitforge/study/catalog_markdown.h"

#include <sstream>

#include "gaitforge/core/text_format.h"

namespace gaitforge::study {

namespace {

std::string code(const std::string& text) { return "`" + text + "`"; }

std::string codes(const std::vector<std::string>& names) {
  std::vector<std::string> quoted;
  for (const auto& name : names) quoted.push_back(code(name));
  return joinNames(quoted);
}

const char* kindName(SettingKind kind) {
  switch (kind) {
    case SettingKind::Number: return "number";
    case SettingKind::Integer: return "integer";
    case SettingKind::Choice: return "choice";
  }
  return "?";
}

void settingsTable(std::ostringstream& out, const SettingsSchema& schema) {
  if (schema.settings.empty()) {
    out << "None.\n";
    return;
  }
  out << "| key | kind | default | range or choices | unit | meaning |\n"
      << "|---|---|---|---|---|---|\n";
  for (const SettingInfo& s : schema.settings) {
    const bool choice = s.kind == SettingKind::Choice;
    out << "| " << code(s.key) << " | " << kindName(s.kind) << " | "
        << code(choice ? s.default_choice : formatNumber(s.default_number)) << " | "
        << (choice ? codes(s.choices) : s.range.describe()) << " | " << s.unit << " | " << s.help
        << " |\n";
  }
}

// Two schemas list the same settings (the NLopt algorithms all do).
bool sameSettings(const SettingsSchema& a, const SettingsSchema& b) {
  if (a.settings.size() != b.settings.size()) return false;
  for (std::size_t i = 0; i < a.settings.size(); ++i) {
    const SettingInfo &x = a.settings[i], &y = b.settings[i];
    if (x.key != y.key || x.help != y.help || x.default_number != y.default_number) return false;
  }
  return true;
}

}  // namespace

std::string catalogMarkdown(const Catalog& catalog) {
  std::ostringstream out;
  out << "# The catalog: what a study file can name\n\n## Models\n";
  for (const ModelInfo& model : catalog.models) {
    out << "\n### " << code(model.name) << "\n\n";
    if (model.analytic)
      out << "Analytic: no simulation; a phase gives `dimension`, `min` and `max`, and its genes "
             "are `x0` ... `x<dimension-1>`.\n\n";
    out << "Hand-over (`start_from`, `start_file`): " << (model.handover ? "yes" : "no");
    if (!model.starts_from.empty())
      out << ", from the final state of a phase of " << codes(model.starts_from);
    out << ".\n\n| cost | genes |\n|---|---|\n";
    for (const CostInfo& cost : model.costs)
      out << "| " << code(cost.name) << " | "
          << (cost.genes.empty() ? "by dimension" : codes(cost.genes))
          << (cost.optional_genes.empty() ? "" : "; optionally " + codes(cost.optional_genes))
          << " |\n";
    out << "\nOptions (`[phase.options]`):\n\n";
    settingsTable(out, model.options);
    if (model.body) {
      out << "\nBody file (`body`, doc/bodies.md), `[torso]`:\n\n";
      settingsTable(out, model.body_torso);
      out << "\nEach `[[leg]]` (a `name`, and these; `[limb]` gives any of them to every leg):"
             "\n\n";
      settingsTable(out, model.body_leg);
    }
  }
  out << "\n## `[phase.simulation]` (every simulated phase)\n\n";
  settingsTable(out, catalog.simulation);
  out << "\n## Optimizers\n";
  for (std::size_t i = 0; i < catalog.optimizers.size();) {
    std::vector<std::string> names = {catalog.optimizers[i].name};
    std::size_t j = i + 1;
    while (j < catalog.optimizers.size() &&
           sameSettings(catalog.optimizers[j].settings, catalog.optimizers[i].settings))
      names.push_back(catalog.optimizers[j++].name);
    out << "\n### " << codes(names) << "\n\n";
    settingsTable(out, catalog.optimizers[i].settings);
    i = j;
  }
  return out.str();
}

}  // namespace gaitforge::study
