#include "gaitforge/report/animation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/json_file.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/gnuplot.h"
#include "gaitforge/report/result_folders.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

// The names before `suffix` of the columns that end with it, in table order.
std::vector<std::string> prefixesOf(const CsvTable& table, const std::string& suffix) {
  std::vector<std::string> out;
  for (const std::string& column : table.header)
    if (endsWith(column, suffix)) out.push_back(column.substr(0, column.size() - suffix.size()));
  return out;
}

struct Point3Columns {
  std::vector<double> x, y, z;
};
Point3Columns point(const CsvTable& table, const std::string& name) {
  return {table.numbers(name + "_x_m"), table.numbers(name + "_y_m"),
          table.numbers(name + "_z_m")};
}

// What the folder holds: a run's best (best.json), or genes evaluated (evaluation.json).
std::string runTitle(const fs::path& run) {
  if (const auto best = tryReadBestRun((run / "best.json").string()))
    return fmt::format("phase {}, {}, seed {}", best->phase, best->optimizer, best->seed);
  if (fs::exists(run / "evaluation.json")) {
    const nlohmann::json e = readJsonFile((run / "evaluation.json").string(), "evaluation");
    if (e.contains("phase") && e["phase"].is_string())
      return "phase " + e["phase"].get<std::string>() + ", genes given";
  }
  return run.filename().string();
}

// The gnuplot body that draws every frame, reading animation.dat (segments) and
// animation_feet.dat (feet), one data block per frame.
std::string animationScript(const AnimationFrames& f, const AnimationOptions& options,
                            const std::string& title) {
  std::string body =
      "set datafile separator whitespace\nunset datafile columnheaders\nunset key\n"
      "set xlabel 'x forward (m)'\n";
  const double half = options.view_m / 2;
  const double top = std::max(0.1, f.top + 0.03);
  for (std::size_t k = 0; k < f.times.size(); ++k) {
    body += fmt::format("set multiplot layout 1,2 title {}\n",
                        gnuplotLiteral(fmt::format("{}    t = {:.2f} s", title, f.times[k])));
    const double cx = f.com_x[k], cz = f.com_z[k];
    // Side view: to scale, the ground a grey line.
    body += fmt::format(
        "set title 'side'\nset ylabel 'y up (m)'\nset size ratio -1\n"
        "set xrange [{}:{}]\nset yrange [-0.02:{}]\n"
        "plot 0 with lines lc rgb '#999999' lw 2, "
        "'animation.dat' index {} using 1:2 with lines lw 3 lc rgb '#333333', "
        "'animation_feet.dat' index {} using 1:2:($4 > 0.5 ? 0xd62728 : 0x1f77b4) "
        "with points pt 7 ps 1.6 lc rgb variable\n",
        cx - half, cx + half, top, k, k);
    body += fmt::format(
        "set title 'top'\nset ylabel 'z lateral (m)'\nset yrange [{}:{}]\n"
        "plot 'animation.dat' index {} using 1:3 with lines lw 3 lc rgb '#333333', "
        "'animation_feet.dat' index {} using 1:3:($4 > 0.5 ? 0xd62728 : 0x1f77b4) "
        "with points pt 7 ps 1.6 lc rgb variable\nunset multiplot\n",
        cz - half / 2, cz + half / 2, k, k);
  }
  return body;
}

}  // namespace

AnimationFrames animationFrames(const CsvTable& table, int fps) {
  const std::vector<double> time = table.numbers("time_s");
  if (time.size() < 2) throw InputError(table.where + ": fewer than two samples to animate");
  // The frames are looked up by time: a time that goes back would make the count meaningless
  // (numbers() has refused what is not a finite number: a nan span allocated until memory ran
  // out).
  const std::size_t time_index = table.column("time_s");
  for (std::size_t i = 1; i < time.size(); ++i)
    if (!(time[i] > time[i - 1]))
      throw InputError(table.where, table.lineOf(i), cellColumn(table.rows[i], time_index),
                       fmt::format("time_s {} does not come after the previous sample's {}: "
                                   "times must increase",
                                   time[i], time[i - 1]));
  const double dt = 1.0 / fps;
  const double span = time.back() - time.front();
  const double frame_count = std::floor(span / dt + 1e-9) + 1;
  if (!(frame_count <= static_cast<double>(kMaxAnimationFrames)))
    throw InputError(fmt::format(
        "{}: {:g} s ({:g} to {:g} s) at {} frames per second is {:.0f} frames; an animation "
        "has at most {} ({:g} s at this rate): lower --fps or animate a shorter series",
        table.where, span, time.front(), time.back(), fps, frame_count, kMaxAnimationFrames,
        (kMaxAnimationFrames - 1) * dt));
  const std::vector<double> com_x = table.numbers("com_x_m");
  const std::vector<double> com_z = table.numbers("com_z_m");
  const std::vector<std::string> shapes = prefixesOf(table, "_from_x_m");
  const std::vector<std::string> springs = prefixesOf(table, "_top_x_m");
  std::vector<std::string> feet;
  for (const std::string& name : prefixesOf(table, "_contact"))
    if (table.has(name + "_x_m")) feet.push_back(name);
  if (shapes.empty() && feet.empty())
    throw InputError(table.where + ": no drawn shapes (<shape>_from_x_m) or feet to animate");
  checkDrawnCount(shapes.size() + springs.size(), kMaxSegmentsDrawn,
                  "shapes and suspensions (<shape>_from_x_m, <spring>_top_x_m)", table.where);
  checkDrawnCount(feet.size(), kMaxFeetDrawn, "feet (<foot>_contact with <foot>_x_m)",
                  table.where);

  std::vector<std::pair<Point3Columns, Point3Columns>> lines;
  for (const auto& s : shapes) lines.emplace_back(point(table, s + "_from"), point(table, s + "_to"));
  for (const auto& s : springs)
    lines.emplace_back(point(table, s + "_top"), point(table, s + "_bottom"));
  std::vector<std::pair<Point3Columns, std::vector<double>>> foot_columns;
  for (const auto& f : feet) foot_columns.emplace_back(point(table, f), table.numbers(f + "_contact"));

  AnimationFrames out;
  const auto frames = static_cast<std::size_t>(frame_count);
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = time.front() + k * dt;
    // The sample at or just after t: the recorder's samples fall on its output rate.
    const auto i = static_cast<std::size_t>(
        std::min<std::ptrdiff_t>(std::lower_bound(time.begin(), time.end(), t - 1e-9) - time.begin(),
                                 static_cast<std::ptrdiff_t>(time.size()) - 1));
    out.times.push_back(time[i]);
    out.com_x.push_back(com_x[i]);
    out.com_z.push_back(com_z[i]);
    std::vector<std::array<double, 6>> segments;
    for (const auto& [a, b] : lines) {
      segments.push_back({a.x[i], a.y[i], a.z[i], b.x[i], b.y[i], b.z[i]});
      out.top = std::max({out.top, a.y[i], b.y[i]});
    }
    std::vector<std::array<double, 4>> frame_feet;
    for (const auto& [p, contact] : foot_columns) {
      frame_feet.push_back({p.x[i], p.y[i], p.z[i], contact[i]});
      out.top = std::max(out.top, p.y[i]);
    }
    out.segments.push_back(std::move(segments));
    out.feet.push_back(std::move(frame_feet));
  }
  return out;
}

std::vector<std::string> animateResults(const std::string& results_dir,
                                        const AnimationOptions& options,
                                        const std::atomic<bool>* stop) {
  if (options.fps <= 0 || 100 % options.fps != 0 || options.fps > 50)
    throw InputError("--fps: must be 10, 20, 25 or 50 (a GIF frame lasts whole hundredths of a "
                     "second, so real time needs a rate that divides 100), got " +
                     std::to_string(options.fps));
  if (!(options.view_m > 0.0 && options.view_m <= 100.0))
    throw InputError("--view: must be above 0 and at most 100 m, got " +
                     fmt::format("{}", options.view_m));
  const fs::path root(results_dir);
  if (!fs::is_directory(root)) throw InputError(results_dir + ": not a folder");
  std::set<fs::path> runs;
  if (fs::exists(root / "timeseries.csv")) runs.insert(root);
  for (const fs::path& folder : resultFolders(root))
    if (fs::exists(folder / "timeseries.csv")) runs.insert(folder);
  if (runs.empty())
    throw InputError(results_dir + ": nothing to animate (no run folder with timeseries.csv)");

  // Every table read and checked first: a damaged one is named and nothing is drawn.
  std::vector<std::pair<fs::path, AnimationFrames>> work;
  for (const fs::path& run : runs) {
    if (stop != nullptr && stop->load()) return {};
    work.emplace_back(run, animationFrames(readCsvFile((run / "timeseries.csv").string()),
                                           options.fps));
  }

  // Stopped (Ctrl-C), the GIFs drawn so far are kept whole and the one being drawn is not
  // written.
  std::vector<std::string> written;
  for (const auto& [run, frames] : work) {
    if (stop != nullptr && stop->load()) return written;
    std::ostringstream segments, feet;
    for (std::size_t k = 0; k < frames.times.size(); ++k) {
      if (k > 0) {
        segments << "\n\n";
        feet << "\n\n";
      }
      for (const auto& s : frames.segments[k])
        segments << s[0] << ' ' << s[1] << ' ' << s[2] << '\n'
                 << s[3] << ' ' << s[4] << ' ' << s[5] << "\n\n";
      for (const auto& f : frames.feet[k])
        feet << f[0] << ' ' << f[1] << ' ' << f[2] << ' ' << f[3] << '\n';
      if (frames.segments[k].empty()) segments << "nan nan nan\n";
      if (frames.feet[k].empty()) feet << "nan nan nan 0\n";
    }
    writeFileAtomically((run / "animation.dat").string(), segments.str());
    writeFileAtomically((run / "animation_feet.dat").string(), feet.str());
    const fs::path gif = run / "animation.gif";
    try {
      runGnuplot(gif, animationScript(frames, options, runTitle(run)), 1000, 380,
                 fmt::format("gif animate delay {} optimize", 100 / options.fps), stop);
    } catch (const DrawingStopped&) {
      return written;
    }
    written.push_back(gif.string());
  }
  return written;
}

}  // namespace gaitforge
