// The robustness settings' one table (study/robustness_settings.cc): every
// entry is complete and unique, its defaults are RobustnessOptions', values
// are checked as declared, and an experiment's `robustness:` reads them.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/study/experiment.h"
#include "obspace/study/robustness_settings.h"

namespace obspace {
namespace {

std::string ErrorOfSet(const std::string& key, const std::string& text) {
  RobustnessOptions o;
  try {
    SetRobustnessSetting(o, key, text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string ErrorOfFile(const std::string& robustness) {
  try {
    ParseExperiment("tasks: [hopper]\nspaces: [rs]\nrobustness: " + robustness + "\n", "t");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RobustnessSettingsTest, EveryEntryIsCompleteUniqueAndItsDefaultIsRobustnessOptions) {
  std::set<std::string> keys, flags;
  const RobustnessOptions defaults;
  for (const RobustnessSetting& s : RobustnessSettings()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key;
    if (s.flag) {
      EXPECT_TRUE(flags.insert(s.flag).second) << s.flag;
    }
    EXPECT_NE(std::string(s.doc), "") << s.key;
    EXPECT_NE(std::string(s.valid), "") << s.key;
    ASSERT_TRUE(s.set && s.get) << s.key;
    RobustnessOptions from_text;
    s.set(from_text, s.default_text);
    EXPECT_EQ(s.get(from_text), s.get(defaults)) << s.key << ": the declared default is not RobustnessOptions'";
  }
  EXPECT_NE(ErrorOfFile("{colour: red}").find("unknown key 'robustness.colour'; valid keys: " + RobustnessSettingKeys()),
            std::string::npos);
}

TEST(RobustnessSettingsTest, ValuesAreCheckedAsDeclared) {
  EXPECT_EQ(ErrorOfSet("episodes", "0"), "episodes=0 must be in 1..100000");
  EXPECT_EQ(ErrorOfSet("per_channel", "maybe"), "per_channel=maybe must be true or false");
  EXPECT_NE(ErrorOfSet("seed", "-1").find("seed='-1' is invalid"), std::string::npos);
  EXPECT_EQ(ErrorOfSet("corruptions", "delay=x").rfind("corruption 'delay=x'", 0), 0u);
  EXPECT_EQ(ErrorOfSet("corruptions", "").rfind("corruptions= must be a non-empty list", 0), 0u);
  RobustnessOptions o;
  SetRobustnessSetting(o, "corruptions", "dropout=0.5, noise=0.1;delay=1");
  EXPECT_EQ(o.corruptions, (std::vector<std::string>{"dropout=0.5", "noise=0.1;delay=1"}));
}

TEST(RobustnessSettingsTest, AnExperimentsRobustnessReadsTheTable) {
  const Experiment e = ParseExperiment(
      "tasks: [hopper]\nspaces: [rs]\nrobustness: {corruptions: [dropout=0.5, \"noise=0.1;delay=1\"], episodes: 2, "
      "per_channel: false, levels: no, seed: 7}\n",
      "t");
  ASSERT_TRUE(e.robustness.has_value());
  EXPECT_EQ(e.robustness->corruptions, (std::vector<std::string>{"dropout=0.5", "noise=0.1;delay=1"}));
  EXPECT_EQ(e.robustness->episodes, 2);
  EXPECT_FALSE(e.robustness->per_channel);
  EXPECT_FALSE(e.robustness->levels);
  EXPECT_EQ(e.robustness->seed, 7u);
  const Experiment d = ParseExperiment("tasks: [hopper]\nspaces: [rs]\nrobustness: true\n", "t");
  ASSERT_TRUE(d.robustness.has_value());
  EXPECT_EQ(d.robustness->corruptions, RobustnessOptions{}.corruptions);
  EXPECT_NE(ErrorOfFile("{episodes: 0}").find("robustness.episodes=0 must be in 1..100000"), std::string::npos);
  EXPECT_NE(ErrorOfFile("{corruptions: []}").find("robustness.corruptions= must be a non-empty list"), std::string::npos);
  EXPECT_NE(ErrorOfFile("{corruptions: [noise=x]}").find("robustness.corruption 'noise=x'"), std::string::npos);
  EXPECT_NE(ErrorOfFile("{episodes: {a: 1}}").find("robustness.episodes must be in 1..100000"), std::string::npos);
}

}  // namespace
}  // namespace obspace
