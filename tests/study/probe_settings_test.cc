// The probe settings' one table (study/probe_settings.cc): every entry is
// complete and unique, its defaults are ProbeSpec's, values parse and are
// checked as declared, an experiment file's probes read them (corruption
// included, the setting added through the table), and a probe's request
// names a corruption only when it has one, so stored probes keep their ids.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/study/experiment.h"
#include "obspace/study/probe_settings.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/stage_context.h"

namespace obspace {
namespace {

std::string ErrorOfSet(const std::string& key, const std::string& text) {
  ProbeSpec p;
  try {
    SetProbeSetting(p, key, text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string ErrorOfFile(const std::string& yaml) {
  try {
    ParseExperiment(yaml, "t");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ProbeSettingsTest, EveryEntryIsCompleteUniqueAndItsDefaultIsProbeSpecs) {
  std::set<std::string> keys, flags;
  const ProbeSpec defaults;
  for (const ProbeSetting& s : ProbeSettings()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key;
    if (s.flag) {
      EXPECT_TRUE(flags.insert(s.flag).second) << s.flag;
    }
    EXPECT_NE(std::string(s.doc), "") << s.key;
    EXPECT_NE(std::string(s.valid), "") << s.key;
    EXPECT_NE(std::string(s.default_text), "") << s.key;
    EXPECT_EQ(static_cast<bool>(s.set), static_cast<bool>(s.get)) << s.key;
    if (!s.set) continue;
    ProbeSpec from_text;
    s.set(from_text, s.default_text);
    EXPECT_EQ(s.get(from_text), s.get(defaults)) << s.key << ": the declared default is not ProbeSpec's";
  }
  // What a file's probes entry may hold is the table.
  const std::string err =
      ErrorOfFile("tasks: [hopper]\nprobes: [{task: hopper, space: rs, color: red}]\n");
  EXPECT_NE(err.find("unknown key 'probes.color'; valid keys: " + ProbeSettingKeys()), std::string::npos) << err;
}

TEST(ProbeSettingsTest, ValuesAreCheckedAsDeclared) {
  EXPECT_EQ(ErrorOfSet("dropout", "0.3,0.1, 0.05,0.01"), "");
  EXPECT_EQ(ErrorOfSet("dropout", "0.1,1.5").rfind("dropout=1.5 must be rates in [0, 1)", 0), 0u);
  EXPECT_EQ(ErrorOfSet("dropout", "0.1,").rfind("dropout= must be rates", 0), 0u);
  EXPECT_EQ(ErrorOfSet("episodes", "0"), "episodes=0 must be in 1..100000");
  EXPECT_EQ(ErrorOfSet("episodes", "2.5"), "episodes=2.5 must be in 1..100000");
  EXPECT_EQ(ErrorOfSet("threshold", "inf"), "threshold=inf must be a finite number");
  EXPECT_EQ(ErrorOfSet("corruption", "noise=x").rfind("corruption 'noise=x'", 0), 0u);
  EXPECT_NE(ErrorOfSet("color", "red").find("unknown probe setting 'color'"), std::string::npos);
  ProbeSpec p;
  SetProbeSetting(p, "dropout", "0.3,0.1");
  SetProbeSetting(p, "corruption", "noise=0.1;delay=1");
  EXPECT_EQ(p.dropouts, (std::vector<double>{0.3, 0.1}));
  ASSERT_TRUE(p.corruption.has_value());
  EXPECT_EQ(FindProbeSetting("corruption")->get(p), "noise=0.1;delay=1");
  SetProbeSetting(p, "corruption", "none");
  EXPECT_FALSE(p.corruption.has_value());
  SetProbeSetting(p, "corruption", "noise=0");  // changes nothing: the space as trained, no folder of its own
  EXPECT_FALSE(p.corruption.has_value());
}

TEST(ProbeSettingsTest, AnExperimentsProbesReadTheTableCorruptionIncluded) {
  const Experiment e = ParseExperiment(
      "tasks: [hopper]\nprobes:\n"
      "  - {task: hopper, space: ours+x, dropout: [0.3, 0.1], steps: 1000, episodes: 4, threshold: 0.1}\n"
      "  - {task: hopper, space: ours+x, steps: 1000, corruption: \"noise=0.1\"}\n",
      "t");
  ASSERT_EQ(e.probes.size(), 2u);
  EXPECT_EQ(e.probes[0].dropouts, (std::vector<double>{0.3, 0.1}));
  EXPECT_EQ(e.probes[0].episodes, 4);
  EXPECT_DOUBLE_EQ(e.probes[0].threshold, 0.1);
  EXPECT_FALSE(e.probes[0].corruption.has_value());
  EXPECT_EQ(e.probes[1].dropouts, (std::vector<double>{0.1}));  // the one default, as obspace probe's
  ASSERT_TRUE(e.probes[1].corruption.has_value());
  EXPECT_DOUBLE_EQ(e.probes[1].corruption->noise, 0.1);
  EXPECT_EQ(e.probes[1].name, "hopper ours+x under noise=0.1");  // beside the clean probe's figure, not over it
  EXPECT_NE(ErrorOfFile("tasks: [hopper]\nprobes: [{task: hopper, space: rs}, {task: hopper, space: rs, dropout: 0.3}]\n")
                .find("two probes are named 'hopper rs'"),
            std::string::npos);
  const std::string err = ErrorOfFile("tasks: [hopper]\nprobes: [{task: hopper, space: rs, episodes: 0}]\n");
  EXPECT_NE(err.find("probes 'hopper rs': episodes=0 must be in 1..100000"), std::string::npos) << err;

  // The request (and so the folder) of a probe names a corruption only when it has one.
  ProbeSpec same = e.probes[1];
  same.corruption.reset();
  TrainConfig a = same.base, b = e.probes[1].base;
  const std::string plain = ProbeRequest(a, 0.1, ProbeOptionsOf(same));
  const std::string corrupted = ProbeRequest(b, 0.1, ProbeOptionsOf(e.probes[1]));
  EXPECT_EQ(plain.find("corruption"), std::string::npos) << plain;
  EXPECT_NE(corrupted.find("corruption: noise=0.1"), std::string::npos) << corrupted;
  EXPECT_NE(ProbeResultPath("x", same, 0.1), ProbeResultPath("x", e.probes[1], 0.1));
}

}  // namespace
}  // namespace obspace
