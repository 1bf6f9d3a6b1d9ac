#pragma once
// One results folder per phase × optimizer × seed: DIR/<phase>/<optimizer>/seed-<N>/ with
//   best.json        fitness, genes (name -> value), seed, evaluations, optimizer, phase, metrics
//   history.csv      one row per generation
//   improvements.csv every improvement of the best so far: evaluation, best (for compare)
//   timeseries.csv   the best individual re-simulated with every channel recorded
//   study.toml       a copy of the study file
//   handover.json    phases that support hand-over: the chain of phases that led to the best
//                    run's final state, and that state (run/handover.h)
//   front.csv        problems with objectives: the run's non-dominated evaluations (run/front.h)
// Every file is written atomically (core/atomic_file.h).
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitforge/opt/optimizer.h"
#include "gaitforge/phase/phase.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/run/front.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

struct RunRecord {
  std::string study;
  std::string phase;
  std::string optimizer;
  std::string budget;            // "quick" or "full"
  std::uint64_t seed = 0;
  std::vector<Gene> genes;
  OptimizationResult result;
  PhaseOutcome replay;           // the best genes simulated again, recorded (simulated phases)
  bool simulated = true;         // false for analytic phases: no replay, no timeseries
  std::optional<double> target;  // the study's target fitness, if any
  std::optional<long> evaluations_to_target;
  std::vector<std::pair<long, double>> improvements;  // (evaluation, best so far)
  double wall_seconds = 0.0;
  std::optional<Handover> handover;  // where the best run ended, for a later phase
  std::vector<FrontRow> front;       // the non-dominated evaluations, when they had objectives
};

std::string runFolder(const std::string& out_dir, const std::string& phase,
                      const std::string& optimizer, std::uint64_t seed);
std::string historyCsv(const std::vector<GenerationRecord>& history);
std::string improvementsCsv(const std::vector<std::pair<long, double>>& improvements);
// Reads an improvements.csv back; throws InputError naming the file and line if any row is
// malformed or cut short.
std::vector<std::pair<long, double>> readImprovementsCsv(const std::string& path);
// What best.json records of a run (report/best_run.h writes and reads it).
BestRun bestRunOf(const RunRecord& record);

// A finished run as the tables of `run` and `compare` list it: its best.json and its
// improvements.
struct FinishedRun {
  BestRun best;
  std::vector<std::pair<long, double>> improvements;  // (evaluation, best so far)
};
FinishedRun finishedRunOf(const RunRecord& record);
// Reads best.json and improvements.csv of a run folder; throws InputError naming the file.
FinishedRun readFinishedRun(const std::string& folder);
// Writes best.json, history.csv, timeseries.csv (simulated phases), front.csv (a front) and
// study.toml into `folder`.
void writeRunFolder(const std::string& folder, const RunRecord& record,
                    const std::string& timeseries_csv, const std::string& study_source);

}  // namespace gaitforge
