// Study files and runs as a hostile user would make them (issue 38): a journal that grows with
// the gene count, optimizers that would share a run folder, optimizers refused only once the
// results folder exists, names whose control characters reach the terminal. Each test failed
// on the code at 5f9e2a7.
#include "cli_harness.h"

namespace {

using std::chrono::seconds;

const fs::path kThousandGenes = kSource / "studies" / "stress" / "analytic_1000_genes.toml";

// An analytic study of one phase of `dimension` genes, budget 200, and `optimizers` (each an
// [[optimizer]] table's text, without its header).
std::string analyticStudy(int dimension, const std::vector<std::string>& optimizers) {
  std::string text =
      "[study]\nname = \"hostile\"\nseeds = [1]\n\n[budget]\nquick = 200\nfull = 200\n\n"
      "[[phase]]\nname = \"bowl\"\nmodel = \"analytic\"\ncost = \"sphere\"\ndimension = " +
      std::to_string(dimension) + "\nmin = -4.0\nmax = 6.0\n";
  for (const auto& optimizer : optimizers) text += "\n[[optimizer]]\n" + optimizer + "\n";
  return text;
}

// The line of the `n`-th (from 1) occurrence of `needle` in `text`.
int lineOfNth(const std::string& text, const std::string& needle, int n) {
  std::size_t at = std::string::npos;
  for (int i = 0; i < n; ++i) {
    at = text.find(needle, at == std::string::npos ? 0 : at + 1);
    if (at == std::string::npos) return 0;
  }
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

class UntrustedStudyTest : public CliTest {
 protected:
  fs::path journal() const { return out() / "sphere" / "ga" / "seed-1" / "checkpoint.journal"; }
  std::vector<std::string> thousandGenes(const std::string& limit) const {
    return {"env",  "GAITFORGE_JOURNAL_LIMIT=" + limit, GAITFORGE_BIN, "run",
            kThousandGenes.string(), "--out", out().string(), "--budget", "quick"};
  }
};

// --- a bounded journal ---------------------------------------------------------------------------

// The journal held every gene: about 21 kB per evaluation at 1000 genes, 3 GB for the study's
// full budget. Stopped after a few generations, the run's journal now holds tens of bytes per
// evaluation, and its full budget stays far below the default limit of 1 GiB.
TEST_F(UntrustedStudyTest, AThousandGeneRunsJournalStaysSmall) {
  // 20000 evaluations, so that the run is still going when the interrupt comes.
  const fs::path study =
      writeStudy(replaceOnce(readFile(kThousandGenes), "quick = 2000", "quick = 20000"));
  startCommand({GAITFORGE_BIN, "run", study.string(), "--out", out().string(), "--budget",
                "quick"});
  ASSERT_TRUE(waitForStderr("gen   5", seconds(120))) << readFile(errPath());
  ASSERT_EQ(::kill(child_, SIGINT), 0);
  const std::optional<int> status = waitForExit(seconds(60));
  ASSERT_TRUE(status.has_value());
  ASSERT_EQ(*status, 130) << readFile(errPath());
  const std::string text = readFile(journal());
  // One line per evaluation, starting with its outcome: 0, or 1 for a failed one.
  const int evaluations = count(text, "\n0 ") + count(text, "\n1 ");
  ASSERT_GE(evaluations, 500) << text.substr(0, 300);
  const double per_evaluation = static_cast<double>(text.size()) / evaluations;
  EXPECT_LT(per_evaluation, 64.0) << text.size() << " bytes for " << evaluations;
  EXPECT_LT(per_evaluation * 150000, 1 << 30) << "the full budget's journal passes 1 GiB";

  // Resumed, the run finishes and removes its journal.
  const Output resumed =
      run({"run", study.string(), "--out", out().string(), "--budget", "quick", "--resume"});
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("resuming: "), std::string::npos) << resumed.err;
  EXPECT_FALSE(fs::exists(journal()));
}

// Past GAITFORGE_JOURNAL_LIMIT the run stops (exit 1) saying so, its journal within the limit
// and kept; resumed under a higher limit it finishes.
TEST_F(UntrustedStudyTest, ARunWhoseJournalWouldPassItsLimitStopsAndResumesUnderAHigherOne) {
  const Output stopped = runCommand(thousandGenes("20KiB"));
  EXPECT_EQ(stopped.status, 1) << stopped.err;
  EXPECT_NE(stopped.err.find("limit of 20 KiB"), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find("GAITFORGE_JOURNAL_LIMIT"), std::string::npos) << stopped.err;
  EXPECT_NE(stopped.err.find(journal().string()), std::string::npos) << stopped.err;
  ASSERT_TRUE(fs::exists(journal()));
  EXPECT_LE(fs::file_size(journal()), 20u * 1024);
  EXPECT_FALSE(fs::exists(journal().parent_path() / "best.json"));

  std::vector<std::string> resume = thousandGenes("1MiB");
  resume.push_back("--resume");
  const Output resumed = runCommand(resume);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_TRUE(fs::exists(journal().parent_path() / "best.json"));

  // A limit that is not one is refused before the results folder exists.
  fs::remove_all(out());
  const Output refused = runCommand(thousandGenes("much"));
  EXPECT_EQ(refused.status, 2) << refused.err;
  EXPECT_NE(refused.err.find("GAITFORGE_JOURNAL_LIMIT=much"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(out()));
}

// --- one folder per optimizer entry ----------------------------------------------------------------

// nlopt:LN_SBPLX and a label nlopt_LN_SBPLX both wrote nlopt_LN_SBPLX/seed-1; so did ga and a
// label GA on a file system that ignores case.
TEST_F(UntrustedStudyTest, OptimizersThatWouldShareARunFolderAreRefusedAtTheSecond) {
  const std::string colon = analyticStudy(
      2, {"name = \"nlopt:LN_SBPLX\"", "name = \"nlopt:LN_COBYLA\"\nlabel = \"nlopt_LN_SBPLX\""});
  expectRefused(colon, lineOf(colon, "label = "),
                {"optimizer[1].label", "'nlopt_LN_SBPLX'", "'nlopt:LN_SBPLX'",
                 "(line " + std::to_string(lineOf(colon, "[[optimizer]]")) + ")",
                 "nlopt_LN_SBPLX/"});
  const std::string cased =
      analyticStudy(2, {"name = \"ga\"\npopulation = 10", "name = \"cmaes\"\nlabel = \"GA\""});
  expectRefused(cased, lineOf(cased, "label = "),
                {"optimizer[1].label", "'GA'", "'ga'", "differ only in case"});
}

// --- refusals at the line ------------------------------------------------------------------------

// simbody-cmaes and NEWUOA on a 1-gene phase failed (exit 1, no line) after the results folder
// existed; NEWUOA inside MLSL ran on with every local search failing.
TEST_F(UntrustedStudyTest, OptimizersThatCannotRunOneGeneAreRefusedAtTheirLine) {
  for (const char* name :
       {"simbody-cmaes", "nlopt:LN_NEWUOA_BOUND", "nlopt:GN_MLSL_LDS+LN_NEWUOA_BOUND"}) {
    SCOPED_TRACE(name);
    const std::string text =
        analyticStudy(1, {"name = \"ga\"\npopulation = 10", std::string("name = \"") + name + "\""});
    expectRefused(text, lineOfNth(text, "[[optimizer]]", 2),
                  {std::string("optimizer '") + name + "'", "at least 2 genes",
                   "the phase has 1"});
  }
}

// simbody-cmaes on 100 genes drew each point hundreds of thousands of times before it lay in
// the box, deaf to Ctrl-C and SIGTERM (1000 genes: still going after 30 minutes); refused at
// its line, naming the largest initial_step that would do. (On the code before, killed after
// 60 s.)
TEST_F(UntrustedStudyTest, SimbodyCmaesWhoseSamplingWouldNotEndIsRefusedAtItsLine) {
  const std::string text = analyticStudy(100, {"name = \"simbody-cmaes\""});
  const fs::path study = writeStudy(text);
  const Output result = runCommand({"timeout", "-s", "KILL", "60", GAITFORGE_BIN, "run",
                                    study.string(), "--out", out().string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find(study.string() + ":" +
                            std::to_string(lineOf(text, "[[optimizer]]")) + ":"),
            std::string::npos)
      << result.err;
  EXPECT_NE(result.err.find("lower initial_step to at most 0.22"), std::string::npos)
      << result.err;
  EXPECT_FALSE(fs::exists(out()));
  // With a smaller step the same genes run, in a second.
  const std::string lowered = replaceOnce(text, "name = \"simbody-cmaes\"",
                                          "name = \"simbody-cmaes\"\ninitial_step = 0.1");
  const Output ran = runCommand({"timeout", "-s", "KILL", "60", GAITFORGE_BIN, "run",
                                 writeStudy(lowered).string(), "--out", out().string()});
  EXPECT_EQ(ran.status, 0) << ran.err;
}

// Every optimizer of the catalog either runs a 1-gene phase or is refused at its
// [[optimizer]] line (exit 2, nothing written): none fails once it has started.
TEST_F(UntrustedStudyTest, EveryOptimizerRunsAOneGenePhaseOrRefusesItAtItsLine) {
  const Output catalog = run({"catalog"});
  ASSERT_EQ(catalog.status, 0) << catalog.err;
  std::vector<std::string> names;
  const std::regex entry("`((ga|cmaes|simbody-cmaes|nsga2|nlopt:[A-Z0-9_+]+))`");
  for (std::sregex_iterator it(catalog.out.begin(), catalog.out.end(), entry), end; it != end;
       ++it)
    if (std::find(names.begin(), names.end(), (*it)[1].str()) == names.end())
      names.push_back((*it)[1].str());
  ASSERT_GE(names.size(), 20u) << catalog.out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string& name = names[i];
    SCOPED_TRACE(name);
    std::string table = "name = \"" + name + "\"";
    if (name == "ga" || name == "nsga2") table += "\npopulation = 10";
    const std::string text = analyticStudy(1, {table});
    const fs::path study = writeStudy(text);
    const fs::path folder = dir_ / ("out-" + std::to_string(i));
    const Output result = run({"run", study.string(), "--out", folder.string()});
    if (result.status == 2) {
      const std::string at = ":" + std::to_string(lineOf(text, "[[optimizer]]")) + ":";
      EXPECT_NE(result.err.find(study.string() + at), std::string::npos) << result.err;
      EXPECT_FALSE(fs::exists(folder));
    } else {
      EXPECT_EQ(result.status, 0) << result.err;
    }
  }
}

// A key or name holding a newline split the message over lines, and an escape sequence in a
// name reached the terminal; both are shown escaped, in a message of one line.
TEST_F(UntrustedStudyTest, ControlCharactersInKeysAndNamesAreShownEscaped) {
  const std::string base = analyticStudy(2, {"name = \"ga\"\npopulation = 10"});
  const std::string key = replaceOnce(base, "seeds = [1]", "seeds = [1]\n\"evil\\nkey\" = 1");
  const fs::path study = writeStudy(key);
  Output result = run({"run", study.string(), "--out", out().string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("unknown key study.\"evil\\nkey\""), std::string::npos) << result.err;
  EXPECT_EQ(count(result.err, "\n"), 1) << result.err;

  const std::string name =
      replaceOnce(base, "name = \"ga\"", "name = \"ga\\u001b]0;owned\\u0007\\u009b2J\"");
  writeStudy(name);
  result = run({"run", study.string(), "--out", out().string()});
  EXPECT_EQ(result.status, 2) << result.err;
  EXPECT_NE(result.err.find("unknown optimizer 'ga\\x1b]0;owned\\x07\\u009b2J'"),
            std::string::npos)
      << result.err;
  EXPECT_EQ(result.err.find('\x1b'), std::string::npos) << "a raw ESC reached the terminal";
  EXPECT_EQ(count(result.err, "\n"), 1) << result.err;

  const std::string label = replaceOnce(base, "population = 10",
                                        "population = 10\nlabel = \"two\\nlines\"");
  expectRefused(label, lineOf(label, "label = "), {"label 'two\\nlines' may use only"});
}

}  // namespace
