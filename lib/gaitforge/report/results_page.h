#pragma once
// `gaitforge report DIR`: a results folder (one `run`, or a `compare`) as one self-contained HTML
// page that works offline (issue 42, doc/results-page.md): the study, the comparison's tables as
// summary.md has them, the convergence of every optimizer, each run's fitness history and joint
// series, the footfalls, and a 3D replay of the best run drawn from its recorded geometry.
//
// What the page embeds: three.js from Debian's libjs-three (THREE_JS_PATH), the page's own
// script and style (report/page/, compiled in), and the data as JSON in a script element that
// holds no markup ('<' escaped). A Content-Security-Policy without any source lets the page
// fetch nothing. Every name read from the folder reaches the page as JSON text and is shown with
// textContent, never as markup. Samples are thinned to at most kPageFramesPerSecond a second for
// a replayed run and kPlotSamplesPerSecond for the others (a plot of a few seconds needs no
// more), and written with four significant digits.
//
// Damaged inputs are InputErrors naming the file: a run folder whose best.json does not read or
// that has no timeseries.csv. A timeseries without a column a panel needs (an older version's)
// still gives a page: the panel says what is missing.
#include <filesystem>
#include <string>

namespace gaitforge {

constexpr double kPageFramesPerSecond = 50.0;
constexpr double kPlotSamplesPerSecond = 25.0;
// Debian's three.js (package libjs-three), embedded whole.
constexpr const char* kThreeJsPath = "/usr/share/javascript/three/three.min.js";

// The page's text for the results folder `dir`; with `reference` (a run folder: best.json and
// timeseries.csv), that run too, labelled as the full-budget reference (the README's command
// shows the stored flagship trot, tests/data/reference/flagship_trot, beside a quick
// comparison whose runs are far from it).
std::string resultsPageHtml(const std::filesystem::path& dir,
                            const std::filesystem::path& reference = {});

// Writes the page to `out` (default DIR/report.html) whole or not at all; returns its path.
std::string writeResultsPage(const std::filesystem::path& dir, const std::string& out = "",
                             const std::filesystem::path& reference = {});

}  // namespace gaitforge
