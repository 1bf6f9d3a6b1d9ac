#pragma once
// A study, as read from a study file (TOML): what to optimize, with which optimizers, seeds and
// budgets. Everything here has been validated by the parser (parser.h): code behind it trusts
// its inputs. doc/study-files.md documents every key.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "gaitforge/opt/problem.h"
#include "gaitforge/settings/setting.h"
#include "gaitforge/study/trial_spec.h"

namespace gaitforge::study {

struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// A body file (doc/bodies.md) as read and checked: its [torso] and each [[leg]] with the
// [limb] table applied, every key filled (ModelInfo::body_torso, body_leg).
struct LegDescription {
  std::string name;
  SettingValues settings;
};
// A number of a body file given as a range instead of a value: a gene of every phase that
// names the body (doc/bodies.md "Design genes"). The description's own value for it is the
// range's middle.
struct DesignGene {
  std::string name;         // body_torso_<key>, body_limb_<key> or body_<group>_<key>
  std::string scope;        // "torso", "limb" (every leg) or a group's name (its legs)
  std::string key;          // the body file's key
  double min = 0.0, max = 0.0;
  std::string unit;
};
struct BodyDescription {
  std::string file;         // as the study names it, resolved from the study's folder
  SettingValues torso;
  std::vector<LegDescription> legs;
  std::vector<DesignGene> design;
  // `urdf`: the mechanism built from this URDF of the body (model/legged_body_urdf.h), its
  // text read with the body so that a hand-over replays without it. Empty = none.
  std::string urdf_file;    // resolved from the body file's folder
  std::string urdf_text;
};

// A phase's URDF robot, [phase.robot] (doc/urdf.md, issue 41): the file and what the study
// makes of it. The parser checks the keys and their types; the names against the robot are
// the model's to check (ModelInfo::robot_genes).
constexpr std::size_t kMaxUrdfBytes = std::size_t(16) << 20;  // a URDF file read, at most
struct RobotUse {
  std::string file;                     // resolved from the study's folder
  // The file's text, read with the study: a results folder's hand-over records it, so that a
  // run replays without the file (results travel; run/handover.h).
  std::string text;
  std::vector<std::string> feet;        // links, each with a sphere collision
  std::vector<std::string> driven;      // the joints the phase drives; empty = every moving one
  std::map<std::string, double> posture;  // joint -> its coordinate at the start, rad or m
  // Feet that land together, the groups evenly spaced over the cycle in this order; empty =
  // the gait pattern's groups, from where the feet stand (doc/urdf.md).
  std::vector<std::vector<std::string>> groups;
  bool fixed_root = false;              // weld the root link to the ground
  SourceLocation where;                 // the [phase.robot] table
};

struct PhaseSpec {
  std::string name;         // results go under DIR/<name>/
  std::string model;        // one of Catalog::models
  std::string cost;         // one of the model's costs
  double duration = 0.0;    // simulated seconds
  // [phase.simulation] of a simulated phase, every key filled (Catalog::simulation).
  SettingValues simulation;
  std::vector<Gene> genes;  // in the order of the file; names are the cost's parameters
  // [phase.options], every option of the model filled (defaults for those not given).
  SettingValues options;
  // Hand-over: at most one is set, and only for a model with ModelInfo::handover.
  std::string start_from;   // name of an earlier phase whose final state this phase starts from
  std::string start_file;   // hand-over file; relative paths resolved from the study's folder
  // With start_from: whose runs of that phase to start from ("" = each optimizer its own).
  std::string start_optimizer;
  std::vector<std::string> optimizers;  // the study's optimizers that run it ("" = all)
  // [[phase.trial]]: robustness trials the fitness is also taken over (ModelInfo::trials).
  std::vector<TrialSpec> trials;
  // `body`: the body file the phase's model is built from (ModelInfo::body); none = the
  // model's own body.
  std::optional<BodyDescription> body;
  // [phase.robot]: the URDF robot the phase's model is built from (ModelInfo::robot).
  std::optional<RobotUse> robot;
  SourceLocation where;
};

// Whether `optimizer` runs `phase` (every optimizer does unless the phase lists some).
inline bool runsPhase(const PhaseSpec& phase, const std::string& optimizer) {
  if (phase.optimizers.empty()) return true;
  for (const auto& name : phase.optimizers)
    if (name == optimizer) return true;
  return false;
}

struct OptimizerSpec {
  // Its name in this study (results folder, tables, phase.optimizers): the [[optimizer]]'s
  // label, or else its algorithm. Unique within a study.
  std::string name;
  std::string algorithm;                    // one of Catalog::optimizers, e.g. "cmaes"
  SettingValues settings;                   // every setting of that algorithm, defaults filled
  SourceLocation where;
};

// The folder name of an optimizer's runs (DIR/<phase>/<folder>/seed-<N>/): its name with ':'
// and '/' (of an algorithm's name such as "nlopt:LN_SBPLX") made '_', so that it stays one
// folder. The parser refuses two optimizers of a study whose folders would be one.
inline std::string optimizerFolder(const std::string& optimizer) {
  std::string folder = optimizer;
  for (char& c : folder)
    if (c == ':' || c == '/') c = '_';
  return folder;
}

struct StudySpec {
  std::string path;         // the file it was read from ("" for a string)
  std::string source;       // the file's text, copied into every results folder
  std::string name;
  std::string description;
  std::vector<std::uint64_t> seeds;
  std::map<std::string, long> budgets;      // "quick" and "full" -> evaluations
  std::optional<double> target_fitness;     // a run "succeeds" when it reaches this
  // The optimizer the comparison tests the others against ([study] reference; the first
  // optimizer listed when not given). A phase it does not run uses its first optimizer.
  std::string reference;
  std::vector<PhaseSpec> phases;
  std::vector<OptimizerSpec> optimizers;
};

}  // namespace gaitforge::study
