#pragma once
// What an optimizer works on: named genes with ranges, and the fitness of a batch of gene
// vectors. FITNESS IS MAXIMIZED, as in the thesis: a larger value is a better gait.
// Optimizers never see Simbody; a Problem may run simulations behind evaluate().
#include <cstddef>
#include <string>
#include <vector>

#include "gaitforge/core/error.h"

namespace gaitforge {

struct Gene {
  std::string name;
  double min = 0.0;
  double max = 1.0;
  double resolution = 0.0;  // step of the decoded value in its unit; 0 = continuous
  std::string unit;         // for tables and plots, e.g. "rad/s"
};

// The thesis's encoding (section 2.4.2): every gene is a real number e in [-1, 1], drawn on a
// grid of kEncodingResolution, mapped linearly to [min, max] of its gene.
constexpr double kEncodingResolution = 0.01;

// e in [-1, 1] -> value in [min, max], rounded to the gene's resolution when it has one.
double decodeGene(const Gene& gene, double encoded);
// value in [min, max] -> e in [-1, 1] (inverse of decodeGene without the rounding).
double encodeGene(const Gene& gene, double value);
std::vector<double> decodeGenes(const std::vector<Gene>& genes, const std::vector<double>& encoded);

// "" when `values` has one finite value per gene, each within its gene's [min, max]; else what
// is wrong, naming the gene and its range exactly ("top_amplitude = 2.0000000001 is outside
// its range [-2, 2]"). For genes read back from files and the command line.
std::string geneRangeProblem(const std::vector<Gene>& genes, const std::vector<double>& values);

struct Evaluation {
  Evaluation() = default;
  Evaluation(double fitness_, bool failed_) : fitness(fitness_), failed(failed_) {}

  double fitness = 0.0;  // maximized
  bool failed = false;   // simulation blew up, threw or went NaN; fitness is then the worst
  // For multi-objective optimizers (opt/nsga2.h): the objectives, each maximized; empty = the
  // fitness is the one objective. Single-objective optimizers read the fitness only.
  std::vector<double> objectives;
  // For multi-objective optimizers too: how far the evaluation is from meeting the problem's
  // constraints, >= 0, 0 = feasible. A feasible evaluation dominates every infeasible one, and
  // of two infeasible ones the smaller violation dominates (Deb et al. 2002, constrained
  // domination); a front keeps feasible evaluations only (opt/pareto_archive.h).
  double constraint_violation = 0.0;

  bool feasible() const { return constraint_violation <= 0.0; }
  // Failed, or a NaN fitness that slipped through (it would break every ranking).
  bool countsAsFailed() const { return failed || fitness != fitness; }
};

// Thrown by a Problem when the Problem itself is broken, not the individual (a checkpoint that
// no longer fits the run, run/checkpoint.h): optimizers let it end the run rather than score
// the individual as failed.
class ProblemBroken : public Error {
 public:
  using Error::Error;
};

class Problem {
 public:
  virtual ~Problem() = default;
  virtual const std::vector<Gene>& genes() const = 0;
  std::size_t dimension() const { return genes().size(); }

  // Fitness of each gene vector (decoded values in the genes' units), in the same order.
  // Implementations may evaluate in parallel but must return the same numbers for any thread
  // count. Must not throw for a bad individual: such an evaluation is reported as failed.
  virtual std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) = 0;

  // The fitness given to a failed evaluation: no real evaluation scores lower.
  virtual double failureFitness() const = 0;
};

}  // namespace gaitforge
