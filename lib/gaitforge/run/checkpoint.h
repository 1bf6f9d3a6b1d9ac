#pragma once
// A run's checkpoint: every batch of evaluations, once it has come back whole, is appended to
// RUN/checkpoint.journal (genes and outcome, doubles in hexadecimal so they read back bit for
// bit). `run --resume` and `compare --resume` start the optimizer again from its seed and
// answer its requests from the journal, without simulating, for as long as the journal lasts;
// then the run goes on with real evaluations. Every optimizer here is a deterministic function
// of its seed and the fitness values it is given, so the resumed run asks for exactly the
// points the first one did and ends byte-identical to a run that was never stopped.
//
// Why a journal rather than the optimizer's state: it works the same for the GA, both CMA-ES
// and every NLopt algorithm (NLopt keeps its state inside its C library and cannot save it),
// it cannot drift from the state an optimizer really uses, and the replay costs only the
// optimizer's own arithmetic (doc/performance.md). Every requested point is checked against
// the journal bit for bit, so a journal that no longer fits the run is found at once.
//
// A batch is written as one append ending in a checksum line; a kill mid-write leaves a torn
// last batch, which a resume drops (and redoes). A batch during which Ctrl-C arrived is not
// written: its evaluations were cut short and are no outcome of the genes.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gaitforge/opt/problem.h"

namespace gaitforge {

// What a journal belongs to: (field, value) pairs written in its header and compared on
// resume (study text, prelude and program as hashes, phase, optimizer, seed, budget).
using CheckpointIdentity = std::vector<std::pair<std::string, std::string>>;

// The checkpoint's file name in a run folder.
inline constexpr const char* kCheckpointFile = "checkpoint.journal";

// 64-bit FNV-1a of `text` as 16 hex digits: a fingerprint for the identity, not a security
// hash.
std::string fingerprint(const std::string& text);

// The fingerprint of the running program's own executable file (read once): a checkpoint
// written by another build is refused, since its fitness values may not be this build's
// physics; the ranks of an MPI job check they run one build.
const std::string& programFingerprint();

// The batches of a journal, as read back.
struct JournalContents {
  CheckpointIdentity identity;
  std::vector<std::vector<std::vector<double>>> batches;  // the genes of each batch
  std::vector<std::vector<Evaluation>> outcomes;          // their evaluations, same order
  std::size_t valid_bytes = 0;  // length of the part that parsed; a torn tail follows it
  long evaluations() const;
};

// Reads a journal; throws InputError naming the file when its header is not one. A torn or
// damaged batch ends what is read (valid_bytes says where). With `header_only`, the batches
// are not read (valid_bytes then ends at the header).
JournalContents readJournal(const std::string& path, bool header_only = false);

// "" when `identity` agrees with the journal's, else which field differs and how. Fields of
// `identity` the journal lacks count as different; fields only the journal has are ignored.
std::string identityMismatch(const CheckpointIdentity& journal,
                             const CheckpointIdentity& identity);

// Throws InputError naming the checkpoint at `path` and the field that differs when `journal`
// (read from it, with a whole header) was written for another run than `identity`'s.
void refuseForeignJournal(const std::string& path, const JournalContents& journal,
                          const CheckpointIdentity& identity);

class CheckpointedProblem : public Problem {
 public:
  // Journals `inner`'s evaluations to `path`. With `resume` and an existing journal there, its
  // batches are replayed first: InputError when it was written for another identity. Without
  // `resume` any journal there is replaced. `stop`: a batch that ends with *stop true is not
  // written.
  CheckpointedProblem(Problem& inner, std::string path, CheckpointIdentity identity,
                      bool resume, const std::atomic<bool>* stop);
  ~CheckpointedProblem() override;
  CheckpointedProblem(const CheckpointedProblem&) = delete;
  CheckpointedProblem& operator=(const CheckpointedProblem&) = delete;

  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  double failureFitness() const override { return inner_.failureFitness(); }
  // Replays while the journal lasts (ProblemBroken if a point differs from the journal's),
  // then evaluates and appends.
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override;

  // True while batches are still being answered from the journal.
  bool replaying() const { return next_ < journal_.batches.size(); }
  long replayedEvaluations() const { return replayed_; }
  long journaledEvaluations() const { return journal_.evaluations(); }
  // Removes the journal: the run's folder is complete and no longer needs it.
  void discard();

 private:
  void append(const std::vector<std::vector<double>>& batch,
              const std::vector<Evaluation>& outcomes);

  Problem& inner_;
  std::string path_;
  const std::atomic<bool>* stop_;
  JournalContents journal_;
  std::size_t next_ = 0;  // next journal batch to replay
  long replayed_ = 0;
  int fd_ = -1;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace gaitforge
