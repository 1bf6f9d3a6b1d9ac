#include "gaitforge/study/catalog_markdown.h"

#include <gtest/gtest.h>

namespace gaitforge::study {
namespace {

SettingInfo number(std::string key, double min, double max, double value, std::string unit) {
  SettingInfo info;
  info.key = std::move(key);
  info.range = SettingRange::closed(min, max);
  info.default_number = value;
  info.unit = std::move(unit);
  info.help = "what " + info.key + " does";
  return info;
}

TEST(CatalogMarkdown, ListsEveryModelOptionAndOptimizerSettingWithItsRangeAndDefault) {
  Catalog catalog;
  ModelInfo hopper;
  hopper.name = "hopper";
  hopper.costs = {{"height", {"leg_length", "push"}}};
  hopper.options.settings = {number("damping", 0, 10, 0.5, "N m s/rad")};
  hopper.handover = true;
  hopper.starts_from = {"hopper"};
  catalog.models.push_back(hopper);
  SettingInfo integrator;
  integrator.key = "integrator";
  integrator.kind = SettingKind::Choice;
  integrator.choices = {"Merson", "Verlet"};
  integrator.default_choice = "Merson";
  catalog.simulation.settings = {integrator};
  // Two optimizers with the same settings share one section, as NLopt's algorithms do.
  catalog.optimizers = {{"nlopt:A", {{number("initial_step", 0, 2, 0, "")}, {}}},
                        {"nlopt:B", {{number("initial_step", 0, 2, 0, "")}, {}}},
                        {"ga", {{number("mutation_rate", 0, 1, 0.05, "")}, {}}}};
  const std::string text = catalogMarkdown(catalog);
  EXPECT_NE(text.find("### `hopper`"), std::string::npos) << text;
  EXPECT_NE(text.find("| `height` | `leg_length`, `push` |"), std::string::npos) << text;
  EXPECT_NE(text.find("| `damping` | number | `0.5` | between 0 and 10 | N m s/rad | what damping "
                      "does |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("| `integrator` | choice | `Merson` | `Merson`, `Verlet` |"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("### `nlopt:A`, `nlopt:B`\n"), std::string::npos) << text;
  EXPECT_NE(text.find("| `mutation_rate` | number | `0.05` | between 0 and 1 |"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace gaitforge::study
