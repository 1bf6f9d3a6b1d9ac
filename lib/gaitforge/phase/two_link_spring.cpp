#include "gaitforge/phase/two_link_spring.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "gaitforge/core/error.h"
#include "gaitforge/cost/spring_compression.h"
#include "gaitforge/functions/sine_speed.h"

namespace gaitforge {

const std::vector<std::string>& TwoLinkSpringPhase::geneNames() {
  static const std::vector<std::string> names = {"top_amplitude",    "top_frequency",
                                                 "top_phase",        "bottom_amplitude",
                                                 "bottom_frequency", "bottom_phase"};
  return names;
}

TwoLinkSpringPhase::TwoLinkSpringPhase(const TwoLinkSpec& spec, double duration,
                                       IntegratorSettings settings,
                                       const std::vector<std::string>& gene_order)
    : mechanism_(buildTwoLink(spec)),
      duration_(duration),
      settings_(std::move(settings)),
      slots_(geneNames(), gene_order, "two_link") {}

PhaseOutcome TwoLinkSpringPhase::run(const std::vector<double>& genes, Recorder* recorder) {
  PhaseOutcome outcome;
  try {
    const std::vector<double> p = slots_.canonical(genes);
    Mechanism& m = *mechanism_;
    m.joints[0].motion->setFunction(0, std::make_unique<SineSpeed>(p[0], p[1], p[2]));
    m.joints[1].motion->setFunction(0, std::make_unique<SineSpeed>(p[3], p[4], p[5]));

    // While optimizing, a run whose spring went below the limit has fitness 0 for good: stop
    // it there. A recorded replay runs to the end.
    ShortestSpringTracker shortest(m, m.springs[0], recorder == nullptr);
    std::vector<SimulationObserver*> observers = {&shortest};
    if (recorder) observers.push_back(recorder);
    outcome.status = simulate(m, duration_, settings_, observers);

    const double x = shortest.shortestFraction();
    outcome.evaluation.failed = outcome.status.failed() || !std::isfinite(x);
    outcome.evaluation.fitness =
        outcome.evaluation.failed ? failureFitness() : springCompressionFitness(x);
    outcome.metrics = {
        {"shortest_spring_fraction", x},
        {"shortest_spring_length_m", x * m.springs[0].rest_length},
        {"time_of_shortest_s", shortest.timeOfShortest()},
        {"simulated_s", outcome.status.end_time},
        {"integrator_steps", static_cast<double>(outcome.status.steps)},
    };
    if (recorder) outcome.metrics.push_back({"actuator_work_J", recorder->work()});
  } catch (const std::exception& e) {
    outcome = failedOutcome(failureFitness(), e.what());
  }
  return outcome;
}

PhaseDescriptor twoLinkSpringDescriptor() {
  PhaseDescriptor d;
  d.info.name = "two_link";
  d.info.costs = {{"min_spring_length", TwoLinkSpringPhase::geneNames(), {}}};
  d.phases = [](const study::PhaseSpec& spec, const std::vector<HandoverStep>&) {
    const IntegratorSettings integrator = integratorOf(spec);
    const std::vector<std::string> genes = geneNamesOf(spec);
    const double duration = spec.duration;
    return PhaseFactory([=]() -> std::unique_ptr<Phase> {
      return std::make_unique<TwoLinkSpringPhase>(TwoLinkSpec{}, duration, integrator, genes);
    });
  };
  return d;
}

}  // namespace gaitforge
