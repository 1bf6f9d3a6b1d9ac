#include "gaitforge/opt/problem.h"

#include <algorithm>
#include <cmath>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"

namespace gaitforge {

double decodeGene(const Gene& gene, double encoded) {
  // A NaN here would travel silently into a simulation; fail where it is still explicable.
  GF_CHECK(std::isfinite(encoded),
           "gene '" << gene.name << "': encoded value is not finite (" << encoded << ")");
  double value = gene.min + (encoded + 1.0) / 2.0 * (gene.max - gene.min);
  if (gene.resolution > 0.0) {
    // Counted from min so that min itself is always on the grid, whatever the resolution.
    value = gene.min + std::round((value - gene.min) / gene.resolution) * gene.resolution;
  }
  // Rounding may step just past max (max - min need not be a multiple of the resolution), and
  // an encoded value outside [-1, 1] must still give a value the model accepts.
  return std::clamp(value, gene.min, gene.max);
}

double encodeGene(const Gene& gene, double value) {
  const double span = gene.max - gene.min;
  // A gene fixed at one value carries no information: every encoding decodes to it, so any
  // answer is an inverse; the middle of the range is the least surprising one.
  if (span == 0.0) return 0.0;
  return 2.0 * (value - gene.min) / span - 1.0;
}

std::vector<double> decodeGenes(const std::vector<Gene>& genes,
                                const std::vector<double>& encoded) {
  GF_CHECK(genes.size() == encoded.size(),
           "decodeGenes: " << encoded.size() << " encoded values for " << genes.size()
                           << " genes");
  std::vector<double> decoded(genes.size());
  for (std::size_t i = 0; i < genes.size(); ++i) decoded[i] = decodeGene(genes[i], encoded[i]);
  return decoded;
}

std::string geneRangeProblem(const std::vector<Gene>& genes, const std::vector<double>& values) {
  if (values.size() != genes.size())
    return std::to_string(values.size()) + " values for " + std::to_string(genes.size()) +
           " genes";
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!(values[i] >= genes[i].min && values[i] <= genes[i].max))
      return genes[i].name + " = " + formatNumber(values[i]) + " is outside its range [" +
             formatNumber(genes[i].min) + ", " + formatNumber(genes[i].max) + "]";
  return "";
}

}  // namespace gaitforge
