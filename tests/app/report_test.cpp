// `gaitforge report` (report/results_page.h): the page of a comparison and of a single run,
// opened in headless Chromium (Debian's chromium, installed by scripts/setup.sh). The page runs
// its own checks when opened at #selftest (report/page/results_page.js) and writes them into
// the DOM Chromium dumps: no error and no blocked request, a replay that draws and moves, a
// scrubber that moves the plot cursor; the summary table is read from the DOM against
// summary.md. Damaged folders are refused with exit 2 and no page.
#include <sys/wait.h>

#include <cstdlib>
#include <regex>

#include "cli_harness.h"

namespace gaitforge {
namespace {

class ReportTest : public CliTest {};

// The default comparison (studies/compare/quadruped_trot.toml) at a tiny budget: one seed, 100
// evaluations a run, its relative paths made absolute for the copy.
std::string tinyComparison() {
  const fs::path studies = kSource / "studies";
  std::string text = readFile(studies / "compare" / "quadruped_trot.toml");
  text = replaceOnce(text, "seeds = [1, 2, 3, 4, 5]", "seeds = [1]");
  text = replaceOnce(text, "quick = 200", "quick = 100");  // the GA's one generation
  text = replaceOnce(text, "\"../bodies/thesis_quadruped.toml\"",
                     "\"" + (studies / "bodies" / "thesis_quadruped.toml").string() + "\"");
  text = replaceOnce(text, "\"../thesis/handover/ch6_standing.json\"",
                     "\"" + (studies / "thesis" / "handover" / "ch6_standing.json").string() + "\"");
  return text;
}

struct Opened {
  std::string dom, log;
  std::string selftest;  // the page's own checks, JSON
};

// The page opened in headless Chromium at #selftest, its DOM after the scripts ran.
Opened openInChromium(const fs::path& page, const fs::path& scratch) {
  const fs::path dom = scratch / "dom.html", log = scratch / "chromium.log";
  // No shell words from the folder: the paths are this test's own.
  const std::string command =
      "timeout 120 chromium --headless --no-sandbox --use-angle=swiftshader "
      "--enable-unsafe-swiftshader --enable-logging=stderr --v=0 --virtual-time-budget=5000 "
      "--user-data-dir='" + (scratch / "profile").string() + "' --dump-dom 'file://" +
      fs::absolute(page).string() + "#selftest' > '" + dom.string() + "' 2> '" + log.string() +
      "'";
  const int status = std::system(command.c_str());
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(log);
  Opened out{readFile(dom), readFile(log), ""};
  std::smatch m;
  if (std::regex_search(out.dom, m, std::regex("<pre id=\"gf-selftest\">([^<]*)</pre>")))
    out.selftest = m[1];
  return out;
}

std::string unescapeHtml(std::string s) {
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
      s.replace(at, from.size(), to);
  }
  return s;
}

// The rows of the first table of the page's summary section, each its cells' text.
std::vector<std::vector<std::string>> summaryRowsOf(const std::string& dom) {
  const std::size_t start = dom.find("<section id=\"gf-summary\">");
  const std::size_t end = dom.find("</table>", start);
  std::vector<std::vector<std::string>> rows;
  if (start == std::string::npos || end == std::string::npos) return rows;
  const std::string table = dom.substr(start, end - start);
  const std::regex row("<tr>(.*?)</tr>"), cell("<t[hd]>(.*?)</t[hd]>");
  for (auto r = std::sregex_iterator(table.begin(), table.end(), row); r != std::sregex_iterator(); ++r) {
    const std::string text = (*r)[1];
    std::vector<std::string> cells;
    for (auto c = std::sregex_iterator(text.begin(), text.end(), cell); c != std::sregex_iterator(); ++c)
      cells.push_back(unescapeHtml((*c)[1]));
    rows.push_back(cells);
  }
  return rows;
}

// summary.md's first table, as cells.
std::vector<std::vector<std::string>> summaryMdRows(const std::string& md) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(md);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("|", 0) != 0) {
      if (!rows.empty()) break;
      continue;
    }
    if (line.rfind("|---", 0) == 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    for (std::size_t i = 1; i < line.size(); ++i) {
      if (line[i] == '|') {
        const auto a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
        cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
        cell.clear();
      } else {
        cell += line[i];
      }
    }
    rows.push_back(cells);
  }
  return rows;
}

void expectThePageWorks(const Opened& opened) {
  ASSERT_FALSE(opened.selftest.empty()) << opened.dom.substr(0, 2000) << opened.log;
  const json checks = json::parse(opened.selftest);
  EXPECT_TRUE(checks["errors"].empty()) << opened.selftest;  // no error, no request blocked
  EXPECT_EQ(opened.log.find("Uncaught"), std::string::npos) << opened.log;
  EXPECT_EQ(opened.log.find("Refused to"), std::string::npos) << opened.log;
  EXPECT_GT(checks["frames"].get<int>(), 10);
  EXPECT_GT(checks["drawn"].get<int>(), 2000) << opened.selftest;    // the body, not background
  EXPECT_GT(checks["changed"].get<int>(), 500) << opened.selftest;   // it moved between times
  EXPECT_NE(checks["cursorFirst"], checks["cursorLater"]) << opened.selftest;
}

TEST_F(ReportTest, TheComparisonsPageOpensOfflineWithItsTableAndAMovingReplay) {
  const fs::path study = dir_ / "compare.toml";
  writeFile(study, tinyComparison());
  const fs::path results = dir_ / "compared";
  const Output compared =
      run({"compare", study.string(), "--out", results.string(), "--budget", "quick"});
  ASSERT_EQ(compared.status, 0) << compared.err;
  // As the README's command writes it: with the stored flagship trot as the reference.
  const Output written =
      run({"report", results.string(), "--reference",
           (kSource / "tests" / "data" / "reference" / "flagship_trot").string()});
  ASSERT_EQ(written.status, 0) << written.err;
  const fs::path page = results / "report.html";
  EXPECT_NE(written.out.find(fs::absolute(page).string()), std::string::npos) << written.out;
  EXPECT_LT(fs::file_size(page), 5000000u);  // 5 MB

  const Opened opened = openInChromium(page, dir_);
  expectThePageWorks(opened);
  // The trot phase's best, then the reference, in the replay's list.
  const json checks = json::parse(opened.selftest);
  ASSERT_EQ(checks["replayable"].size(), 2u) << opened.selftest;
  EXPECT_NE(checks["replayable"][1].get<std::string>().find("ch6_quadruped_trot_closed_loop_20s_1_6hz seed 3"),
            std::string::npos) << opened.selftest;
  // The summary table: one row per optimizer, the cells of summary.md.
  const auto rows = summaryRowsOf(opened.dom);
  const auto md = summaryMdRows(readFile(results / "summary.md"));
  ASSERT_EQ(rows.size(), 5u);  // the header and the four optimizers
  EXPECT_EQ(rows, md);
}

TEST_F(ReportTest, ASingleRunsPageOfAForelimbWalkOpensAndDamagedFoldersAreRefused) {
  const fs::path results = dir_ / "walk";
  const fs::path study = kSource / "studies" / "thesis" / "ch5_forelimbs_walk_case1.toml";
  const Output walked = run({"run", study.string(), "--out", results.string(), "--budget",
                             "quick", "--seed", "1"});
  ASSERT_EQ(walked.status, 0) << walked.err;
  const fs::path page = dir_ / "walk.html";
  ASSERT_EQ(run({"report", results.string(), "--out", page.string()}).status, 0);
  expectThePageWorks(openInChromium(page, dir_));

  // An older version's series without the joint angles: a page whose panel says so.
  fs::path run_folder;
  for (const auto& entry : fs::recursive_directory_iterator(results))
    if (entry.path().filename() == "best.json") run_folder = entry.path().parent_path();
  ASSERT_FALSE(run_folder.empty());
  const fs::path series = run_folder / "timeseries.csv";
  const std::string original = readFile(series);
  {
    std::istringstream in(original);
    std::ostringstream out;
    std::string line;
    std::vector<bool> keep;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream cs(line);
      std::string c;
      while (std::getline(cs, c, ',')) cells.push_back(c);
      if (keep.empty())
        for (const auto& name : cells) keep.push_back(name.find("_angle_rad") == std::string::npos);
      std::string joined;
      for (std::size_t i = 0; i < cells.size(); ++i)
        if (keep[i]) joined += (joined.empty() ? "" : ",") + cells[i];
      out << joined << "\n";
    }
    writeFile(series, out.str());
  }
  const fs::path older = dir_ / "older.html";
  ASSERT_EQ(run({"report", results.string(), "--out", older.string()}).status, 0);
  EXPECT_NE(openInChromium(older, dir_).dom.find("_angle_rad is missing from its timeseries.csv"),
            std::string::npos);

  // A missing series and a cut best.json: named in one line, exit 2, no page.
  fs::remove(series);
  const fs::path none = dir_ / "none.html";
  const Output missing = run({"report", results.string(), "--out", none.string()});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find(series.string()), std::string::npos) << missing.err;
  EXPECT_FALSE(fs::exists(none));
  writeFile(series, original);
  const std::string best = readFile(run_folder / "best.json");
  writeFile(run_folder / "best.json", best.substr(0, best.size() / 2));
  const Output cut = run({"report", results.string(), "--out", none.string()});
  EXPECT_EQ(cut.status, 2);
  EXPECT_NE(cut.err.find((run_folder / "best.json").string()), std::string::npos) << cut.err;
  EXPECT_FALSE(fs::exists(none));
}

}  // namespace
}  // namespace gaitforge
