#pragma once
// A stored best run, loaded back so it can be simulated again: its phase, the genes it found
// and the chain of earlier phases it started from. The source is either a run folder (best.json
// with handover.json, or with the study.toml copy when the phase hands nothing over) or a
// handover.json file on its own (tests/data/regression/<name>.handover.json), which carries
// all three.
#include <string>
#include <vector>

#include "gaitforge/run/handover.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

struct StoredRun {
  study::PhaseSpec spec;              // the phase that ran
  std::vector<double> genes;          // its best genes, in spec.genes order
  std::vector<HandoverStep> prelude;  // the phases before it, oldest first
};

// The genes a best.json file records ("genes": name -> value), in the order given. Throws
// InputError naming the file and the first gene it lacks.
std::vector<double> bestGenes(const std::string& best_json, const std::vector<std::string>& names);
std::vector<double> bestGenes(const std::string& best_json, const std::vector<Gene>& genes);

// Throws InputError naming the source when it is neither a run folder nor a handover file, or
// when the folder's study has no phase of best.json's name.
StoredRun loadStoredRun(const std::string& source);

}  // namespace gaitforge
