#pragma once
// best.json: the record of one finished run (phase × optimizer × seed), written by
// run/results.cpp when the run ends and read back by everything that looks at a results
// folder (compare --resume, stored runs, plots, export, replay). This file is its one writer
// and reader: a field is added here, to the struct and to both functions.
//
// JSON has no NaN or infinity: such a number is written as null and read back as NaN.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitforge {

struct BestRun {
  std::string study;
  std::string phase;
  std::string optimizer;
  std::uint64_t seed = 0;
  std::string budget;                       // "quick" or "full"
  double fitness = 0.0;                     // the best found (maximized)
  std::optional<double> replay_fitness;     // the best genes simulated again (simulated phases)
  std::optional<double> target_fitness;     // the study's target, if any
  std::optional<long> evaluations_to_target;
  std::vector<std::pair<std::string, double>> genes;    // name -> value
  long evaluations = 0;
  long failed_evaluations = 0;
  long generations = 0;
  bool stopped_early = false;               // cut short by Ctrl-C
  double wall_seconds = 0.0;
  std::vector<std::pair<std::string, double>> metrics;  // the phase's physical results
  struct Simulation {                       // the replay (simulated phases)
    std::string outcome;                    // "completed", "terminated early", "failed"
    double end_time_s = 0.0;
    std::string failure;                    // why it failed, if it did
    std::string note;                       // what a reader should know
  };
  std::optional<Simulation> simulation;

  // The value of metric `name`, if the run reported one.
  std::optional<double> metric(const std::string& name) const;
  // The value of gene `name`; throws InputError naming `file` when best.json has none.
  double gene(const std::string& name, const std::string& file) const;
};

// A finite number, or null.
nlohmann::json jsonNumber(double value);

nlohmann::json bestRunJson(const BestRun& run);
// A key that is missing takes its default (NaN for fitness); one of the wrong type throws
// InputError naming `file`.
BestRun bestRunFromJson(const nlohmann::json& json, const std::string& file);
// Reads `path`; throws InputError naming it when it cannot be read or is not a best.json.
BestRun readBestRun(const std::string& path);
// Like readBestRun, but nullopt for a missing or malformed file (folders being written, or
// not run folders at all, are skipped by those that look through a tree).
std::optional<BestRun> tryReadBestRun(const std::string& path);

}  // namespace gaitforge
