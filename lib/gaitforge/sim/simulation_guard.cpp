#include "gaitforge/sim/simulation_guard.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace gaitforge {

namespace {
thread_local const std::atomic<bool>* t_evaluation_stop = nullptr;
}  // namespace

long stepBudget(const IntegratorSettings& settings, double duration) {
  if (settings.max_steps > 0) return settings.max_steps;
  double steps = std::max(double(kAutoStepsMinimum), kAutoStepsPerSecond * duration);
  if (settings.fixed_step > 0) steps = std::max(steps, 2.0 * duration / settings.fixed_step);
  return static_cast<long>(std::min(steps, 1e15));
}

EvaluationStopScope::EvaluationStopScope(const std::atomic<bool>* stop)
    : previous_(t_evaluation_stop) {
  t_evaluation_stop = stop;
}

EvaluationStopScope::~EvaluationStopScope() { t_evaluation_stop = previous_; }

SimulationGuard::SimulationGuard(const IntegratorSettings& settings, double duration)
    : max_steps_(stepBudget(settings, duration)),
      max_wall_seconds_(settings.max_wall_time),
      start_(std::chrono::steady_clock::now()),
      stop_(t_evaluation_stop) {}

std::string SimulationGuard::check(long steps, double t) {
  if (stop_ != nullptr && stop_->load(std::memory_order_relaxed))
    return fmt::format("interrupted at t = {:.6g} s", t);
  if (steps > max_steps_)
    return fmt::format("step budget exceeded: {} steps by t = {:.6g} s (max_steps)", max_steps_,
                       t);
  // The clock is read every 16th check (a count of its own: `steps` may jump past a multiple
  // when steps are rejected); a step costs 10-100 us, reading the clock 20 ns.
  if (++checks_ % 16 == 0) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (wall > max_wall_seconds_)
      return fmt::format("wall-time budget exceeded: {:.3g} s by t = {:.6g} s (max_wall_time)",
                         max_wall_seconds_, t);
  }
  return "";
}

}  // namespace gaitforge
