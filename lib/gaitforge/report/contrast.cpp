#include "gaitforge/report/contrast.h"

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "gaitforge/core/error.h"
#include "gaitforge/core/text_format.h"
#include "gaitforge/report/result_folders.h"
#include "gaitforge/report/statistics.h"

namespace gaitforge {

namespace {

std::string number(double x) { return fmt::format("{:.4g}", x); }

}  // namespace

std::vector<BestRun> runsOfPhase(const std::filesystem::path& root, const std::string& phase) {
  std::vector<BestRun> all;
  std::set<std::string> phases;
  std::vector<std::filesystem::path> folders = {root};  // a run folder itself, or a tree
  for (const auto& folder : resultFolders(root)) folders.push_back(folder);
  for (const auto& folder : folders) {
    const auto best = tryReadBestRun((folder / "best.json").string());
    if (!best || best->stopped_early) continue;
    phases.insert(best->phase);
    all.push_back(*best);
  }
  std::string chosen = phase;
  if (chosen.empty()) {
    if (phases.size() > 1)
      throw InputError(root.string() + " holds runs of phases " +
                       joinNames(std::vector<std::string>(phases.begin(), phases.end())) +
                       ": name one with --phase");
    if (!phases.empty()) chosen = *phases.begin();
  }
  std::vector<BestRun> runs;
  for (const BestRun& run : all)
    if (run.phase == chosen) runs.push_back(run);
  if (runs.empty())
    throw InputError(root.string() + " holds no finished run" +
                     (phase.empty() ? std::string() : " of phase " + phase));
  return runs;
}

std::string contrastMarkdown(const ContrastSide& a, const ContrastSide& b) {
  GF_CHECK(!a.runs.empty() && !b.runs.empty(), "contrast: each side needs a run");
  struct Column {
    std::vector<double> fitness, cot;
    int kept = 0, judged = 0;
  };
  auto columnOf = [](const ContrastSide& side) {
    Column c;
    for (const BestRun& run : side.runs) {
      c.fitness.push_back(run.fitness);
      if (const auto cot = run.metric("cot_positive"); cot && std::isfinite(*cot))
        c.cot.push_back(*cot);
      std::optional<double> rule = run.metric("td_trot");
      if (!rule) rule = run.metric("td_pattern");
      if (rule) {
        ++c.judged;
        if (*rule == 1.0) ++c.kept;
      }
    }
    return c;
  };
  const Column ca = columnOf(a), cb = columnOf(b);
  std::ostringstream out;
  out << "| results | runs | median fitness | IQR | best | median CoT | keep their gait's rule |\n"
      << "|---|---|---|---|---|---|---|\n";
  for (const auto& [side, c] : {std::pair{&a, &ca}, {&b, &cb}}) {
    const Quartiles q = quartiles(c->fitness);
    double best = c->fitness.front();
    for (double f : c->fitness) best = std::max(best, f);
    out << "| " << side->label << " | " << c->fitness.size() << " | " << number(q.median)
        << " | " << number(q.q1) << "–" << number(q.q3) << " | " << number(best) << " | "
        << (c->cot.empty() ? "–" : number(median(c->cot))) << " | "
        << (c->judged == 0 ? "–" : fmt::format("{} of {}", c->kept, c->judged)) << " |\n";
  }
  out << "\nWilcoxon rank-sum p, fitness: "
      << number(wilcoxonRankSumPValue(ca.fitness, cb.fitness));
  if (!ca.cot.empty() && !cb.cot.empty())
    out << "; cost of transport: " << number(wilcoxonRankSumPValue(ca.cot, cb.cot));
  out << "\n";
  return out.str();
}

}  // namespace gaitforge
