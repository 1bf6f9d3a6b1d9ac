#pragma once
// Driving gnuplot for report/plots.cpp and report/animation.cpp: text from files as gnuplot
// strings that stay text, and one figure drawn from a script kept beside it.
//
// Results folders come from elsewhere (a colleague, a cluster job), so every name in them
// (study, phase, optimizer, column, folder) is data to gnuplot, never code: names reach a
// script only through gnuplotLiteral, columns are referred to by number (gnuplotColumn), and
// gnuplot is started without a shell in the figure's folder.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <string>

#include "gaitforge/core/error.h"

namespace gaitforge {

bool endsWith(const std::string& s, const std::string& suffix);

// A gnuplot string literal of `text` that gnuplot reads as text only: single-quoted (gnuplot
// substitutes backquoted commands inside double quotes, never inside single ones; `@` macros
// are not expanded in either), a quote doubled. Control characters (a newline would end the
// command and start another) become '?', and text past kMaxLabelBytes is cut with "...", so
// that a label is one bounded line of the script (an animation repeats its title per frame).
// The figures are drawn noenhanced, so a label's `_`, `^` and `{}` are drawn as they are.
std::string gnuplotLiteral(const std::string& text);
constexpr std::size_t kMaxLabelBytes = 300;

// Bounds on a figure whose size follows from the data: a timeseries.csv with a thousand feet
// would make a gait diagram 60 000 pixels high, and a legend of a thousand lines is unreadable.
// A file past one is refused (InputError) naming it, what it holds and the bound.
constexpr std::size_t kMaxFeetDrawn = 32;          // feet: a gait diagram's rows, discs
constexpr std::size_t kMaxMobilitiesDrawn = 64;    // joint mobilities: lines per panel
constexpr std::size_t kMaxSegmentsDrawn = 256;     // shapes and suspensions in a stick figure
constexpr std::size_t kMaxOptimizersDrawn = 32;    // optimizers in a comparison's figures
void checkDrawnCount(std::size_t count, std::size_t bound, const std::string& what,
                     const std::string& where);

// A gnuplot column reference, column(N), for the 0-based `index` of a CSV column: a header
// name never reaches a script.
std::string gnuplotColumn(std::size_t index);

// Thrown by runGnuplot when the stop flag was set: gnuplot was ended and its image removed.
class DrawingStopped : public Error {
 public:
  DrawingStopped() : Error("plot: stopped") {}
};

// Writes <image without its extension>.gp (terminal and output set, then `body`) and runs
// gnuplot on it in the figure's folder, without a shell. gnuplot writes into a fresh temporary
// file beside the image (.gaitforge-tmp.<pid>.<name>, created here so that no link is
// followed), which is renamed over the image when gnuplot succeeded and removed otherwise;
// run by hand, the script writes the image itself. `terminal`: gnuplot's terminal and its
// options before the size ("pngcairo", "gif animate delay 4"). Throws Error when gnuplot is
// missing, fails or writes no image, DrawingStopped when `stop` is set.
void runGnuplot(const std::filesystem::path& image, const std::string& body, int width,
                int height, const std::string& terminal = "pngcairo",
                const std::atomic<bool>* stop = nullptr);

}  // namespace gaitforge
