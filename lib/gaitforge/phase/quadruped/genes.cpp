#include "gaitforge/phase/quadruped/genes.h"

#include "gaitforge/core/error.h"

#include <algorithm>

namespace gaitforge {

namespace {
std::vector<std::string> prefixedPulseNames(const std::string& prefix) {
  std::vector<std::string> names;
  for (const auto& name : standingPulseGeneNames()) names.push_back(prefix + name);
  return names;
}

// The trot genes' joints in TrotLimbGenes order, front then hind.
constexpr double TrotLimbGenes::*kTrotJoints[5] = {&TrotLimbGenes::scapula,
                                                   &TrotLimbGenes::shoulder,
                                                   &TrotLimbGenes::elbow, &TrotLimbGenes::roll,
                                                   &TrotLimbGenes::yaw};
}  // namespace

const std::vector<std::string>& frontPulseNames() {
  static const std::vector<std::string> names = prefixedPulseNames("front_");
  return names;
}

const std::vector<std::string>& middleGeneNames() {
  static const std::vector<std::string> names = {
      "middle_scapula_amplitude", "middle_shoulder_amplitude", "middle_elbow_amplitude",
      "middle_roll_amplitude", "middle_yaw_amplitude"};
  return names;
}

std::vector<std::string> quadrupedGeneNames(QuadrupedTask task, bool middle) {
  static const std::vector<std::string> stand = prefixedPulseNames("hind_");
  static const std::vector<std::string> trot = {
      "front_scapula_amplitude", "front_shoulder_amplitude", "front_elbow_amplitude",
      "front_roll_amplitude",    "front_yaw_amplitude",      "hind_scapula_amplitude",
      "hind_shoulder_amplitude", "hind_elbow_amplitude",     "hind_roll_amplitude",
      "hind_yaw_amplitude"};
  static const std::vector<std::string> closed_loop = [] {
    std::vector<std::string> names = trot;
    for (const char* gain :
         {"contact_gain", "contact_phase", "coupling_gain", "heading_gain", "roll_gain"})
      names.push_back(gain);
    return names;
  }();
  GF_CHECK(!middle || isTrot(task), "quadruped: the middle legs' own genes are the trot's");
  std::vector<std::string> names = task == QuadrupedTask::Stand  ? stand
                                   : task == QuadrupedTask::Trot ? trot
                                                                 : closed_loop;
  if (middle) names.insert(names.end(), middleGeneNames().begin(), middleGeneNames().end());
  return names;
}

LimbPulses hindPulses(const std::vector<double>& genes) {
  GF_CHECK(genes.size() == 9, "quadruped: standing takes 9 genes, got " << genes.size());
  return limbPulses(genes.data());
}

TrotGenes trotGenes(const std::vector<double>& genes, bool middle) {
  const std::size_t own = middle ? 5 : 0;
  const std::size_t task = genes.size() - std::min(own, genes.size());
  GF_CHECK(task == 10 || task == 15, "quadruped: the trot takes 10 genes (15 closed loop)"
                                         << (middle ? ", and 5 for the middle legs" : "")
                                         << ", got " << genes.size());
  TrotGenes t;
  for (int j = 0; j < 5; ++j) {
    t.front.*kTrotJoints[j] = genes[j];
    t.hind.*kTrotJoints[j] = genes[5 + j];
  }
  if (task == 15) t.gains = {genes[10], genes[11], genes[12], genes[13], genes[14]};
  if (middle) {
    t.middle.emplace();
    for (int j = 0; j < 5; ++j) (*t.middle).*kTrotJoints[j] = genes[task + j];
  }
  return t;
}

}  // namespace gaitforge
