#pragma once
// A run's checkpoint: every batch of evaluations, once it has come back whole, is appended to
// RUN/checkpoint.journal (each evaluation's outcome, doubles in hexadecimal so they read back
// bit for bit, and a 64-bit fingerprint of its genes' bit patterns). `run --resume` and
// `compare --resume` start the optimizer again from its seed and answer its requests from the
// journal, without simulating, for as long as the journal lasts; then the run goes on with
// real evaluations. Every optimizer here is a deterministic function of its seed and the
// fitness values it is given, so the resumed run asks for exactly the points the first one
// did and ends byte-identical to a run that was never stopped.
//
// Why a journal rather than the optimizer's state: it works the same for the GA, both CMA-ES
// and every NLopt algorithm (NLopt keeps its state inside its C library and cannot save it),
// it cannot drift from the state an optimizer really uses, and the replay costs only the
// optimizer's own arithmetic (doc/performance.md). Every requested point is checked against
// the journal's fingerprint of it, so a journal that no longer fits the run is found at once.
//
// Why fingerprints rather than the genes: the replay recomputes every point, so the journal
// needs the genes only to check them, and a fingerprint checks them as well while its size
// does not grow with the gene count. Journals of genes ("gaitforge checkpoint 1", up to
// 5f9e2a7: 19 bytes per gene per evaluation, 2.8 GB for an analytic run of 1000 genes)
// are still read, in bounded memory, and written again as fingerprints when resumed.
// Measured (doc/study-files.md, "Checkpoints"), whatever the number of genes: 39 to 41 bytes
// per evaluation for optimizers that evaluate a generation per batch (ga, nsga2, cmaes; about 40
// for the GA at 1000 genes, where version 1 wrote 18 992), 68 for those that evaluate one
// point per batch (NLopt, simbody-cmaes); about 23 more per objective or constraint violation.
//
// The journal's size is bounded: a batch that would take it past journalLimit() ends the run
// (ProblemBroken) with the journal whole before it, to be resumed under a higher limit.
//
// A batch is written as one append ending in a checksum line; a kill mid-write leaves a torn
// last batch, which a resume drops (and redoes). A batch during which Ctrl-C arrived is not
// written: its evaluations were cut short and are no outcome of the genes. The journal is
// opened without following a symbolic link: a link at its place is refused.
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

// A 64-bit fingerprint of the bit patterns of `genes` (so 0.0 and -0.0 differ), as the journal
// keeps each evaluation's genes: two gene vectors that differ in one gene always differ in it.
// Not a security hash (a journal's outcomes are trusted anyway).
std::uint64_t geneFingerprint(const std::vector<double>& genes);

// The largest journal a run writes, by default; the environment variable overrides it (a
// whole number of bytes, or with KiB, MiB, GiB or TiB: "4GiB"). An environment variable and
// not a study key, so that a run stopped at the limit resumes under a higher one with the
// same study.
inline constexpr std::uint64_t kDefaultJournalLimit = std::uint64_t(1) << 30;  // 1 GiB
inline constexpr const char* kJournalLimitVariable = "GAITFORGE_JOURNAL_LIMIT";
// The limit in force: kJournalLimitVariable's, else kDefaultJournalLimit. InputError naming
// the variable for a value that is not one.
std::uint64_t journalLimit();

// The fingerprint of the running program's own executable file (read once): a checkpoint
// written by another build is refused, since its fitness values may not be this build's
// physics; the ranks of an MPI job check they run one build.
const std::string& programFingerprint();

// The batches of a journal, as read back.
struct JournalContents {
  CheckpointIdentity identity;
  int version = 0;  // 1: genes written out (an older build's), 2: their fingerprints
  // Each batch's genes, one geneFingerprint per evaluation (of a version-1 journal: computed
  // from the genes it holds).
  std::vector<std::vector<std::uint64_t>> batches;
  std::vector<std::vector<Evaluation>> outcomes;  // their evaluations, same order
  std::size_t valid_bytes = 0;  // length of the part that parsed; a torn tail follows it
  long evaluations() const;
};

// Reads a journal of either version, line by line (memory bounded by what it holds, not by
// its size on disk); throws InputError naming the file when its header is not one, or when it
// is a symbolic link or not a regular file. A torn or damaged batch ends what is read
// (valid_bytes says where). With `header_only`, the batches are not read (valid_bytes then
// ends at the header).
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
  // batches are replayed first: InputError when it was written for another identity; a
  // journal of version 1 is first written again as version 2. Without `resume` any journal
  // there is replaced. `stop`: a batch that ends with *stop true is not written. A batch that
  // would take the journal past `limit_bytes` throws ProblemBroken, which ends the run.
  CheckpointedProblem(Problem& inner, std::string path, CheckpointIdentity identity,
                      bool resume, const std::atomic<bool>* stop,
                      std::uint64_t limit_bytes = journalLimit());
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
  std::uint64_t limit_bytes_;
  JournalContents journal_;
  std::uint64_t bytes_ = 0;  // the journal's size on disk
  long journaled_ = 0;       // evaluations it holds
  std::size_t next_ = 0;  // next journal batch to replay
  long replayed_ = 0;
  int fd_ = -1;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace gaitforge
