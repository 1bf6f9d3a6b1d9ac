#pragma once
// One phase of a study simulated once with genes the user gives (for example a thesis table's
// published values, or a best.json's genes on a changed model), with every channel recorded.
// The phase starts where its study says (start_file) or from a hand-over file given here
// (needed for a phase with start_from, whose earlier phase is not run).
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gaitforge/phase/phase.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

struct GeneEvaluation {
  std::string phase;
  std::vector<Gene> genes;           // the phase's genes, in study order
  std::vector<double> values;        // what was evaluated, same order
  PhaseOutcome outcome;              // fitness, metrics, note, final state
  std::string timeseries_csv;        // empty for analytic phases
  std::optional<Handover> handover;  // for phases that hand over
};

// Throws InputError (naming the phase, the gene and its range, or the valid phase names) for
// an unknown phase, a wrong number of values, a value outside its gene's range, or a phase
// with start_from but no `start_file`. `start_file` (may be empty) overrides the study's.
// Once *stop is true (Ctrl-C), the hand-over chain's re-simulation or the phase's simulation
// ends at its next integrator step and Interrupted (sim/simulation_guard.h) is thrown: an
// evaluation cut short is no result.
GeneEvaluation evaluateGenes(const study::StudySpec& spec, const std::string& phase_name,
                             const std::vector<double>& values, const std::string& start_file,
                             const std::atomic<bool>* stop = nullptr);
// The checks of the genes alone (phase, count, ranges), for use before anything is written.
void checkGenes(const study::StudySpec& spec, const std::string& phase_name,
                const std::vector<double>& values);
// Every check evaluateGenes makes before it simulates: the genes, and the hand-over file the
// phase starts from (`start_file`, else the study's), read whole. For use before anything is
// written.
void checkEvaluation(const study::StudySpec& spec, const std::string& phase_name,
                     const std::vector<double>& values, const std::string& start_file);

// "a,b,c" -> numbers; throws InputError naming the item that is not a number.
std::vector<double> parseGeneList(const std::string& text);

// `values` replayed under each trial (study/trial_spec.h) from the phase's start; throws as
// evaluateGenes (Interrupted too), and InputError for an analytic phase or Error for a model
// without trials.
std::vector<TrialOutcome> evaluateTrials(const study::StudySpec& spec,
                                         const std::string& phase_name,
                                         const std::vector<double>& values,
                                         const std::string& start_file,
                                         const std::vector<TrialSpec>& trials,
                                         const std::atomic<bool>* stop = nullptr);
// trials.csv: one row per trial (trial, survived, kept_course, end_time_s, forward_speed_m_s, heading_deg,
// max_yaw_deg, lateral_drift_m, note); and the same as a Markdown table with the survivors'
// count, for the terminal.
std::string trialsCsv(const std::vector<TrialOutcome>& outcomes);
std::string trialsTable(const std::vector<TrialOutcome>& outcomes);

// evaluation.json: phase, genes by name, fitness, failed, note, metrics.
nlohmann::json evaluationJson(const GeneEvaluation& evaluation);

// Writes evaluation.json, timeseries.csv and handover.json (those that apply) into `dir`,
// each atomically.
void writeEvaluationFolder(const std::string& dir, const GeneEvaluation& evaluation);

}  // namespace gaitforge
