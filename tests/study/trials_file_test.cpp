// Trials files (study/trials_file.h): read whole, every mistake refused at its line with the
// valid keys, defaults where a key is absent.
#include "gaitforge/study/trials_file.h"

#include <string>

#include <gtest/gtest.h>

#include "gaitforge/core/error.h"

namespace gaitforge::study {
namespace {

// The InputError `text` is refused with, at `line`, its message containing `needle`.
void expectRefusedAt(const std::string& text, int line, const std::string& needle) {
  try {
    parseTrialsText(text, "trials.toml");
    ADD_FAILURE() << "accepted:\n" << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "trials.toml");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(TrialsFile, ReadsEachTrialWithDefaultsForWhatItOmits) {
  const auto trials = parseTrialsText(R"(
[[trial]]
name = "push"
push_sideways = -0.35
push_time = 4

[[trial]]
name = "slope"
slope_deg = 5
friction = 1.0
)",
                                      "trials.toml");
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].name, "push");
  EXPECT_EQ(trials[0].push_sideways, -0.35);
  EXPECT_EQ(trials[0].push_time, 4.0);
  EXPECT_EQ(trials[0].slope_deg, 0.0);
  EXPECT_EQ(trials[0].duration, TrialSpec{}.duration);
  EXPECT_EQ(trials[1].slope_deg, 5.0);
  EXPECT_EQ(trials[1].friction, 1.0);
  EXPECT_EQ(trials[1].push_forward, 0.0);
}

TEST(TrialsFile, RefusesMistakesAtTheirLine) {
  expectRefusedAt("[[trial]]\nname = \"a\"\npush_forwards = 0.2\n", 3,
                  "valid keys: name, duration, push_time, push_forward");
  expectRefusedAt("[[trial]]\nslope_deg = 2\n", 1, "name");
  expectRefusedAt("[[trial]]\nname = \"a\"\n[[trial]]\nname = \"a\"\n", 4, "named twice");
  expectRefusedAt("[[trial]]\nname = \"a\"\nslope_deg = 45\n", 3, "slope_deg");
  expectRefusedAt("[[trial]]\nname = \"a\"\nfriction = \"high\"\n", 3, "friction");
  expectRefusedAt("[[trial]]\nname = \"a\"\nbump_height = 0.01\nbump_spacing = 0.1\n", 4,
                  "bumps must not overlap");
  expectRefusedAt("[trials]\nname = \"a\"\n", 1, "valid keys: trial");
  expectRefusedAt("# nothing\n", 1, "at least one");
}

TEST(TrialsFile, TheStudiesTwentyTrialsRead) {
  const auto trials =
      readTrialsFile(std::string(GAITFORGE_SOURCE_DIR) + "/studies/trials/robustness_20.toml");
  EXPECT_EQ(trials.size(), 20u);
}

}  // namespace
}  // namespace gaitforge::study
