#pragma once
// Thesis eq. 2.3 (section 2.4.3): with x the shortest spring length over the run as a fraction
// of its rest length, fitness = 1.3 - x when x > 0.3 and 0 when x < 0.3. The thesis leaves
// x = 0.3 itself open; we give it 1.0, the limit from above, so the best fitness is exactly 1.
#include <limits>

#include "gaitforge/sim/simulation.h"

namespace gaitforge {

constexpr double kSpringCompressionLimit = 0.3;  // shortest allowed length / rest length

double springCompressionFitness(double shortest_fraction);

// Tracks the shortest length of one suspension over every integrator step. Once the spring is
// shorter than the limit the fitness is 0 whatever happens next, so it can end the run early.
class ShortestSpringTracker : public SimulationObserver {
 public:
  ShortestSpringTracker(const Mechanism& mechanism, const Suspension& spring,
                        bool stop_below_limit);
  void onStep(const SimTK::State& s) override;
  bool shouldTerminate(const SimTK::State&) override;

  double shortestFraction() const { return shortest_fraction_; }
  double timeOfShortest() const { return time_of_shortest_; }

 private:
  const Mechanism& mechanism_;
  const Suspension& spring_;
  bool stop_below_limit_;
  double shortest_fraction_ = std::numeric_limits<double>::infinity();
  double time_of_shortest_ = 0.0;
};

}  // namespace gaitforge
