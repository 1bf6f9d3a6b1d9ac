#include "gaitforge/run/replay.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <Simbody.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/time_series_export.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/sim/recorder.h"
#include "gaitforge/sim/simulation_guard.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

// Draws the mechanism's shapes as boxes and its feet as spheres in every frame.
class ShapeDrawer : public SimTK::DecorationGenerator {
 public:
  explicit ShapeDrawer(const Mechanism& m) : m_(m) {}
  void generateDecorations(const SimTK::State& s,
                           SimTK::Array_<SimTK::DecorativeGeometry>& geometry) override {
    for (const Shape& shape : m_.shapes)
      geometry.push_back(SimTK::DecorativeBrick(shape.half_extents)
                             .setTransform(shape.body.getBodyTransform(s) * shape.X_BS)
                             .setColor(shape.may_touch_ground ? SimTK::Gray : SimTK::Blue));
    for (const Foot& foot : m_.feet)
      geometry.push_back(SimTK::DecorativeSphere(foot.radius)
                             .setTransform(foot.body.getBodyTransform(s) *
                                           SimTK::Transform(foot.p_BC))
                             .setColor(SimTK::Red));
  }

 private:
  const Mechanism& m_;
};

// The recorder of the replay, showing each sample as it is taken, when its time comes: the
// pace is kept here rather than by the Visualizer's real-time mode, whose report() waits a
// whole frame's interval at once (a slow --speed or a low output rate makes that minutes), so
// that a stop request is seen within kStopLatency.
class ShowingRecorder : public Recorder {
 public:
  ShowingRecorder(const Mechanism& m, SimTK::Visualizer& viz, double speed,
                  const std::atomic<bool>* stop)
      : Recorder(m), viz_(viz), speed_(speed), stop_(stop),
        start_(std::chrono::steady_clock::now()) {}

  void onSample(const SimTK::State& s) override {
    Recorder::onSample(s);
    const auto due =
        start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(std::min(s.getTime() / speed_, kLongestReplay)));
    while (!stopped()) {
      const auto now = std::chrono::steady_clock::now();
      if (now >= due) break;
      std::this_thread::sleep_for(
          std::min<std::chrono::steady_clock::duration>(due - now, kStopLatency));
    }
    // Once stopped the simulation ends at its next step (sim/simulation_guard.h); nothing more
    // is drawn. A frame already late by more than one wait is dropped, as a real-time display
    // does when drawing is slower than the simulation.
    if (stopped() || std::chrono::steady_clock::now() > due + kStopLatency) return;
    viz_.report(s);
  }

 private:
  static constexpr std::chrono::milliseconds kStopLatency{50};
  // A bound on the wait's arithmetic, not on the replay: a year of wall time.
  static constexpr double kLongestReplay = 3.2e7;

  bool stopped() const { return stop_ != nullptr && stop_->load(); }

  SimTK::Visualizer& viz_;
  double speed_;
  const std::atomic<bool>* stop_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

void replayBestRun(const ReplayRequest& request, std::ostream& log,
                   const std::atomic<bool>* stop) {
  if (!(request.speed > 0)) throw InputError("replay: --speed must be > 0");
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw InputError("replay: no X display (DISPLAY is not set). Simbody's visualizer needs one; "
                     "on a machine without a screen run: xvfb-run gaitforge replay ...");

  // The run: the requested phase's best, else the first phase's.
  fs::path run;
  for (const std::string& folder : bestRunFolders(request.results_dir)) {
    const BestRun best = readBestRun((fs::path(folder) / "best.json").string());
    if (request.phase.empty() || best.phase == request.phase) {
      run = folder;
      break;
    }
  }
  if (run.empty()) throw InputError("replay: no run of phase '" + request.phase + "' in " +
                                    request.results_dir);

  const StoredRun stored = loadStoredRun(run.string());
  const study::PhaseSpec& spec = stored.spec;
  const std::vector<double>& genes = stored.genes;

  // A hand-over chain is re-simulated here, before the window opens.
  const std::unique_ptr<Phase> phase =
      interruptible(stop, [&] { return phaseFactory(spec, stored.prelude)(); });
  const Mechanism& mechanism = phase->prepare(genes);
  PhaseOutcome outcome;
  try {
    SimTK::Visualizer viz(mechanism.system);
    viz.setShutdownWhenDestructed(true);  // the window closes when the replay ends
    // Every frame drawn as it is reported; ShowingRecorder keeps the pace.
    viz.setMode(SimTK::Visualizer::PassThrough);
    viz.setWindowTitle("gaitforge replay: " + run.string());
    viz.addDecorationGenerator(new ShapeDrawer(mechanism));
    // A side view from the right, slightly above, then framed to hold the whole model.
    viz.setCameraTransform(SimTK::Transform(SimTK::Rotation(-0.3, SimTK::XAxis),
                                            SimTK::Vec3(0.3, 0.4, 1.2)));
    viz.report(mechanism.initialState());
    viz.zoomCameraToShowAllGeometry();
    log << "replaying " << run.string() << " (" << spec.duration << " s simulated at "
        << request.speed << "x real time)\n";
    ShowingRecorder recorder(mechanism, viz, request.speed, stop);
    outcome = interruptible(stop, [&] { return phase->run(genes, &recorder); });
  } catch (const Interrupted&) {
    throw;
  } catch (const std::exception& e) {
    throw Error(std::string("replay: Simbody's visualizer failed (") + e.what() +
                "); is simbody-visualizer installed and the display usable?");
  }
  log << "fitness " << outcome.evaluation.fitness << (outcome.note.empty() ? "" : "; ")
      << outcome.note << "\n";
}

}  // namespace gaitforge
