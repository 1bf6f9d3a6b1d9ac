// What spreading a batch over MPI ranks costs (run/distributed_run.h), apart from any
// simulation: batches of an analytic function that costs microseconds, sent through the same
// spread Problem `gaitforge run` uses. Rank 0 times each batch; with one rank the time is the
// evaluation alone, with more it adds the broadcast of the batch, the claims of its parts and
// the evaluations sent back. Prints the median and quartiles per batch over BATCHES batches,
// and the bytes sent per batch.
//
//   mpirun -np N build/bin/bench_distributed_overhead [GENES] [BATCH] [BATCHES]
//   (default: 40 genes, the trot's; batches of 100, the GA's generation; 2000 batches)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gaitforge/core/rng.h"
#include "gaitforge/distributed/cluster.h"
#include "gaitforge/run/distributed_run.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/parser.h"

using namespace gaitforge;

int main(int argc, char** argv) {
  const distributed::ClusterSession cluster(argc, argv);
  const int genes = argc > 1 ? std::atoi(argv[1]) : 40;
  const int batch_size = argc > 2 ? std::atoi(argv[2]) : 100;
  const int batches = argc > 3 ? std::atoi(argv[3]) : 2000;
  const std::string text = "[study]\nname = \"overhead\"\nseeds = [1]\n"
                           "[budget]\nquick = 100\nfull = 100\n"
                           "[[phase]]\nname = \"sphere\"\nmodel = \"analytic\"\n"
                           "cost = \"sphere\"\ndimension = " +
                           std::to_string(genes) +
                           "\nmin = -1.0\nmax = 1.0\n[[optimizer]]\nname = \"ga\"\n"
                           "population = 100\n";
  const study::StudySpec spec = study::parseStudyText(text, "overhead.toml", catalog());
  if (!distributed::isRoot()) {
    serveEvaluations(spec, 1, nullptr);
    return 0;
  }
  std::vector<double> micros;
  {
    const EvaluationService service(spec, nullptr);
    PhaseInstance instance =
        spreadOverRanks(makePhaseInstance(spec.phases[0], 1), spec.phases[0], {});
    Rng rng(1);
    std::vector<std::vector<double>> batch(static_cast<std::size_t>(batch_size),
                                           std::vector<double>(static_cast<std::size_t>(genes)));
    for (int b = 0; b < batches; ++b) {
      for (auto& x : batch)
        for (double& g : x) g = rng.uniform(-1.0, 1.0);
      const auto start = std::chrono::steady_clock::now();
      const std::vector<Evaluation> results = instance.problem->evaluate(batch);
      micros.push_back(std::chrono::duration<double, std::micro>(
                           std::chrono::steady_clock::now() - start)
                           .count());
      if (results.size() != batch.size()) return 1;
    }
  }
  std::sort(micros.begin(), micros.end());
  const auto at = [&](double q) {
    return micros[static_cast<std::size_t>(q * static_cast<double>(micros.size() - 1))];
  };
  // The batch as run/distributed_run.h counts it; the parts' messages depend on the claims.
  const long sent = 25 + 8L * batch_size * (genes + 1);
  std::printf("ranks %d  genes %d  batch %d  batches %d\n", distributed::size(), genes,
              batch_size, batches);
  std::printf("per batch: median %.1f us (quartiles %.1f - %.1f)\n", at(0.5), at(0.25), at(0.75));
  std::printf("bytes per batch: %ld to each other rank, then per claimed part 36 and 17 per "
              "evaluation\n", sent);
  return 0;
}
