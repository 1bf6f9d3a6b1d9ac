#pragma once
// Driving gnuplot for report/plots.cpp: strings as gnuplot reads them, and one figure drawn from
// a script kept beside it.
#include <filesystem>
#include <string>

namespace gaitforge {

bool endsWith(const std::string& s, const std::string& suffix);

// A gnuplot string literal of `text`, exactly.
std::string gnuplotLiteral(const std::string& text);

// A gnuplot string for display: underscores would turn into subscripts, so they become spaces.
std::string gnuplotQuoted(std::string text);

// Writes <image without its extension>.gp (terminal and output set, then `body`) and runs
// gnuplot on it in the figure's folder. `terminal`: gnuplot's terminal and its options before
// the size ("pngcairo", "gif animate delay 4"). Throws Error when gnuplot is missing, fails or
// writes no image.
void runGnuplot(const std::filesystem::path& image, const std::string& body, int width,
                int height, const std::string& terminal = "pngcairo");

}  // namespace gaitforge
