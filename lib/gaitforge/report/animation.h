#pragma once
// `gaitforge animate`: a run's best individual (its timeseries.csv) as an animated GIF at real
// time, to see a gait move without a screen. Two views side by side, both following the centre
// of mass: from the side (x forward, y up) and from above (x forward, z lateral). Each drawn
// shape is its long axis (the Recorder's <shape>_from/_to), each suspension its top to bottom,
// each foot a disc, red while in contact and blue in the air; the time is in the title. Drawn by
// gnuplot's gif terminal (libgd), which `gaitforge plot` already needs: no video tool. A GIF
// frame lasts a whole number of hundredths of a second, so the frame rate divides 100.
#include <array>
#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include "gaitforge/report/csv_table.h"

namespace gaitforge {

struct AnimationOptions {
  int fps = 25;          // frames per second; one of 10, 20, 25, 50
  double view_m = 0.8;   // width of each view around the centre of mass, m
};

// The most frames one animation draws: 2 minutes at 50 frames per second, 4 at 25, 10 at 10.
// Measured at the bound (one shape and one foot, a busy 2-core machine): 3 minutes of gnuplot
// and a GIF of 46 MB; a series that needs more is refused, not drawn for hours.
constexpr std::size_t kMaxAnimationFrames = 6000;

// What a timeseries holds to draw, per frame: the segments (shape axes and suspensions) and the
// feet. Throws InputError naming the table when it has no time_s, no com_x_m/com_z_m or nothing
// to draw; naming its line and column when a time is not finite or does not come after the one
// before; and when it would take more than kMaxAnimationFrames frames or draw more shapes or
// feet than report/gnuplot.h allows.
struct AnimationFrames {
  std::vector<double> times;                           // s, one per frame
  std::vector<std::vector<std::array<double, 6>>> segments;  // per frame: x1 y1 z1 x2 y2 z2
  std::vector<std::vector<std::array<double, 4>>> feet;      // per frame: x y z contact
  std::vector<double> com_x, com_z;                    // per frame, m
  double top = 0.0;                                    // highest point drawn over the run, m
};
AnimationFrames animationFrames(const CsvTable& timeseries, int fps);

// Writes RUN/animation.gif for every run folder under (or at) `results_dir` that has a
// timeseries.csv, and returns their paths. Every table is read and checked before the first GIF
// is drawn (InputError naming the file and line, nothing written); options out of range are
// InputError too. When `stop` is set (Ctrl-C) the GIF being drawn is abandoned (gnuplot ended,
// nothing of it written) and those drawn are returned.
std::vector<std::string> animateResults(const std::string& results_dir,
                                        const AnimationOptions& options,
                                        const std::atomic<bool>* stop = nullptr);

}  // namespace gaitforge
