#include "gaitforge/run/stored_run.h"

#include <filesystem>

#include "gaitforge/core/error.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/parser.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

StoredRun fromHandover(const std::string& path) {
  const Handover handover = readHandoverFile(path);
  StoredRun run;
  run.prelude = handover.steps;
  run.spec = run.prelude.back().spec;
  run.genes = run.prelude.back().genes;
  run.prelude.pop_back();
  return run;  // handoverFromJson checked the genes against their recorded ranges
}

// The genes of a best.json, in the order given; `file` names it in the error.
std::vector<double> genesOf(const BestRun& best, const std::vector<std::string>& names,
                            const std::string& file) {
  std::vector<double> values;
  for (const std::string& name : names) values.push_back(best.gene(name, file));
  return values;
}

std::vector<std::string> namesOf(const std::vector<Gene>& genes) {
  std::vector<std::string> names;
  for (const Gene& g : genes) names.push_back(g.name);
  return names;
}

}  // namespace

std::vector<double> bestGenes(const std::string& best_json, const std::vector<std::string>& names) {
  return genesOf(readBestRun(best_json), names, best_json);
}

std::vector<double> bestGenes(const std::string& best_json, const std::vector<Gene>& genes) {
  return bestGenes(best_json, namesOf(genes));
}

StoredRun loadStoredRun(const std::string& source) {
  const fs::path path(source);
  if (fs::is_regular_file(path)) return fromHandover(source);
  if (!fs::is_directory(path) || !fs::exists(path / "best.json"))
    throw InputError(source + ": neither a handover.json file nor a run folder with best.json");
  if (fs::exists(path / "handover.json")) return fromHandover((path / "handover.json").string());

  const std::string best_json = (path / "best.json").string();
  const BestRun best = readBestRun(best_json);
  const study::StudySpec study = study::parseStudyFile((path / "study.toml").string(), catalog());
  const std::string& name = best.phase;
  StoredRun run;
  bool found = false;
  for (const auto& p : study.phases)
    if (p.name == name) {
      run.spec = p;
      found = true;
    }
  if (!found) throw InputError(source + ": its study has no phase '" + name + "'");
  run.genes = genesOf(best, namesOf(run.spec.genes), best_json);
  const std::string problem = geneRangeProblem(run.spec.genes, run.genes);
  if (!problem.empty()) throw InputError(best_json + ": " + problem + " in its study");
  return run;
}

}  // namespace gaitforge
