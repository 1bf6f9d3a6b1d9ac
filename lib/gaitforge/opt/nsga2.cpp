#include "gaitforge/opt/nsga2.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include "gaitforge/core/error.h"

namespace gaitforge {

const SettingsTable<Nsga2Settings>& nsga2SettingsTable() {
  using S = Nsga2Settings;
  static const SettingsTable<S> table =
      SettingsTable<S>("nsga2")
          .integer("population", &S::population, SettingRange::closed(4, 100000),
                   "points per generation (even)")
          .integer("generations", &S::generations, SettingRange::closed(0, 1e6),
                   "generations, the initial one included; 0 = as many as the budget allows")
          .number("crossover_rate", &S::crossover_rate, SettingRange::closed(0, 1), "",
                  "probability that a pair of parents crosses (Deb et al. 2002: 0.9)")
          .number("eta_crossover", &S::eta_crossover, SettingRange::closed(0, 1000), "",
                  "SBX distribution index (larger: children nearer their parents; 15)")
          .number("mutation_rate", &S::mutation_rate, SettingRange::closed(0, 1), "",
                  "per gene; 0 = 1 / number of genes")
          .number("eta_mutation", &S::eta_mutation, SettingRange::closed(0, 1000), "",
                  "polynomial mutation distribution index (20)")
          .rule("population", [](const S& s) {
            return s.population % 2 == 0
                       ? std::string()
                       : "must be even (children come in pairs), got " +
                             std::to_string(s.population);
          });
  return table;
}

Nsga2::Nsga2(Nsga2Settings settings) : settings_(settings) { nsga2SettingsTable().check(settings_); }

namespace nsga2 {

bool dominates(const std::vector<double>& a, const std::vector<double>& b) {
  bool better = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] < b[i]) return false;
    if (a[i] > b[i]) better = true;
  }
  return better;
}

bool constrainedDominates(const std::vector<double>& a, double a_violation,
                          const std::vector<double>& b, double b_violation) {
  if (a_violation > 0 || b_violation > 0) return a_violation < b_violation;
  return dominates(a, b);
}

std::vector<std::vector<std::size_t>> nondominatedFronts(
    const std::vector<std::vector<double>>& objectives, const std::vector<double>& violations) {
  const std::size_t n = objectives.size();
  GF_CHECK(violations.empty() || violations.size() == n,
           "nsga2: " << violations.size() << " violations for " << n << " points");
  auto violation = [&](std::size_t i) { return violations.empty() ? 0.0 : violations[i]; };
  auto dominates = [&](std::size_t i, std::size_t j) {
    return constrainedDominates(objectives[i], violation(i), objectives[j], violation(j));
  };
  std::vector<std::vector<std::size_t>> dominated(n);  // whom each dominates
  std::vector<int> dominators(n, 0);                   // how many dominate each
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (dominates(i, j)) {
        dominated[i].push_back(j);
        ++dominators[j];
      } else if (dominates(j, i)) {
        dominated[j].push_back(i);
        ++dominators[i];
      }
    }
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i)
    if (dominators[i] == 0) current.push_back(i);
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t i : current)
      for (std::size_t j : dominated[i])
        if (--dominators[j] == 0) next.push_back(j);
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

std::vector<double> crowdingDistances(const std::vector<std::vector<double>>& objectives,
                                      const std::vector<std::size_t>& front) {
  const std::size_t m = front.size();
  std::vector<double> distance(m, 0.0);
  if (m == 0) return distance;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(m);
  for (std::size_t k = 0; k < objectives[front[0]].size(); ++k) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return objectives[front[a]][k] < objectives[front[b]][k];
    });
    const double low = objectives[front[order.front()]][k];
    const double high = objectives[front[order.back()]][k];
    distance[order.front()] = distance[order.back()] = inf;
    if (!(high > low)) continue;  // every member equal here: no spread to reward
    for (std::size_t r = 1; r + 1 < m; ++r)
      distance[order[r]] += (objectives[front[order[r + 1]]][k] -
                             objectives[front[order[r - 1]]][k]) / (high - low);
  }
  return distance;
}

namespace {
constexpr double kLow = -1.0, kHigh = 1.0;  // the encoding's bounds
}  // namespace

void simulatedBinaryCrossover(std::vector<double>& a, std::vector<double>& b, double eta,
                              Rng& rng) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!rng.bernoulli(0.5)) continue;
    const double y1 = std::min(a[i], b[i]), y2 = std::max(a[i], b[i]);
    if (y2 - y1 < 1e-14) continue;
    const double u = rng.uniform();
    // The spread factor's distribution bounded so that each child stays in [low, high]: the
    // probability beyond a bound is folded back inside (Deb and Agrawal 1995, bounded form).
    auto spread = [&](double beta) {
      const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
      return u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0))
                              : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
    };
    const double mid = 0.5 * (y1 + y2), half = 0.5 * (y2 - y1);
    double c1 = mid - spread(1.0 + 2.0 * (y1 - kLow) / (y2 - y1)) * half;
    double c2 = mid + spread(1.0 + 2.0 * (kHigh - y2) / (y2 - y1)) * half;
    c1 = std::clamp(c1, kLow, kHigh);
    c2 = std::clamp(c2, kLow, kHigh);
    if (rng.bernoulli(0.5)) std::swap(c1, c2);
    a[i] = c1;
    b[i] = c2;
  }
}

void polynomialMutation(std::vector<double>& x, double rate, double eta, Rng& rng) {
  const double range = kHigh - kLow, power = 1.0 / (eta + 1.0);
  for (double& y : x) {
    if (!rng.bernoulli(rate)) continue;
    const double u = rng.uniform();
    double shift;
    if (u < 0.5) {
      const double reach = 1.0 - (y - kLow) / range;
      shift = std::pow(2.0 * u + (1.0 - 2.0 * u) * std::pow(reach, eta + 1.0), power) - 1.0;
    } else {
      const double reach = 1.0 - (kHigh - y) / range;
      shift = 1.0 - std::pow(2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(reach, eta + 1.0), power);
    }
    y = std::clamp(y + shift * range, kLow, kHigh);
  }
}

}  // namespace nsga2

OptimizationResult Nsga2::run(Problem& problem, const RunOptions& options) {
  const Nsga2Settings& s = settings_;
  const std::vector<Gene>& genes = problem.genes();
  GF_CHECK(!genes.empty(), "nsga2: the problem has no genes");
  GF_CHECK(options.budget >= s.population,
           "nsga2: a budget of " << options.budget << " evaluations does not fit the initial "
                                 << "population of " << s.population);
  const std::size_t n = genes.size(), size = static_cast<std::size_t>(s.population);
  const double mutation_rate = s.mutation_rate > 0 ? s.mutation_rate : 1.0 / double(n);

  OptimizationResult result;
  RunLedger ledger(problem, result, std::chrono::steady_clock::now());
  Rng rng(options.seed);
  using Point = std::vector<double>;
  std::vector<Point> points(size, Point(n));
  for (Point& p : points)
    for (double& e : p) e = rng.uniform(-1.0, 1.0);
  std::vector<std::vector<double>> objectives;
  std::vector<double> violations;  // constrained domination (nsga2.h); failed: infinite
  std::vector<double> fitness;
  std::size_t objective_count = 0;

  // Evaluates points[from..) into objectives and fitness.
  auto evaluateFrom = [&](std::size_t from) {
    std::vector<std::vector<double>> batch;
    for (std::size_t i = from; i < points.size(); ++i) batch.push_back(decodeGenes(genes, points[i]));
    const std::vector<Evaluation> evaluations = problem.evaluate(batch);
    GF_CHECK(evaluations.size() == batch.size(),
             "nsga2: the problem returned " << evaluations.size() << " evaluations for a batch of "
                                            << batch.size());
    std::vector<double> generation_fitness;
    for (std::size_t j = 0; j < evaluations.size(); ++j) {
      const Evaluation& e = evaluations[j];
      const double f = ledger.record(e, points[from + j]);
      // A failed evaluation carries no objectives (a problem cannot score what did not run):
      // it gets the failure fitness in each, once their number is known (below).
      std::vector<double> o;
      if (!e.countsAsFailed()) {
        o = e.objectives.empty() ? std::vector<double>{e.fitness} : e.objectives;
        if (objective_count == 0) objective_count = o.size();
        GF_CHECK(o.size() == objective_count,
                 "nsga2: an evaluation has " << o.size() << " objectives, the first had "
                                             << objective_count);
        for (double& v : o)
          if (v != v) v = problem.failureFitness();
      }
      objectives.push_back(std::move(o));
      // A NaN violation would order nothing: it counts as a failure's.
      const double v = e.constraint_violation;
      violations.push_back(e.countsAsFailed() || v != v ? std::numeric_limits<double>::infinity()
                                                        : std::max(0.0, v));
      fitness.push_back(f);
      generation_fitness.push_back(f);
    }
    // Only failed points can differ in size from objective_count (the successes are checked):
    // they get the failure fitness in every objective; one while no evaluation has succeeded.
    const std::size_t count = objective_count > 0 ? objective_count : 1;
    for (std::vector<double>& o : objectives)
      if (o.size() != count) o.assign(count, problem.failureFitness());
    return generation_fitness;
  };

  // Rank (front number) and crowding distance of every current point.
  std::vector<int> rank;
  std::vector<double> crowding;
  auto rankAll = [&]() {
    rank.assign(points.size(), 0);
    crowding.assign(points.size(), 0.0);
    const auto fronts = nsga2::nondominatedFronts(objectives, violations);
    for (std::size_t f = 0; f < fronts.size(); ++f) {
      const std::vector<double> d = nsga2::crowdingDistances(objectives, fronts[f]);
      for (std::size_t k = 0; k < fronts[f].size(); ++k) {
        rank[fronts[f][k]] = static_cast<int>(f);
        crowding[fronts[f][k]] = d[k];
      }
    }
  };

  std::vector<double> first = evaluateFrom(0);
  rankAll();
  for (int generation = 0;; ++generation) {
    const GenerationRecord record = ledger.addGeneration(first);  // this generation's evaluations
    if (options.on_generation) options.on_generation(record);
    if (s.generations > 0 && generation + 1 >= s.generations) break;
    if (result.evaluations + s.population > options.budget) break;
    if (options.stop != nullptr && options.stop->load()) {
      result.stopped = true;
      break;
    }

    // Children of the current population, appended after it.
    auto tournament = [&]() {
      const std::size_t a = rng.below(size), b = rng.below(size);
      if (rank[a] != rank[b]) return rank[a] < rank[b] ? a : b;
      return crowding[b] > crowding[a] ? b : a;
    };
    const std::size_t parents = points.size();
    for (std::size_t c = 0; c < size; c += 2) {
      Point x = points[tournament()], y = points[tournament()];
      if (rng.bernoulli(s.crossover_rate)) nsga2::simulatedBinaryCrossover(x, y, s.eta_crossover, rng);
      nsga2::polynomialMutation(x, mutation_rate, s.eta_mutation, rng);
      nsga2::polynomialMutation(y, mutation_rate, s.eta_mutation, rng);
      points.push_back(std::move(x));
      points.push_back(std::move(y));
    }
    first = evaluateFrom(parents);

    // The next population: whole fronts while they fit, then the most crowded-apart.
    const auto fronts = nsga2::nondominatedFronts(objectives, violations);
    std::vector<std::size_t> keep;
    for (const auto& front : fronts) {
      if (keep.size() + front.size() <= size) {
        keep.insert(keep.end(), front.begin(), front.end());
        continue;
      }
      const std::vector<double> d = nsga2::crowdingDistances(objectives, front);
      std::vector<std::size_t> order(front.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(),
                       [&](std::size_t a, std::size_t b) { return d[a] > d[b]; });
      for (std::size_t k = 0; keep.size() < size; ++k) keep.push_back(front[order[k]]);
      break;
    }
    std::vector<Point> kept_points;
    std::vector<std::vector<double>> kept_objectives;
    std::vector<double> kept_violations, kept_fitness;
    for (std::size_t i : keep) {
      kept_points.push_back(std::move(points[i]));
      kept_objectives.push_back(std::move(objectives[i]));
      kept_violations.push_back(violations[i]);
      kept_fitness.push_back(fitness[i]);
    }
    points = std::move(kept_points);
    objectives = std::move(kept_objectives);
    violations = std::move(kept_violations);
    fitness = std::move(kept_fitness);
    rankAll();
  }

  for (std::size_t i = 0; i < points.size(); ++i)
    if (rank[i] == 0 && violations[i] <= 0)
      result.front.push_back({decodeGenes(genes, points[i]), objectives[i], fitness[i], 0});
  result.best_genes = decodeGenes(genes, result.best_encoded);
  return result;
}

}  // namespace gaitforge
