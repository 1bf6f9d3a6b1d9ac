#pragma once
// The names a study file may use, and the settings each optimizer accepts: the parser checks
// a study against a Catalog and lists the valid choices in its errors. The Catalog is built
// by the layer that knows the models and optimizers (run/registry.h), so that the parser
// itself stays free of Simbody.
#include <string>
#include <vector>

namespace gaitforge::study {

struct CostInfo {
  std::string name;                 // e.g. "min_spring_length"
  // Every parameter a study must give a gene for, with this cost: a cost may drive parameters
  // that another cost of the same model leaves alone.
  std::vector<std::string> genes;
};

// A model option: a setting of the model itself, not a gene (the optimizer never changes it).
struct OptionInfo {
  std::string name;                       // e.g. "wheels"
  std::vector<std::string> choices;       // non-empty: a string option taking one of these
  double min = 0.0, max = 0.0;            // choices empty: a number option in [min, max]
  std::string default_choice;             // default of a string option
  double default_value = 0.0;             // default of a number option
  std::string help;                       // one line for docs and errors
};

struct ModelInfo {
  std::string name;                       // e.g. "two_link"
  std::vector<CostInfo> costs;            // costs defined for this model
  std::vector<OptionInfo> options;        // model options a phase may set in [phase.options]
  // An analytic model has no simulation: its phase gives `dimension`, `min` and `max` instead
  // of genes, duration and simulation settings, and its genes are x0..x{dimension-1}.
  bool analytic = false;
  // Phases of this model may start from another phase's final state (start_from, start_file).
  bool handover = false;
};

struct SettingInfo {
  std::string name;                 // e.g. "population"
  bool integer = false;             // integer settings refuse 2.5
  double min = 0.0;                 // inclusive range
  double max = 0.0;
  double default_value = 0.0;
  std::string help;                 // one line for doc and errors
};

struct OptimizerInfo {
  std::string name;                 // e.g. "ga"
  std::vector<SettingInfo> settings;
};

struct Catalog {
  std::vector<ModelInfo> models;
  std::vector<OptimizerInfo> optimizers;
  std::vector<std::string> integrators;  // e.g. "RungeKuttaMerson"
};

}  // namespace gaitforge::study
