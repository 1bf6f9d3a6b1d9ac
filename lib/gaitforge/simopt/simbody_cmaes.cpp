#include "gaitforge/simopt/simbody_cmaes.h"

#include <SimTKmath.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <limits>
#include <mutex>
#include <system_error>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/core/rng.h"
#include "gaitforge/core/subprocess.h"
#include "gaitforge/core/text_format.h"

namespace gaitforge {

namespace {

namespace fs = std::filesystem;

// Returned for a call that is not evaluated (past the budget, after the stop flag, after an
// error). It is also c-cmaes's stopFitness, so the run ends after the current generation.
constexpr double kSkipped = std::numeric_limits<double>::lowest();
// Real objective values are clamped to [kLowestReal, max] so that none can be mistaken for
// kSkipped, and so that infinities never enter c-cmaes's arithmetic.
constexpr double kLowestReal = 0.5 * std::numeric_limits<double>::lowest();

// c-cmaes seeds above this are halved (to avoid an endless loop on 32-bit systems), which
// would map two of our seeds to one of its streams.
constexpr std::uint64_t kSeedModulus = 2000000000;

// The working directory and c-cmaes's error file are shared by the whole process.
std::mutex& runMutex() {
  static std::mutex mutex;
  return mutex;
}

constexpr const char* kScratchPrefix = "gaitforge-simbody-cmaes-";

// Removes the scratch directories of runs killed before they could remove their own (SIGKILL,
// an out-of-memory kill): ours by name, gaitforge-simbody-cmaes-<pid>-XXXXXX, owned by this
// user, and their process gone. A directory whose process lives is a run at work and stays;
// links are never followed.
void removeScratchOfGoneRuns() {
  std::error_code error;
  for (fs::directory_iterator it(fs::temp_directory_path(error), error), end; !error && it != end;
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kScratchPrefix, 0) != 0) continue;
    const std::string rest = name.substr(std::string(kScratchPrefix).size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || dash > 9 ||
        rest.find_first_not_of("0123456789") != dash)
      continue;
    struct stat st {};
    if (::lstat(it->path().c_str(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid())
      continue;
    if (processAlive(static_cast<pid_t>(std::stol(rest.substr(0, dash))))) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

// A fresh directory for c-cmaes's files. enter() makes it the working directory, leave()
// restores the original one; the destructor leaves and removes it with everything inside.
// A killed run's is removed by the next run's (removeScratchOfGoneRuns).
class ScratchDirectory {
 public:
  ScratchDirectory() : original_(fs::current_path()) {
    removeScratchOfGoneRuns();
    // mkdtemp rather than a name of our own: atomic and unique even across processes; the pid
    // tells which process a leftover (after a crash) belonged to.
    std::string pattern = (fs::temp_directory_path() /
                           (kScratchPrefix + std::to_string(::getpid()) + "-XXXXXX"))
                              .string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    GF_CHECK(::mkdtemp(buffer.data()) != nullptr,
             "simbody-cmaes: cannot create a scratch directory " << pattern << ": "
                                                                 << std::strerror(errno));
    path_ = buffer.data();
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  ~ScratchDirectory() {
    leaveNoThrow();
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }

  void enter() { fs::current_path(path_); }
  void leave() { fs::current_path(original_); }
  void enterNoThrow() noexcept {
    std::error_code ignored;
    fs::current_path(path_, ignored);
  }
  void leaveNoThrow() noexcept {
    std::error_code ignored;
    fs::current_path(original_, ignored);
  }

 private:
  fs::path original_;
  fs::path path_;
};

// Everything one run needs while c-cmaes calls back; the OptimizerSystem points here.
struct RunState {
  RunState(Problem& problem, const RunOptions& options, std::size_t lambda)
      : problem(&problem),
        genes(&problem.genes()),
        options(&options),
        lambda(lambda),
        ledger(problem, result, std::chrono::steady_clock::now()) {}

  Problem* problem;
  const std::vector<Gene>* genes;
  const RunOptions* options;
  ScratchDirectory* scratch = nullptr;
  std::size_t lambda;

  OptimizationResult result;
  RunLedger ledger;                // fills `result`
  std::vector<double> generation;  // fitness of this generation's points so far
  bool stop_requested = false;     // the stop flag was seen at a generation boundary
  bool stopping = false;           // evaluate nothing more
  // An error that must end the run (a broken Problem, a throwing callback). Throwing it
  // through Simbody would skip cmaes_exit and leak c-cmaes's state, so it is kept here, the
  // run is wound down and it is rethrown after optimize() returns.
  std::exception_ptr error;

  void flushGeneration() {
    if (generation.empty()) return;
    const GenerationRecord record = ledger.addGeneration(generation);
    generation.clear();
    if (options->on_generation) options->on_generation(record);
  }

  // The fitness of one encoded point; failures score problem->failureFitness().
  double evaluate(const std::vector<double>& encoded) {
    std::vector<Evaluation> evaluations;
    Evaluation evaluation;
    try {
      evaluations = problem->evaluate({decodeGenes(*genes, encoded)});
    } catch (const ProblemBroken&) {
      throw;
    } catch (const std::exception&) {
      // Problem::evaluate must not throw for a bad individual; if it does anyway, the
      // individual is what failed, not the run.
      evaluation.failed = true;
    }
    if (!evaluation.failed) {
      GF_CHECK(evaluations.size() == 1, "simbody-cmaes: the problem returned "
                                            << evaluations.size()
                                            << " evaluations for a batch of 1");
      evaluation = evaluations[0];
    }
    const double fitness = ledger.record(evaluation, encoded);
    generation.push_back(fitness);
    // c-cmaes asks for exactly lambda points per generation, so this is its boundary.
    if (generation.size() == lambda) {
      flushGeneration();
      if (result.evaluations < options->budget && options->stop != nullptr &&
          options->stop->load()) {
        stop_requested = true;
      }
    }
    return fitness;
  }

  // c-cmaes's objective for the point x: -fitness, or kSkipped without evaluating.
  double objective(const SimTK::Vector& x) noexcept {
    // `stopped` only when c-cmaes wanted more after the flag: a natural end comes first.
    if (!stopping && stop_requested) {
      stopping = true;
      result.stopped = true;
    }
    if (!stopping && result.evaluations >= options->budget) stopping = true;
    if (stopping) return kSkipped;

    try {
      std::vector<double> encoded(genes->size());
      for (std::size_t i = 0; i < encoded.size(); ++i) {
        const double e = x[static_cast<int>(i)];
        if (!std::isfinite(e)) {
          // c-cmaes's distribution has broken down (its box test lets NaN through): end the
          // run rather than evaluate or count a point that means nothing.
          stopping = true;
          return kSkipped;
        }
        // c-cmaes redraws points until they are inside the limits; this only guards the
        // promise to the Problem.
        encoded[i] = std::clamp(e, -1.0, 1.0);
      }
      // The Problem and the callbacks see the process's own working directory.
      scratch->leave();
      const double fitness = evaluate(encoded);
      scratch->enter();
      return std::clamp(-fitness, kLowestReal, std::numeric_limits<double>::max());
    } catch (...) {
      error = std::current_exception();
      stopping = true;
      scratch->enterNoThrow();
      return kSkipped;
    }
  }
};

class System : public SimTK::OptimizerSystem {
 public:
  System(int dimension, RunState& state) : state_(&state) {
    setNumParameters(dimension);
    setParameterLimits(SimTK::Vector(dimension, -1.0), SimTK::Vector(dimension, 1.0));
  }

  int objectiveFunc(const SimTK::Vector& parameters, bool /*new_parameters*/,
                    SimTK::Real& f) const override {
    f = state_->objective(parameters);
    return 0;
  }

 private:
  RunState* state_;  // objectiveFunc is const; the run's state is not
};

}  // namespace

const SettingsTable<SimbodyCmaesSettings>& simbodyCmaesSettingsTable() {
  static const SettingsTable<SimbodyCmaesSettings> table =
      SettingsTable<SimbodyCmaesSettings>("simbody-cmaes")
          .integer("population", &SimbodyCmaesSettings::population,
                   SettingRange::closed(0, 100000),
                   "points per generation; 0 = Simbody's default 4 + floor(3 ln n)")
          .number("initial_step", &SimbodyCmaesSettings::initial_step,
                  SettingRange::closed(1e-6, 2), "", "initial step size in the [-1, 1] encoding")
          .rule("population", [](const SimbodyCmaesSettings& s) {
            return s.population == 1 ? "must be 0 (the default) or at least 2, got 1" : "";
          });
  return table;
}

int simbodyCmaesPopulation(const SimbodyCmaesSettings& settings, std::size_t dimension) {
  GF_CHECK(dimension >= 1, "simbody-cmaes: dimension must be at least 1");
  if (settings.population > 0) return settings.population;
  // Exactly c-cmaes's expression (cmaes_readpara_SupplementDefaults), truncation included.
  return 4 + static_cast<int>(3 * std::log(static_cast<double>(dimension)));
}

long SimbodyCmaes::firstBatch(std::size_t dimension) const {
  return simbodyCmaesPopulation(settings_, dimension);
}

double simbodyCmaesStartingDraws(double initial_step, std::size_t dimension) {
  // A coordinate of a mean uniform in [-1, 1] plus initial_step * N(0, 1) leaves the box with
  // probability initial_step * E[max(Z, 0)] = initial_step / sqrt(2 pi) (for steps below 1).
  const double outside = initial_step / std::sqrt(2.0 * M_PI);
  return std::exp(-static_cast<double>(dimension) * std::log1p(-std::min(outside, 0.999)));
}

std::string SimbodyCmaes::problemWith(std::size_t dimension, long budget) const {
  if (dimension < 2)
    return "Simbody's CMAES needs at least 2 genes, the phase has " + std::to_string(dimension) +
           "; use cmaes, gaitforge's own CMA-ES, which takes 1";
  const double draws = simbodyCmaesStartingDraws(settings_.initial_step, dimension);
  if (draws > kSimbodyCmaesMaxStartingDraws) {
    // The largest step that keeps the draws within the bound, rounded down to 3 digits.
    const double step = std::floor(1000.0 * std::sqrt(2.0 * M_PI) *
                                   -std::expm1(-std::log(kSimbodyCmaesMaxStartingDraws) /
                                               static_cast<double>(dimension))) /
                        1000.0;
    return "c-cmaes redraws each point until it lies inside the genes' box, about " +
           formatNumber(std::round(draws)) + " draws per point at the start with initial_step " +
           formatNumber(settings_.initial_step) + " on " + std::to_string(dimension) +
           " genes (more than " + formatNumber(kSimbodyCmaesMaxStartingDraws) +
           ", and Ctrl-C is not seen while it draws); lower initial_step to at most " +
           formatNumber(step) + ", or use cmaes";
  }
  return Optimizer::problemWith(dimension, budget);
}

int simbodyCmaesSeed(std::uint64_t seed) { return static_cast<int>(seed % kSeedModulus) + 1; }

SimbodyCmaes::SimbodyCmaes(SimbodyCmaesSettings settings) : settings_(settings) {
  simbodyCmaesSettingsTable().check(settings_);
}

OptimizationResult SimbodyCmaes::run(Problem& problem, const RunOptions& options) {
  const std::vector<Gene>& genes = problem.genes();
  GF_CHECK(genes.size() >= 2, "simbody-cmaes: Simbody's CMAES needs at least 2 genes, the "
                              "problem has " << genes.size());
  GF_CHECK(genes.size() <= static_cast<std::size_t>(INT_MAX),
           "simbody-cmaes: too many genes: " << genes.size());
  GF_CHECK(options.budget >= 1,
           "simbody-cmaes: the budget must be at least 1, got " << options.budget);
  const int n = static_cast<int>(genes.size());

  std::lock_guard<std::mutex> lock(runMutex());
  RunState state(problem, options,
                 static_cast<std::size_t>(simbodyCmaesPopulation(settings_, genes.size())));

  // The same initial mean as gaitforge's "cmaes" draws for this seed.
  Rng rng(options.seed);
  SimTK::Vector x(n);
  for (int i = 0; i < n; ++i) x[i] = rng.uniform(-1.0, 1.0);

  System system(n, state);
  SimTK::Optimizer optimizer(system, SimTK::CMAES);
  optimizer.setDiagnosticsLevel(0);  // the fewest files and no console output
  optimizer.setConvergenceTolerance(1e-12);  // c-cmaes's own TolFun; Simbody's 1e-3 is coarse
  // No iteration limit: the budget is the limit. (c-cmaes also lowers its step-size damping
  // when min(stopMaxIter, stopMaxFunEvals / lambda) is small, so MaxIter must not be smaller.)
  optimizer.setMaxIterations(INT_MAX);
  optimizer.setAdvancedIntOption("seed", simbodyCmaesSeed(options.seed));
  optimizer.setAdvancedRealOption("maxTimeFractionForEigendecomposition", 1.0);
  optimizer.setAdvancedIntOption("stopMaxFunEvals",
                                 static_cast<int>(std::min<long>(options.budget, INT_MAX)));
  optimizer.setAdvancedRealOption("stopFitness", kSkipped);
  // A coordinate's standard deviation above 2, the box's width, ends the run.
  optimizer.setAdvancedRealOption("stopTolUpXFactor", 2.0 / settings_.initial_step);
  optimizer.setAdvancedRealOption("init_stepsize", settings_.initial_step);
  if (settings_.population > 0) optimizer.setAdvancedIntOption("popsize", settings_.population);

  {
    ScratchDirectory scratch;
    state.scratch = &scratch;
    scratch.enter();
    optimizer.optimize(x);  // its result is c-cmaes's view; the best is tracked here
    scratch.leave();
    state.scratch = nullptr;
  }
  if (state.error) std::rethrow_exception(state.error);
  GF_CHECK(state.result.evaluations > 0, "simbody-cmaes: Simbody's CMAES evaluated nothing");
  state.flushGeneration();  // a last generation cut by the budget

  OptimizationResult result = std::move(state.result);
  result.best_genes = decodeGenes(genes, result.best_encoded);
  return result;
}

}  // namespace gaitforge
