#pragma once
// Reads one [[phase]] table of a study file into a PhaseSpec, checked against the catalog:
// its model and cost, duration, [phase.simulation], genes, [phase.options] and hand-over
// (start_from, start_file). The study-level checks that need the optimizers too (optimizers,
// start_optimizer) are parser.cpp's.
#include <filesystem>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "gaitforge/study/catalog.h"
#include "gaitforge/study/checked_toml.h"
#include "gaitforge/study/settings_reader.h"
#include "gaitforge/study/study.h"
#include "gaitforge/study/trials_file.h"

namespace gaitforge::study {

// A simulated phase's duration, in seconds (the reason is where PhaseReader checks it); a
// hand-over file's recorded phases are held to the same bounds (run/handover.cpp).
constexpr double kMinDuration = 0.01;
constexpr double kMaxDuration = 600.0;

class PhaseReader : private CheckedToml {
 public:
  // base_dir: the folder a relative start_file is resolved from ("" for a study given as
  // text, whose paths are taken as written).
  PhaseReader(std::string file, std::filesystem::path base_dir, const Catalog& catalog)
      : CheckedToml(file),
        settings_(file),
        trials_(file),
        base_dir_(std::move(base_dir)),
        catalog_(catalog) {}

  // `path` is the table's key path (phase[2]); `earlier` the phases read before it.
  PhaseSpec read(const toml::table& table, const std::string& path,
                 const std::vector<PhaseSpec>& earlier) const;

 private:
  void readOptions(const toml::table& phase_table, const std::string& path,
                   const ModelInfo& model, PhaseSpec& phase) const;
  // [phase.robot] (study.h RobotUse): its keys and types, the file resolved and present.
  RobotUse readRobot(const toml::node& node, const std::string& path) const;
  // The names in an array of strings, each non-empty and unique.
  std::vector<std::string> readNames(const toml::node& node, const std::string& path) const;
  void readHandover(const toml::table& table, const std::string& path, const ModelInfo& model,
                    const std::vector<PhaseSpec>& earlier, PhaseSpec& phase) const;
  // The file `node` names (key path `key`), resolved from the study's folder; fails unless it
  // is a regular file. `what` names it in messages ("hand-over file").
  std::string existingFile(const toml::node& node, const std::string& key,
                           const std::string& what) const;
  // Fails at `node` unless `model`'s phases can start from the final state of `source_model`
  // (`source` names where that state comes from, for the message).
  void checkStartsFrom(const toml::node& node, const std::string& key, const ModelInfo& model,
                       const std::string& source_model, const std::string& source) const;
  // dimension (integer 1..1000), min < max: genes x0..x{n-1}, each in [min, max].
  void readAnalyticGenes(const toml::table& table, const std::string& path,
                         const std::string& where, PhaseSpec& phase) const;
  Gene readGene(const toml::table& table, const std::string& path, const ModelInfo& model,
                const CostInfo& cost) const;

  SettingsReader settings_;
  TrialTablesReader trials_;
  std::filesystem::path base_dir_;
  const Catalog& catalog_;
};

}  // namespace gaitforge::study
