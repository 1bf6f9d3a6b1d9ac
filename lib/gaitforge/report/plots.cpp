#include "gaitforge/report/plots.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "gaitforge/core/atomic_file.h"
#include "gaitforge/core/error.h"
#include "gaitforge/core/text_file.h"
#include "gaitforge/report/best_run.h"
#include "gaitforge/report/csv_table.h"
#include "gaitforge/report/gnuplot.h"
#include "gaitforge/report/result_folders.h"
#include "gaitforge/report/statistics.h"
#include "gaitforge/report/time_series_reader.h"

namespace gaitforge {

namespace fs = std::filesystem;

namespace {

// The figures drawn so far, and the flag that stops the drawing (Ctrl-C).
struct Drawing {
  const std::atomic<bool>* stop = nullptr;
  std::vector<std::string> written;

  void draw(const fs::path& png, const std::string& body, int width, int height) {
    runGnuplot(png, body, width, height, "pngcairo", stop);
    written.push_back(png.string());
  }
  bool drew(const fs::path& png) const {
    return std::find(written.begin(), written.end(), png.string()) != written.end();
  }
};

struct RunLabel {
  std::string study, phase, optimizer;
  long seed = 0;
  bool every_run = false;  // a comparison's phase front, over all its runs
  std::string text() const {
    if (every_run) return fmt::format("{}, phase {}, every run", study, phase);
    return fmt::format("{}, phase {}, {}, seed {}", study, phase, optimizer, seed);
  }
};

RunLabel runLabel(const fs::path& run) {
  RunLabel label;
  if (const auto best = tryReadBestRun((run / "best.json").string())) {
    label.phase = best->phase;
    label.optimizer = best->optimizer;
    label.seed = static_cast<long>(best->seed);
  }
  // The study's name from its copy: the line `name = "..."` of its [study] table (the first).
  if (fs::exists(run / "study.toml")) {
    const std::string toml = readTextFile((run / "study.toml").string());
    const auto at = toml.find("\nname");
    if (at != std::string::npos) {
      const auto open = toml.find('"', at);
      const auto close = open == std::string::npos ? open : toml.find('"', open + 1);
      if (close != std::string::npos) label.study = toml.substr(open + 1, close - open - 1);
    }
  }
  return label;
}

void plotFitness(const fs::path& run, const RunLabel& label, Drawing& out) {
  const CsvTable history = readCsvFile((run / "history.csv").string());
  if (!history.has("generation") || history.rows.empty()) return;
  const fs::path png = run / "fitness.png";
  const std::string generation = gnuplotColumn(history.column("generation"));
  const std::string body = fmt::format(
      "set title {}\nset xlabel 'generation'\nset ylabel 'fitness (maximized)'\n"
      "plot 'history.csv' using ({}):({}) with linespoints title 'best', \\\n"
      "     'history.csv' using ({}):({}) with linespoints title 'mean'\n",
      gnuplotLiteral("Fitness per generation: " + label.text()), generation,
      gnuplotColumn(history.column("best")), generation, gnuplotColumn(history.column("mean")));
  out.draw(png, body, 900, 500);
}

// A run's front (front.csv, run/front.h): for a trot's, cost of transport against forward
// speed, trots by the touchdown rule filled and the rest open, and beside it the mean
// positive power against speed where the front has it (speed_and_power's objectives); else
// objective 2 against 1.
void plotFront(const fs::path& run, const RunLabel& label, Drawing& out) {
  const CsvTable front = readCsvFile((run / "front.csv").string());
  if (front.rows.empty()) return;
  const fs::path png = run / "front.png";
  const bool power = front.has("scored_positive_power_W");
  auto column = [&](const char* name) { return gnuplotColumn(front.column(name)); };
  std::string body;
  if (front.has("forward_speed_m_s") && front.has("scored_cot_positive")) {
    // A CoT of 0 marks a run that went nowhere forward (undefined): not drawn.
    const std::string cot = fmt::format("({0} > 0 ? {0} : 1/0)", column("scored_cot_positive"));
    // Three kinds of point: a trot by the touchdown rule, a gait that is none, and a run that
    // fell (touched the ground with another body, tilted, or needed more than a torque
    // limit), whose speed is up to the fall.
    std::string fell = "0";
    for (const char* flag : {"touched_ground", "tilted", "over_torque_limit"})
      if (front.has(flag)) fell += " + " + column(flag);
    fell = "(" + fell + " > 0)";
    const std::string trot =
        front.has("scored_td_trot") ? "(" + column("scored_td_trot") + " == 1)" : "0";
    auto series = [&](const std::string& y, const std::string& when, const char* style,
                      const char* title) {
      return fmt::format("'front.csv' using ({} ? {} : 1/0):{} with points {} ps 1.5 title '{}'",
                         when, column("forward_speed_m_s"), y, style, title);
    };
    auto plot = [&](const std::string& y) {
      return "plot " + series(y, "!" + fell + " && " + trot, "pt 7", "trot by touchdowns") +
             ", \\\n     " + series(y, "!" + fell + " && !" + trot, "pt 6", "not a trot") +
             ", \\\n     " + series(y, fell, "pt 2", "fell") + "\n";
    };
    const std::string axes = "set xlabel 'forward speed (m/s)'\nset key inside top left\n";
    if (power)
      body = fmt::format(
          "set multiplot layout 1,2 title {}\n{}set title 'mean positive power'\nset ylabel "
          "'positive work / time (W)'\n{}set title 'cost of transport'\nset ylabel "
          "'positive work / m g d'\n{}unset multiplot\n",
          gnuplotLiteral("Front, speed against power: " + label.text()), axes,
          plot("(" + column("scored_positive_power_W") + ")"), plot(cot));
    else
      body = fmt::format(
          "set title {}\n{}set ylabel 'cost of transport (positive work / m g d)'\n{}",
          gnuplotLiteral("Front, speed against cost of transport: " + label.text()), axes,
          plot(cot));
  } else if (front.has("objective_1") && front.has("objective_2")) {
    body = fmt::format(
        "set title {}\nset xlabel 'objective 1 (maximized)'\nset ylabel 'objective 2 "
        "(maximized)'\nplot 'front.csv' using ({}):({}) with points pt 7 ps 1.5 notitle\n",
        gnuplotLiteral("Front: " + label.text()), column("objective_1"), column("objective_2"));
  } else {
    return;
  }
  out.draw(png, body, power ? 1400 : 900, 550);
}

// The joint mobilities of a time series: "<joint>_<axis>" with _angle_rad, _speed_rad_s,
// _torque_Nm and _power_W columns, in column order.
std::vector<std::string> mobilities(const CsvTable& series) {
  std::vector<std::string> names;
  for (const auto& h : series.header)
    if (endsWith(h, "_angle_rad")) {
      const std::string base = h.substr(0, h.size() - 10);
      if (series.has(base + "_speed_rad_s") && series.has(base + "_torque_Nm") &&
          series.has(base + "_power_W"))
        names.push_back(base);
    }
  return names;
}

// The <foot>_contact columns of a time series, in column order.
std::vector<std::string> contactColumns(const CsvTable& series) {
  std::vector<std::string> names;
  for (const auto& h : series.header)
    if (endsWith(h, "_contact")) names.push_back(h);
  return names;
}

// What a motion sequence draws: the shapes (<shape>_from_x_m ...), the suspensions
// (<spring>_top_x_m ...) and the feet with a position (<foot>_contact, _x_m, _y_m).
struct StickParts {
  std::vector<std::string> shapes, springs, feet;
};
StickParts stickParts(const CsvTable& series) {
  StickParts parts;
  for (const auto& h : series.header) {
    if (endsWith(h, "_from_x_m")) parts.shapes.push_back(h.substr(0, h.size() - 9));
    if (endsWith(h, "_top_x_m")) parts.springs.push_back(h.substr(0, h.size() - 8));
  }
  for (const auto& h : contactColumns(series)) {
    const std::string foot = h.substr(0, h.size() - 8);
    if (series.has(foot + "_x_m") && series.has(foot + "_y_m")) parts.feet.push_back(foot);
  }
  return parts;
}

// Refuses a time series whose figures would be sized beyond the bounds of report/gnuplot.h;
// only its header is needed.
void checkFigureSizes(const CsvTable& series) {
  checkDrawnCount(mobilities(series).size(), kMaxMobilitiesDrawn,
                  "joint mobilities (<joint>_angle_rad, _speed_rad_s, _torque_Nm, _power_W)",
                  series.where);
  checkDrawnCount(contactColumns(series).size(), kMaxFeetDrawn, "feet (<foot>_contact)",
                  series.where);
  const StickParts parts = stickParts(series);
  checkDrawnCount(parts.shapes.size() + parts.springs.size(), kMaxSegmentsDrawn,
                  "shapes and suspensions (<shape>_from_x_m, <spring>_top_x_m)", series.where);
}

// One line per mobility of `suffix`'s column against time, titled with the mobility's name.
std::string linesOf(const CsvTable& series, const std::vector<std::string>& mobility,
                    const std::string& suffix) {
  std::string plot = "plot ";
  for (std::size_t i = 0; i < mobility.size(); ++i)
    plot += fmt::format("{}'timeseries.csv' using ({}):({}) with lines lw 1.5 title {}",
                        i ? ", \\\n     " : "", gnuplotColumn(series.column("time_s")),
                        gnuplotColumn(series.column(mobility[i] + suffix)),
                        gnuplotLiteral(mobility[i]));
  return plot + "\n";
}

// The motion sequence's instants, evenly spaced over the series.
constexpr int kMotionFrames = 8;

void plotMotionSequence(const fs::path& run, const CsvTable& series, const RunLabel& label,
                        Drawing& out);
void plotPath(const fs::path& run, const CsvTable& series, const RunLabel& label, Drawing& out);

void plotTimeSeries(const fs::path& run, const RunLabel& label, Drawing& out) {
  // The header and the motion sequence's instants only: gnuplot reads the file itself.
  const CsvTable series = readCsvSample((run / "timeseries.csv").string(), kMotionFrames);
  if (!series.has("time_s") || series.rows.size() < 2) return;
  const std::string time = gnuplotColumn(series.column("time_s"));
  const std::vector<std::string> mobility = mobilities(series);
  if (!mobility.empty()) {
    std::string body = fmt::format("set multiplot layout 3,1 title {}\nset xlabel 'time (s)'\n",
                                   gnuplotLiteral("Joints: " + label.text()));
    body += "set ylabel 'angular velocity (rad/s)'\n" + linesOf(series, mobility, "_speed_rad_s");
    body += "set ylabel 'applied torque (N m)'\n" + linesOf(series, mobility, "_torque_Nm");
    body += "set ylabel 'power (W)'\n" + linesOf(series, mobility, "_power_W");
    body += "unset multiplot\n";
    out.draw(run / "joints.png", body, 1000, 1100);

    out.draw(run / "angles.png",
             fmt::format("set title {}\nset xlabel 'time (s)'\nset ylabel 'angle (rad)'\n",
                         gnuplotLiteral("Joint angles: " + label.text())) +
                 linesOf(series, mobility, "_angle_rad"),
             1000, 500);
  }
  const std::vector<std::string> feet = contactColumns(series);
  if (!feet.empty()) {
    // One bar per foot: drawn at height k where the foot touches the ground.
    std::string body = fmt::format(
        "set title {}\nset xlabel 'time (s)'\nset ylabel 'foot'\nset yrange [0.3:{}]\n"
        "set ytics (",
        gnuplotLiteral("Gait diagram (ground contact): " + label.text()), feet.size() + 0.7);
    for (std::size_t k = 0; k < feet.size(); ++k)
      body += fmt::format("{}{} {}", k ? ", " : "", gnuplotLiteral(feet[k].substr(0, feet[k].size() - 8)),
                          k + 1);
    body += ")\nunset key\nplot ";
    for (std::size_t k = 0; k < feet.size(); ++k)
      body += fmt::format("{}'timeseries.csv' using ({}):({} > 0.5 ? {} : 1/0) with points pt 5 "
                          "ps 0.6",
                          k ? ", \\\n     " : "", time, gnuplotColumn(series.column(feet[k])),
                          k + 1);
    out.draw(run / "gait.png", body + "\n", 1000, 120 + 60 * static_cast<int>(feet.size()));
  }
  plotMotionSequence(run, series, label, out);
  plotPath(run, series, label, out);
}

// Side-view stick figures at 8 evenly spaced instants (as Figs. 3.9, 4.7, 6.12): every shape
// as a segment along its long axis, every suspension as a thin segment, every foot as a dot. Each figure is moved to start where
// the previous one ended plus a gap, so they stand side by side; the time is written above.
void plotMotionSequence(const fs::path& run, const CsvTable& series, const RunLabel& label,
                        Drawing& out) {
  const auto [shapes, springs, feet] = stickParts(series);
  if (shapes.empty()) return;
  const std::vector<double> time = series.numbers("time_s");
  auto value = [&](std::size_t row, const std::string& name) {
    return parseNumberCell(series.rows[row][series.column(name)], series.where,
                           series.lineOf(row));
  };
  std::string csv = "frame,time_s,kind,x1,y1,x2,y2\n";
  double shift = 0.0, top = 0.0;
  std::string labels;
  for (int k = 0; k < kMotionFrames; ++k) {
    const std::size_t row = static_cast<std::size_t>(
        std::lround(static_cast<double>(k) * (time.size() - 1) / (kMotionFrames - 1)));
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& shape : shapes)
      for (const char* end : {"_from_x_m", "_to_x_m"}) {
        lo = std::min(lo, value(row, shape + end));
        hi = std::max(hi, value(row, shape + end));
      }
    const double dx = shift - lo;
    for (const auto& shape : shapes) {
      csv += fmt::format("{},{},segment,{:.6g},{:.6g},{:.6g},{:.6g}\n", k, time[row],
                         value(row, shape + "_from_x_m") + dx, value(row, shape + "_from_y_m"),
                         value(row, shape + "_to_x_m") + dx, value(row, shape + "_to_y_m"));
      top = std::max({top, value(row, shape + "_from_y_m"), value(row, shape + "_to_y_m")});
    }
    for (const auto& spring : springs)
      csv += fmt::format("{},{},spring,{:.6g},{:.6g},{:.6g},{:.6g}\n", k, time[row],
                         value(row, spring + "_top_x_m") + dx, value(row, spring + "_top_y_m"),
                         value(row, spring + "_bottom_x_m") + dx,
                         value(row, spring + "_bottom_y_m"));
    for (const auto& foot : feet)
      csv += fmt::format("{},{},foot,{:.6g},{:.6g},{:.6g},{:.6g}\n", k, time[row],
                         value(row, foot + "_x_m") + dx, value(row, foot + "_y_m"),
                         value(row, foot + "_x_m") + dx, value(row, foot + "_y_m"));
    labels += fmt::format("set label {} '{:.2f} s' at {:.4g}, graph 0.95 center\n", k + 1,
                          time[row], shift + (hi - lo) / 2);
    shift += (hi - lo) + 0.05;
  }
  writeFileAtomically((run / "motion_sequence.csv").string(), csv);
  // motion_sequence.csv is ours: its kind column holds only these three words.
  const std::string body = fmt::format(
      "set title {}\nset xlabel 'x (m), each figure moved next to the previous one'\n"
      "set ylabel 'height (m)'\nset size ratio -1\nset yrange [-0.02:{:.3g}]\nunset key\n{}"
      "plot 'motion_sequence.csv' using 4:(strcol(3) eq 'segment' ? column(5) : 1/0):($6-$4):($7-$5) "
      "with vectors nohead lw 2 lc rgb '#1f4e79', \\\n"
      "     'motion_sequence.csv' using 4:(strcol(3) eq 'spring' ? column(5) : 1/0):($6-$4):($7-$5) "
      "with vectors nohead lw 1 lc rgb '#7f8c8d', \\\n"
      "     'motion_sequence.csv' using 4:(strcol(3) eq 'foot' ? column(5) : 1/0) with points "
      "pt 7 ps 0.8 lc rgb '#c0392b', 0 with lines lc rgb '#555555'\n",
      gnuplotLiteral("Motion sequence (side view): " + label.text()), 1.25 * top, labels);
  out.draw(run / "motion.png", body, 1400, 380);
}

// The top view of the torso's path (as Fig. 5.15): the middle of the drawn "torso" shape
// (the quadruped's body, the cart model's beam to the girdle), or the centre of mass for a
// model without one.
void plotPath(const fs::path& run, const CsvTable& series, const RunLabel& label, Drawing& out) {
  const bool torso = series.has("torso_from_x_m") && series.has("torso_to_x_m") &&
                     series.has("torso_from_z_m") && series.has("torso_to_z_m");
  if (!torso && (!series.has("com_x_m") || !series.has("com_z_m"))) return;
  auto column = [&](const char* name) { return gnuplotColumn(series.column(name)); };
  const std::string x =
      torso ? "((" + column("torso_from_x_m") + " + " + column("torso_to_x_m") + ") / 2)"
            : "(" + column("com_x_m") + ")";
  const std::string z =
      torso ? "((" + column("torso_from_z_m") + " + " + column("torso_to_z_m") + ") / 2)"
            : "(" + column("com_z_m") + ")";
  out.draw(run / "path.png",
           fmt::format("set title {}\nset xlabel 'forward x (m)'\nset ylabel 'lateral z (m)'\n"
                       "set size ratio -1\nunset key\n"
                       "plot 'timeseries.csv' using {}:{} with lines lw 2\n",
                       gnuplotLiteral(std::string(torso ? "Path of the torso"
                                                       : "Path of the centre of mass") +
                                     " (top view): " + label.text()),
                       x, z),
           900, 500);
}

void plotComparison(const fs::path& dir, Drawing& out) {
  const CsvTable convergence = readCsvFile((dir / "convergence.csv").string());
  const CsvTable comparison = readCsvFile((dir / "comparison.csv").string());
  // Best so far of every run, as a step function of evaluations.
  struct Run {
    std::vector<double> evaluations, best;
  };
  std::map<std::string, std::map<std::string, Run>> runs;  // optimizer -> "phase/seed" -> run
  std::vector<std::string> optimizers;
  const auto evals = convergence.numbers("evaluations");
  const auto best = convergence.numbers("best_so_far");
  const std::size_t c_phase = convergence.column("phase"), c_opt = convergence.column("optimizer"),
                    c_seed = convergence.column("seed");
  double max_evals = 1;
  for (std::size_t r = 0; r < convergence.rows.size(); ++r) {
    const auto& row = convergence.rows[r];
    if (std::find(optimizers.begin(), optimizers.end(), row[c_opt]) == optimizers.end())
      optimizers.push_back(row[c_opt]);
    Run& run = runs[row[c_opt]][row[c_phase] + "/" + row[c_seed]];
    run.evaluations.push_back(evals[r]);
    run.best.push_back(best[r]);
    max_evals = std::max(max_evals, evals[r]);
  }
  const std::vector<double> budget = comparison.numbers("evaluations");
  for (double b : budget) max_evals = std::max(max_evals, b);
  checkDrawnCount(optimizers.size(), kMaxOptimizersDrawn, "optimizers", convergence.where);

  // Quartiles over the runs on 201 evaluation counts spaced evenly on a log scale, 1 to the
  // budget: runs are told apart in their first hundred evaluations.
  std::string csv = "optimizer,evaluations,q1,median,q3\n";
  // The same numbers for gnuplot, the optimizer by its number (1, 2, ...): its data reader
  // takes a '"' in a cell for the start of a quoted field, so a name as data could misread
  // the rest of its row, and a name in the script could be code.
  std::string bands = "$bands << EOD\noptimizer,evaluations,q1,median,q3\n";
  for (std::size_t o = 0; o < optimizers.size(); ++o) {
    const std::string& optimizer = optimizers[o];
    for (int k = 0; k <= 200; ++k) {
      const double e = std::pow(max_evals, k / 200.0);
      std::vector<double> at;
      for (const auto& [key, run] : runs[optimizer]) {
        double value = NAN;
        for (std::size_t i = 0; i < run.evaluations.size() && run.evaluations[i] <= e; ++i)
          value = run.best[i];
        if (value == value) at.push_back(value);
      }
      if (at.empty()) continue;
      const Quartiles q = quartiles(at);
      csv += fmt::format("{},{},{:.10g},{:.10g},{:.10g}\n", optimizer, e, q.q1, q.median, q.q3);
      bands += fmt::format("{},{},{:.10g},{:.10g},{:.10g}\n", o + 1, e, q.q1, q.median, q.q3);
    }
  }
  bands += "EOD\n";
  writeFileAtomically((dir / "convergence_bands.csv").string(), csv);

  // The study's name from any of its run folders' study.toml, else the folder's name.
  std::string study = dir.filename().string();
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().filename() == "study.toml") {
      const RunLabel label = runLabel(entry.path().parent_path());
      if (!label.study.empty()) study = label.study;
      break;
    }
  std::string body = bands + fmt::format(
      "set title {}\nset xlabel 'evaluations'\nset logscale x\nset ylabel 'best fitness so far'\n"
      "set style fill transparent solid 0.2 noborder\nplot ",
      gnuplotLiteral("Convergence (median and interquartile band over seeds): " + study));
  for (std::size_t i = 0; i < optimizers.size(); ++i)
    body += fmt::format(
        "{0}$bands using 2:(column(1) == {1} ? column(3) : 1/0):(column(1) == {1} ? column(5) : "
        "1/0) with filledcurves lc {1} notitle, \\\n"
        "     $bands using 2:(column(1) == {1} ? column(4) : 1/0) with lines lw 2 lc {1} title {2}",
        i ? ", \\\n     " : "", i + 1, gnuplotLiteral(optimizers[i]));
  out.draw(dir / "convergence.png", body + "\n", 1000, 550);

  // The final best fitness of every run, by optimizer number as above.
  const std::size_t c_final_opt = comparison.column("optimizer");
  const std::vector<double> final_best = comparison.numbers("final_best");
  std::string box = "$final << EOD\noptimizer,final_best\n";
  for (std::size_t r = 0; r < comparison.rows.size(); ++r) {
    const auto at = std::find(optimizers.begin(), optimizers.end(), comparison.rows[r][c_final_opt]);
    if (at != optimizers.end())
      box += fmt::format("{},{:.10g}\n", at - optimizers.begin() + 1, final_best[r]);
  }
  box += "EOD\n" + fmt::format(
      "set title {}\nset ylabel 'final best fitness'\nset style fill solid 0.3\n"
      "set style data boxplot\nset boxwidth 0.5\nunset key\nset offsets 0, 0, graph 0.05, graph 0.05\n"
      "set xtics (",
      gnuplotLiteral("Final fitness per optimizer: " + study));
  for (std::size_t i = 0; i < optimizers.size(); ++i)
    box += fmt::format("{}{} {}", i ? ", " : "", gnuplotLiteral(optimizers[i]), i + 1);
  box += fmt::format(") rotate by -30\nset xrange [0.5:{}]\nplot ", optimizers.size() + 0.5);
  for (std::size_t i = 0; i < optimizers.size(); ++i)
    box += fmt::format("{0}$final using ({1}):(column(1) == {1} ? column(2) : 1/0) lc {1}",
                       i ? ", \\\n     " : "", i + 1);
  out.draw(dir / "final_fitness.png", box + "\n", 900, 550);
}

}  // namespace

namespace {
// Every cell of the table a number, except the name columns of a comparison's tables (an
// evaluations_to_target cell may be empty: the run never reached the target); a time series
// also with its time increasing (report/time_series_reader.h). Read row by row: a series of
// any length is checked in memory of one row.
// False when `stop` was set before the check ended (looked at every few thousand rows, so a
// long series answers Ctrl-C at once).
bool checkNumericTable(const fs::path& path, const std::atomic<bool>* stop) {
  constexpr long kRowsBetweenStopChecks = 4096;
  auto stopped = [&](long row) {
    return row % kRowsBetweenStopChecks == 0 && stop != nullptr && stop->load();
  };
  if (path.filename() == "timeseries.csv") {
    TimeSeriesReader series(path.string());
    // The sizes of the run's figures follow from the header.
    CsvTable header;
    header.where = path.string();
    header.header = series.columns();
    checkFigureSizes(header);
    while (series.next())  // each row is checked as it is read
      if (stopped(series.rows())) return false;
    return true;
  }
  CsvReader table(path.string());
  for (long row = 1; table.next(); ++row) {
    for (std::size_t c = 0; c < table.header().size(); ++c) {
      const std::string& column = table.header()[c];
      if (column == "phase" || column == "optimizer") continue;
      if (table.cells()[c].empty() && column == "evaluations_to_target") continue;
      table.number(c);
    }
    if (stopped(row)) return false;
  }
  return true;
}

}  // namespace

std::vector<std::string> plotResults(const std::string& results_dir,
                                     const std::atomic<bool>* stop) {
  const fs::path root(results_dir);
  if (!fs::is_directory(root)) throw InputError(results_dir + ": not a folder");
  std::set<fs::path> run_folders;
  if (fs::exists(root / "history.csv")) run_folders.insert(root);
  for (const fs::path& folder : resultFolders(root))
    if (fs::exists(folder / "history.csv") && fs::exists(folder / "best.json"))
      run_folders.insert(folder);
  if (run_folders.empty() && !fs::exists(root / "convergence.csv"))
    throw InputError(results_dir + ": nothing to plot (no run folder with history.csv, no "
                                   "comparison with convergence.csv)");
  // Every table is read and checked before the first figure is drawn: a damaged one is named,
  // with its line, and nothing is written.
  std::vector<fs::path> tables;
  if (fs::exists(root / "convergence.csv") && fs::exists(root / "comparison.csv"))
    tables = {root / "convergence.csv", root / "comparison.csv"};
  for (const fs::path& run : run_folders) {
    readBestRun((run / "best.json").string());  // throws, naming it, when damaged
    tables.push_back(run / "history.csv");
    if (fs::exists(run / "timeseries.csv")) tables.push_back(run / "timeseries.csv");
    if (fs::exists(run / "front.csv")) tables.push_back(run / "front.csv");
  }
  for (const fs::path& table : tables) {
    if ((stop != nullptr && stop->load()) || !checkNumericTable(table, stop)) return {};
  }

  // Stopped (Ctrl-C), the figures drawn so far are kept whole and the one being drawn is
  // not written.
  Drawing drawing{stop, {}};
  try {
    if (fs::exists(root / "convergence.csv") && fs::exists(root / "comparison.csv"))
      plotComparison(root, drawing);
    for (const fs::path& run : run_folders) {
      const RunLabel label = runLabel(run);
      plotFitness(run, label, drawing);
      if (fs::exists(run / "timeseries.csv")) plotTimeSeries(run, label, drawing);
      if (fs::exists(run / "front.csv")) plotFront(run, label, drawing);
    }
    // A comparison's phase fronts over every run (run/front.h studyFrontCsv), labelled from
    // one of the phase's runs.
    for (const fs::path& run : run_folders) {
      const fs::path phase = run.parent_path().parent_path();
      if (phase.parent_path() != root || !fs::exists(phase / "front.csv")) continue;
      if (drawing.drew(phase / "front.png")) continue;
      RunLabel label = runLabel(run);
      label.every_run = true;
      plotFront(phase, label, drawing);
    }
  } catch (const DrawingStopped&) {
    return drawing.written;
  }
  if (drawing.written.empty())
    throw InputError(results_dir + ": nothing to plot (no run folder with history.csv, no "
                                   "comparison with convergence.csv)");
  return drawing.written;
}

}  // namespace gaitforge
