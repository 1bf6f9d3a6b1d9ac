#pragma once
// `gaitforge compare` over MPI (doc/distributed.md): whole runs handed out to the job's ranks
// as `--jobs` hands them to threads. Every rank, rank 0 included, runs `--jobs` runs side by
// side; a rank with a free slot asks rank 0 for the next unfinished run of the current phase
// and is told which (with the hand-over chain it starts from), to wait (the phase's last runs
// are still going, or the rank already runs its share of the phase), or that the comparison is
// over. Phases go in order, as locally.
//
// Each rank writes the folders of the runs it ran, so the results folder must be one shared
// file system for all ranks (as a cluster's home or scratch is); rank 0 reads a finished run
// back from its folder, keeps the hand-over book and alone writes comparison.csv,
// convergence.csv and summary.md. A run depends only on its phase, optimizer and seed, so
// the tables are those of a one-process comparison whatever the ranks and jobs. With
// `resume`, rank 0 keeps the finished runs before it hands any out, and a checkpointed run
// continues on whichever rank takes it.
#include <atomic>
#include <ostream>
#include <vector>

#include "gaitforge/run/compare.h"

namespace gaitforge {

// Called on every rank; returns the runs on rank 0 and nothing on the others. *stop is this
// rank's Ctrl-C; another rank's stops the whole comparison too, so rank 0 raises its own.
std::vector<FinishedRun> runDistributedComparison(const study::StudySpec& spec,
                                                  const CompareRequest& request,
                                                  std::atomic<bool>* stop,
                                                  std::ostream& progress);

}  // namespace gaitforge
