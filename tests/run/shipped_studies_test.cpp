// Every study file shipped under studies/ parses against the real catalog, every trials file
// under studies/trials/ as a trials file, and every body file under studies/bodies/ through
// the studies that name it (each must be named by one): a wrong key, type, range, gene or
// start_file in one of them is caught here instead of by a user's first run.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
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
  // The thesis's nine studies and the comparisons at least.
  EXPECT_GE(files.size(), 12u);
  // A body file is read against the model of the study that names it, so each is read
  // through the studies, and each must be named by one.
  std::set<fs::path> bodies, named_bodies;
  for (const fs::path& file : files) {
    try {
      if (file.parent_path().filename() == "trials") {
        EXPECT_FALSE(study::readTrialsFile(file.string()).empty()) << file;
        continue;
      }
      if (file.parent_path().filename() == "bodies") {
        bodies.insert(fs::canonical(file));
        continue;
      }
      const study::StudySpec spec = study::parseStudyFile(file.string(), catalog());
      EXPECT_FALSE(spec.phases.empty()) << file;
      EXPECT_FALSE(spec.optimizers.empty()) << file;
      EXPECT_FALSE(spec.seeds.empty()) << file;
      for (const study::PhaseSpec& phase : spec.phases)
        if (phase.body) {
          EXPECT_FALSE(phase.body->legs.empty()) << phase.body->file;
          named_bodies.insert(fs::canonical(phase.body->file));
        }
    } catch (const InputError& error) {
      ADD_FAILURE() << error.what();
    }
  }
  for (const fs::path& body : bodies)
    EXPECT_TRUE(named_bodies.count(body)) << body << " is named by no study";
}

}  // namespace
}  // namespace gaitforge
