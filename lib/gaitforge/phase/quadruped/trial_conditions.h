#pragma once
// A robustness trial's conditions (study/trial_spec.h) set on a legged model (the quadruped's
// body, a URDF robot): its push, friction and bumps as the model's parameters for as long as a
// TrialConditions lives, its slope as the start state's gravity (trialStart).
// phase/quadruped/trials.cpp and phase/urdf/phase.cpp report trials with them, and the
// quadruped's phase.cpp scores them.
#include <Simbody.h>

#include "gaitforge/phase/phase.h"
#include "gaitforge/phase/quadruped/watchers.h"
#include "gaitforge/sim/body_pushes.h"
#include "gaitforge/sim/mechanism.h"
#include "gaitforge/study/trial_spec.h"

namespace gaitforge {

// `start` with gravity turned for the trial's slopes: the ground frame stays level.
SimTK::State trialStart(const Mechanism& mechanism, const SimTK::State& start,
                        const TrialSpec& trial);

// A trial's figures from where it ended, `last` (its fall, or its end; realized here to
// Position): the end time, forward speed, sideways drift, heading over the last cycle of
// `period` and largest yaw from `yaw`, and whether it survived and held its course.
void measureTrial(TrialOutcome& out, const Mechanism& mechanism, const SimTK::MobilizedBody& torso,
                  const SimTK::Vec3& torso0, const SimTK::State& last, bool survived,
                  const YawTrace& yaw, double period);

class TrialConditions {
 public:
  // `pushes` on the torso; `friction_dynamic` the feet's as built (a trial's friction is
  // given as the coefficient it sets). Bumps from `start_x` (the torso's x at the start) +
  // bump_start to start_x + reach_m.
  TrialConditions(Mechanism& mechanism, BodyPushes& pushes, double friction_dynamic,
                  const TrialSpec& trial, double start_x, double reach_m);
  ~TrialConditions();  // pushes gone, friction and ground as built
  TrialConditions(const TrialConditions&) = delete;
  TrialConditions& operator=(const TrialConditions&) = delete;

 private:
  Mechanism& mechanism_;
  BodyPushes& pushes_;
};

}  // namespace gaitforge
