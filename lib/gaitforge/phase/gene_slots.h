#pragma once
// A study lists a phase's genes in any order; a phase reads them by its own canonical order.
// GeneSlots maps one onto the other once, when the phase is built.
#include <string>
#include <vector>

namespace gaitforge {

class GeneSlots {
 public:
  // `order` must be a permutation of `canonical`; throws gaitforge::Error naming `model`
  // and the gene otherwise.
  GeneSlots(const std::vector<std::string>& canonical, const std::vector<std::string>& order,
            const std::string& model);
  // The genes of a run(), given in the study's order, in canonical order.
  std::vector<double> canonical(const std::vector<double>& genes) const;

 private:
  std::string model_;
  std::vector<int> slot_;  // slot_[i] = canonical position of the study's i-th gene
};

}  // namespace gaitforge
