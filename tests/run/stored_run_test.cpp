// loadStoredRun: a stored best run read back from a handover file or a run folder.
#include "gaitforge/run/stored_run.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = fs::path(GAITFORGE_SOURCE_DIR);

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(StoredRunTest, HandoverFileGivesThePhaseItsBestGenesAndItsPrelude) {
  const fs::path data = kSource / "tests" / "data" / "regression";
  const StoredRun run = loadStoredRun((data / "ch6_trot.handover.json").string());
  EXPECT_EQ(run.spec.name, "trot");
  const nlohmann::json best = readJson(data / "ch6_trot.best.json");
  ASSERT_EQ(run.genes.size(), run.spec.genes.size());
  for (std::size_t i = 0; i < run.genes.size(); ++i)
    EXPECT_DOUBLE_EQ(run.genes[i], best.at("genes").at(run.spec.genes[i].name).get<double>())
        << run.spec.genes[i].name;
  // The trot starts from the standing, which is the prelude's last step.
  ASSERT_FALSE(run.prelude.empty());
  EXPECT_EQ(run.prelude.back().spec.name, "standing");
}

class StoredRunFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gaitforge_stored_run_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(kSource / "studies" / "thesis" / "ch2_two_link.toml", dir_ / "study.toml");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void writeBest(const std::string& phase) {
    nlohmann::json genes = {{"top_amplitude", 0.1},    {"top_frequency", 1.5},
                            {"top_phase", 0.2},        {"bottom_amplitude", 0.3},
                            {"bottom_frequency", 1.2}, {"bottom_phase", 0.4}};
    std::ofstream(dir_ / "best.json") << nlohmann::json{{"phase", phase}, {"genes", genes}};
  }
  fs::path dir_;
};

TEST_F(StoredRunFolderTest, FolderWithoutHandoverReadsItsStudyCopy) {
  writeBest("spring");
  const StoredRun run = loadStoredRun(dir_.string());
  EXPECT_EQ(run.spec.name, "spring");
  EXPECT_TRUE(run.prelude.empty());
  const nlohmann::json best = readJson(dir_ / "best.json");
  ASSERT_EQ(run.genes.size(), 6u);
  ASSERT_EQ(run.spec.genes.size(), 6u);
  for (std::size_t i = 0; i < run.genes.size(); ++i)
    EXPECT_DOUBLE_EQ(run.genes[i], best["genes"][run.spec.genes[i].name].get<double>())
        << run.spec.genes[i].name;
}

TEST_F(StoredRunFolderTest, UnknownPhaseAndMissingSourceAreRefusedByName) {
  writeBest("walk");
  try {
    loadStoredRun(dir_.string());
    FAIL() << "a phase the study does not have was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no phase 'walk'"), std::string::npos) << e.what();
  }
  const std::string missing = (dir_ / "nothing_here").string();
  try {
    loadStoredRun(missing);
    FAIL() << "a missing source was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
}

TEST_F(StoredRunFolderTest, BestGenesNamesTheGeneABestFileLacks) {
  std::ofstream(dir_ / "best.json") << nlohmann::json{{"genes", {{"a", 1.5}, {"b", -2.0}}}};
  const std::string best = (dir_ / "best.json").string();
  EXPECT_EQ(bestGenes(best, std::vector<std::string>{"b", "a"}), (std::vector<double>{-2.0, 1.5}));
  try {
    bestGenes(best, std::vector<std::string>{"a", "c"});
    FAIL() << "a missing gene was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'c'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gaitforge
