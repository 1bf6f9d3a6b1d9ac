#include "gaitforge/run/distributed_run.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gaitforge/distributed/cluster.h"
#include "gaitforge/distributed/wire.h"
#include "gaitforge/run/checkpoint.h"  // fingerprint
#include "gaitforge/run/handover.h"
#include "gaitforge/run/phase_problem.h"

namespace gaitforge {

namespace {

namespace mpi = distributed;

// What rank 0 broadcasts. After a kEvaluate, every rank claims parts of the batch from rank 0
// (kClaim, answered kPart) and sends each part's evaluations back (kEvaluations) until a claim
// finds nothing left.
enum Command : std::uint8_t { kSetUp = 1, kEvaluate = 2, kRelease = 3, kQuit = 4 };
enum Tag : int { kClaim = 21, kPart = 22, kEvaluations = 23 };

void putEvaluation(mpi::WireWriter& out, const Evaluation& e) {
  out.put(e.fitness)
      .put<std::uint8_t>(e.failed ? 1 : 0)
      .put(e.objectives)
      .put(e.constraint_violation);
}

Evaluation getEvaluation(mpi::WireReader& in) {
  Evaluation e;
  e.fitness = in.get<double>();
  e.failed = in.get<std::uint8_t>() != 0;
  e.objectives = in.getDoubles();
  e.constraint_violation = in.get<double>();
  return e;
}

std::vector<std::vector<double>> part(const std::vector<std::vector<double>>& batch,
                                      std::size_t first, std::size_t count) {
  return {batch.begin() + static_cast<long>(first),
          batch.begin() + static_cast<long>(first + count)};
}

// Rank 0's stop flag (EvaluationService): a part cut by another rank's Ctrl-C raises it, so
// the batch is not journaled and the run ends as stopped, as when rank 0's own Ctrl-C comes.
std::atomic<bool>* g_job_stop = nullptr;
// Rank 0's study text's fingerprint, for the other ranks to check theirs against.
std::string g_study_fingerprint;

int threadsOf(const PhaseInstance& instance) {
  return instance.simulated ? instance.simulated->threads() : 1;
}

// The parts of one batch still to hand out, by guided self-scheduling: each claim takes half
// of an even share of what is left, and at least one individual per thread of the claimer.
// Big parts first keep the messages few; small ones at the end let a rank whose individuals
// happened to be slow (long walks against early falls) finish with the others.
class BatchClaims {
 public:
  BatchClaims(std::size_t size, int ranks) : size_(size), ranks_(ranks) {}

  // (first, count) of the claimed part; count 0 once the batch is all handed out.
  std::pair<std::size_t, std::size_t> claim(int threads) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::size_t left = size_ - next_;
    const std::size_t share = (left + 2 * ranks_ - 1) / (2 * static_cast<std::size_t>(ranks_));
    const std::size_t count = std::min(left, std::max(share, static_cast<std::size_t>(threads)));
    const std::size_t first = next_;
    next_ += count;
    return {first, count};
  }

 private:
  std::mutex mutex_;
  std::size_t size_;
  std::size_t ranks_;
  std::size_t next_ = 0;
};

// Rank 0's side of a spread phase.
class DistributedProblem : public Problem {
 public:
  DistributedProblem(std::unique_ptr<Problem> local, int threads, std::uint64_t id)
      : local_(std::move(local)), threads_(threads), id_(id) {}

  ~DistributedProblem() override {
    // While an exception unwinds, the other ranks may be anywhere; the MPI_Abort that follows
    // ends them (apps/gaitforge/main.cpp).
    if (std::uncaught_exceptions() > 0) return;
    std::string message = mpi::WireWriter().put<std::uint8_t>(kRelease).put(id_).bytes();
    mpi::broadcast(message);
  }

  const std::vector<Gene>& genes() const override { return local_->genes(); }
  double failureFitness() const override { return local_->failureFitness(); }

  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    mpi::WireWriter out;
    out.put<std::uint8_t>(kEvaluate).put(id_).put<std::uint64_t>(batch.size());
    for (const auto& genes : batch) out.put(genes);
    std::string message = out.bytes();
    mpi::broadcast(message);

    std::vector<Evaluation> results(batch.size());
    BatchClaims claims(batch.size(), mpi::size());
    // Rank 0's own share runs beside the loop below, which serves the other ranks (only this
    // thread calls MPI).
    std::future<void> own = std::async(std::launch::async, [&] {
      for (;;) {
        const auto [first, count] = claims.claim(threads_);
        if (count == 0) return;
        const std::vector<Evaluation> done = local_->evaluate(part(batch, first, count));
        std::copy(done.begin(), done.end(), results.begin() + static_cast<long>(first));
      }
    });
    try {
      serveClaims(batch, claims, results);
    } catch (const std::exception& e) {
      // The other ranks wait for answers this rank will not give: end the job now.
      mpi::abortJob(e.what());
    }
    own.get();
    return results;
  }

 private:
  // Answers the other ranks' claims and files their evaluations until every rank has been
  // told the batch is all handed out and every part has come back.
  void serveClaims(const std::vector<std::vector<double>>& batch, BatchClaims& claims,
                   std::vector<Evaluation>& results) {
    int ranks_done = 0;
    std::size_t received = 0;  // evaluations back from other ranks
    std::size_t handed_out = 0;
    // Idle looks back soon after a message (the next claim tends to follow) and ever less
    // often, to 1 ms, while the ranks compute: this loop shares the cores with them.
    auto pause = std::chrono::microseconds(10);
    while (ranks_done < mpi::size() - 1 || received < handed_out) {
      bool busy = false;
      while (const std::optional<mpi::Message> ask = mpi::poll(kClaim)) {
        busy = true;
        mpi::WireReader in(ask->bytes);
        const auto [first, count] = claims.claim(in.get<std::int32_t>());
        mpi::send(ask->from, kPart,
                  mpi::WireWriter().put<std::uint64_t>(first).put<std::uint64_t>(count).bytes());
        handed_out += count;
        if (count == 0) ++ranks_done;
      }
      while (const std::optional<mpi::Message> back = mpi::poll(kEvaluations)) {
        busy = true;
        mpi::WireReader in(back->bytes);
        const auto first = in.get<std::uint64_t>();
        const auto count = in.get<std::uint64_t>();
        GF_CHECK(first + count <= batch.size(),
                 "rank " << back->from << " sent evaluations " << first << "+" << count
                         << " of a batch of " << batch.size());
        for (std::uint64_t i = 0; i < count; ++i) results[first + i] = getEvaluation(in);
        if (in.get<std::uint8_t>() != 0 && g_job_stop) g_job_stop->store(true);
        received += count;
      }
      if (busy) {
        pause = std::chrono::microseconds(10);
      } else {
        std::this_thread::sleep_for(pause);
        pause = std::min<std::chrono::microseconds>(2 * pause, std::chrono::milliseconds(1));
      }
    }
  }

  std::unique_ptr<Problem> local_;
  int threads_;
  std::uint64_t id_;
};

std::uint64_t g_next_id = 1;

}  // namespace

void putJobIdentity(distributed::WireWriter& out, const std::string& study_fingerprint) {
  out.put(study_fingerprint).put(programFingerprint());
}

void checkJobIdentity(distributed::WireReader& in, const study::StudySpec& spec) {
  GF_CHECK(in.getString() == fingerprint(spec.source),
           "this rank's study file differs from rank 0's (same path, other text): every rank "
           "must read the same study");
  GF_CHECK(in.getString() == programFingerprint(),
           "this rank runs another build of gaitforge than rank 0: every rank must run the "
           "same one");
}

PhaseInstance spreadOverRanks(PhaseInstance local, const study::PhaseSpec& phase,
                              const std::vector<HandoverStep>& prelude) {
  if (mpi::size() == 1) return local;
  const std::uint64_t id = g_next_id++;
  mpi::WireWriter out;
  out.put<std::uint8_t>(kSetUp).put(id).put(phase.name).put(preludeJson(prelude).dump());
  putJobIdentity(out, g_study_fingerprint);
  std::string message = out.bytes();
  mpi::broadcast(message);
  PhaseInstance spread;
  spread.simulated = local.simulated;  // still inside local.problem, now owned by the wrapper
  spread.problem =
      std::make_unique<DistributedProblem>(std::move(local.problem), threadsOf(local), id);
  return spread;
}

void serveEvaluations(const study::StudySpec& spec, int threads, const std::atomic<bool>* stop) {
  std::map<std::uint64_t, PhaseInstance> phases;
  for (;;) {
    std::string message;
    mpi::broadcast(message);
    try {
      mpi::WireReader in(message);
      const auto command = in.get<std::uint8_t>();
      if (command == kQuit) return;
      const auto id = in.get<std::uint64_t>();
      if (command == kRelease) {
        phases.erase(id);
      } else if (command == kSetUp) {
        const std::string name = in.getString();
        const study::PhaseSpec* phase = nullptr;
        for (const auto& p : spec.phases)
          if (p.name == name) phase = &p;
        GF_CHECK(phase != nullptr, "rank 0 set up phase '" << name
                                                           << "', which this study file lacks");
        const auto prelude = preludeFromJson(nlohmann::json::parse(in.getString()));
        checkJobIdentity(in, spec);
        PhaseInstance instance = makePhaseInstance(*phase, threads, prelude);
        if (instance.simulated) instance.simulated->setStop(stop);
        phases[id] = std::move(instance);
      } else if (command == kEvaluate) {
        const auto n = in.get<std::uint64_t>();
        std::vector<std::vector<double>> batch;
        for (std::uint64_t i = 0; i < n; ++i) batch.push_back(in.getDoubles());
        const auto it = phases.find(id);
        GF_CHECK(it != phases.end(), "rank 0 asked for phase " << id << ", never set up here");
        const std::int32_t threads = threadsOf(it->second);
        for (;;) {
          mpi::send(0, kClaim, mpi::WireWriter().put(threads).bytes());
          const std::string answer = mpi::receive(0, kPart);
          mpi::WireReader part_in(answer);
          const auto first = part_in.get<std::uint64_t>();
          const auto count = part_in.get<std::uint64_t>();
          if (count == 0) break;
          GF_CHECK(first + count <= n, "rank 0 handed out " << first << "+" << count
                                                             << " of a batch of " << n);
          const std::vector<Evaluation> results =
              it->second.problem->evaluate(part(batch, first, count));
          mpi::WireWriter out;
          out.put<std::uint64_t>(first).put<std::uint64_t>(results.size());
          for (const auto& e : results) putEvaluation(out, e);
          // Whether this rank's Ctrl-C may have cut these evaluations short.
          out.put<std::uint8_t>(stop && stop->load() ? 1 : 0);
          mpi::send(0, kEvaluations, out.bytes());
        }
      } else {
        throw Error("unknown command " + std::to_string(command) + " from rank 0");
      }
    } catch (const std::exception& e) {
      mpi::abortJob(e.what());
    }
  }
}

EvaluationService::EvaluationService(const study::StudySpec& spec, std::atomic<bool>* stop) {
  g_job_stop = stop;
  g_study_fingerprint = fingerprint(spec.source);
}

EvaluationService::~EvaluationService() {
  g_job_stop = nullptr;
  if (mpi::size() == 1 || !mpi::isRoot() || std::uncaught_exceptions() > 0) return;
  std::string message = distributed::WireWriter().put<std::uint8_t>(kQuit).bytes();
  distributed::broadcast(message);
}

}  // namespace gaitforge
