// handover.json: a phase's settings survive the round trip, files written before the
// simulation settings took their study-file keys still read, and a hand-over file is read as
// strictly as a study file: every recorded setting through the study's tables and bounds, the
// state exactly the model's size, each refusal at the file and line of the value.
#include "gaitforge/run/handover.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

#include "gaitforge/core/error.h"

namespace gaitforge {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kHandovers = fs::path(GAITFORGE_SOURCE_DIR) / "studies" / "thesis" / "handover";

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A folder of its own per test, removed afterwards.
class HandoverFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "gaitforge-handover-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  // `text` written as DIR/name and read back.
  Handover readBack(const std::string& text, const std::string& name = "handover.json") {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return readHandoverFile(path.string());
  }

  fs::path dir_;
};

// The shipped chapter 6 standing hand-over (one quadruped step) with `change` applied.
json standing(const std::function<void(json&)>& change = {}) {
  json j = json::parse(readText(kHandovers / "ch6_standing.json"));
  if (change) change(j);
  return j;
}

TEST_F(HandoverFileTest, JsonRoundTripKeepsEverySetting) {
  Handover h = readHandoverFile((kHandovers / "ch6_standing.json").string());
  study::PhaseSpec& spec = h.steps[0].spec;
  spec.simulation.choices["integrator"] = "CVODE_BDF";
  spec.simulation.numbers["accuracy"] = 1e-5;
  spec.simulation.numbers["output_rate"] = 50.0;
  spec.options.choices["joint_start"] = "mid_range";
  spec.options.numbers["max_tilt_deg"] = 20.0;
  const Handover back = readBack(handoverJson(h).dump(1));
  ASSERT_EQ(back.steps.size(), 1u);
  EXPECT_EQ(back.steps[0].spec.simulation, spec.simulation);
  EXPECT_EQ(back.steps[0].spec.options, spec.options);
  EXPECT_EQ(back.steps[0].spec.duration, spec.duration);
  EXPECT_EQ(back.steps[0].genes, h.steps[0].genes);
  EXPECT_EQ(back.q, h.q);
  EXPECT_EQ(back.u, h.u);
}

TEST_F(HandoverFileTest, ReadsTheOutputRateUnderItsEarlierName) {
  const Handover back = readBack(standing([](json& j) {
                                   json& simulation = j["steps"][0]["phase"]["simulation"];
                                   simulation.erase("output_rate");
                                   simulation["output_rate_hz"] = 25.0;
                                 }).dump(1));
  const SettingValues& read = back.steps[0].spec.simulation;
  EXPECT_EQ(read.numbers.at("output_rate"), 25.0);
  EXPECT_EQ(read.numbers.count("output_rate_hz"), 0u);
}

// One hostile hand-over: what is changed, the text that marks the line it must be refused at
// (its first occurrence in the file as written), and what the message must say.
struct Hostile {
  std::string what;
  std::function<void(json&)> change;
  std::string marker;
  std::vector<std::string> words;
};

// 1-based line of the first occurrence of `needle` in `text`, 0 when absent.
int lineOf(const std::string& text, const std::string& needle) {
  const auto at = text.find(needle);
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST_F(HandoverFileTest, EveryRecordedSettingIsCheckedAtItsLine) {
  auto phase = [](json& j) -> json& { return j["steps"][0]["phase"]; };
  auto simulation = [phase](json& j) -> json& { return phase(j)["simulation"]; };
  const std::vector<Hostile> cases = {
      // Hung `evaluate --start` for ever (the step's re-simulation ran to its wall-time budget).
      {"a duration of 1e6 s", [&](json& j) { phase(j)["duration"] = 1e6; },
       "\"duration\": 1000000.0", {"steps[0].phase.duration", "between 0.01 and 600"}},
      // These three failed late, at the re-simulation, with exit 1 and no line.
      {"an unknown integrator", [&](json& j) { simulation(j)["integrator"] = "Bogus"; },
       "\"Bogus\"", {"steps[0].phase.simulation.integrator", "unknown choice 'Bogus'",
                     "RungeKuttaMerson"}},
      {"an accuracy of 5", [&](json& j) { simulation(j)["accuracy"] = 5; },
       "\"accuracy\": 5", {"steps[0].phase.simulation.accuracy", "> 0 and < 1, got 5"}},
      {"an output rate of 1e9", [&](json& j) { simulation(j)["output_rate"] = 1e9; },
       "\"output_rate\": 1000000000.0", {"output_rate", "<= 10000 Hz, got 1000000000"}},
      {"a step budget that is no integer", [&](json& j) { simulation(j)["max_steps"] = 2.5; },
       "\"max_steps\"", {"max_steps", "must be an integer, got 2.5"}},
      {"a setting given as text", [&](json& j) { simulation(j)["accuracy"] = "1e-3"; },
       "\"accuracy\": \"1e-3\"", {"accuracy must be a number, got string"}},
      {"fixed steps with CVODE (a rule between settings)",
       [&](json& j) {
         simulation(j)["integrator"] = "CVODE_BDF";
         simulation(j)["fixed_step"] = 0.001;
       },
       "\"fixed_step\"", {"fixed_step must be 0 with CVODE"}},
      {"an unknown simulation key", [&](json& j) { simulation(j)["acuracy"] = 1e-3; },
       "\"acuracy\"", {"unknown setting \"acuracy\"", "accuracy"}},
      {"an option out of its range", [&](json& j) { phase(j)["values"]["max_tilt_deg"] = -5; },
       "\"max_tilt_deg\"", {"steps[0].phase.values.max_tilt_deg"}},
      {"an unknown option choice", [&](json& j) { phase(j)["choices"]["joint_start"] = "x"; },
       "\"joint_start\"", {"joint_start", "unknown choice 'x'", "mid_range"}},
      {"an unknown model", [&](json& j) { phase(j)["model"] = "hexapod"; },
       "\"hexapod\"", {"unknown model \"hexapod\"", "quadruped", "forelimb_cart"}},
      {"a cost the model lacks", [&](json& j) { phase(j)["cost"] = "sphere"; },
       "\"sphere\"", {"unknown cost \"sphere\"", "stand_up"}},
      {"a gene the cost lacks", [&](json& j) { phase(j)["genes"][0]["name"] = "wing_a"; },
       "\"wing_a\"", {"unknown gene \"wing_a\"", "valid genes"}},
      {"a gene of the cost left out",
       [&](json& j) {
         phase(j)["genes"].erase(0);
         j["steps"][0]["genes"].erase(0);
       },
       "\"genes\": [\n     {", {"steps[0].phase.genes lacks genes", "stand_up"}},
      {"a gene value outside its recorded range",
       [](json& j) { j["steps"][0]["genes"][0] = 1e300; }, "1e+300", {"is outside its range"}},
      {"a name that is no phase name", [&](json& j) { phase(j)["name"] = "a\nb"; },
       "\"a\\nb\"", {"\"a\\nb\" must be a phase name"}},
      {"an unknown key in a step", [](json& j) { j["steps"][0]["genez"] = json::array(); },
       "\"genez\"", {"unknown key \"genez\""}},
      // Accepted before: the state is the model's, exactly.
      {"a state one coordinate short", [](json& j) { j["final_state"]["q"].erase(0); },
       "\"q\"", {"final_state.q has 30 values", "'quadruped' has 31 generalized coordinates"}},
      {"a state one speed long", [](json& j) { j["final_state"]["u"].push_back(0.0); },
       "\"u\"", {"final_state.u has 31 values", "has 30 generalized speeds"}},
  };
  for (const Hostile& hostile : cases) {
    SCOPED_TRACE(hostile.what);
    const std::string text = standing(hostile.change).dump(1);
    const int line = lineOf(text, hostile.marker);
    ASSERT_GT(line, 0) << "the test could not find " << hostile.marker;
    try {
      readBack(text);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), (dir_ / "handover.json").string());
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_GT(e.column(), 0) << e.what();
      for (const std::string& word : hostile.words)
        EXPECT_NE(e.message().find(word), std::string::npos) << "'" << word << "' in " << e.what();
    }
  }
}

// nlohmann keeps no positions: the value's line is found in the text as written, here with its
// key spelt with an escape and written twice (nlohmann keeps the last).
TEST_F(HandoverFileTest, AKeyWrittenTwiceAndSpeltWithAnEscapeIsFoundWhereItIsRead) {
  std::string text = standing().dump(1);
  const std::string duration = "\"duration\": 2.0";
  ASSERT_GT(lineOf(text, duration), 0);
  text.replace(text.find(duration), duration.size(),
               "\"duration\": 2.0,\n     \"dur\\u0061tion\": 1e6");
  try {
    readBack(text);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), lineOf(text, "\"dur\\u0061tion\"")) << e.what();
    EXPECT_EQ(e.column(), 6) << e.what();
    EXPECT_NE(e.message().find("steps[0].phase.duration must be between 0.01 and 600"),
              std::string::npos)
        << e.what();
  }
}

// A number beyond a double (1e999) is refused by nlohmann's parser, which says neither line nor
// column; the reader finds them.
TEST_F(HandoverFileTest, ANumberTooLargeForADoubleIsRefusedAtItsLine) {
  std::string text = standing().dump(1);
  const std::string time = "\"time_s\": 2.0";
  ASSERT_GT(lineOf(text, time), 0);
  text.replace(text.find(time), time.size(), "\"time_s\":  1e999");
  try {
    readBack(text);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), lineOf(text, "1e999")) << e.what();
    EXPECT_EQ(e.column(), 14) << e.what();  // '  "time_s":  ' is 13 characters
    EXPECT_NE(e.message().find("1e999"), std::string::npos) << e.what();
  }
}

TEST_F(HandoverFileTest, AMissingKeyIsReportedAtTheObjectThatLacksIt) {
  const std::string text = standing([](json& j) { j["final_state"].erase("time_s"); }).dump(1);
  try {
    readBack(text);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), lineOf(text, "\"final_state\"")) << e.what();
    EXPECT_NE(e.message().find("final_state lacks 'time_s'"), std::string::npos) << e.what();
  }
}

// A chain sent to another rank of an MPI job is checked the same way, without a position.
TEST(Handover, APreludeFromAnotherRankIsCheckedToo) {
  json j = json::parse(readText(kHandovers / "ch4_intermediate.json"));
  j["steps"][1]["phase"]["duration"] = 1e6;
  EXPECT_THROW(preludeFromJson(j["steps"]), InputError);
  EXPECT_TRUE(preludeFromJson(json::array()).empty());
}

}  // namespace
}  // namespace gaitforge
