#include "gaitforge/run/stored_run.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "gaitforge/core/error.h"
#include "gaitforge/report/csv_table.h"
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
  return run;
}

}  // namespace

StoredRun loadStoredRun(const std::string& source) {
  const fs::path path(source);
  if (fs::is_regular_file(path)) return fromHandover(source);
  if (!fs::is_directory(path) || !fs::exists(path / "best.json"))
    throw InputError(source + ": neither a handover.json file nor a run folder with best.json");
  if (fs::exists(path / "handover.json")) return fromHandover((path / "handover.json").string());

  const auto best = nlohmann::json::parse(readTextFile((path / "best.json").string()));
  const study::StudySpec study = study::parseStudyFile((path / "study.toml").string(), catalog());
  const std::string name = best.value("phase", "");
  StoredRun run;
  bool found = false;
  for (const auto& p : study.phases)
    if (p.name == name) {
      run.spec = p;
      found = true;
    }
  if (!found) throw InputError(source + ": its study has no phase '" + name + "'");
  for (const Gene& g : run.spec.genes) run.genes.push_back(best.at("genes").at(g.name).get<double>());
  return run;
}

}  // namespace gaitforge
