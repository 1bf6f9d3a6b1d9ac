#include "gaitforge/settings/settings_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace gaitforge {
namespace {

enum class Gait { Walk, Trot };

struct Tuning {
  double gain = 2.0;
  int passes = 3;
  Gait gait = Gait::Trot;
  bool fast = false;
  double pair[2] = {0.5, 1.5};
};

const SettingsTable<Tuning>& tuningTable() {
  static const SettingsTable<Tuning> table = [] {
    SettingsTable<Tuning> t("tuning");
    t.number("gain", &Tuning::gain, SettingRange::closed(0, 10), "N/m", "spring gain")
        .integer("passes", &Tuning::passes, SettingRange::closed(1, 9), "passes over the data")
        .choice("gait", &Tuning::gait, {{"walk", Gait::Walk}, {"trot", Gait::Trot}}, "which gait")
        .choice("speed", &Tuning::fast, {{"careful", false}, {"fast", true}}, "how to run")
        .number("second", [](Tuning& s) -> double& { return s.pair[1]; },
                SettingRange::above(0), "s", "an array element")
        .rule("passes", [](const Tuning& s) {
          return s.fast && s.passes > 5 ? "a fast run takes at most 5 passes" : "";
        });
    return t;
  }();
  return table;
}

TEST(SettingsTable, SchemaTakesEveryDefaultFromTheStruct) {
  const SettingsSchema schema = tuningTable().schema();
  ASSERT_EQ(schema.keys(), (std::vector<std::string>{"gain", "passes", "gait", "speed", "second"}));
  EXPECT_EQ(schema.find("gain")->default_number, 2.0);
  EXPECT_EQ(schema.find("gain")->unit, "N/m");
  EXPECT_EQ(schema.find("passes")->kind, SettingKind::Integer);
  EXPECT_EQ(schema.find("passes")->default_number, 3.0);
  EXPECT_EQ(schema.find("gait")->default_choice, "trot");
  EXPECT_EQ(schema.find("gait")->choices, (std::vector<std::string>{"walk", "trot"}));
  EXPECT_EQ(schema.find("speed")->default_choice, "careful");
  EXPECT_EQ(schema.find("second")->default_number, 1.5);
  // Other defaults, e.g. a phase's, come from the struct given.
  Tuning other;
  other.gain = 7.0;
  EXPECT_EQ(tuningTable().schema(other).find("gain")->default_number, 7.0);
  EXPECT_EQ(schema.find("nothing"), nullptr);
}

TEST(SettingsTable, ReadFillsTheStructAndWriteGivesTheValuesBack) {
  SettingValues values;
  values.numbers = {{"gain", 4.5}, {"passes", 7}, {"second", 0.25}};
  values.choices = {{"gait", "walk"}, {"speed", "fast"}};
  const Tuning t = tuningTable().read(values);
  EXPECT_EQ(t.gain, 4.5);
  EXPECT_EQ(t.passes, 7);
  EXPECT_EQ(t.gait, Gait::Walk);
  EXPECT_TRUE(t.fast);
  EXPECT_EQ(t.pair[1], 0.25);
  EXPECT_EQ(t.pair[0], 0.5);  // not a setting: untouched
  EXPECT_EQ(tuningTable().write(t), values);
  // Keys not given keep the base's values.
  Tuning base;
  base.gain = 9.0;
  EXPECT_EQ(tuningTable().read({{{"passes", 2}}, {}}, base).gain, 9.0);
  EXPECT_EQ(tuningTable().write(Tuning{}), tuningTable().schema().defaults());
}

TEST(SettingsTable, ReadRefusesWhatTheParserWouldHave) {
  auto read = [](SettingValues v) { return tuningTable().read(v); };
  EXPECT_THROW(read({{{"gian", 1}}, {}}), Error);            // no such key
  EXPECT_THROW(read({{{"gain", 11}}, {}}), Error);           // out of range
  EXPECT_THROW(read({{{"gain", NAN}}, {}}), Error);          // NaN is never in range
  EXPECT_THROW(read({{{"passes", 2.5}}, {}}), Error);        // not an integer
  EXPECT_THROW(read({{}, {{"gait", "gallop"}}}), Error);     // not a choice
  EXPECT_THROW(read({{{"gait", 1}}, {}}), Error);            // a number for a choice
  EXPECT_THROW(read({{{"second", 0}}, {}}), Error);          // the open end of (0, inf)
}

TEST(SettingsTable, RulesTieSettingsTogether) {
  const SettingsSchema schema = tuningTable().schema();
  SettingValues values = schema.defaults();
  EXPECT_FALSE(schema.checkRules(values).has_value());
  values.choices["speed"] = "fast";
  values.numbers["passes"] = 6;
  const auto broken = schema.checkRules(values);
  ASSERT_TRUE(broken.has_value());
  EXPECT_EQ(broken->key, "passes");
  EXPECT_EQ(broken->message, "a fast run takes at most 5 passes");
  Tuning t;
  t.fast = true;
  t.passes = 6;
  EXPECT_THROW(tuningTable().check(t), Error);
  t.passes = 5;
  EXPECT_NO_THROW(tuningTable().check(t));
  t.gain = -1;
  EXPECT_THROW(tuningTable().check(t), Error);
}

TEST(SettingsTable, BindingOneKeyTwiceIsABug) {
  SettingsTable<Tuning> t("tuning");
  t.number("gain", &Tuning::gain, SettingRange::closed(0, 1), "", "");
  EXPECT_THROW(t.number("gain", &Tuning::gain, SettingRange::closed(0, 1), "", ""), Error);
}

TEST(SettingRange, ContainsAndDescribe) {
  EXPECT_TRUE(SettingRange::closed(0, 1).contains(0));
  EXPECT_TRUE(SettingRange::closed(0, 1).contains(1));
  EXPECT_FALSE(SettingRange::open(0, 1).contains(0));
  EXPECT_FALSE(SettingRange::open(0, 1).contains(1));
  EXPECT_TRUE(SettingRange::aboveUpTo(0, 2).contains(2));
  EXPECT_FALSE(SettingRange::aboveUpTo(0, 2).contains(0));
  EXPECT_TRUE(SettingRange::above(0).contains(1e300));
  EXPECT_FALSE(SettingRange::above(0).contains(INFINITY));
  EXPECT_FALSE(SettingRange::closed(0, 1).contains(NAN));
  EXPECT_EQ(SettingRange::closed(0, 1).describe(), "between 0 and 1");
  EXPECT_EQ(SettingRange::open(0, 1).describe(), "> 0 and < 1");
  EXPECT_EQ(SettingRange::aboveUpTo(0, 2).describe(), "> 0 and <= 2");
  EXPECT_EQ(SettingRange::above(0).describe(), "> 0");
}

TEST(SettingInfo, ProblemsSayWhatIsWrongWithUnits) {
  const SettingsSchema schema = tuningTable().schema();
  EXPECT_EQ(schema.find("gain")->problemWith(12.0), "must be between 0 and 10 N/m, got 12");
  EXPECT_EQ(schema.find("gain")->problemWith(3.0), "");
  EXPECT_EQ(schema.find("passes")->problemWith(2.5), "must be an integer, got 2.5");
  EXPECT_EQ(schema.find("gait")->problemWith(std::string("gallop")),
            "unknown choice 'gallop'; valid choices: walk, trot");
}

}  // namespace
}  // namespace gaitforge
