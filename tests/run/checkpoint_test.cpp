// Checkpoints (run/checkpoint.h): a run stopped or killed at any batch and then resumed ends
// exactly where a run that was never stopped ends, for every optimizer a study can name.
#include "gaitforge/run/checkpoint.h"

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "../opt/same_run.h"
#include "gaitforge/core/error.h"
#include "gaitforge/opt/analytic.h"
#include "gaitforge/opt/nsga2.h"
#include "gaitforge/opt/tracked_problem.h"
#include "gaitforge/run/registry.h"
#include "optimizer_specs.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

// Raises *stop once `after` evaluations have come back, as Ctrl-C would mid-run; counts the
// evaluations it passes on.
class StopAfter : public Problem {
 public:
  StopAfter(Problem& inner, long after, std::atomic<bool>& stop)
      : inner_(inner), after_(after), stop_(stop) {}
  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  double failureFitness() const override { return inner_.failureFitness(); }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out = inner_.evaluate(batch);
    evaluated_ += static_cast<long>(batch.size());
    if (after_ >= 0 && evaluated_ >= after_) stop_ = true;
    return out;
  }
  long evaluated() const { return evaluated_; }

 private:
  Problem& inner_;
  long after_;
  std::atomic<bool>& stop_;
  long evaluated_ = 0;
};

using test_support::specFor;

const CheckpointIdentity kIdentity = {{"study", "0123456789abcdef"}, {"seed", "7"}};

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitforge-checkpoint-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }

  struct Outcome {
    OptimizationResult result;
    std::vector<std::pair<long, double>> improvements;
    std::vector<FrontPoint> front;  // of every evaluation (TrackedProblem)
    long evaluated = 0;  // evaluations that reached the problem (not replayed)
    long replayed = 0;
  };

  // One run of `spec` on `problem` through a checkpoint at `path`; Ctrl-C after `stop_after`
  // evaluations (-1: never).
  Outcome runOn(Problem& problem, const study::OptimizerSpec& spec, const fs::path& path,
                bool resume, long stop_after, long budget, std::uint64_t seed) {
    std::atomic<bool> stop{false};
    StopAfter stopping(problem, stop_after, stop);
    CheckpointedProblem checkpoint(stopping, path.string(), kIdentity, resume, &stop);
    TrackedProblem tracked(checkpoint);
    RunOptions options;
    options.budget = budget;
    options.seed = seed;
    options.stop = &stop;
    Outcome out;
    out.result = makeOptimizer(spec)->run(tracked, options);
    out.improvements = tracked.improvements();
    out.front = tracked.front();
    out.evaluated = stopping.evaluated();
    out.replayed = checkpoint.replayedEvaluations();
    return out;
  }

  // The same on rosenbrock, 300 evaluations, seed 7.
  Outcome runOnce(const study::OptimizerSpec& spec, const fs::path& path, bool resume,
                  long stop_after, double upper = 6.0) {
    AnalyticProblem analytic("rosenbrock", 4, -3.0, upper);
    return runOn(analytic, spec, path, resume, stop_after, 300, 7);
  }

  fs::path dir_;
};

TEST_F(CheckpointTest, EveryOptimizerStoppedThenResumedEndsAsIfNeverStopped) {
  for (const auto& info : catalog().optimizers) {
    SCOPED_TRACE(info.name);
    const study::OptimizerSpec spec = specFor(info);
    const Outcome reference = runOnce(spec, dir_ / (info.name + "-ref"), false, -1);
    ASSERT_FALSE(reference.result.stopped);
    for (const long at : {1L, 45L, 170L}) {
      SCOPED_TRACE("stopped after " + std::to_string(at) + " evaluations");
      const fs::path path = dir_ / (info.name + "-" + std::to_string(at));
      const Outcome first = runOnce(spec, path, false, at);
      ASSERT_TRUE(first.result.stopped);
      const Outcome resumed = runOnce(spec, path, true, -1);
      EXPECT_FALSE(resumed.result.stopped);
      test_support::expectSameRun(reference.result, resumed.result);
      EXPECT_EQ(reference.improvements, resumed.improvements);
      // The batch during which the stop came is not kept, so it is evaluated again; nothing
      // before it is.
      if (at > 1) EXPECT_GT(resumed.replayed, 0);
      EXPECT_LE(resumed.replayed, first.evaluated);
      EXPECT_EQ(resumed.replayed + resumed.evaluated, reference.result.evaluations);
    }
  }
}

TEST_F(CheckpointTest, AJournalTornAtAnyByteResumesToTheSameRun) {
  const study::OptimizerSpec spec = specFor(catalog().optimizers.front());
  const Outcome reference = runOnce(spec, dir_ / "ref", false, -1);
  std::ifstream in(dir_ / "ref", std::ios::binary);
  std::ostringstream whole;
  whole << in.rdbuf();
  const std::string journal = whole.str();
  // A kill mid-append leaves a prefix of the file: cut it at a spread of byte offsets.
  for (int k = 1; k <= 12; ++k) {
    const std::size_t cut = journal.size() * k / 13;
    const fs::path path = dir_ / ("torn-" + std::to_string(k));
    std::ofstream(path, std::ios::binary) << journal.substr(0, cut);
    const Outcome resumed = runOnce(spec, path, true, -1);
    SCOPED_TRACE("cut at byte " + std::to_string(cut));
    test_support::expectSameRun(reference.result, resumed.result);
    EXPECT_EQ(resumed.replayed + resumed.evaluated, reference.result.evaluations);
  }
}

TEST_F(CheckpointTest, AJournalOfAnotherRunIsRefused) {
  const study::OptimizerSpec spec = specFor(catalog().optimizers.front());
  runOnce(spec, dir_ / "j", false, 50);
  AnalyticProblem analytic("rosenbrock", 4, -3.0, 6.0);
  const CheckpointIdentity other = {{"study", "0123456789abcdef"}, {"seed", "8"}};
  try {
    CheckpointedProblem checkpoint(analytic, (dir_ / "j").string(), other, true, nullptr);
    FAIL() << "a checkpoint of seed 7 was accepted for seed 8";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("seed 7, this run's is 8"), std::string::npos)
        << e.what();
  }
}

TEST_F(CheckpointTest, AnOptimizerThatAsksOtherPointsThanTheJournalEndsTheRun) {
  // Same identity, other gene ranges: the optimizer's first request differs from the
  // journal's. No optimizer may score that as a failed individual and go on.
  for (const auto& info : catalog().optimizers) {
    SCOPED_TRACE(info.name);
    const fs::path path = dir_ / info.name;
    runOnce(specFor(info), path, false, 60);
    EXPECT_THROW(runOnce(specFor(info), path, true, -1, /*upper=*/5.0), ProblemBroken);
  }
}

// Two objectives of four genes (a ZDT1-like trade-off, both maximized), for the journal's
// objectives; points with a < 0.2 violate a constraint by 0.2 - a.
class TradeOff : public Problem {
 public:
  const std::vector<Gene>& genes() const override { return genes_; }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out;
    for (const auto& x : batch) {
      const double g = 1 + x[1] * x[1] + x[2] * x[2] + x[3] * x[3];
      Evaluation e(-g, false);
      e.objectives = {x[0], g * (1 - std::sqrt(std::abs(x[0]) / g))};
      e.objectives[1] = -e.objectives[1];
      e.constraint_violation = std::max(0.0, 0.2 - x[0]);
      out.push_back(e);
    }
    return out;
  }
  double failureFitness() const override { return -1e9; }

 private:
  std::vector<Gene> genes_ = {{"a", 0, 1}, {"b", -1, 1}, {"c", -1, 1}, {"d", -1, 1}};
};

// NSGA-II stopped and resumed on a problem with objectives and a constraint: the journal gives
// both back bit for bit, so the resumed run ends on the same population front and the same
// archive.
TEST_F(CheckpointTest, ObjectivesComeBackFromTheJournal) {
  study::OptimizerSpec spec;
  spec.name = spec.algorithm = "nsga2";
  spec.settings = nsga2SettingsTable().schema().defaults();
  spec.settings.numbers["population"] = 20;
  auto once = [&](const fs::path& path, bool resume, long stop_after) {
    TradeOff problem;
    return runOn(problem, spec, path, resume, stop_after, 200, 5);
  };
  const Outcome reference = once(dir_ / "ref", false, -1);
  ASSERT_GT(reference.result.front.size(), 3u);
  const Outcome stopped = once(dir_ / "cut", false, 90);
  ASSERT_TRUE(stopped.result.stopped);
  const Outcome resumed = once(dir_ / "cut", true, -1);
  ASSERT_EQ(resumed.result.front.size(), reference.result.front.size());
  for (std::size_t i = 0; i < reference.result.front.size(); ++i)
    EXPECT_EQ(resumed.result.front[i].objectives, reference.result.front[i].objectives);
  ASSERT_EQ(resumed.front.size(), reference.front.size());
  for (std::size_t i = 0; i < reference.front.size(); ++i) {
    EXPECT_EQ(resumed.front[i].objectives, reference.front[i].objectives);
    EXPECT_EQ(resumed.front[i].evaluation, reference.front[i].evaluation);
  }
  const JournalContents journal = readJournal((dir_ / "ref").string());
  EXPECT_EQ(journal.evaluations(), 200);
  EXPECT_EQ(journal.outcomes[0][0].objectives.size(), 2u);
  std::size_t infeasible = 0;
  for (const auto& batch : journal.outcomes)
    for (const Evaluation& e : batch) infeasible += e.feasible() ? 0 : 1;
  EXPECT_GT(infeasible, 0u);  // the violations were journaled, not read back as 0
  for (const FrontPoint& p : reference.front) EXPECT_GE(p.objectives[0], 0.2);
}

TEST_F(CheckpointTest, WithoutResumeAJournalIsReplaced) {
  const study::OptimizerSpec spec = specFor(catalog().optimizers.front());
  runOnce(spec, dir_ / "j", false, 50);
  const Outcome fresh = runOnce(spec, dir_ / "j", false, -1);
  EXPECT_EQ(fresh.replayed, 0);
  EXPECT_EQ(readJournal((dir_ / "j").string()).evaluations(), fresh.result.evaluations);
}

std::string fileText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Sets an environment variable for one scope.
class ScopedEnvironment {
 public:
  ScopedEnvironment(const char* name, const char* value) : name_(name) {
    ::setenv(name, value, 1);
  }
  ~ScopedEnvironment() { ::unsetenv(name_); }

 private:
  const char* name_;
};

// Issue 38: the journal held every gene of every evaluation in hexadecimal, about 20 bytes
// per gene: an analytic run of 1000 genes wrote 3 GB in 15 s. Its size per evaluation no
// longer depends on the gene count.
TEST_F(CheckpointTest, AJournalsSizeDoesNotGrowWithTheGeneCount) {
  const study::OptimizerSpec spec = specFor(catalog().optimizers.front());  // ga
  ASSERT_EQ(spec.algorithm, "ga");
  auto bytesPerEvaluation = [&](int genes) {
    AnalyticProblem sphere("sphere", genes, -4.0, 6.0);
    const fs::path path = dir_ / ("sphere-" + std::to_string(genes));
    const Outcome done = runOn(sphere, spec, path, false, -1, 1000, 3);
    EXPECT_EQ(readJournal(path.string()).evaluations(), done.evaluated);
    EXPECT_GT(done.evaluated, 900);
    return static_cast<double>(fs::file_size(path)) / static_cast<double>(done.evaluated);
  };
  const double few = bytesPerEvaluation(4);
  const double many = bytesPerEvaluation(1000);
  EXPECT_LT(many, 64.0) << "a 1000-gene journal holds the genes";
  EXPECT_NEAR(many, few, 4.0);
}

// A run whose journal would pass GAITFORGE_JOURNAL_LIMIT ends with the journal whole and
// within the limit; resumed under a higher limit it ends as if it had never been stopped.
TEST_F(CheckpointTest, ABatchPastTheJournalsLimitEndsTheRunAndAResumeFinishesIt) {
  const study::OptimizerSpec spec = specFor(catalog().optimizers.front());
  const Outcome reference = runOnce(spec, dir_ / "ref", false, -1);
  const fs::path path = dir_ / "limited";
  {
    const ScopedEnvironment limit("GAITFORGE_JOURNAL_LIMIT", "3000");
    try {
      runOnce(spec, path, false, -1);
      FAIL() << "a journal of " << fs::file_size(path) << " bytes passed a limit of 3000";
    } catch (const ProblemBroken& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path.string()), std::string::npos) << message;
      EXPECT_NE(message.find("limit of 2.93 KiB"), std::string::npos) << message;
      EXPECT_NE(message.find("GAITFORGE_JOURNAL_LIMIT"), std::string::npos) << message;
    }
  }
  EXPECT_LE(fs::file_size(path), 3000u);
  const long journaled = readJournal(path.string()).evaluations();
  EXPECT_GT(journaled, 0);
  const Outcome resumed = runOnce(spec, path, true, -1);
  test_support::expectSameRun(reference.result, resumed.result);
  EXPECT_EQ(resumed.replayed, journaled);
}

TEST_F(CheckpointTest, ALimitThatIsNotOneIsRefusedNamingTheVariable) {
  for (const char* bad : {"lots", "-5", "0", "1.5GiB", "3 GiB", "2GB", "99999999999999999999"}) {
    const ScopedEnvironment limit(kJournalLimitVariable, bad);
    try {
      journalLimit();
      FAIL() << bad << " was taken for a limit";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("GAITFORGE_JOURNAL_LIMIT=") + bad),
                std::string::npos)
          << e.what();
    }
  }
  const ScopedEnvironment limit(kJournalLimitVariable, "4GiB");
  EXPECT_EQ(journalLimit(), std::uint64_t(4) << 30);
}

// Records every batch that reaches `inner`, and its outcomes.
class RecordingProblem : public Problem {
 public:
  explicit RecordingProblem(Problem& inner) : inner_(inner) {}
  const std::vector<Gene>& genes() const override { return inner_.genes(); }
  double failureFitness() const override { return inner_.failureFitness(); }
  std::vector<Evaluation> evaluate(const std::vector<std::vector<double>>& batch) override {
    std::vector<Evaluation> out = inner_.evaluate(batch);
    batches.push_back(batch);
    outcomes.push_back(out);
    return out;
  }
  std::vector<std::vector<std::vector<double>>> batches;
  std::vector<std::vector<Evaluation>> outcomes;

 private:
  Problem& inner_;
};

std::string hexDouble(double x) {
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::hex).ptr;
  return std::string(buffer, end);
}

// The first `count` batches of `run` as a journal of 5f9e2a7 and before ("gaitforge
// checkpoint 1": every gene in hexadecimal), for single-objective outcomes.
std::string journalOfGenes(const RecordingProblem& run, std::size_t count) {
  std::string text = "gaitforge checkpoint 1\n";
  for (const auto& [key, value] : kIdentity) text += key + " " + value + "\n";
  text += "---\n";
  for (std::size_t b = 0; b < count; ++b) {
    std::string body = "batch " + std::to_string(run.batches[b].size()) + "\n";
    for (std::size_t i = 0; i < run.batches[b].size(); ++i) {
      const Evaluation& e = run.outcomes[b][i];
      EXPECT_TRUE(e.objectives.empty() && e.constraint_violation == 0.0);
      body += std::string(e.failed ? "1" : "0") + " " + hexDouble(e.fitness);
      for (double g : run.batches[b][i]) body += " " + hexDouble(g);
      body += "\n";
    }
    text += body + "sum " + fingerprint(body) + "\n";
  }
  return text;
}

// Journals written by an older build hold the genes; a resume reads them, ends the run as if
// it had never been stopped, and continues the journal in fingerprints.
TEST_F(CheckpointTest, AJournalOfGenesFromAnOlderBuildStillResumes) {
  for (const char* name : {"ga", "nlopt:LN_SBPLX"}) {
    SCOPED_TRACE(name);
    const study::OptimizerInfo* info = nullptr;
    for (const auto& o : catalog().optimizers)
      if (o.name == name) info = &o;
    ASSERT_NE(info, nullptr);
    const study::OptimizerSpec spec = specFor(*info);
    AnalyticProblem analytic("rosenbrock", 4, -3.0, 6.0);
    RecordingProblem recorded(analytic);
    const Outcome reference = runOn(recorded, spec, dir_ / (std::string(name) + "-ref"), false,
                                    -1, 300, 7);
    const std::size_t kept = recorded.batches.size() / 2;
    long kept_evaluations = 0;
    for (std::size_t b = 0; b < kept; ++b)
      kept_evaluations += static_cast<long>(recorded.batches[b].size());
    const fs::path path = dir_ / (std::string(name) + "-old");
    std::ofstream(path, std::ios::binary) << journalOfGenes(recorded, kept);
    ASSERT_GT(kept_evaluations, 0) << "the older journal must hold batches to replay";
    ASSERT_EQ(readJournal(path.string()).evaluations(), kept_evaluations);

    const Outcome resumed = runOnce(spec, path, true, -1);
    test_support::expectSameRun(reference.result, resumed.result);
    EXPECT_EQ(resumed.replayed, kept_evaluations);
    const std::string after = fileText(path);
    EXPECT_EQ(after.substr(0, after.find('\n')), "gaitforge checkpoint 2");
    EXPECT_EQ(readJournal(path.string()).evaluations(), reference.result.evaluations);
  }
}

// A journal that is a symbolic link (a results folder from elsewhere) is refused on resume:
// the file it points to is neither replayed nor appended to.
TEST_F(CheckpointTest, AJournalThatIsASymbolicLinkIsRefused) {
  const study::OptimizerSpec spec = specFor(catalog().optimizers.front());
  const fs::path elsewhere = dir_ / "elsewhere";
  runOnce(spec, elsewhere, false, 50);
  const std::string before = fileText(elsewhere);
  ASSERT_FALSE(before.empty()) << "the file the link points to must hold something to keep";
  const fs::path link = dir_ / "linked";
  fs::create_symlink(elsewhere, link);
  try {
    runOnce(spec, link, true, -1);
    FAIL() << "a journal reached through a symbolic link was resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(link.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("symbolic link"), std::string::npos) << e.what();
  }
  EXPECT_EQ(fileText(elsewhere), before);
}

}  // namespace
}  // namespace gaitforge
