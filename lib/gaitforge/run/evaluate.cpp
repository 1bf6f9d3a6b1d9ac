#include "gaitforge/run/evaluate.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/decimal_number.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"
#include "gaitforge/run/phase_problem.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/results.h"
#include "gaitforge/sim/simulation_guard.h"

namespace gaitforge {

namespace {

const study::PhaseSpec& findPhase(const study::StudySpec& spec, const std::string& name) {
  std::ostringstream valid;
  for (const auto& phase : spec.phases) {
    if (phase.name == name) return phase;
    valid << (valid.tellp() > 0 ? ", " : "") << phase.name;
  }
  throw InputError(spec.path, 0, 0,
                   "no phase '" + name + "' in study " + spec.name + "; valid phases: " +
                       valid.str());
}

}  // namespace

std::vector<double> parseGeneList(const std::string& text) {
  // Decimal numbers only (core/decimal_number.h), each may have spaces around it.
  std::vector<double> values;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::size_t end = comma == std::string::npos ? text.size() : comma;
    std::string_view item = std::string_view(text).substr(begin, end - begin);
    constexpr std::string_view kSpaces = " \t\r\n\f\v";
    item.remove_prefix(std::min(item.size(), item.find_first_not_of(kSpaces)));
    item.remove_suffix(item.size() - (item.find_last_not_of(kSpaces) + 1));
    std::string problem;
    const std::optional<double> value = parseDecimal(item, &problem);
    if (!value)
      throw InputError("--genes: value " + std::to_string(values.size() + 1) + ": " + problem +
                       " (expected a,b,c,...)");
    values.push_back(*value);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return values;
}

void checkGenes(const study::StudySpec& spec, const std::string& phase_name,
                const std::vector<double>& values) {
  const study::PhaseSpec& phase = findPhase(spec, phase_name);
  std::ostringstream names;
  for (const auto& gene : phase.genes) names << (names.tellp() > 0 ? ", " : "") << gene.name;
  if (values.size() != phase.genes.size())
    throw InputError("--genes: phase '" + phase.name + "' has " +
                     std::to_string(phase.genes.size()) + " genes (" + names.str() +
                     "), got " + std::to_string(values.size()) + " values");
  const std::string problem = geneRangeProblem(phase.genes, values);
  if (!problem.empty()) throw InputError("--genes: " + problem + " in the study");
}

namespace {

// The hand-over steps `phase` starts from: `start_file`, else the study's; checked as the
// study's own start_file was when it was parsed.
std::vector<HandoverStep> preludeOf(const study::PhaseSpec& phase, const std::string& start_file) {
  const std::string& file = start_file.empty() ? phase.start_file : start_file;
  if (file.empty() && !phase.start_from.empty())
    throw InputError("phase '" + phase.name + "' starts from phase '" + phase.start_from +
                     "', which evaluate does not run: give --start with its handover.json");
  const std::vector<HandoverStep> prelude =
      file.empty() ? std::vector<HandoverStep>{} : readHandoverFile(file).steps;
  if (!file.empty()) {
    const study::ModelInfo& model = phaseDescriptor(phase.model).info;
    for (const auto& step : prelude) {
      const auto& accepted = model.starts_from;
      if (std::find(accepted.begin(), accepted.end(), step.spec.model) == accepted.end())
        throw InputError(file, 0, 0,
                         "phase '" + phase.name + "' (model '" + phase.model +
                             "') cannot start from this hand-over's phase '" + step.spec.name +
                             "', of model '" + step.spec.model + "'" +
                             (accepted.empty() ? std::string("; its model takes no hand-over")
                                               : "; valid models to start from: " +
                                                     joinNames(accepted)));
    }
  }
  return prelude;
}

}  // namespace

void checkEvaluation(const study::StudySpec& spec, const std::string& phase_name,
                     const std::vector<double>& values, const std::string& start_file) {
  checkGenes(spec, phase_name, values);
  preludeOf(findPhase(spec, phase_name), start_file);
}

GeneEvaluation evaluateGenes(const study::StudySpec& spec, const std::string& phase_name,
                             const std::vector<double>& values, const std::string& start_file,
                             const std::atomic<bool>* stop) {
  checkGenes(spec, phase_name, values);
  const study::PhaseSpec& phase = findPhase(spec, phase_name);
  const std::vector<HandoverStep> prelude = preludeOf(phase, start_file);

  // The chain is re-simulated when the phase is built, so that is interruptible too.
  return interruptible(stop, [&] {
    GeneEvaluation result;
    result.phase = phase.name;
    result.genes = phase.genes;
    result.values = values;
    PhaseInstance instance = makePhaseInstance(phase, 1, prelude);
    if (!instance.simulated) {
      result.outcome.evaluation = instance.problem->evaluate({values}).front();
      return result;
    }
    Phase& simulated = instance.simulated->phase(0);
    Recorder recorder(simulated.prepare(values));
    result.outcome = simulated.run(values, &recorder);
    // Before the recording is formatted: a long run's table takes a while to write out.
    if (stop != nullptr && stop->load()) throw Interrupted();
    result.timeseries_csv = recorder.toCsv();
    if (result.outcome.final_state)
      result.handover = handoverAfter(prelude, phase, values, *result.outcome.final_state);
    return result;
  });
}

nlohmann::json evaluationJson(const GeneEvaluation& e) {
  nlohmann::json genes = nlohmann::json::object();
  for (std::size_t i = 0; i < e.genes.size(); ++i) genes[e.genes[i].name] = e.values[i];
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& [name, value] : e.outcome.metrics) metrics[name] = jsonNumber(value);
  return {{"phase", e.phase},
          {"genes", genes},
          {"fitness", jsonNumber(e.outcome.evaluation.fitness)},
          {"failed", e.outcome.evaluation.countsAsFailed()},
          {"note", e.outcome.note},
          {"failure", e.outcome.status.failure},
          {"metrics", metrics}};
}

std::vector<TrialOutcome> evaluateTrials(const study::StudySpec& spec,
                                         const std::string& phase_name,
                                         const std::vector<double>& values,
                                         const std::string& start_file,
                                         const std::vector<TrialSpec>& trials,
                                         const std::atomic<bool>* stop) {
  checkGenes(spec, phase_name, values);
  const study::PhaseSpec& phase = findPhase(spec, phase_name);
  if (phaseDescriptor(phase.model).info.analytic)
    throw InputError("phase '" + phase.name + "' is analytic: it has no robustness trials");
  const std::vector<HandoverStep> prelude = preludeOf(phase, start_file);
  // Each trial's simulation ends at its next step once *stop is set; those after it at their
  // first.
  return interruptible(stop, [&] {
    PhaseInstance instance = makePhaseInstance(phase, 1, prelude);
    return instance.simulated->phase(0).runTrials(values, trials);
  });
}

std::string trialsCsv(const std::vector<TrialOutcome>& outcomes) {
  std::ostringstream out;
  out << "trial,survived,kept_course,end_time_s,forward_speed_m_s,heading_deg,max_yaw_deg,"
         "lateral_drift_m,note\n";
  for (const TrialOutcome& t : outcomes) {
    // Names and notes are free text: quoted, their double quotes made single.
    std::string name = t.name, note = t.note;
    std::replace(name.begin(), name.end(), '"', '\'');
    std::replace(note.begin(), note.end(), '"', '\'');
    out << '"' << name << "\"," << (t.survived ? 1 : 0) << ',' << (t.kept_course ? 1 : 0) << ','
        << formatNumber(t.end_time) << ','
        << formatNumber(t.forward_speed) << ',' << formatNumber(t.heading_deg) << ','
        << formatNumber(t.max_yaw_deg) << ',' << formatNumber(t.lateral_drift_m) << ",\""
        << note << "\"\n";
  }
  return out.str();
}

std::string trialsTable(const std::vector<TrialOutcome>& outcomes) {
  std::ostringstream out;
  out << "| trial | survived | kept course | to s | speed m/s | heading deg | max yaw deg | "
         "drift m | note |\n|---|---|---|---|---|---|---|---|---|\n";
  int survived = 0, kept = 0;
  for (const TrialOutcome& t : outcomes) {
    survived += t.survived ? 1 : 0;
    kept += t.kept_course ? 1 : 0;
    out << "| " << t.name << " | " << (t.survived ? "yes" : "no") << " | "
        << (t.kept_course ? "yes" : "no") << " | "
        << fmt::format("{:.2f} | {:.3f} | {:.1f} | {:.1f} | {:.3f}", t.end_time, t.forward_speed,
                       t.heading_deg, t.max_yaw_deg, t.lateral_drift_m)
        << " | " << t.note << " |\n";
  }
  out << "\nsurvived " << survived << " of " << outcomes.size() << " trials; kept course (forward, "
      << "heading within " << kCourseLimitDeg << " degrees at the end) in " << kept << "\n";
  return out.str();
}

void writeEvaluationFolder(const std::string& dir, const GeneEvaluation& e) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  writeFileAtomically((fs::path(dir) / "evaluation.json").string(),
                      evaluationJson(e).dump(2) + "\n");
  if (!e.timeseries_csv.empty())
    writeFileAtomically((fs::path(dir) / "timeseries.csv").string(), e.timeseries_csv);
  if (e.handover)
    writeFileAtomically((fs::path(dir) / "handover.json").string(),
                        handoverJson(*e.handover).dump(1) + "\n");
}

}  // namespace gaitforge
