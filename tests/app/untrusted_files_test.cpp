// Results folders nobody here wrote (issue 38): export and plot read every number strictly,
// want time to increase, read a series of any length in bounded memory, and stop on SIGTERM;
// evaluate takes a gene value of any length without crashing. Each test failed on the code
// before the change it checks.
#include <charconv>

#include "cli_harness.h"

namespace {

using std::chrono::steady_clock;

class UntrustedFilesTest : public CliTest {
 protected:
  // A run folder as `gaitforge run` writes one, with `series` as its timeseries.csv and
  // `fitness` as best.json's (on line 6, from column 14).
  fs::path runFolder(const std::string& series, const std::string& fitness = "0.9") {
    const fs::path run = out() / "walking" / "ga" / "seed-1";
    fs::create_directories(run);
    writeFile(run / "best.json",
              "{\n  \"study\": \"s\",\n  \"phase\": \"walking\",\n  \"optimizer\": \"ga\",\n"
              "  \"seed\": 1,\n  \"fitness\": " + fitness + "\n}\n");
    writeFile(run / "history.csv",
              "generation,evaluations,failed,best,mean,median,worst,best_so_far,wall_s\n"
              "0,10,0,0.5,0.3,0.3,0,0.5,0.1\n1,20,0,0.9,0.5,0.5,0,0.9,0.2\n");
    writeFile(run / "study.toml", "[study]\nname = \"s\"\n");
    writeFile(run / "timeseries.csv", series);
    return run;
  }

  // Export (both formats) and plot must refuse the folder with exit 2 and `where` (a
  // file:line:column) in the message, and write nothing.
  void expectRefusedByExportAndPlot(const fs::path& folder, const std::string& where,
                                    const std::string& what) {
    for (const std::vector<std::string>& command :
         {std::vector<std::string>{"export", out().string(), "--format", "csv"},
          std::vector<std::string>{"export", out().string(), "--format", "sto"},
          std::vector<std::string>{"plot", out().string()}}) {
      const Output result = run(command);
      EXPECT_EQ(result.status, 2) << command[0] << ": " << result.err;
      EXPECT_NE(result.err.find(where), std::string::npos)
          << command[0] << ": expected " << where << " in: " << result.err;
      EXPECT_NE(result.err.find(what), std::string::npos)
          << command[0] << ": expected '" << what << "' in: " << result.err;
    }
    EXPECT_FALSE(fs::exists(out() / "export"));
    EXPECT_FALSE(fs::exists(folder / "fitness.png")) << "plot drew before it checked";
  }

  static double secondsSince(steady_clock::time_point start) {
    return std::chrono::duration<double>(steady_clock::now() - start).count();
  }
};

// A timeseries.csv of about `bytes`: time_s in milliseconds and 39 angle channels, each cell
// the shortest text of its double (as long as the recorder's ten digits, or longer).
std::string largeSeries(std::size_t bytes) {
  std::string text = "time_s";
  for (int c = 1; c < 40; ++c) text += ",joint" + std::to_string(c) + "_angle_rad";
  text += '\n';
  text.reserve(bytes + 1024);
  char cell[32];
  for (long row = 0; text.size() < bytes; ++row) {
    text.append(cell, std::to_chars(cell, cell + sizeof cell, static_cast<double>(row) * 1e-3).ptr);
    for (int c = 1; c < 40; ++c) {
      text += ',';
      text.append(cell, std::to_chars(cell, cell + sizeof cell, std::sin(row * 1e-3 * c)).ptr);
    }
    text += '\n';
  }
  return text;
}

const char* kSeriesHead = "time_s,foot_x_m,knee_angle_rad\n0,1.5,2\n0.01,1.5,2\n";

TEST_F(UntrustedFilesTest, NanInfinityOverflowAndHexCellsAreRefusedAtTheirCell) {
  for (const char* cell : {"nan", "inf", "-inf", "1e999", "0x1p3"}) {
    // Line 4, column 6: the cell after "0.02,".
    const fs::path run = runFolder(std::string(kSeriesHead) + "0.02," + cell + ",2\n0.03,1,2\n");
    expectRefusedByExportAndPlot(run, (run / "timeseries.csv").string() + ":4:6:",
                                 std::string("column 'foot_x_m': '") + cell + "' is ");
  }
}

TEST_F(UntrustedFilesTest, TimeGoingBackwardsIsRefusedAtItsLine) {
  const fs::path run = runFolder(std::string(kSeriesHead) + "0.005,1.5,2\n0.03,1,2\n");
  expectRefusedByExportAndPlot(run, (run / "timeseries.csv").string() + ":4:1:",
                               "the time must increase");
}

TEST_F(UntrustedFilesTest, ABestJsonNumberBeyondADoubleIsRefusedAtItsLine) {
  const fs::path run = runFolder(std::string(kSeriesHead), "1e999");
  expectRefusedByExportAndPlot(run, (run / "best.json").string() + ":6:14:",
                               "beyond a double's range");
}

// The value went to a std::regex, which recursed once per character and overflowed the stack.
TEST_F(UntrustedFilesTest, AGeneValueOfAHundredThousandDigitsIsRefusedNotACrash) {
  for (const std::string& value : {std::string(100000, '7'), std::string(100000, '1') + "x"}) {
    const Output result = run({"evaluate", kStudy.string(), "--phase", "spring", "--genes",
                               value + ",0.8,0,1,0.8,0"});
    EXPECT_EQ(result.status, 2) << result.err.substr(0, 300);
    EXPECT_NE(result.err.find("--genes: value 1: '"), std::string::npos)
        << result.err.substr(0, 300);
    EXPECT_NE(result.err.find(std::to_string(value.size()) + " characters)"), std::string::npos)
        << result.err.substr(0, 300);
    EXPECT_LT(result.err.size(), 400u) << "the message should not quote the whole value";
  }
}

// A 40 MB series exported under a 300 MB cap on the address space beyond the program's own:
// the whole-table reader needed about 30 times the file (6.2 GB for 204 MB) and ran out.
TEST_F(UntrustedFilesTest, ExportOfALargeSeriesStaysInBoundedMemory) {
  const std::string series = largeSeries(40u << 20);
  runFolder(series);
  const std::string cap_kib = std::to_string((300 << 10));
  for (const char* format : {"csv", "sto"}) {
    const Output result =
        runCommand({"/bin/sh", "-c", "ulimit -v " + cap_kib + " && exec \"$0\" \"$@\"",
                    GAITFORGE_BIN, "export", out().string(), "--format", format});
    ASSERT_EQ(result.status, 0) << format << ": " << result.err;
  }
  EXPECT_EQ(readFile(out() / "export" / "walking_ga_seed-1.csv"), series);
  const std::string sto = readFile(out() / "export" / "walking_ga_seed-1.sto");
  // The .sto header's six lines before the column labels, then a line per row as in the CSV.
  EXPECT_EQ(count(sto, "\n"), count(series, "\n") + 6);
}

// SIGTERM while the export is being written (its temporary exists): exit 130 within 2 s, and
// no export file, whole or part, is left.
TEST_F(UntrustedFilesTest, ExportStopsOnSigtermWithinTwoSecondsWritingNothingHalf) {
  runFolder(largeSeries(100u << 20));
  start({"export", out().string(), "--format", "sto"});
  const auto deadline = steady_clock::now() + std::chrono::seconds(60);
  auto writing = [&] {
    std::error_code ignored;
    return fs::exists(out() / "export") && !fs::is_empty(out() / "export", ignored);
  };
  while (!writing() && steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(writing()) << "the export never started writing: " << readFile(errPath());
  ASSERT_EQ(::kill(child_, SIGTERM), 0);
  const auto stopped = steady_clock::now();
  const std::optional<int> status = waitForExit(std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value()) << "export did not exit after SIGTERM";
  EXPECT_EQ(*status, 130) << readFile(errPath());
  EXPECT_LT(secondsSince(stopped), 2.0);
  EXPECT_TRUE(!fs::exists(out() / "export") || fs::is_empty(out() / "export"))
      << "a part of the export was left";
}

}  // namespace
