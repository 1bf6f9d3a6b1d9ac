// Writes stay inside the results folder (issue 38): a symbolic link placed at a temporary's
// name or at a folder below a results root carries no write out of it. Each test failed on the
// code before (5f9e2a7): the first wrote through the link; the others, with results_root.cpp
// beside the old atomic_file.cpp, wrote into the folder the link points at.
#include "gaitforge/core/atomic_file.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gaitforge/core/error.h"
#include "gaitforge/core/results_root.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitforge-atomic-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    fs::create_directories(results());
    fs::create_directories(outside());
    std::ofstream(precious(), std::ios::binary) << "the user's own file\n";
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path results() const { return dir_ / "results"; }
  fs::path outside() const { return dir_ / "elsewhere"; }
  fs::path precious() const { return outside() / "precious.txt"; }

  fs::path dir_;
};

// A folder that came from elsewhere holds links where this process's temporary goes, under
// the name it has now and the one it had before: neither is written through.
TEST_F(AtomicFileTest, ALinkAtTheTemporarysNameIsNotWrittenThrough) {
  const std::string pid = std::to_string(::getpid());
  fs::create_symlink(precious(), results() / (".gaitforge-tmp." + pid + ".best.json"));
  fs::create_symlink(precious(), results() / ("best.json.tmp." + pid));
  EXPECT_EQ(temporaryNameFor("best.json"), ".gaitforge-tmp." + pid + ".best.json");

  writeFileAtomically((results() / "best.json").string(), "{}\n");

  EXPECT_EQ(readAll(precious()), "the user's own file\n");
  EXPECT_FALSE(fs::is_symlink(results() / "best.json"));
  EXPECT_EQ(readAll(results() / "best.json"), "{}\n");
}

// Below a results root, a folder that is a link out is refused with its path, and nothing is
// made where it points; a link at the file itself is replaced by the file, its target kept.
TEST_F(AtomicFileTest, AFolderLinkedOutBelowAResultsRootIsRefusedByName) {
  fs::create_symlink(outside(), results() / "spring");
  fs::create_symlink(precious(), results() / "summary.md");
  const ResultsRoot root(results().string());

  const std::string target = (results() / "spring" / "ga" / "seed-1" / "best.json").string();
  try {
    writeFileAtomically(target, "{}\n");
    FAIL() << "wrote " << target << " through a link";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find((results() / "spring").string() + " is a symbolic link"),
              std::string::npos)
        << message;
  }
  EXPECT_FALSE(fs::exists(outside() / "ga"));
  EXPECT_THROW(openFileForWriting((results() / "spring" / "journal").string(), O_WRONLY | O_CREAT),
               Error);
  EXPECT_FALSE(fs::exists(outside() / "journal"));

  writeFileAtomically((results() / "summary.md").string(), "# Comparison\n");
  EXPECT_FALSE(fs::is_symlink(results() / "summary.md"));
  EXPECT_EQ(readAll(precious()), "the user's own file\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(outside()), fs::directory_iterator()), 1);
}

// The root and the path to write are matched by what they mean, not their exact text: a root
// named with a trailing "/", and paths through "." and "..", or relative to the working folder,
// still find each other.
TEST_F(AtomicFileTest, ARootIsMatchedHoweverItsPathIsSpelt) {
  fs::create_symlink(outside(), results() / "export");
  const ResultsRoot root(results().string() + "/");
  for (const fs::path& target : {results() / "export" / "a.csv",
                                 dir_ / "." / "results" / "export" / "b.csv",
                                 results() / "spring" / ".." / "export" / "c.csv",
                                 results().lexically_relative(fs::current_path()) / "export" /
                                     "d.csv"}) {
    EXPECT_THROW(writeFileAtomically(target.string(), "t\n"), Error) << target;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(outside()), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace gaitforge
