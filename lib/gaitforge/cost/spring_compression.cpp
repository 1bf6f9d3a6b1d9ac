#include "gaitforge/cost/spring_compression.h"

namespace gaitforge {

double springCompressionFitness(double shortest_fraction) {
  return shortest_fraction >= kSpringCompressionLimit ? 1.3 - shortest_fraction : 0.0;
}

ShortestSpringTracker::ShortestSpringTracker(const Mechanism& mechanism, const Suspension& spring,
                                             bool stop_below_limit)
    : mechanism_(mechanism), spring_(spring), stop_below_limit_(stop_below_limit) {}

void ShortestSpringTracker::onStep(const SimTK::State& s) {
  const double fraction = mechanism_.springLength(s, spring_) / spring_.rest_length;
  if (fraction < shortest_fraction_) {
    shortest_fraction_ = fraction;
    time_of_shortest_ = s.getTime();
  }
}

bool ShortestSpringTracker::shouldTerminate(const SimTK::State&) {
  return stop_below_limit_ && shortest_fraction_ < kSpringCompressionLimit;
}

}  // namespace gaitforge
