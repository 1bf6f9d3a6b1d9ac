// What the foot and contact model costs the quadruped's trot, variant by variant and
// integrator by integrator, side by side in one run: a stored trot's genes simulated from the
// rest posture as an optimizer evaluates them (no recorder, early termination on), then once
// recorded for what the variant does to the gait.
//
//   build/bin/bench_step_budget BEST_JSON [--duration S] [--repeats R]
//                               [--integrators NAME:ACCURACY[:STEP],...]
//
// Per variant and integrator: integrator steps (and per simulated second), rejected steps,
// realizations (Simbody's Acceleration-stage count), median wall ms of one evaluation on one
// thread, fitness, forward speed, and the deepest any foot sank. A STEP > 0 fixes the step
// (error control off). Figures, not a test: record them in doc/performance.md with the
// machine.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "gaitforge/phase/quadruped/phase.h"
#include "gaitforge/report/statistics.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/sim/recorder.h"

using namespace gaitforge;

namespace {

struct IntegratorChoice {
  std::string name;
  double accuracy = 1e-3;
  double fixed_step = 0.0;
};

std::vector<IntegratorChoice> parseIntegrators(const std::string& text) {
  std::vector<IntegratorChoice> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? comma : comma - start);
    IntegratorChoice c;
    const std::size_t a = item.find(':');
    c.name = item.substr(0, a);
    if (a != std::string::npos) {
      const std::size_t b = item.find(':', a + 1);
      c.accuracy = std::atof(item.substr(a + 1, b == std::string::npos ? b : b - a - 1).c_str());
      if (b != std::string::npos) c.fixed_step = std::atof(item.substr(b + 1).c_str());
    }
    out.push_back(c);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

// The heavier feet of a variant take their mass from the torso, so the quadruped keeps its
// 4 kg (the thesis's totals).
// Every leg's limb changed alike.
void everyLimb(QuadrupedSpec& spec, const std::function<void(ForelimbSpec&)>& change) {
  for (LegSpec& leg : spec.body.legs) change(leg.limb);
}

void setFootMass(QuadrupedSpec& spec, double foot_mass) {
  spec.body.torso_mass -= 4 * (foot_mass - spec.limb().foot_mass);
  everyLimb(spec, [&](ForelimbSpec& l) { l.foot_mass = foot_mass; });
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_step_budget BEST_JSON [--duration S] [--repeats R] "
                         "[--integrators NAME:ACCURACY[:STEP],...]\n");
    return 2;
  }
  double duration = 2.0;
  int repeats = 3;
  std::vector<IntegratorChoice> integrators =
      parseIntegrators("RungeKuttaMerson:1e-5,RungeKuttaMerson:1e-3,SemiExplicitEuler2:1e-2");
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--duration") duration = std::atof(argv[i + 1]);
    else if (flag == "--repeats") repeats = std::max(1, std::atoi(argv[i + 1]));
    else if (flag == "--integrators") integrators = parseIntegrators(argv[i + 1]);
    else throw std::runtime_error("unknown flag " + flag);
  }
  const std::vector<double> genes = bestGenes(argv[1], quadrupedGeneNames(QuadrupedTask::Trot));

  QuadrupedPhaseSettings base;
  base.task = QuadrupedTask::Trot;
  base.duration = duration;
  base.joint_start = QuadrupedPhaseSettings::JointStart::MidRange;
  base.pattern_weight = 1.0;
  base.max_tilt_deg = 20.0;
  base.validation_duration = 0.1;  // the replays are not what is measured

  using Change = std::function<void(QuadrupedSpec&)>;
  // The model the studies ran on until the contact model changed (doc/models.md, "Feet and
  // contact"): Simbody's compliant contact, light feet.
  const Change old_model = [](QuadrupedSpec& s) {
    setFootMass(s, 0.05);
    everyLimb(s, [](ForelimbSpec& l) {
      l.spring_damping = 20.0;
      l.contact.model = ContactModel::SimbodyCompliant;
      l.contact.material.stiffness = 1e6;
      l.contact.material.dissipation = 1.0;
      l.contact.transition_speed = 0.03;
    });
  };
  const std::vector<std::pair<std::string, Change>> variants = {
      {"until now: compliant, 0.05 kg, vt 0.03, E 1e6", old_model},
      {"compliant, 0.2 kg, vt 0.1, E 1e7 (creeps)",
       [](QuadrupedSpec& s) {
         everyLimb(s, [](ForelimbSpec& l) {
           l.contact.model = ContactModel::SimbodyCompliant;
           l.contact.transition_speed = 0.1;
         });
       }},
      {"now: friction spring, 0.2 kg, E 1e7", [](QuadrupedSpec&) {}},
      {"  with 0.05 kg feet", [](QuadrupedSpec& s) { setFootMass(s, 0.05); }},
      {"  with 0.1 kg feet", [](QuadrupedSpec& s) { setFootMass(s, 0.1); }},
      {"  with E 3e7", [](QuadrupedSpec& s) { everyLimb(s, [](ForelimbSpec& l) { l.contact.material.stiffness = 3e7; }); }},
      {"  with kt 5e4 N/m",
       [](QuadrupedSpec& s) { everyLimb(s, [](ForelimbSpec& l) { l.contact.material.tangential_stiffness = 5e4; }); }},
      {"  with c 1 s/m", [](QuadrupedSpec& s) { everyLimb(s, [](ForelimbSpec& l) { l.contact.material.dissipation = 1.0; }); }},
  };

  std::printf("genes %s, %.1f s from the rest posture, %d repeats, median of one evaluation\n",
              argv[1], duration, repeats);
  std::printf("%-46s %-26s %7s %8s %7s %8s %7s %7s %7s %8s\n", "variant", "integrator", "steps",
              "steps/s", "reject", "realiz.", "ms", "fitness", "speed", "sink mm");
  for (const auto& [label, change] : variants) {
    for (const IntegratorChoice& choice : integrators) {
      QuadrupedPhaseSettings settings = base;
      change(settings.model);
      SettingValues values;
      values.choices["integrator"] = choice.name;
      values.numbers["accuracy"] = choice.accuracy;
      settings.integrator = integratorSettingsTable().read(values, settings.integrator);
      settings.integrator.fixed_step = choice.fixed_step;
      QuadrupedPhase phase(settings, quadrupedGeneNames(QuadrupedTask::Trot), {});
      const SimTK::System& system = phase.mechanism().system;
      std::vector<double> ms;
      PhaseOutcome outcome;
      long realizations = 0;
      for (int r = 0; r < repeats; ++r) {
        const int before = system.getNumRealizationsOfThisStage(SimTK::Stage::Acceleration);
        const auto start = std::chrono::steady_clock::now();
        outcome = phase.run(genes, nullptr);
        ms.push_back(1000.0 * std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                             start).count());
        realizations = system.getNumRealizationsOfThisStage(SimTK::Stage::Acceleration) - before;
      }
      Recorder recorder(phase.prepare(genes));
      const PhaseOutcome recorded = phase.run(genes, &recorder);
      double sink = 0.0, speed = 0.0;
      for (const Foot& foot : phase.mechanism().feet)
        for (double h : recorder.channel(foot.name + "_height_m")) sink = std::max(sink, -h);
      for (const auto& [key, value] : recorded.metrics)
        if (key == "forward_speed_m_s") speed = value;
      char integrator[64];
      std::snprintf(integrator, sizeof integrator, "%s %g%s", choice.name.c_str(),
                    choice.accuracy,
                    choice.fixed_step > 0 ? (" h " + std::to_string(choice.fixed_step)).c_str()
                                          : "");
      std::printf("%-46s %-26s %7ld %8.0f %7ld %8ld %7.1f %7.3f %7.3f %8.2f%s\n", label.c_str(),
                  integrator, outcome.status.steps,
                  outcome.status.steps / std::max(outcome.status.end_time, 1e-9),
                  outcome.status.rejected_steps, realizations, median(ms),
                  outcome.evaluation.fitness, speed, 1000 * sink,
                  outcome.evaluation.failed ? ("  failed: " + outcome.status.failure).c_str() : "");
      std::fflush(stdout);
    }
  }
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "bench_step_budget: %s\n", e.what());
  return 2;
}
