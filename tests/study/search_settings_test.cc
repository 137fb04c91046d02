// The search settings' one table (study/search_settings.cc): every entry is
// complete and unique, values parse and are checked as declared, and the
// records it writes keep the text of folders made before it.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "obspace/study/experiment.h"
#include "obspace/study/search_settings.h"

namespace obspace {
namespace {

std::string ErrorOfSet(const std::string& key, const std::string& text) {
  SearchVariant v;
  try {
    SetSearchSetting(v, key, text);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SearchSettingsTest, EveryEntryIsCompleteAndUnique) {
  std::set<std::string> keys, flags;
  for (const SearchSetting& s : SearchSettings()) {
    EXPECT_TRUE(keys.insert(s.key).second) << s.key;
    if (s.flag) EXPECT_TRUE(flags.insert(s.flag).second) << s.flag;
    EXPECT_NE(std::string(s.doc), "") << s.key;
    EXPECT_NE(std::string(s.valid), "") << s.key;
    EXPECT_NE(std::string(s.default_text), "") << s.key;
    EXPECT_EQ(static_cast<bool>(s.set), static_cast<bool>(s.get)) << s.key;
    // A method's setting is recorded with its method or away from its default.
    if (*s.method && std::string(s.method) != "paper") {
      EXPECT_TRUE(s.record == JobRecord::kWithMethod || s.record == JobRecord::kUnlessDefault) << s.key;
    }
  }
  // The experiment reader's keys are the table's.
  EXPECT_NE(SearchSettingKeys().find("saliency_states"), std::string::npos);
  EXPECT_NE(SearchSettingsMarkdown().find("| `mask_rate` | `--mask-rate` | number | 0.5 | in (0, 1) | masked |"),
            std::string::npos);
}

TEST(SearchSettingsTest, DefaultsAreTheVariantsDefaults) {
  // The docs' default column is what a SearchVariant starts with.
  const SearchVariant v;
  for (const SearchSetting& s : SearchSettings()) {
    if (!s.get) continue;
    SearchVariant parsed;
    s.set(parsed, s.default_text);
    EXPECT_EQ(s.get(parsed), s.get(v)) << s.key;
  }
}

TEST(SearchSettingsTest, ValuesAreCheckedAsDeclared) {
  EXPECT_EQ(ErrorOfSet("dropout", "1.5"), "dropout=1.5 must be in [0, 1)");
  EXPECT_EQ(ErrorOfSet("dropout", "abc"), "dropout=abc must be in [0, 1)");
  EXPECT_EQ(ErrorOfSet("threshold", "inf"), "threshold=inf must be a finite number");
  EXPECT_EQ(ErrorOfSet("mask_rate", "1"), "mask_rate=1 must be in (0, 1)");
  EXPECT_EQ(ErrorOfSet("saliency_states", "0"), "saliency_states=0 must be in 1..1000000");
  EXPECT_EQ(ErrorOfSet("probe_episodes", "2.5"), "probe_episodes=2.5 must be in 1..100000");
  EXPECT_EQ(ErrorOfSet("prune", "maybe"), "prune=maybe must be true or false");
  EXPECT_EQ(ErrorOfSet("metric", "best"), "metric='best' must be all, half or test");
  EXPECT_NE(ErrorOfSet("colour", "red").find("unknown search setting 'colour'; valid: "), std::string::npos);
  EXPECT_EQ(ErrorOfSet("probe_steps", "2e5"), "");
  EXPECT_EQ(ErrorOfSet("prune", "no"), "");
  SearchVariant v;
  SetSearchSetting(v, "probe_steps", "1_000");
  EXPECT_EQ(v.probe_steps, 1000);
}

TEST(SearchSettingsTest, JobRecordLinesKeepTheTextOfEarlierFolders) {
  SearchVariant v;
  EXPECT_EQ(SearchJobRecordLines(v), "");  // the paper's search: the fixed block only
  EXPECT_EQ(MethodSettingLines(v), "");
  v.method = "masked";
  EXPECT_EQ(SearchJobRecordLines(v), "method: masked\nmask_rate: 0.5\n");
  v.method = "gates";
  EXPECT_EQ(SearchJobRecordLines(v),
            "method: gates\ngate_penalty: 0.10000000000000001\ngate_threshold: 0.10000000000000001\n");
  v.method = "saliency";
  EXPECT_EQ(SearchJobRecordLines(v), "method: saliency\nsaliency_threshold: 0.25\n");  // states at its default
  v.saliency_states = 64;
  EXPECT_EQ(SearchJobRecordLines(v), "method: saliency\nsaliency_threshold: 0.25\nsaliency_states: 64\n");
  EXPECT_EQ(MethodSettingLines(v), "saliency_threshold: 0.25\nsaliency_states: 64\nsaliency_reference: start\n");
  v.saliency_reference = "strongest";
  EXPECT_EQ(SearchJobRecordLines(v),
            "method: saliency\nsaliency_threshold: 0.25\nsaliency_states: 64\nsaliency_reference: strongest\n");
}

TEST(SearchSettingsTest, ExperimentFilesReadThemAndRefuseAnotherMethods) {
  const std::string head = "tasks: [inverted_double_pendulum]\nseeds: 1\nsteps: 1000\nspaces: [\"search:s\"]\n";
  const Experiment e = ParseExperiment(head + "searches: {s: {steps: 1000, method: saliency, saliency_states: 64}}\n", "t");
  EXPECT_EQ(e.searches[0].saliency_states, 64);
  EXPECT_FALSE(e.searches[0].prune);  // a one-run method does not prune
  try {
    ParseExperiment(head + "searches: {s: {steps: 1000, method: gates, saliency_states: 64}}\n", "t");
    FAIL() << "another method's setting was accepted";
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("searches.s: saliency_states is a setting of method saliency"),
              std::string::npos)
        << ex.what();
  }
}

}  // namespace
}  // namespace obspace
