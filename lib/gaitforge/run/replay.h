#pragma once
// `gaitforge replay`: the best run of a results folder re-simulated and shown in Simbody's
// Visualizer (the simbody-visualizer program Debian ships), at real time or scaled, with the
// ground, every drawn shape (links, cart, wheels) and the feet.
//
// The run is rebuilt from its folder alone: a run that handed over (handover.json) carries
// its phase, genes and the chain of earlier phases it started from; any other run is its
// study.toml copy and best.json's genes.
#include <atomic>
#include <ostream>
#include <string>

namespace gaitforge {

struct ReplayRequest {
  std::string results_dir;
  std::string phase;   // empty: the first phase (in name order) with a run
  double speed = 1.0;  // simulated seconds per real second
};

// Throws InputError for a folder without runs, an unknown phase, a speed <= 0, or no X
// display (DISPLAY unset: run it under xvfb-run on a headless machine); Error when the
// visualizer cannot be started. Once *stop is true (Ctrl-C) the replay (and the re-simulation
// of a hand-over chain before it) ends within a frame and Interrupted is thrown.
void replayBestRun(const ReplayRequest& request, std::ostream& log,
                   const std::atomic<bool>* stop = nullptr);

}  // namespace gaitforge
