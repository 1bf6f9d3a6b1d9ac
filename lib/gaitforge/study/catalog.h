#pragma once
// The names a study file may use, and the settings each optimizer accepts: the parser checks
// a study against a Catalog and lists the valid choices in its errors. The Catalog is built
// by the layer that knows the models and optimizers (run/registry.h), so that the parser
// itself stays free of Simbody.
#include <string>
#include <vector>

namespace gaitforge::study {

struct ModelInfo {
  std::string name;                 // e.g. "two_link"
  std::vector<std::string> genes;   // every parameter a study must give a gene for
  std::vector<std::string> costs;   // costs defined for this model, e.g. "min_spring_length"
  // An analytic model has no simulation: its phase gives `dimension`, `min` and `max` instead
  // of genes, duration and simulation settings, and its genes are x0..x{dimension-1}.
  bool analytic = false;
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
