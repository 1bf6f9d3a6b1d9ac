#include "gaitforge/study/parser.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge::study {
namespace {

SettingInfo numberSetting(std::string key, SettingKind kind, double min, double max,
                          double default_number, std::string help) {
  SettingInfo info;
  info.key = std::move(key);
  info.kind = kind;
  info.range = SettingRange::closed(min, max);
  info.default_number = default_number;
  info.help = std::move(help);
  return info;
}
SettingInfo integer(std::string key, double min, double max, double default_number,
                    std::string help) {
  return numberSetting(std::move(key), SettingKind::Integer, min, max, default_number,
                       std::move(help));
}
SettingInfo number(std::string key, double min, double max, double default_number,
                   std::string help) {
  return numberSetting(std::move(key), SettingKind::Number, min, max, default_number,
                       std::move(help));
}
SettingInfo choice(std::string key, std::vector<std::string> choices, std::string default_choice,
                   std::string help) {
  SettingInfo info;
  info.key = std::move(key);
  info.kind = SettingKind::Choice;
  info.choices = std::move(choices);
  info.default_choice = std::move(default_choice);
  info.help = std::move(help);
  return info;
}

// The catalog the thesis's two-link chapter needs; built here so the parser is tested without
// the registry (and Simbody).
Catalog testCatalog() {
  Catalog catalog;
  ModelInfo two_link;
  two_link.name = "two_link";
  two_link.costs = {{"min_spring_length",
                     {"top_amplitude", "top_frequency", "top_phase", "bottom_amplitude",
                      "bottom_frequency", "bottom_phase"}}};
  catalog.models.push_back(two_link);
  OptimizerInfo ga;
  ga.name = "ga";
  ga.settings.settings = {
      integer("population", 2, 100000, 100, "individuals per generation"),
      integer("generations", 0, 1e6, 50, "generations including the initial one"),
      integer("elites", 0, 1000, 5, "kept unchanged"),
      number("crossover_rate", 0, 1, 0.85, "probability that a pair is crossed"),
      number("swap_probability", 0, 1, 0.5, "per gene in a crossing pair"),
      number("mutation_rate", 0, 1, 0.05, "per gene"),
      number("mutation_step", 1e-9, 2, 0.25, "divided by generation + 1"),
  };
  // A rule between settings, as the GA's own table has.
  ga.settings.rules = [](const SettingValues& v) -> std::optional<SettingProblem> {
    if (v.numbers.at("elites") < v.numbers.at("population")) return std::nullopt;
    return SettingProblem{"elites", "must be below population"};
  };
  catalog.optimizers.push_back(ga);
  catalog.simulation.settings = {
      choice("integrator",
             {"RungeKuttaMerson", "RungeKuttaFeldberg", "RungeKutta3", "SemiExplicitEuler2",
              "Verlet", "CPodes"},
             "RungeKuttaMerson", ""),
      numberSetting("accuracy", SettingKind::Number, 0, 1, 1e-4, ""),
      numberSetting("output_rate", SettingKind::Number, 0, 1e300, 100, "")};
  catalog.simulation.settings[1].range = SettingRange::open(0, 1);
  catalog.simulation.settings[2].range = SettingRange::above(0);
  catalog.simulation.settings[2].unit = "Hz";
  ModelInfo analytic;
  analytic.name = "analytic";
  analytic.costs = {{"sphere", {}}, {"rosenbrock", {}}};
  analytic.analytic = true;
  catalog.models.push_back(analytic);
  // A model made up for the parser: it hands over, its two costs drive different genes, and it
  // has one option of each kind.
  ModelInfo hopper;
  hopper.name = "hopper";
  hopper.costs = {{"height", {"leg_length", "push"}}, {"speed", {"leg_length", "stride"}}};
  hopper.options.settings = {choice("ground", {"flat", "rough", "slope"}, "flat", "terrain"),
                            number("damping", 0, 10, 0.5, "joint damping, N m s/rad")};
  hopper.handover = true;
  hopper.starts_from = {"hopper"};
  catalog.models.push_back(hopper);
  return catalog;
}

// Genes written in an order that differs from the model's, so that keeping the file's order is
// observable. Each gene has its own range, so a test can edit one gene by replacing its lines.
const char* const kGenes = R"([[phase.gene]]
name = "top_amplitude"
min = -2.0
max = 2.0
unit = "rad/s"
resolution = 0.5

[[phase.gene]]
name = "top_frequency"
min = 0.5
max = 3
unit = "Hz"

[[phase.gene]]
name = "bottom_amplitude"
min = -1.5
max = 1.5

[[phase.gene]]
name = "bottom_frequency"
min = 0.25
max = 4

[[phase.gene]]
name = "top_phase"
min = -3.25
max = 3.25

[[phase.gene]]
name = "bottom_phase"
min = -1
max = 1
)";

std::string validStudy() {
  return std::string(R"([study]
name = "ch2_two_link"
description = "Two-link hopper of chapter 2"
seeds = [1, 2, 3]
target_fitness = 0.99

[budget]
quick = 500
full = 5000

[[phase]]
name = "spring"
model = "two_link"
cost = "min_spring_length"
duration = 6.0

[phase.simulation]
integrator = "RungeKuttaFeldberg"
accuracy = 1e-5
output_rate = 50

)") + kGenes + R"(
[[optimizer]]
name = "ga"
population = 20
generations = 10
crossover_rate = 0.9
)";
}

// The text with the one occurrence of from replaced by to.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test text lacks: " << from;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "test text repeats: " << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// 1-based line and column of the first occurrence of needle, as the parser should report.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << "text lacks: " << needle;
  int line = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

int columnOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  const auto line_start = text.rfind('\n', at);
  return static_cast<int>(line_start == std::string::npos ? at + 1 : at - line_start);
}

InputError parseError(const std::string& text, const Catalog& catalog = testCatalog()) {
  try {
    parseStudyText(text, "test.toml", catalog);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("no error");
}

// Checks the reported position and that the message holds every expected fragment.
void expectError(const InputError& error, int line, int column,
                 std::initializer_list<const char*> fragments) {
  EXPECT_EQ(error.file(), "test.toml");
  EXPECT_EQ(error.line(), line) << error.what();
  if (column > 0) EXPECT_EQ(error.column(), column) << error.what();
  for (const char* fragment : fragments) {
    EXPECT_NE(error.message().find(fragment), std::string::npos)
        << "message lacks '" << fragment << "': " << error.message();
  }
}

TEST(StudyParser, ParsesEveryFieldOfAValidStudy) {
  const std::string text = validStudy();
  const StudySpec spec = parseStudyText(text, "ch2.toml", testCatalog());

  EXPECT_EQ(spec.path, "");
  EXPECT_EQ(spec.source, text);
  EXPECT_EQ(spec.name, "ch2_two_link");
  EXPECT_EQ(spec.description, "Two-link hopper of chapter 2");
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{1, 2, 3}));
  ASSERT_TRUE(spec.target_fitness.has_value());
  EXPECT_DOUBLE_EQ(*spec.target_fitness, 0.99);
  EXPECT_EQ(spec.budgets, (std::map<std::string, long>{{"quick", 500}, {"full", 5000}}));

  ASSERT_EQ(spec.phases.size(), 1u);
  const PhaseSpec& phase = spec.phases[0];
  EXPECT_EQ(phase.name, "spring");
  EXPECT_EQ(phase.model, "two_link");
  EXPECT_EQ(phase.cost, "min_spring_length");
  EXPECT_DOUBLE_EQ(phase.duration, 6.0);
  EXPECT_EQ(phase.simulation.choices.at("integrator"), "RungeKuttaFeldberg");
  EXPECT_DOUBLE_EQ(phase.simulation.numbers.at("accuracy"), 1e-5);
  EXPECT_DOUBLE_EQ(phase.simulation.numbers.at("output_rate"), 50.0);
  EXPECT_TRUE(phase.options.empty());  // two_link has no options
  EXPECT_EQ(phase.start_from, "");
  EXPECT_EQ(phase.start_file, "");
  EXPECT_EQ(phase.where.file, "ch2.toml");
  EXPECT_EQ(phase.where.line, lineOf(text, "[[phase]]"));
  EXPECT_EQ(phase.where.column, 1);

  const std::vector<std::string> order = {"top_amplitude",    "top_frequency", "bottom_amplitude",
                                          "bottom_frequency", "top_phase",     "bottom_phase"};
  ASSERT_EQ(phase.genes.size(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(phase.genes[i].name, order[i]);
  EXPECT_DOUBLE_EQ(phase.genes[0].min, -2.0);
  EXPECT_DOUBLE_EQ(phase.genes[0].max, 2.0);
  EXPECT_EQ(phase.genes[0].unit, "rad/s");
  EXPECT_DOUBLE_EQ(phase.genes[0].resolution, 0.5);
  EXPECT_DOUBLE_EQ(phase.genes[1].min, 0.5);
  EXPECT_DOUBLE_EQ(phase.genes[1].max, 3.0);  // written as the integer 3
  EXPECT_EQ(phase.genes[1].unit, "Hz");
  EXPECT_DOUBLE_EQ(phase.genes[1].resolution, 0.0);  // default: continuous
  EXPECT_EQ(phase.genes[2].unit, "");
  EXPECT_DOUBLE_EQ(phase.genes[4].min, -3.25);
  EXPECT_DOUBLE_EQ(phase.genes[5].max, 1.0);

  ASSERT_EQ(spec.optimizers.size(), 1u);
  const OptimizerSpec& ga = spec.optimizers[0];
  EXPECT_EQ(ga.name, "ga");
  EXPECT_EQ(ga.where.line, lineOf(text, "[[optimizer]]"));
  const std::map<std::string, double> settings = {
      {"population", 20},          {"generations", 10},    {"elites", 5},
      {"crossover_rate", 0.9},     {"swap_probability", 0.5}, {"mutation_rate", 0.05},
      {"mutation_step", 0.25}};
  EXPECT_EQ(ga.settings.numbers, settings);
  EXPECT_TRUE(ga.settings.choices.empty());
  EXPECT_EQ(spec.reference, "ga");  // the first optimizer, none named
}

TEST(StudyParser, FillsDefaultsOfOptionalKeys) {
  const std::string text = std::string(R"([study]
name = "minimal"
seeds = [0]

[budget]
quick = 1
full = 2

[[phase]]
name = "hop"
model = "two_link"
cost = "min_spring_length"
duration = 1

)") + kGenes + R"(
[[optimizer]]
name = "ga"
)";
  const StudySpec spec = parseStudyText(text, "minimal.toml", testCatalog());
  EXPECT_EQ(spec.description, "");
  EXPECT_FALSE(spec.target_fitness.has_value());
  EXPECT_EQ(spec.seeds, (std::vector<std::uint64_t>{0}));
  ASSERT_EQ(spec.phases.size(), 1u);
  const SettingValues& simulation = spec.phases[0].simulation;
  EXPECT_EQ(simulation.choices.at("integrator"), "RungeKuttaMerson");
  EXPECT_DOUBLE_EQ(simulation.numbers.at("accuracy"), 1e-4);
  EXPECT_DOUBLE_EQ(simulation.numbers.at("output_rate"), 100.0);
  EXPECT_DOUBLE_EQ(spec.phases[0].duration, 1.0);
  ASSERT_EQ(spec.optimizers.size(), 1u);
  const Catalog catalog = testCatalog();
  for (const auto& setting : catalog.optimizers[0].settings.settings) {
    ASSERT_EQ(spec.optimizers[0].settings.numbers.count(setting.key), 1u) << setting.key;
    EXPECT_DOUBLE_EQ(spec.optimizers[0].settings.numbers.at(setting.key), setting.default_number);
  }
}

TEST(StudyParser, KeepsPhasesAndOptimizersInOrder) {
  std::string text = validStudy();
  text = replaced(text, "\n[[optimizer]]\n",
                  "\n[[phase]]\nname = \"hop-2\"\nmodel = \"two_link\"\n"
                  "cost = \"min_spring_length\"\nduration = 2\n\n" +
                      std::string(kGenes) + "\n[[optimizer]]\n");
  const StudySpec spec = parseStudyText(text, "two.toml", testCatalog());
  ASSERT_EQ(spec.phases.size(), 2u);
  EXPECT_EQ(spec.phases[0].name, "spring");
  EXPECT_EQ(spec.phases[1].name, "hop-2");
  // [phase.simulation] belongs to the phase above it only.
  EXPECT_EQ(spec.phases[0].simulation.choices.at("integrator"), "RungeKuttaFeldberg");
  EXPECT_EQ(spec.phases[1].simulation.choices.at("integrator"), "RungeKuttaMerson");
  EXPECT_EQ(spec.phases[1].genes.size(), 6u);
}

TEST(StudyParser, AcceptsIntegralFloatsWhereIntegersAreExpected) {
  std::string text = replaced(validStudy(), "population = 20", "population = 30.0");
  text = replaced(text, "quick = 500", "quick = 500.0");
  const StudySpec spec = parseStudyText(text, "test.toml", testCatalog());
  EXPECT_DOUBLE_EQ(spec.optimizers[0].settings.numbers.at("population"), 30.0);
  EXPECT_EQ(spec.budgets.at("quick"), 500);
}

TEST(StudyParser, AcceptsInlineTables) {
  // TOML lets a table be written inline; the parser must not care how it was spelt.
  // (Before [study]: a key after a [table] header would belong to that table.)
  const std::string text = "budget = { quick = 7, full = 8 }\n" +
                           replaced(validStudy(), "[budget]\nquick = 500\nfull = 5000\n", "");
  const StudySpec spec = parseStudyText(text, "test.toml", testCatalog());
  EXPECT_EQ(spec.budgets.at("quick"), 7);
  EXPECT_EQ(spec.budgets.at("full"), 8);
}

TEST(StudyParser, RefusesAMissingFile) {
  const std::string path = "/nonexistent-dir/no-such-study.toml";
  try {
    parseStudyFile(path, testCatalog());
    FAIL() << "no error for a missing file";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path);
    EXPECT_EQ(error.line(), 0);
    EXPECT_NE(error.message().find("cannot read study file"), std::string::npos)
        << error.message();
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
  }
}

TEST(StudyParser, RefusesADirectoryAsStudyFile) {
  const std::string path = std::filesystem::temp_directory_path().string();
  try {
    parseStudyFile(path, testCatalog());
    FAIL() << "no error for a directory";
  } catch (const InputError& error) {
    EXPECT_NE(error.message().find("cannot read study file"), std::string::npos)
        << error.message();
  }
}

TEST(StudyParser, ReportsTomlSyntaxErrorsWithTheirPosition) {
  const std::string text = replaced(validStudy(), "duration = 6.0", "duration = ");
  const InputError error = parseError(text);
  expectError(error, lineOf(text, "duration = "), 0, {});
  EXPECT_FALSE(error.message().empty());

  // A key given twice is a TOML error too, reported at the second one.
  const std::string twice = replaced(validStudy(), "quick = 500", "quick = 500\nquick = 600");
  expectError(parseError(twice), lineOf(twice, "quick = 600"), 0, {"quick"});
}

TEST(StudyParser, RefusesAnUnknownKeyInStudyListingTheValidOnes) {
  const std::string text = replaced(validStudy(), "seeds = [1, 2, 3]", "seed = [1, 2, 3]");
  expectError(parseError(text), lineOf(text, "seed = "), 1,
              {"study.seed", "[study]", "seeds", "name", "description", "target_fitness"});
}

TEST(StudyParser, RefusesAnUnknownKeyInEveryTable) {
  // Each case adds the line `added` after the line `after`.
  struct Case {
    std::string after, added, key, valid;
  };
  const std::vector<Case> cases = {
      {"", "colour = 1", "colour", "study, budget, phase, optimizer"},
      {"full = 5000", "slow = 9", "budget.slow", "quick, full"},
      {"duration = 6.0", "duraton = 6.0", "phase[0].duraton",
       "name, model, cost, duration, simulation, gene"},
      {"output_rate = 50", "step = 0.1", "phase[0].simulation.step",
       "integrator, accuracy, output_rate"},
      {"resolution = 0.5", "units = \"m\"", "phase[0].gene[0].units",
       "name, min, max, unit, resolution"},
      {"generations = 10", "popsize = 10", "optimizer[0].popsize", "name, label, population"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.key);
    const std::string text = c.after.empty()
                                 ? c.added + "\n" + validStudy()
                                 : replaced(validStudy(), c.after, c.after + "\n" + c.added);
    expectError(parseError(text), lineOf(text, c.added), 1,
                {("unknown key " + c.key).c_str(), c.valid.c_str(), "valid keys"});
  }
}

TEST(StudyParser, RefusesWrongTypes) {
  const std::string text = replaced(validStudy(), "duration = 6.0", "duration = \"6\"");
  const InputError error = parseError(text);
  expectError(error, lineOf(text, "duration = "), columnOf(text, "\"6\""), {});
  EXPECT_EQ(error.message(), "phase[0].duration must be a number, got a string");

  const std::string name = replaced(validStudy(), "name = \"ch2_two_link\"", "name = 2");
  expectError(parseError(name), 2, 8, {"study.name must be a string, got an integer"});

  const std::string seeds = replaced(validStudy(), "seeds = [1, 2, 3]", "seeds = 1");
  expectError(parseError(seeds), lineOf(seeds, "seeds"), 0,
              {"study.seeds must be an array, got an integer"});

  const std::string sim =
      replaced(validStudy(),
               "[phase.simulation]\nintegrator = \"RungeKuttaFeldberg\"\naccuracy = 1e-5\n"
               "output_rate = 50\n",
               "simulation = true\n");
  expectError(parseError(sim), lineOf(sim, "simulation = "), 0,
              {"phase[0].simulation must be a table, got a boolean"});

  const std::string unit = replaced(validStudy(), "unit = \"Hz\"", "unit = 1.5");
  expectError(parseError(unit), lineOf(unit, "unit = 1.5"), 0,
              {"phase[0].gene[1].unit must be a string, got a float"});

  const std::string setting = replaced(validStudy(), "crossover_rate = 0.9",
                                       "crossover_rate = \"high\"");
  expectError(parseError(setting), lineOf(setting, "crossover_rate"), 0,
              {"optimizer[0].crossover_rate must be a number, got a string"});

  // [phase] instead of [[phase]]: a table, where an array of tables is needed.
  const std::string single = replaced(validStudy(), "[[phase]]", "[phase]");
  const InputError phase_table = parseError(single);
  expectError(phase_table, lineOf(single, "[phase]"), 0,
              {"phase must be an array of tables", "[[phase]]", "got a table"});
}

TEST(StudyParser, RefusesFractionsWhereIntegersAreExpected) {
  const std::string population = replaced(validStudy(), "population = 20", "population = 2.5");
  expectError(parseError(population), lineOf(population, "population"),
              columnOf(population, "2.5"), {"optimizer[0].population must be an integer, got 2.5"});

  const std::string seeds = replaced(validStudy(), "seeds = [1, 2, 3]", "seeds = [1, 2.5, 3]");
  expectError(parseError(seeds), lineOf(seeds, "seeds"), columnOf(seeds, "2.5"),
              {"study.seeds[1] must be an integer, got 2.5"});

  const std::string budget = replaced(validStudy(), "full = 5000", "full = 5000.5");
  expectError(parseError(budget), lineOf(budget, "full"), 0,
              {"budget.full must be an integer, got 5000.5"});
}

TEST(StudyParser, RefusesMissingRequiredKeysAtTheTableThatLacksThem) {
  const std::string duration = replaced(validStudy(), "duration = 6.0\n", "");
  expectError(parseError(duration), lineOf(duration, "[[phase]]"), 1,
              {"missing required key phase[0].duration"});

  const std::string seeds = replaced(validStudy(), "seeds = [1, 2, 3]\n", "");
  expectError(parseError(seeds), 1, 1, {"missing required key study.seeds", "[study]"});

  const std::string max = replaced(validStudy(), "min = 0.25\nmax = 4\n", "min = 0.25\n");
  expectError(parseError(max), lineOf(max, "[[phase.gene]]\nname = \"bottom_frequency\""), 1,
              {"missing required key phase[0].gene[3].max"});

  const std::string model = replaced(validStudy(), "model = \"two_link\"\n", "");
  expectError(parseError(model), lineOf(model, "[[phase]]"), 1,
              {"missing required key phase[0].model", "two_link"});

  const std::string ga = replaced(validStudy(), "name = \"ga\"\n", "");
  expectError(parseError(ga), lineOf(ga, "[[optimizer]]"), 1,
              {"missing required key optimizer[0].name", "ga"});

  const std::string budget =
      replaced(validStudy(), "[budget]\nquick = 500\nfull = 5000\n", "");
  expectError(parseError(budget), 1, 1, {"[budget]", "quick", "full"});

  const std::string no_optimizer =
      replaced(validStudy(), "[[optimizer]]\nname = \"ga\"\npopulation = 20\ngenerations = 10\n"
                             "crossover_rate = 0.9\n", "");
  expectError(parseError(no_optimizer), 1, 1, {"optimizer", "at least one", "ga"});

  expectError(parseError("[study]\nname = \"x\"\nseeds = [1]\n[budget]\nquick = 1\nfull = 1\n"),
              1, 1, {"phase", "at least one"});
}

TEST(StudyParser, RefusesValuesOutOfRange) {
  // `at` is the text the error must point at; "" means the value written in `to`.
  struct Case {
    std::string from, to, fragment, at;
  };
  const std::vector<Case> cases = {
      {"duration = 6.0", "duration = 0", "phase[0].duration must be between 0.01 and 600 (seconds), got 0"},
      {"accuracy = 1e-5", "accuracy = 1", "phase[0].simulation.accuracy must be > 0 and < 1"},
      {"accuracy = 1e-5", "accuracy = -0.1", "got -0.1"},
      {"output_rate = 50", "output_rate = 0", "phase[0].simulation.output_rate must be > 0"},
      {"seeds = [1, 2, 3]", "seeds = [1, -2, 3]", "study.seeds[1] must be >= 0, got -2", "-2"},
      {"seeds = [1, 2, 3]", "seeds = []", "study.seeds must hold at least one seed"},
      {"quick = 500", "quick = 0", "budget.quick must be >= 1, got 0"},
      {"population = 20", "population = 1",
       "optimizer[0].population (individuals per generation) must be between 2 and 100000, got 1"},
      {"crossover_rate = 0.9", "crossover_rate = 1.5",
       "optimizer[0].crossover_rate (probability that a pair is crossed) must be between 0 and 1, "
       "got 1.5"},
      {"generations = 10", "mutation_step = 0",
       "optimizer[0].mutation_step (divided by generation + 1) must be between 1e-09"},
      {"resolution = 0.5", "resolution = 5",
       "phase[0].gene[0].resolution must be >= 0 and <= max - min (4), got 5"},
      {"resolution = 0.5", "resolution = -0.5", "phase[0].gene[0].resolution must be >= 0"},
      {"target_fitness = 0.99", "target_fitness = nan",
       "study.target_fitness must be a finite number, got nan"},
      {"name = \"ch2_two_link\"", "name = \"\"", "study.name must not be empty"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string text = replaced(validStudy(), c.from, c.to);
    const std::string at = c.at.empty() ? c.to.substr(c.to.find(" = ") + 3) : c.at;
    const int column = columnOf(text, c.to) + static_cast<int>(c.to.find(at));
    expectError(parseError(text), lineOf(text, c.to), column, {c.fragment.c_str()});
  }
}

TEST(StudyParser, RefusesGeneMinNotBelowMax) {
  const std::string text =
      replaced(validStudy(), "min = -1.5\nmax = 1.5", "min = 2\nmax = 1");
  const InputError error = parseError(text);
  expectError(error, lineOf(text, "max = 1\n"), 7,
              {"phase[0].gene[2].max", "gene 'bottom_amplitude': min (2) must be below max (1)"});

  const std::string equal = replaced(validStudy(), "min = -1\nmax = 1", "min = 1\nmax = 1");
  expectError(parseError(equal), lineOf(equal, "min = 1\nmax = 1") + 1, 7,
              {"gene 'bottom_phase': min (1) must be below max (1)"});
}

TEST(StudyParser, RefusesDuplicateNames) {
  // A second phase named like the first.
  const std::string phases =
      replaced(validStudy(), "\n[[optimizer]]\n",
               "\n[[phase]]\nname = \"spring\"\nmodel = \"two_link\"\n"
               "cost = \"min_spring_length\"\nduration = 2\n\n" +
                   std::string(kGenes) + "\n[[optimizer]]\n");
  const int second = lineOf(phases, "[[phase]]\nname = \"spring\"\nmodel = \"two_link\"\n"
                                    "cost = \"min_spring_length\"\nduration = 2") + 1;
  const InputError phase = parseError(phases);
  expectError(phase, second, 8, {"phase[1].name", "'spring'", "already defined at line 11"});

  const std::string optimizers = validStudy() + "\n[[optimizer]]\nname = \"ga\"\n";
  const int last_line = static_cast<int>(std::count(optimizers.begin(), optimizers.end(), '\n'));
  const std::string first_line =
      "already defined at line " + std::to_string(lineOf(optimizers, "[[optimizer]]"));
  expectError(parseError(optimizers), last_line, 8,
              {"optimizer[1].name", "'ga'", first_line.c_str()});

  const std::string genes = replaced(validStudy(), "name = \"bottom_phase\"",
                                     "name = \"top_phase\"");
  expectError(parseError(genes), lineOf(genes, "min = -1\n") - 1, 8,
              {"phase[0].gene[5].name", "'top_phase'", "twice"});

  const std::string seeds = replaced(validStudy(), "seeds = [1, 2, 3]", "seeds = [1, 2, 1]");
  expectError(parseError(seeds), lineOf(seeds, "seeds"), 16,
              {"study.seeds[2]", "seed 1", "study.seeds[0]", "distinct"});
}

TEST(StudyParser, RefusesPhaseNamesThatCannotNameAFolder) {
  const std::string text = replaced(validStudy(), "name = \"spring\"", "name = \"my/phase\"");
  expectError(parseError(text), lineOf(text, "my/phase"), 8,
              {"phase[0].name", "letters, digits, '_' and '-'"});
}

TEST(StudyParser, RefusesAnUnknownModelListingTheModels) {
  const std::string text = replaced(validStudy(), "model = \"two_link\"", "model = \"biped\"");
  expectError(parseError(text), lineOf(text, "biped"), 9,
              {"phase[0].model", "unknown model 'biped'", "valid models: two_link"});
}

TEST(StudyParser, RefusesAnUnknownCostListingTheModelsCosts) {
  const std::string text = replaced(validStudy(), "cost = \"min_spring_length\"",
                                    "cost = \"speed\"");
  expectError(parseError(text), lineOf(text, "speed"), 8,
              {"phase[0].cost", "unknown cost 'speed'", "two_link", "min_spring_length"});
}

TEST(StudyParser, RefusesAnUnknownGeneListingTheModelsGenes) {
  const std::string text = replaced(validStudy(), "name = \"top_phase\"", "name = \"knee\"");
  expectError(parseError(text), lineOf(text, "knee"), 8,
              {"phase[0].gene[4].name", "unknown gene 'knee'",
               "valid genes for model 'two_link' with cost 'min_spring_length'", "top_amplitude",
               "top_frequency", "top_phase", "bottom_amplitude", "bottom_frequency",
               "bottom_phase"});
}

// A label names one configuration of an algorithm, so a study can compare several.
TEST(StudyParser, LabelsLetOneAlgorithmRunInSeveralConfigurations) {
  const std::string text =
      replaced(validStudy(), "[[optimizer]]\nname = \"ga\"\n",
               "[[optimizer]]\nname = \"ga\"\nlabel = \"ga-small\"\npopulation = 10\n\n"
               "[[optimizer]]\nname = \"ga\"\n");
  const StudySpec spec = parseStudyText(text, "labels.toml", testCatalog());
  ASSERT_EQ(spec.optimizers.size(), 2u);
  EXPECT_EQ(spec.optimizers[0].name, "ga-small");
  EXPECT_EQ(spec.optimizers[0].algorithm, "ga");
  EXPECT_EQ(spec.optimizers[0].settings.numbers.at("population"), 10.0);
  EXPECT_EQ(spec.optimizers[1].name, "ga");
  EXPECT_EQ(spec.optimizers[1].algorithm, "ga");
  // Without a label the same algorithm twice is refused, pointing at the remedy.
  const std::string twice = replaced(validStudy(), "[[optimizer]]\nname = \"ga\"\n",
                                     "[[optimizer]]\nname = \"ga\"\n\n[[optimizer]]\nname = \"ga\"\n");
  const InputError duplicate = parseError(twice);
  for (const char* fragment : {"optimizer[1].name", "already defined", "give each a label"})
    EXPECT_NE(duplicate.message().find(fragment), std::string::npos) << duplicate.message();
  const std::string bad = replaced(text, "label = \"ga-small\"", "label = \"ga small\"");
  expectError(parseError(bad), lineOf(bad, "ga small"), 0, {"optimizer[0].label", "'ga small'"});
}

TEST(StudyParser, ReferenceOptimizerIsOneOfTheStudys) {
  const std::string named = replaced(validStudy(), "target_fitness = 0.99",
                                     "target_fitness = 0.99\nreference = \"ga\"");
  EXPECT_EQ(parseStudyText(named, "test.toml", testCatalog()).reference, "ga");
  const std::string other = replaced(validStudy(), "target_fitness = 0.99",
                                     "target_fitness = 0.99\nreference = \"cmaes\"");
  expectError(parseError(other), lineOf(other, "reference"), 13,
              {"study.reference: 'cmaes' is not an optimizer of this study",
               "valid optimizers (this study's): ga"});
}

// A rule between settings is checked with the others, at the line of the setting it names, or
// at the table when the study wrote neither.
TEST(StudyParser, RefusesABrokenRuleBetweenSettingsAtItsLine) {
  const std::string text = replaced(validStudy(), "generations = 10", "elites = 20");
  expectError(parseError(text), lineOf(text, "elites = 20"), 10,
              {"optimizer[0].elites must be below population"});
  const std::string unwritten = replaced(validStudy(), "population = 20\n", "");
  Catalog catalog = testCatalog();
  catalog.optimizers[0].settings.settings[2].default_number = 200;  // elites above population
  expectError(parseError(unwritten, catalog), lineOf(unwritten, "[[optimizer]]"), 1,
              {"optimizer[0].elites must be below population"});
}

TEST(StudyParser, RefusesAnUnknownIntegratorListingTheIntegrators) {
  const std::string text = replaced(validStudy(), "integrator = \"RungeKuttaFeldberg\"",
                                    "integrator = \"Euler\"");
  expectError(parseError(text), lineOf(text, "Euler"), 14,
              {"phase[0].simulation.integrator", "unknown choice 'Euler'; valid choices:", "RungeKuttaMerson",
               "RungeKuttaFeldberg", "RungeKutta3", "SemiExplicitEuler2", "Verlet", "CPodes"});
}

TEST(StudyParser, RefusesAnUnknownOptimizerListingTheOptimizers) {
  const std::string text = replaced(validStudy(), "name = \"ga\"", "name = \"cmaes\"");
  expectError(parseError(text), lineOf(text, "cmaes"), 8,
              {"optimizer[0].name", "unknown optimizer 'cmaes'", "valid optimizers: ga"});
}

TEST(StudyParser, RefusesAnUnknownOptimizerSettingListingTheSettings) {
  const std::string text = replaced(validStudy(), "generations = 10", "mutation = 0.1");
  expectError(parseError(text), lineOf(text, "mutation = "), 1,
              {"optimizer[0].mutation", "'ga'", "population", "generations", "elites",
               "crossover_rate", "swap_probability", "mutation_rate", "mutation_step"});
}

TEST(StudyParser, RefusesAPhaseThatLacksModelGenes) {
  const std::string text = replaced(validStudy(), "[[phase.gene]]\nname = \"bottom_phase\"\n"
                                                  "min = -1\nmax = 1\n", "");
  const InputError error = parseError(text);
  expectError(error, lineOf(text, "[[phase]]"), 1,
              {"phase[0].gene", "phase 'spring' lacks genes for model 'two_link' with cost "
                                 "'min_spring_length': bottom_phase"});

  const std::string none = replaced(validStudy(), kGenes, "");
  expectError(parseError(none), lineOf(none, "[[phase]]"), 1,
              {"lacks genes for model 'two_link' with cost 'min_spring_length': top_amplitude, "
               "top_frequency, top_phase, bottom_amplitude, bottom_frequency, bottom_phase"});
}

TEST(StudyParser, ParseStudyFileReadsATemporaryFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "gaitforge_parser_test_study.toml";
  const std::string text = validStudy();
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
  const StudySpec spec = parseStudyFile(path.string(), testCatalog());
  EXPECT_EQ(spec.path, path.string());
  EXPECT_EQ(spec.source, text);
  EXPECT_EQ(spec.name, "ch2_two_link");
  ASSERT_EQ(spec.phases.size(), 1u);
  EXPECT_EQ(spec.phases[0].where.file, path.string());

  // Errors in a file name the file.
  {
    std::ofstream out(path, std::ios::binary);
    out << replaced(text, "duration = 6.0", "duration = -1");
  }
  try {
    parseStudyFile(path.string(), testCatalog());
    ADD_FAILURE() << "no error for a negative duration";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), path.string());
    EXPECT_EQ(error.line(), lineOf(text, "duration"));
    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ":", 0), 0u) << error.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace gaitforge::study

namespace gaitforge::study {
namespace {

const char* kAnalytic = R"([study]
name = "a"
seeds = [1]

[budget]
quick = 10
full = 20

[[phase]]
name = "sphere"
model = "analytic"
cost = "sphere"
dimension = 4
min = -5
max = 5

[[optimizer]]
name = "ga"
)";

TEST(StudyParser, AnalyticPhaseGeneratesItsGenes) {
  const StudySpec spec = parseStudyText(kAnalytic, "test.toml", testCatalog());
  const auto& genes = spec.phases.at(0).genes;
  ASSERT_EQ(genes.size(), 4u);
  EXPECT_EQ(genes[0].name, "x0");
  EXPECT_EQ(genes[3].name, "x3");
  EXPECT_EQ(genes[2].min, -5.0);
  EXPECT_EQ(genes[2].max, 5.0);
}

TEST(StudyParser, AnalyticPhaseRefusesSimulationKeysAndBadRanges) {
  std::string text = kAnalytic;
  const std::string with_duration =
      text.replace(text.find("dimension = 4"), 13, "dimension = 4\nduration = 6");
  expectError(parseError(with_duration), lineOf(with_duration, "duration = 6"), 0,
              {"phase[0].duration", "does not apply to analytic", "dimension, min, max"});
  std::string zero = kAnalytic;
  zero.replace(zero.find("dimension = 4"), 13, "dimension = 0");
  expectError(parseError(zero), lineOf(zero, "dimension = 0"), 0, {"phase[0].dimension"});
  std::string inverted = kAnalytic;
  inverted.replace(inverted.find("max = 5"), 7, "max = -6");
  expectError(parseError(inverted), lineOf(inverted, "max = -6"), 0, {"must be below max"});
  std::string missing = kAnalytic;
  missing.replace(missing.find("min = -5\n"), 9, "");
  expectError(parseError(missing), lineOf(missing, "[[phase]]"), 0, {"phase[0].min"});
  // Options and hand-over belong to simulated models.
  for (const std::string added : {"start_from = \"x\"", "start_file = \"x\"", "options = {}"}) {
    SCOPED_TRACE(added);
    std::string with = kAnalytic;
    with.replace(with.find("dimension = 4"), 13, "dimension = 4\n" + added);
    expectError(parseError(with), lineOf(with, added), 0,
                {"does not apply to analytic model 'analytic'"});
  }
}

TEST(StudyParser, SimulatedPhaseRefusesAnalyticKeys) {
  std::string text = validStudy();
  text.replace(text.find("duration = "), 0, "dimension = 3\n");
  expectError(parseError(text), lineOf(text, "dimension = 3"), 0,
              {"phase[0].dimension", "does not apply to simulated model 'two_link'"});
}

}  // namespace
}  // namespace gaitforge::study

namespace gaitforge::study {
namespace {

// Two phases of the test catalog's hopper: "run" starts from "stand" and sets one option.
const char* const kStand = R"([[phase]]
name = "stand"
model = "hopper"
cost = "height"
duration = 2

[[phase.gene]]
name = "leg_length"
min = 0.5
max = 1

[[phase.gene]]
name = "push"
min = 0
max = 1

)";

const char* const kRun = R"([[phase]]
name = "run"
model = "hopper"
cost = "speed"
duration = 4
start_from = "stand"

[phase.options]
ground = "rough"

[[phase.gene]]
name = "leg_length"
min = 0.5
max = 1

[[phase.gene]]
name = "stride"
min = 0.1
max = 2

)";

const char* const kRelayHeader = R"([study]
name = "relay"
seeds = [1]

[budget]
quick = 10
full = 20

)";

std::string relayStudy(const std::string& phases = std::string(kStand) + kRun) {
  return kRelayHeader + phases + "[[optimizer]]\nname = \"ga\"\n";
}

TEST(StudyParserHopper, ParsesGenesOptionsAndHandOver) {
  const std::string text = relayStudy();
  const StudySpec spec = parseStudyText(text, "relay.toml", testCatalog());
  ASSERT_EQ(spec.phases.size(), 2u);
  const PhaseSpec& stand = spec.phases[0];
  EXPECT_EQ(stand.genes.size(), 2u);
  EXPECT_EQ(stand.genes[1].name, "push");
  // Options not given take their defaults.
  EXPECT_EQ(stand.options.choices, (std::map<std::string, std::string>{{"ground", "flat"}}));
  EXPECT_EQ(stand.options.numbers, (std::map<std::string, double>{{"damping", 0.5}}));
  EXPECT_EQ(stand.start_from, "");
  const PhaseSpec& run = spec.phases[1];
  EXPECT_EQ(run.genes[1].name, "stride");
  EXPECT_EQ(run.options.choices, (std::map<std::string, std::string>{{"ground", "rough"}}));
  EXPECT_EQ(run.options.numbers, (std::map<std::string, double>{{"damping", 0.5}}));
  EXPECT_EQ(run.start_from, "stand");
  EXPECT_EQ(run.start_file, "");

  // A number option accepts an integer.
  const std::string damping =
      replaced(text, "ground = \"rough\"\n", "ground = \"slope\"\ndamping = 10\n");
  const StudySpec set = parseStudyText(damping, "relay.toml", testCatalog());
  EXPECT_EQ(set.phases[1].options.choices.at("ground"), "slope");
  EXPECT_DOUBLE_EQ(set.phases[1].options.numbers.at("damping"), 10.0);
}

TEST(StudyParserHopper, GenesDependOnTheCost) {
  // push is a gene of cost 'height', not of cost 'speed'.
  const std::string text = replaced(relayStudy(), "name = \"stride\"", "name = \"push\"");
  expectError(parseError(text), lineOf(text, "name = \"push\"\nmin = 0.1"), 8,
              {"phase[1].gene[1].name", "unknown gene 'push'",
               "valid genes for model 'hopper' with cost 'speed': leg_length, stride"});

  const std::string missing =
      replaced(relayStudy(), "[[phase.gene]]\nname = \"push\"\nmin = 0\nmax = 1\n", "");
  expectError(parseError(missing), lineOf(missing, "[[phase]]"), 1,
              {"phase[0].gene", "phase 'stand' lacks genes for model 'hopper' with cost "
                                "'height': push"});
}

TEST(StudyParserHopper, RefusesBadOptions) {
  const std::string unknown = replaced(relayStudy(), "ground = \"rough\"\n",
                                       "ground = \"rough\"\ngrip = 1\n");
  expectError(parseError(unknown), lineOf(unknown, "grip = 1"), 1,
              {"unknown key phase[1].options.grip in [phase.options]",
               "valid options for model 'hopper': ground, damping"});

  // A model without options refuses any.
  const std::string none = replaced(validStudy(), "\n[phase.simulation]\n",
                                    "\n[phase.options]\nwheels = 2\n\n[phase.simulation]\n");
  expectError(parseError(none), lineOf(none, "wheels = 2"), 1,
              {"unknown key phase[0].options.wheels", "model 'two_link' takes no options"});

  const std::string choice = replaced(relayStudy(), "ground = \"rough\"", "ground = \"ice\"");
  expectError(parseError(choice), lineOf(choice, "ground = \"ice\""), 10,
              {"phase[1].options.ground (terrain): unknown choice 'ice'",
               "valid choices: flat, rough, slope"});

  struct Case {
    std::string to, fragment;
  };
  const std::vector<Case> cases = {
      {"damping = 12",
       "phase[1].options.damping (joint damping, N m s/rad) must be between 0 and 10, got 12"},
      {"damping = -0.5", "got -0.5"},
      {"damping = inf", "phase[1].options.damping must be a finite number, got inf"},
      {"damping = \"high\"", "phase[1].options.damping must be a number, got a string"},
      {"ground = 3", "phase[1].options.ground must be a string, got an integer"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string text = replaced(relayStudy(), "ground = \"rough\"", c.to);
    const int column = columnOf(text, c.to) + static_cast<int>(c.to.find(" = ")) + 3;
    expectError(parseError(text), lineOf(text, c.to), column, {c.fragment.c_str()});
  }

  // [phase.options] must be a table.
  const std::string table =
      replaced(relayStudy(), "\n[phase.options]\nground = \"rough\"\n", "options = 3\n");
  expectError(parseError(table), lineOf(table, "options = 3"), 11,
              {"phase[1].options must be a table, got an integer"});
}

TEST(StudyParserHopper, RefusesStartFromAnythingButAnEarlierPhase) {
  // The first phase has no earlier phase; naming a later one does not help.
  const std::string first = replaced(relayStudy(), "cost = \"height\"\n",
                                     "cost = \"height\"\nstart_from = \"run\"\n");
  expectError(parseError(first), lineOf(first, "start_from = \"run\""), 14,
              {"phase[0].start_from: 'run' is not an earlier phase of this study",
               "there are no earlier phases"});

  // A phase cannot start from itself.
  const std::string self = replaced(relayStudy(), "start_from = \"stand\"", "start_from = \"run\"");
  expectError(parseError(self), lineOf(self, "start_from = \"run\""), 14,
              {"phase[1].start_from: 'run' is not an earlier phase", "earlier phases: stand"});

  // A third phase lists both earlier ones.
  const std::string third = relayStudy(std::string(kStand) + kRun +
                                       replaced(replaced(kRun, "name = \"run\"", "name = \"rest\""),
                                                "start_from = \"stand\"", "start_from = \"fly\""));
  expectError(parseError(third), lineOf(third, "start_from = \"fly\""), 14,
              {"phase[2].start_from: 'fly' is not an earlier phase",
               "earlier phases: stand, run"});
}

TEST(StudyParserHopper, RefusesHandOverWithModelsThatCannot) {
  const std::string two_link = replaced(validStudy(), "duration = 6.0\n",
                                        "duration = 6.0\nstart_from = \"spring\"\n");
  expectError(parseError(two_link), lineOf(two_link, "start_from"), 14,
              {"phase[0].start_from", "model 'two_link' does not support hand-over"});
  const std::string file = replaced(validStudy(), "duration = 6.0\n",
                                    "duration = 6.0\nstart_file = \"handover.json\"\n");
  expectError(parseError(file), lineOf(file, "start_file"), 14,
              {"phase[0].start_file", "model 'two_link' does not support hand-over"});

  // A hopper phase cannot start from a two_link phase.
  const std::string from = replaced(validStudy(), "\n[[optimizer]]\n",
                                    "\n" + replaced(kRun, "\"stand\"", "\"spring\"") +
                                        "[[optimizer]]\n");
  expectError(parseError(from), lineOf(from, "start_from"), 14,
              {"phase[1].start_from", "phase 'spring' has model 'two_link'",
               "cannot hand over"});
}

TEST(StudyParserHopper, RefusesAnEarlierPhaseOfAModelItCannotStartFrom) {
  // Both phases hand over, but this catalog's hopper starts only from a walker's state.
  Catalog catalog = testCatalog();
  for (auto& model : catalog.models)
    if (model.name == "hopper") model.starts_from = {"walker"};
  const std::string text = relayStudy();
  expectError(parseError(text, catalog), lineOf(text, "start_from"), 14,
              {"phase[1].start_from: a phase of model 'hopper' cannot start from phase 'stand', "
               "of model 'hopper'",
               "valid models to start from: walker"});
}

TEST(StudyParserHopper, ReadsAStartFileWholeAndChecksItsModels) {
  // The catalog's reader stands in for run/handover.h's: it names each step's model, or throws
  // as a damaged file would.
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / "parser_handover.json").lexically_normal();
  std::ofstream(path) << "{}";
  Catalog catalog = testCatalog();
  std::vector<std::string> models = {"hopper"};
  catalog.handover_file_phases = [&](const std::string& file) {
    if (models.empty()) throw InputError(file, 0, 0, "not valid JSON: cut short");
    std::vector<PhaseSpec> phases(models.size());
    for (std::size_t i = 0; i < models.size(); ++i) phases[i].model = models[i];
    return phases;
  };
  const std::string text = replaced(relayStudy(), "start_from = \"stand\"",
                                    "start_file = \"" + path + "\"");
  EXPECT_EQ(parseStudyText(text, "test.toml", catalog).phases[1].start_file, path);

  models = {"hopper", "two_link"};
  const std::string foreign = "phase[1].start_file: a phase of model 'hopper' cannot start from "
                              "step 2 of hand-over file '" + path + "', of model 'two_link'";
  expectError(parseError(text, catalog), lineOf(text, "start_file"), 14,
              {foreign.c_str(), "valid models to start from: hopper"});
  models.clear();
  const std::string damaged = "phase[1].start_file: " + path + ": not valid JSON: cut short";
  expectError(parseError(text, catalog), lineOf(text, "start_file"), 14, {damaged.c_str()});
}

TEST(StudyParserHopper, RefusesStartFromWithStartFile) {
  const std::string text = replaced(relayStudy(), "start_from = \"stand\"\n",
                                    "start_from = \"stand\"\nstart_file = \"handover.json\"\n");
  expectError(parseError(text), lineOf(text, "start_file"), 14,
              {"phase[1].start_file", "not both"});
}

TEST(StudyParserHopper, RefusesAStartFileThatIsNotAFile) {
  const std::string missing =
      replaced(relayStudy(), "start_from = \"stand\"",
               "start_file = \"/nonexistent/gaitforge/x/../handover.json\"");
  expectError(parseError(missing), lineOf(missing, "start_file"), 14,
              {"phase[1].start_file",
               "hand-over file '/nonexistent/gaitforge/handover.json' does not exist"});

  const std::string folder = std::filesystem::temp_directory_path().string();
  const std::string directory =
      replaced(relayStudy(), "start_from = \"stand\"", "start_file = '" + folder + "'");
  expectError(parseError(directory), lineOf(directory, "start_file"), 14,
              {"phase[1].start_file", "is not a regular file"});

  const std::string empty = replaced(relayStudy(), "start_from = \"stand\"", "start_file = \"\"");
  expectError(parseError(empty), lineOf(empty, "start_file"), 14,
              {"phase[1].start_file must not be empty"});
}

TEST(StudyParserHopper, ResolvesStartFileFromTheStudyFilesFolder) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "gaitforge_parser_test_handover";
  fs::remove_all(dir);
  fs::create_directories(dir / "earlier");
  std::ofstream(dir / "earlier" / "handover.json") << "{}\n";
  const fs::path study = dir / "study.toml";
  const std::string relative = "start_file = \"./earlier/../earlier/handover.json\"";
  std::ofstream(study) << relayStudy(replaced(kRun, "start_from = \"stand\"", relative));
  const StudySpec spec = parseStudyFile(study.string(), testCatalog());
  ASSERT_EQ(spec.phases.size(), 1u);
  EXPECT_EQ(spec.phases[0].start_file, (dir / "earlier" / "handover.json").string());
  EXPECT_EQ(spec.phases[0].start_from, "");

  // From text, the path is taken as written (normalized): here an absolute one.
  const std::string absolute = (dir / "." / "earlier" / "handover.json").string();
  const StudySpec text = parseStudyText(
      relayStudy(replaced(kRun, "start_from = \"stand\"", "start_file = '" + absolute + "'")),
      "relay.toml", testCatalog());
  EXPECT_EQ(text.phases[0].start_file, (dir / "earlier" / "handover.json").string());

  // The same relative path, read from a study elsewhere, names no file: it is relative to the
  // study file, not to the working directory.
  fs::create_directories(dir / "other");
  const fs::path elsewhere = dir / "other" / "study.toml";
  std::ofstream(elsewhere) << relayStudy(
      replaced(kRun, "start_from = \"stand\"", "start_file = \"earlier/handover.json\""));
  try {
    parseStudyFile(elsewhere.string(), testCatalog());
    ADD_FAILURE() << "no error for a start_file next to another study";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), elsewhere.string());
    EXPECT_EQ(error.line(), lineOf(relayStudy(kRun), "start_from"));
    EXPECT_NE(error.message().find((dir / "other" / "earlier" / "handover.json").string()),
              std::string::npos)
        << error.message();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gaitforge::study

namespace gaitforge::study {
namespace {

// Per-phase optimizers: a study of two optimizers where only "ga" runs "run", starting from
// "other"'s runs of "stand".
Catalog twoOptimizerCatalog() {
  Catalog catalog = testCatalog();
  OptimizerInfo other;
  other.name = "other";
  catalog.optimizers.push_back(other);
  return catalog;
}

std::string chainStudy(const std::string& run_keys) {
  std::string run = kRun;
  run = replaced(run, "start_from = \"stand\"\n", "start_from = \"stand\"\n" + run_keys);
  return std::string(kRelayHeader) + kStand + run +
         "[[optimizer]]\nname = \"ga\"\n\n[[optimizer]]\nname = \"other\"\n";
}

InputError chainError(const std::string& text) {
  return parseError(text, twoOptimizerCatalog());
}

TEST(StudyParserPhaseOptimizers, ReadsWhichOptimizersRunAPhaseAndWhoseRunItStartsFrom) {
  const StudySpec spec = parseStudyText(
      chainStudy("optimizers = [\"ga\"]\nstart_optimizer = \"other\"\n"), "chain.toml",
      twoOptimizerCatalog());
  EXPECT_TRUE(spec.phases[0].optimizers.empty());
  EXPECT_TRUE(runsPhase(spec.phases[0], "other"));
  EXPECT_EQ(spec.phases[1].optimizers, (std::vector<std::string>{"ga"}));
  EXPECT_FALSE(runsPhase(spec.phases[1], "other"));
  EXPECT_EQ(spec.phases[1].start_optimizer, "other");
}

TEST(StudyParserPhaseOptimizers, RefusesNamesThatAreNotTheStudysAndChainsThatCannotStart) {
  const std::string unknown = chainStudy("optimizers = [\"ga\", \"cmaes\"]\n");
  expectError(chainError(unknown), lineOf(unknown, "optimizers = "), 0,
              {"phase[1].optimizers[1]: 'cmaes' is not an optimizer of this study",
               "valid optimizers (this study's): ga, other"});
  const std::string twice = chainStudy("optimizers = [\"ga\", \"ga\"]\n");
  expectError(chainError(twice), lineOf(twice, "optimizers = "), 0, {"listed twice"});
  const std::string start = chainStudy("start_optimizer = \"best\"\n");
  expectError(chainError(start), lineOf(start, "start_optimizer"), 0,
              {"'best' is not an optimizer of this study", "ga, other"});
  // start_optimizer without start_from.
  const std::string alone = std::string(kRelayHeader) +
                            replaced(kStand, "duration = 2\n",
                                     "duration = 2\nstart_optimizer = \"ga\"\n") +
                            "[[optimizer]]\nname = \"ga\"\n";
  expectError(chainError(alone), lineOf(alone, "start_optimizer"), 0,
              {"applies only to a phase with start_from"});
  // "stand" is run by "ga" only, so "other"'s runs of "run" would have nothing to start from.
  std::string orphan = chainStudy("");
  orphan = replaced(orphan, "duration = 2\n", "duration = 2\noptimizers = [\"ga\"]\n");
  expectError(chainError(orphan), lineOf(orphan, "start_from = \"stand\""), 0,
              {"would start other's runs from other's runs of phase 'stand'",
               "set start_optimizer"});
}

}  // namespace
}  // namespace gaitforge::study
