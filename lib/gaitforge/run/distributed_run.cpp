#include "gaitforge/run/distributed_run.h"

#include <map>
#include <memory>
#include <string>

#include "gaitforge/distributed/cluster.h"
#include "gaitforge/distributed/wire.h"
#include "gaitforge/run/handover.h"
#include "gaitforge/run/phase_problem.h"

namespace gaitforge {

namespace {

namespace mpi = distributed;

// What rank 0 broadcasts; every other rank answers kEvaluate with its block's evaluations.
enum Command : std::uint8_t { kSetUp = 1, kEvaluate = 2, kRelease = 3, kQuit = 4 };

void putEvaluation(mpi::WireWriter& out, const Evaluation& e) {
  out.put(e.fitness).put<std::uint8_t>(e.failed ? 1 : 0).put(e.objectives);
}

Evaluation getEvaluation(mpi::WireReader& in) {
  Evaluation e;
  e.fitness = in.get<double>();
  e.failed = in.get<std::uint8_t>() != 0;
  e.objectives = in.getDoubles();
  return e;
}

std::vector<std::vector<double>> block(const std::vector<std::vector<double>>& batch, int rank,
                                       int ranks) {
  return {batch.begin() + static_cast<long>(blockStart(batch.size(), rank, ranks)),
          batch.begin() + static_cast<long>(blockStart(batch.size(), rank + 1, ranks))};
}

// Rank 0's side of a spread phase.
class DistributedProblem : public Problem {
 public:
  DistributedProblem(std::unique_ptr<Problem> local, std::uint64_t id)
      : local_(std::move(local)), id_(id) {}

  ~DistributedProblem() override {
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

    std::vector<Evaluation> results = local_->evaluate(block(batch, 0, mpi::size()));
    const std::vector<std::string> blocks = mpi::gather("");
    for (int r = 1; r < mpi::size(); ++r) {
      mpi::WireReader in(blocks[static_cast<std::size_t>(r)]);
      const auto count = in.get<std::uint64_t>();
      GF_CHECK(count == blockStart(batch.size(), r + 1, mpi::size()) -
                            blockStart(batch.size(), r, mpi::size()),
               "rank " << r << " answered " << count << " evaluations for its block");
      for (std::uint64_t i = 0; i < count; ++i) results.push_back(getEvaluation(in));
    }
    return results;
  }

 private:
  std::unique_ptr<Problem> local_;
  std::uint64_t id_;
};

std::uint64_t g_next_id = 1;

}  // namespace

std::size_t blockStart(std::size_t n, int rank, int ranks) {
  return n * static_cast<std::size_t>(rank) / static_cast<std::size_t>(ranks);
}

PhaseInstance spreadOverRanks(PhaseInstance local, const study::PhaseSpec& phase,
                              const std::vector<HandoverStep>& prelude) {
  if (mpi::size() == 1) return local;
  const std::uint64_t id = g_next_id++;
  std::string message = mpi::WireWriter()
                            .put<std::uint8_t>(kSetUp)
                            .put(id)
                            .put(phase.name)
                            .put(preludeJson(prelude).dump())
                            .bytes();
  mpi::broadcast(message);
  PhaseInstance spread;
  spread.simulated = local.simulated;  // still inside local.problem, now owned by the wrapper
  spread.problem = std::make_unique<DistributedProblem>(std::move(local.problem), id);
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
        PhaseInstance instance = makePhaseInstance(*phase, threads, prelude);
        if (instance.simulated) instance.simulated->setStop(stop);
        phases[id] = std::move(instance);
      } else if (command == kEvaluate) {
        const auto n = in.get<std::uint64_t>();
        std::vector<std::vector<double>> batch;
        for (std::uint64_t i = 0; i < n; ++i) batch.push_back(in.getDoubles());
        const auto it = phases.find(id);
        GF_CHECK(it != phases.end(), "rank 0 asked for phase " << id << ", never set up here");
        const auto mine = block(batch, mpi::rank(), mpi::size());
        const std::vector<Evaluation> results = it->second.problem->evaluate(mine);
        mpi::WireWriter out;
        out.put<std::uint64_t>(results.size());
        for (const auto& e : results) putEvaluation(out, e);
        mpi::gather(out.bytes());
      } else {
        throw Error("unknown command " + std::to_string(command) + " from rank 0");
      }
    } catch (const std::exception& e) {
      mpi::abortJob(e.what());
    }
  }
}

EvaluationService::~EvaluationService() {
  if (mpi::size() == 1 || !mpi::isRoot()) return;
  std::string message = distributed::WireWriter().put<std::uint8_t>(kQuit).bytes();
  distributed::broadcast(message);
}

}  // namespace gaitforge
