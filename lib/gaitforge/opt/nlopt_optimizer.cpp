#include "gaitforge/opt/nlopt_optimizer.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <exception>
#include <new>
#include <stdexcept>
#include <utility>

#include "gaitforge/core/error.h"
#include "gaitforge/core/rng.h"
#include "gaitforge/core/text_format.h"

namespace gaitforge {

namespace {

const char* const kMlsl = "GN_MLSL_LDS";

// The plain NLopt algorithms we drive, by NLopt name. MLSL is separate: it needs a local one.
const std::vector<std::pair<std::string, nlopt::algorithm>>& globalAlgorithms() {
  static const std::vector<std::pair<std::string, nlopt::algorithm>> table = {
      {"GN_CRS2_LM", nlopt::GN_CRS2_LM},
      {"GN_ISRES", nlopt::GN_ISRES},
      {"GN_ESCH", nlopt::GN_ESCH},
      {"GN_DIRECT", nlopt::GN_DIRECT},
      {"GN_DIRECT_L", nlopt::GN_DIRECT_L},
      {"GN_DIRECT_L_RAND", nlopt::GN_DIRECT_L_RAND},
      {"GN_AGS", nlopt::GN_AGS},
  };
  return table;
}

const std::vector<std::pair<std::string, nlopt::algorithm>>& localAlgorithms() {
  static const std::vector<std::pair<std::string, nlopt::algorithm>> table = {
      {"LN_SBPLX", nlopt::LN_SBPLX},
      {"LN_BOBYQA", nlopt::LN_BOBYQA},
      {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD},
      {"LN_COBYLA", nlopt::LN_COBYLA},
      {"LN_NEWUOA_BOUND", nlopt::LN_NEWUOA_BOUND},
      {"LN_PRAXIS", nlopt::LN_PRAXIS},
  };
  return table;
}

double flatObjective(unsigned, const double*, double*, void*) { return 0.0; }

// GN_AGS lives in NLopt's C++ library only; the C library refuses it with "invalid argument".
// Which one is linked depends on what find_package found, so ask once, at first use.
bool agsAvailable() {
  static const bool available = [] {
    try {
      nlopt::opt opt(nlopt::GN_AGS, 2);
      opt.set_lower_bounds(-1.0);
      opt.set_upper_bounds(1.0);
      opt.set_maxeval(1);
      opt.set_min_objective(flatObjective, nullptr);
      std::vector<double> x(2, 0.0);
      double value = 0.0;
      opt.optimize(x, value);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  }();
  return available;
}

bool findLocal(const std::string& name, nlopt::algorithm& out) {
  for (const auto& [n, a] : localAlgorithms()) {
    if (n == name) {
      out = a;
      return true;
    }
  }
  return false;
}

std::string joinedNames() {
  std::string out;
  for (const std::string& name : nloptAlgorithmNames()) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

std::string localNames() {
  std::string out;
  for (const auto& entry : localAlgorithms()) {
    if (!out.empty()) out += ", ";
    out += entry.first;
  }
  return out;
}

// What a name in nloptAlgorithmNames() means to NLopt.
struct AlgorithmSpec {
  nlopt::algorithm main = nlopt::LN_SBPLX;
  bool global = false;
  bool has_local = false;  // MLSL: `local` drives its local searches
  nlopt::algorithm local = nlopt::LN_SBPLX;
};

AlgorithmSpec resolve(const std::string& name, const NloptSettings& settings) {
  GF_CHECK(name != "GN_AGS" || agsAvailable(),
           "nlopt: GN_AGS is not available: gaitforge was linked with NLopt's C library, "
           "which lacks it (NLopt::nlopt_cxx has it); valid: " << joinedNames());
  GF_CHECK(std::find(nloptAlgorithmNames().begin(), nloptAlgorithmNames().end(), name) !=
               nloptAlgorithmNames().end(),
           "nlopt: unknown algorithm '" << name << "'; valid: " << joinedNames());
  AlgorithmSpec spec;
  const std::string mlsl = kMlsl;
  if (name.compare(0, mlsl.size(), mlsl) == 0) {
    spec.main = nlopt::GN_MLSL_LDS;
    spec.global = true;
    spec.has_local = true;
    // "GN_MLSL_LDS+LN_X" names its local algorithm; plain "GN_MLSL_LDS" takes the setting's.
    const std::string local =
        name.size() > mlsl.size() ? name.substr(mlsl.size() + 1) : settings.local_algorithm;
    GF_CHECK(findLocal(local, spec.local), "nlopt: unknown local algorithm '" << local << "'");
    return spec;
  }
  for (const auto& [n, a] : globalAlgorithms()) {
    if (n == name) {
      spec.main = a;
      spec.global = true;
      return spec;
    }
  }
  GF_CHECK(findLocal(name, spec.main), "nlopt: algorithm table out of sync for '" << name << "'");
  return spec;
}

void setLocalStops(nlopt::opt& opt, const NloptSettings& settings) {
  opt.set_xtol_abs(kNloptXtolAbs);
  opt.set_ftol_rel(kNloptFtolRel);
  if (settings.initial_step > 0.0) opt.set_initial_step(settings.initial_step);
}

// Everything the objective needs; NLopt passes it through its void* data.
struct RunState {
  RunState(Problem& problem, const RunOptions& options, std::string name, long report_every)
      : problem(&problem),
        genes(&problem.genes()),
        options(&options),
        name(std::move(name)),
        report_every(report_every),
        ledger(problem, result, std::chrono::steady_clock::now()) {}

  Problem* problem;
  const std::vector<Gene>* genes;
  const RunOptions* options;
  std::string name;
  long report_every;

  OptimizationResult result;
  RunLedger ledger;           // fills `result`
  std::vector<double> chunk;  // fitness of the points since the last history row
  bool stopping = false;      // the stop flag was seen: evaluate nothing more
  // An error that must end the run (a broken Problem, a throwing callback). NLopt's C++
  // wrapper would turn it into a bare runtime_error, so it is kept here and rethrown as is.
  std::exception_ptr error;

  void flushChunk() {
    if (chunk.empty()) return;
    const GenerationRecord record = ledger.addGeneration(chunk);
    chunk.clear();
    if (options->on_generation) options->on_generation(record);
  }

  nlopt::opt* current = nullptr;  // the optimizer now running, to be stopped from inside

  // One evaluation of the encoded point x; returns NLopt's objective, -fitness.
  double evaluate(unsigned n, const double* x) {
    // Exact budget: refuse before evaluating, not after. The stop is asked for with a finite
    // value rather than by throwing: NLopt's wrapper would hand the algorithm HUGE_VAL, on
    // which LN_NEWUOA_BOUND's inner MMA solver spins for 20-40 s before it sees the stop
    // (NLopt issue 117; measured in tests/run/checkpoint_test.cpp's stopped runs).
    if (stopping || result.evaluations >= options->budget) {
      if (current == nullptr) throw nlopt::forced_stop();
      current->force_stop();
      return kNloptObjectiveLimit;
    }

    // Some algorithms (COBYLA) may step slightly past a bound; the box is a promise to the
    // Problem, so the point is clamped, and the clamped point is what gets recorded.
    std::vector<double> encoded(x, x + n);
    for (double& e : encoded) {
      // A NaN point means the algorithm's own state has broken down: evaluating it would
      // tell nothing, so this start is abandoned (not counted) and the run restarts.
      if (std::isnan(e)) throw nlopt::forced_stop();
      e = std::clamp(e, -1.0, 1.0);
    }

    Evaluation evaluation;
    {
      std::vector<Evaluation> evaluations;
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
        GF_CHECK(evaluations.size() == 1, name << ": the problem returned "
                                               << evaluations.size()
                                               << " evaluations for a batch of 1");
        evaluation = evaluations[0];
      }
    }
    const double fitness = ledger.record(evaluation, encoded);

    chunk.push_back(fitness);
    if (static_cast<long>(chunk.size()) >= report_every) {
      flushChunk();
      // A natural end comes first: `stopped` means the run was cut short.
      if (result.evaluations < options->budget && options->stop != nullptr &&
          options->stop->load()) {
        stopping = true;
        result.stopped = true;
      }
    }
    return std::clamp(-fitness, -kNloptObjectiveLimit, kNloptObjectiveLimit);
  }
};

double objective(unsigned n, const double* x, double* /*grad*/, void* data) {
  auto* state = static_cast<RunState*>(data);
  try {
    return state->evaluate(n, x);
  } catch (const nlopt::forced_stop&) {
    throw;
  } catch (...) {
    state->error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

}  // namespace

const std::vector<std::string>& nloptAlgorithmNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : globalAlgorithms()) {
      if (entry.second != nlopt::GN_AGS || agsAvailable()) out.push_back(entry.first);
    }
    out.push_back(kMlsl);
    for (const auto& entry : localAlgorithms()) {
      out.push_back(std::string(kMlsl) + "+" + entry.first);
    }
    for (const auto& entry : localAlgorithms()) out.push_back(entry.first);
    return out;
  }();
  return names;
}

const SettingsTable<NloptSettings>& nloptSettingsTable() {
  static const SettingsTable<NloptSettings> table =
      SettingsTable<NloptSettings>("nlopt")
          .number("initial_step", &NloptSettings::initial_step, SettingRange::closed(0, 2), "",
                  "initial step in the [-1, 1] encoding; 0 = NLopt's default")
          .integer("report_every", &NloptSettings::report_every, SettingRange::closed(0, 1e6),
                   "evaluations per history row; 0 = 10 x dimension");
  return table;
}

NloptOptimizer::NloptOptimizer(std::string algorithm, NloptSettings settings)
    : algorithm_(std::move(algorithm)), settings_(std::move(settings)) {
  nloptSettingsTable().check(settings_);
  nlopt::algorithm unused;
  GF_CHECK(findLocal(settings_.local_algorithm, unused),
           "nlopt: local_algorithm must be one of " << localNames() << ", got '"
                                                   << settings_.local_algorithm << "'");
  resolve(algorithm_, settings_);  // refuses unknown names
}

std::string NloptOptimizer::problemWith(std::size_t dimension, long budget) const {
  const std::string first = Optimizer::problemWith(dimension, budget);
  if (!first.empty()) return first;
  const AlgorithmSpec spec = resolve(algorithm_, settings_);
  if (spec.main == nlopt::GN_AGS && dimension > 10)
    return "GN_AGS takes at most 10 genes, the phase has " + std::to_string(dimension);
  // Measured: NEWUOA refuses 1 gene when it starts ("dimension 1 must be >= 2"); as MLSL's
  // local algorithm every local search fails so, and MLSL runs on as its sampling alone.
  const bool newuoa = spec.main == nlopt::LN_NEWUOA_BOUND ||
                      (spec.has_local && spec.local == nlopt::LN_NEWUOA_BOUND);
  if (newuoa && dimension < 2)
    return "LN_NEWUOA_BOUND needs at least 2 genes, the phase has " + std::to_string(dimension) +
           (spec.has_local ? " (as MLSL's local algorithm each of its local searches would fail)"
                           : "") +
           "; LN_BOBYQA, LN_SBPLX and LN_COBYLA take 1";
  // Measured: LN_BOBYQA (alone or inside MLSL) fails before any evaluation with "insufficient
  // space between the bounds" above 1, half the encoding's width; the others accept up to 2.
  const bool bobyqa =
      spec.main == nlopt::LN_BOBYQA || (spec.has_local && spec.local == nlopt::LN_BOBYQA);
  if (bobyqa && settings_.initial_step > 1.0)
    return "initial_step must be <= 1 with LN_BOBYQA (its first trust region must fit in the "
           "[-1, 1] box), got " + formatNumber(settings_.initial_step);
  return "";
}

OptimizationResult NloptOptimizer::run(Problem& problem, const RunOptions& options) {
  const std::vector<Gene>& genes = problem.genes();
  const std::string name = this->name();
  GF_CHECK(!genes.empty(), name << ": the problem has no genes");
  GF_CHECK(options.budget >= 1, name << ": the budget must be at least 1, got " << options.budget);
  const AlgorithmSpec spec = resolve(algorithm_, settings_);
  const auto n = static_cast<unsigned>(genes.size());
  // NLopt would only say "invalid argument".
  GF_CHECK(spec.main != nlopt::GN_AGS || n <= 10,
           name << ": GN_AGS takes at most 10 genes, the problem has " << n);

  RunState state(problem, options, name,
                 settings_.report_every > 0 ? settings_.report_every
                                            : 10 * static_cast<long>(n));

  // NLopt's generator is per thread and seeded from the clock unless seeded here.
  nlopt::srand(static_cast<unsigned long>(options.seed));
  Rng rng(options.seed);

  while (!state.stopping && state.result.evaluations < options.budget) {
    std::vector<double> x(n);
    for (double& e : x) e = rng.uniform(-1.0, 1.0);
    const long before = state.result.evaluations;
    const long remaining = options.budget - before;
    try {
      nlopt::opt opt(spec.main, n);
      opt.set_lower_bounds(-1.0);
      opt.set_upper_bounds(1.0);
      opt.set_maxeval(static_cast<int>(std::min<long>(remaining, INT_MAX)));
      if (spec.has_local) {
        nlopt::opt local(spec.local, n);
        setLocalStops(local, settings_);
        opt.set_local_optimizer(local);
      } else if (!spec.global) {
        setLocalStops(opt, settings_);
      }
      opt.set_min_objective(objective, &state);
      double value = 0.0;
      state.current = &opt;
      opt.optimize(x, value);
    } catch (const nlopt::forced_stop&) {
      // The budget, the stop flag, a NaN point or a stored error: handled below.
    } catch (const nlopt::roundoff_limited&) {
      // The result is usable, as after convergence: restart.
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception& e) {
      if (state.error) std::rethrow_exception(state.error);
      // Before any evaluation this is a misconfiguration (invalid arguments, a dimension the
      // algorithm does not take): say so. After some progress the best so far is kept.
      GF_CHECK(state.result.evaluations > 0,
               name << ": NLopt failed before any evaluation: " << e.what());
    }
    state.current = nullptr;  // `opt` is gone
    if (state.error) std::rethrow_exception(state.error);
    // A restart that evaluates nothing would do so again: end instead of spinning.
    if (state.result.evaluations == before) break;
  }
  state.flushChunk();

  OptimizationResult result = std::move(state.result);
  result.best_genes = decodeGenes(genes, result.best_encoded);
  return result;
}

std::unique_ptr<Optimizer> makeNloptOptimizer(const std::string& name_after_prefix,
                                              const NloptSettings& settings) {
  return std::make_unique<NloptOptimizer>(name_after_prefix, settings);
}

}  // namespace gaitforge
