#include "gaitforge/phase/descriptor.h"

namespace gaitforge {

std::vector<std::string> geneNamesOf(const study::PhaseSpec& spec) {
  std::vector<std::string> names;
  for (const auto& gene : spec.genes) names.push_back(gene.name);
  return names;
}

IntegratorSettings integratorOf(const study::PhaseSpec& spec) {
  return integratorSettingsTable().read(spec.simulation);
}

}  // namespace gaitforge
