#pragma once
// `gaitforge run` over MPI (doc/distributed.md). Rank 0 runs the study as one process would;
// the only difference is its phase's Problem: each batch goes to every rank, and the ranks
// (rank 0 too) claim parts of it from rank 0 until none is left, evaluate each part on their
// own threads and send the evaluations back, which rank 0 puts in batch order. Parts shrink
// as the batch runs out (guided self-scheduling), so a rank that drew slow individuals does
// not hold the others up. The other ranks build the same phase from the same study file and
// hand-over chain, and every simulation depends only on its genes, so the results are
// bit-identical to a one-process run for any number of ranks and threads.
//
// What goes over the wire per batch of n individuals of g genes: the batch to every other rank,
// 25 + 8·n·(g + 1) bytes; per claimed part a 4-byte claim, a 16-byte answer and 16 bytes plus
// 17 per evaluation (and 8 per objective) back; one more claim per rank, answered "none".
// bench/distributed_overhead.cpp measures the time.
#include <atomic>
#include <cstdint>
#include <vector>

#include "gaitforge/distributed/wire.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/study.h"

namespace gaitforge {

// Rank 0: `local` with its batches spread over every rank of the job; the other ranks build
// `phase` after `prelude` now. With one rank, `local` is returned as it is.
PhaseInstance spreadOverRanks(PhaseInstance local, const study::PhaseSpec& phase,
                              const std::vector<HandoverStep>& prelude);

// Every rank but 0: builds and evaluates what rank 0's spread phases ask for, each on
// `threads` threads (0 = one per core), until rank 0's EvaluationService ends. Once *stop is
// true (this rank's Ctrl-C), evaluations in flight end at their next step and score as failed,
// and rank 0 is told so: it then stops the run as if its own Ctrl-C had come. A phase that
// cannot be built here, or a study file that differs from rank 0's, ends the whole job, naming
// this rank.
void serveEvaluations(const study::StudySpec& spec, int threads, const std::atomic<bool>* stop);

// Rank 0, for the life of a distributed `run` of `spec`: `stop` is the flag the run stops on,
// raised when another rank reports its evaluations were cut by its Ctrl-C; when the service ends
// normally, the other ranks' serveEvaluations return. (Ending by an exception, it leaves them
// to the MPI_Abort that follows: they may not be listening.)
class EvaluationService {
 public:
  EvaluationService(const study::StudySpec& spec, std::atomic<bool>* stop);
  ~EvaluationService();
  EvaluationService(const EvaluationService&) = delete;
  EvaluationService& operator=(const EvaluationService&) = delete;
};

// What every message that sets work up on another rank carries (here and in
// run/distributed_compare.cpp): the fingerprints of rank 0's study text and of its build, so that
// a rank that reads another study or runs another build ends the job instead of giving other
// numbers. checkJobIdentity throws Error naming what differs.
void putJobIdentity(distributed::WireWriter& out, const std::string& study_fingerprint);
void checkJobIdentity(distributed::WireReader& in, const study::StudySpec& spec);

}  // namespace gaitforge
