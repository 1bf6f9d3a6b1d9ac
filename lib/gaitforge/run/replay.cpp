#include "gaitforge/run/replay.h"

#include <cstdlib>
#include <filesystem>

#include <Simbody.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/time_series_export.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/run/stored_run.h"
#include "gaitforge/sim/recorder.h"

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

// The recorder of the replay, showing each sample as it is taken (the Visualizer keeps real
// time by waiting in report()).
class ShowingRecorder : public Recorder {
 public:
  ShowingRecorder(const Mechanism& m, SimTK::Visualizer& viz) : Recorder(m), viz_(viz) {}
  void onSample(const SimTK::State& s) override {
    Recorder::onSample(s);
    viz_.report(s);
  }

 private:
  SimTK::Visualizer& viz_;
};

}  // namespace

void replayBestRun(const ReplayRequest& request, std::ostream& log) {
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

  const std::unique_ptr<Phase> phase = phaseFactory(spec, stored.prelude)();
  const Mechanism& mechanism = phase->prepare(genes);
  PhaseOutcome outcome;
  try {
    SimTK::Visualizer viz(mechanism.system);
    viz.setShutdownWhenDestructed(true);  // the window closes when the replay ends
    viz.setMode(SimTK::Visualizer::RealTime);
    viz.setRealTimeScale(request.speed);
    viz.setWindowTitle("gaitforge replay: " + run.string());
    viz.addDecorationGenerator(new ShapeDrawer(mechanism));
    // A side view from the right, slightly above, then framed to hold the whole model.
    viz.setCameraTransform(SimTK::Transform(SimTK::Rotation(-0.3, SimTK::XAxis),
                                            SimTK::Vec3(0.3, 0.4, 1.2)));
    viz.report(mechanism.initialState());
    viz.zoomCameraToShowAllGeometry();
    log << "replaying " << run.string() << " (" << spec.duration << " s simulated at "
        << request.speed << "x real time)\n";
    ShowingRecorder recorder(mechanism, viz);
    outcome = phase->run(genes, &recorder);
  } catch (const std::exception& e) {
    throw Error(std::string("replay: Simbody's visualizer failed (") + e.what() +
                "); is simbody-visualizer installed and the display usable?");
  }
  log << "fitness " << outcome.evaluation.fitness << (outcome.note.empty() ? "" : "; ")
      << outcome.note << "\n";
}

}  // namespace gaitforge
