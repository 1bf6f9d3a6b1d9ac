#include "gaitforge/phase/gene_slots.h"

#include <algorithm>

#include "gaitforge/core/error.h"

namespace gaitforge {

GeneSlots::GeneSlots(const std::vector<std::string>& canonical,
                     const std::vector<std::string>& order, const std::string& model)
    : model_(model) {
  GF_CHECK(order.size() == canonical.size(),
           model << " needs " << canonical.size() << " genes, got " << order.size());
  std::vector<bool> seen(canonical.size(), false);
  for (const auto& name : order) {
    const auto it = std::find(canonical.begin(), canonical.end(), name);
    GF_CHECK(it != canonical.end(), model << " has no gene '" << name << "'");
    const int slot = static_cast<int>(it - canonical.begin());
    GF_CHECK(!seen[slot], model << ": gene '" << name << "' given twice");
    seen[slot] = true;
    slot_.push_back(slot);
  }
}

std::vector<double> GeneSlots::canonical(const std::vector<double>& genes) const {
  GF_CHECK(genes.size() == slot_.size(),
           model_ << ": expected " << slot_.size() << " genes, got " << genes.size());
  std::vector<double> out(genes.size());
  for (std::size_t i = 0; i < genes.size(); ++i) out[slot_[i]] = genes[i];
  return out;
}

}  // namespace gaitforge
