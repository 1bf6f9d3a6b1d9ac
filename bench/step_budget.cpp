// Which model choice sets the integrator's step count? One trot gene vector simulated from the
// quadruped's rest posture, first with the default model, then with one contact or suspension
// parameter changed at a time; steps, rejected steps and time for each. A diagnosis, not a
// proposal: every change alters the physics, and a default that changed would re-run the
// chapter 6 studies.
//
//   build/bin/bench_step_budget BEST_JSON [--duration S] [--accuracy A]
//
// The run is recorded (so it never stops early at a touch or a tilt) and uses the trot
// studies' settings (mid-range start, pattern term, RungeKuttaMerson at --accuracy, default
// 1e-5). From the rest posture rather than the stored standing: the step counts compare
// among the variants, not with a study's evaluations.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "gaitforge/phase/quadruped/phase.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/sim/recorder.h"

using namespace gaitforge;

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_step_budget BEST_JSON [--duration S] [--accuracy A]\n");
    return 2;
  }
  double duration = 4.0, accuracy = 1e-5;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--duration") duration = std::atof(argv[i + 1]);
    else if (flag == "--accuracy") accuracy = std::atof(argv[i + 1]);
    else throw std::runtime_error("unknown flag " + flag);
  }
  const std::vector<double> genes =
      bestGenes(argv[1], quadrupedGeneNames(QuadrupedTask::Trot));

  QuadrupedPhaseSettings settings;
  settings.task = QuadrupedTask::Trot;
  settings.duration = duration;
  settings.mid_range_start = true;
  settings.pattern_weight = 1.0;
  settings.max_tilt_deg = 20.0;
  settings.validation_duration = 0.1;  // the replays are not what is measured
  settings.integrator.accuracy = accuracy;

  const ForelimbSpec d;
  const std::vector<std::pair<std::string, std::function<void(ForelimbSpec&)>>> variants = {
      {"default", [](ForelimbSpec&) {}},
      {"friction transition 0.03 -> 0.1 m/s", [](ForelimbSpec& s) { s.friction_transition_speed = 0.1; }},
      {"friction transition 0.03 -> 0.01 m/s", [](ForelimbSpec& s) { s.friction_transition_speed = 0.01; }},
      {"contact stiffness 1e6 -> 3e5 Pa", [](ForelimbSpec& s) { s.contact_stiffness = 3e5; }},
      {"contact dissipation 1 -> 0.1 s/m", [](ForelimbSpec& s) { s.contact_dissipation = 0.1; }},
      {"suspension damping 20 -> 5 N s/m", [](ForelimbSpec& s) { s.spring_damping = 5.0; }},
      {"suspension stiffness 5000 -> 20000 N/m", [](ForelimbSpec& s) { s.spring_stiffness = 2e4; }},
      {"foot mass 0.05 -> 0.2 kg", [](ForelimbSpec& s) { s.foot_mass = 0.2; }},
  };
  std::printf("genes %s, %.1f s from rest, RungeKuttaMerson %.0e (defaults: transition %g m/s, "
              "E %g Pa, dissipation %g s/m, damping %g N s/m, foot %g kg)\n",
              argv[1], duration, accuracy, d.friction_transition_speed, d.contact_stiffness,
              d.contact_dissipation, d.spring_damping, d.foot_mass);
  std::printf("%-42s %8s %9s %8s %8s %9s\n", "variant", "steps", "rejected", "ms", "fitness",
              "speed");
  for (const auto& [label, change] : variants) {
    QuadrupedPhaseSettings variant = settings;
    change(variant.model.limb);
    QuadrupedPhase phase(variant, quadrupedGeneNames(QuadrupedTask::Trot), {});
    Recorder recorder(phase.prepare(genes));
    const auto start = std::chrono::steady_clock::now();
    const PhaseOutcome outcome = phase.run(genes, &recorder);
    const double ms =
        1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double speed = 0.0;
    for (const auto& [key, value] : outcome.metrics)
      if (key == "forward_speed_m_s") speed = value;
    std::printf("%-42s %8ld %9ld %8.0f %8.3f %9.3f%s\n", label.c_str(), outcome.status.steps,
                outcome.status.rejected_steps, ms, outcome.evaluation.fitness, speed,
                outcome.evaluation.failed ? ("  failed: " + outcome.status.failure).c_str() : "");
    std::fflush(stdout);
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_step_budget: %s\n", e.what());
  return 2;
}
