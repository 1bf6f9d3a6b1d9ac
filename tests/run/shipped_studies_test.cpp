// Every study file shipped under studies/ parses against the real catalog, every trials file
// under studies/trials/ as a trials file and every body file under studies/bodies/ as one: a
// wrong key, type, range, gene or start_file in one of them is caught here instead of by a
// user's first run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "gaitforge/core/error.h"
#include "gaitforge/run/registry.h"
#include "gaitforge/study/body_file.h"
#include "gaitforge/study/parser.h"
#include "gaitforge/study/trials_file.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

TEST(ShippedStudies, EveryStudyFileParses) {
  const fs::path root = fs::path(GAITFORGE_SOURCE_DIR) / "studies";
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".toml")
      files.push_back(entry.path());
  const study::ModelInfo* model = nullptr;
  for (const auto& info : catalog().models)
    if (info.name == "quadruped") model = &info;
  ASSERT_NE(model, nullptr);
  const study::ModelInfo& quadruped = *model;
  // The thesis's nine studies and the comparisons at least.
  EXPECT_GE(files.size(), 12u);
  for (const fs::path& file : files) {
    try {
      if (file.parent_path().filename() == "trials") {
        EXPECT_FALSE(study::readTrialsFile(file.string()).empty()) << file;
        continue;
      }
      if (file.parent_path().filename() == "bodies") {
        EXPECT_FALSE(study::readBodyFile(file.string(), quadruped).legs.empty()) << file;
        continue;
      }
      const study::StudySpec spec = study::parseStudyFile(file.string(), catalog());
      EXPECT_FALSE(spec.phases.empty()) << file;
      EXPECT_FALSE(spec.optimizers.empty()) << file;
      EXPECT_FALSE(spec.seeds.empty()) << file;
    } catch (const InputError& error) {
      ADD_FAILURE() << error.what();
    }
  }
}

}  // namespace
}  // namespace gaitforge
