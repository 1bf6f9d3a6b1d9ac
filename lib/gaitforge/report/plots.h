#pragma once
// Thesis-style figures of a results folder, drawn by gnuplot (Debian's gnuplot-nox, installed
// by scripts/setup.sh). Each PNG is written beside the data it shows, together with the
// gnuplot script that drew it (<name>.gp), so a user can re-plot or restyle it; data that had
// to be computed for a plot (a comparison's quartile bands) is written as CSV too.
//
// Per run folder (<phase>/<optimizer>/seed-<N> with history.csv):
//   fitness.png   best and mean fitness per generation (as Figs. 2.10, 4.6, 6.11)
// and, where the run has a timeseries.csv:
//   joints.png    per joint mobility: angular velocity, applied torque and power against time
//                 (as Figs. 4.8, 5.4, 6.13)
//   angles.png    joint angles against time (as Fig. 5.6)
//   gait.png      each foot's ground contact against time (as Figs. 5.7, 5.8, 6.7), when the
//                 series has <foot>_contact columns
// and, where the run has a front.csv (run/front.h):
//   front.png     the front: a trot's cost of transport against speed (trots by the touchdown
//                 rule filled), else objective 2 against objective 1
// Per comparison folder (convergence.csv and comparison.csv at its top):
//   convergence.png       best so far against evaluations: median and interquartile band per
//                         optimizer (data: convergence_bands.csv)
//   final_fitness.png     final best fitness per optimizer as a box plot
//   motion.png    side-view stick figures at 8 evenly spaced instants, side by side (as Figs.
//                 3.9, 4.7, 6.12; data: motion_sequence.csv), from the shapes' end points
//   path.png      top view of the centre of mass's path (as Fig. 5.15)
#include <atomic>
#include <string>
#include <vector>

namespace gaitforge {

// Draws every figure of `results_dir` that its files allow and returns the PNG paths.
// Throws InputError when `results_dir` holds no run or comparison, or a table is damaged or
// sized beyond the bounds of report/gnuplot.h (before anything is drawn), or Error when
// gnuplot is missing or fails (its message included). Names in the files stay text: none
// reaches a shell or becomes a gnuplot command. When `stop` is set (Ctrl-C) the figure being
// drawn is abandoned (gnuplot ended, nothing of it written) and those drawn are returned.
std::vector<std::string> plotResults(const std::string& results_dir,
                                     const std::atomic<bool>* stop = nullptr);

}  // namespace gaitforge
