#pragma once
// The replays a recorded trot run adds to its metrics (the best run, for best.json), each
// from the same start as the run:
// - validation: the same functions for validation_duration (6 s): speed, drift, whether it
//   touched or tilted, and its gait (report/gait_metrics.h) when it lasts a whole cycle;
// - backward (section 6.3), as long as the optimized run, in each reading of `Motion`
//   (time-reversed, negated, mirrored): speed, and whether it touched or tilted (watched, not
//   stopped: the speed is over the whole run, and one earned lying down is flagged beside it).
#include <vector>

#include "gaitforge/phase/phase.h"
#include "gaitforge/phase/quadruped/rig.h"

namespace gaitforge {

// `genes` canonical; leaves the rig's joints with the forward functions again.
void addTrotReplayMetrics(QuadrupedRig& rig, const QuadrupedPhaseSettings& settings,
                          const std::vector<double>& genes, PhaseOutcome& outcome);

}  // namespace gaitforge
