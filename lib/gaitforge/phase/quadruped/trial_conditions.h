#pragma once
// A robustness trial's conditions (study/trial_spec.h) set on the quadruped: its push, friction
// and bumps as the model's parameters for as long as a TrialConditions lives, its slope as the
// start state's gravity (trialStart). phase/quadruped/trials.cpp reports trials with them and
// phase.cpp scores them.
#include <Simbody.h>

#include "gaitforge/model/quadruped.h"
#include "gaitforge/study/trial_spec.h"

namespace gaitforge {

// `start` with gravity turned for the trial's slopes: the ground frame stays level.
SimTK::State trialStart(const Quadruped& model, const SimTK::State& start, const TrialSpec& trial);

class TrialConditions {
 public:
  // Bumps from `start_x` (the torso's x at the start) + bump_start to start_x + reach_m.
  TrialConditions(Quadruped& model, const QuadrupedSpec& spec, const TrialSpec& trial,
                  double start_x, double reach_m);
  ~TrialConditions();  // pushes gone, friction and ground as built
  TrialConditions(const TrialConditions&) = delete;
  TrialConditions& operator=(const TrialConditions&) = delete;

 private:
  Quadruped& model_;
};

}  // namespace gaitforge
