#pragma once
// Two sets of runs side by side: the same phase of two studies that differ in one thing, over
// the same seeds and budget (`gaitforge contrast A B`; doc/bodies.md "Design against fixed
// design" is what it was made for: a body with design genes against the same body fixed).
// compare's summary.md ranks the optimizers within one study; this ranks two studies' runs.
//
// Per side: its runs (stopped ones left out), the median fitness and its interquartile range,
// the best, the median cost of transport (cot_positive) where the runs report one, and how
// many keep their gait's rule by touchdowns (td_trot, or td_pattern for other bodies). Then
// the Wilcoxon rank-sum p of the fitness, and of the cost of transport, between the sides.
#include <filesystem>
#include <string>
#include <vector>

#include "gaitforge/report/best_run.h"

namespace gaitforge {

struct ContrastSide {
  std::string label;          // how the table names it (its folder, say)
  std::vector<BestRun> runs;
};

// The finished runs of `phase` in results folder `root` (its own best.json and every one
// below it); with `phase` empty, the one phase they hold. Throws InputError naming the folder
// when it holds no run of the phase, or several phases and none was named.
std::vector<BestRun> runsOfPhase(const std::filesystem::path& root, const std::string& phase);

// The table described at the top, as Markdown. Throws Error when a side has no run.
std::string contrastMarkdown(const ContrastSide& a, const ContrastSide& b);

}  // namespace gaitforge
