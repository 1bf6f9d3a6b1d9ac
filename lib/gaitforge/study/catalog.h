#pragma once
// The names a study file may use, and the settings each takes: the parser checks a study
// against a Catalog and lists the valid choices in its errors. The Catalog is built by the
// layer that knows the models and optimizers (run/registry.h) from their settings tables
// (settings/settings_table.h), so that the parser itself stays free of Simbody.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/settings/setting.h"
#include "gaitforge/study/study.h"

namespace gaitforge::study {

struct CostInfo {
  std::string name;                 // e.g. "min_spring_length"
  // Every parameter a study must give a gene for, with this cost: a cost may drive parameters
  // that another cost of the same model leaves alone.
  std::vector<std::string> genes;
  // Parameters a study may add to these (the model checks which combinations it takes).
  std::vector<std::string> optional_genes;
};

struct ModelInfo {
  std::string name;                 // e.g. "two_link"
  std::vector<CostInfo> costs;      // costs defined for this model
  SettingsSchema options;           // the model's options, [phase.options] (never genes)
  // An analytic model has no simulation: its phase gives `dimension`, `min` and `max` instead
  // of genes, duration and simulation settings, and its genes are x0..x{dimension-1}.
  bool analytic = false;
  // Phases of this model may start from another phase's final state (start_from, start_file).
  bool handover = false;
  // The models whose final state a phase of this model can start from (its hand-over chain
  // re-simulated on this model, run/handover.h).
  std::vector<std::string> starts_from;
  // Its phases may list robustness trials ([[phase.trial]], study/trial_spec.h).
  bool trials = false;
  // Its phases may name a body file (`body`, doc/bodies.md), read against these tables; what
  // the file's values together cannot build (a posture a leg cannot reach, a leg the model's
  // phases need and the body lacks) is body_problem's to say: the leg it concerns ("" = the
  // body as a whole) and why, or nothing.
  bool body = false;
  SettingsSchema body_torso, body_leg;
  std::function<std::optional<std::pair<std::string, std::string>>(const BodyDescription&)>
      body_problem;
  // Its phases name a URDF robot ([phase.robot]): robot_genes gives the genes `phase`'s cost
  // takes on that robot (they depend on its joints), its options read; it throws InputError
  // naming the URDF file and element for a robot it cannot build or a name the robot lacks.
  std::function<CostInfo(const PhaseSpec& phase)> robot_genes;
  // What a phase's genes, options and body together cannot run (the middle legs' own genes on
  // a body without middle legs, say), or nothing; refused at the phase's genes.
  std::function<std::optional<std::string>(const PhaseSpec&)> genes_problem;
  // What keeps `phase` from continuing from `earlier`'s final state once their models may
  // hand over (the quadruped's: a hand-over continues on the body it ran), or nothing;
  // refused at start_from or start_file.
  std::function<std::optional<std::string>(const PhaseSpec& phase, const PhaseSpec& earlier)>
      continues_problem;
};

struct OptimizerInfo {
  std::string name;                 // e.g. "ga"
  SettingsSchema settings;
  // What makes a run with these settings on that many genes within that budget impossible, or
  // "" (Optimizer::problemWith; never asked when empty).
  std::function<std::string(const SettingValues&, std::size_t dimension, long budget)>
      problem_with;
};

struct Catalog {
  std::vector<ModelInfo> models;
  std::vector<OptimizerInfo> optimizers;
  SettingsSchema simulation;        // [phase.simulation] of every simulated phase
  // The phase of each step of the hand-over file at `path`, oldest first, once the file has
  // been read and checked whole (its genes within their recorded ranges, its state sizes);
  // throws InputError naming the file and what is wrong. Empty: hand-over files are not read
  // when parsing (a catalog without the run layer).
  std::function<std::vector<PhaseSpec>(const std::string& path)> handover_file_phases;
};

// The names of catalog entries (models, costs, optimizers), in order, for messages.
template <typename Info>
std::vector<std::string> namesOf(const std::vector<Info>& infos) {
  std::vector<std::string> names;
  for (const auto& info : infos) names.push_back(info.name);
  return names;
}

}  // namespace gaitforge::study
