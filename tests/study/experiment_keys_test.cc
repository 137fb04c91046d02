// The experiment file's top-level keys: one table, and the reader takes its
// valid keys and the keys it hands to the trials' train configs from it.
#include "obspace/study/experiment_keys.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "obspace/rl/config.h"
#include "obspace/study/experiment.h"

namespace obspace {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseExperiment(yaml, "keys");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentKeys, EachKeyOnceAndEveryTrainKeyIsATrainConfigKey) {
  std::set<std::string> keys, config;
  for (const ConfigKey& c : ConfigKeys()) config.insert(c.key);
  for (const ExperimentKey& k : ExperimentKeys()) {
    EXPECT_TRUE(keys.insert(k.key).second) << k.key << " is declared twice";
    if (k.train) {
      EXPECT_TRUE(config.count(k.key)) << k.key;
    } else {
      EXPECT_NE(std::string(k.type), "") << k.key;
      EXPECT_NE(std::string(k.doc), "") << k.key;
    }
  }
  EXPECT_EQ(FindExperimentKey("tasks")->key, std::string("tasks"));
  EXPECT_EQ(FindExperimentKey("task"), nullptr);
}

TEST(ExperimentKeys, TheReaderAcceptsExactlyTheTable) {
  const std::string grid = "tasks: [inverted_double_pendulum]\nspaces: [rs]\nsteps: 1000\n";
  // Every train key is handed to the trials: a bad value is refused, named.
  for (const ExperimentKey& k : ExperimentKeys()) {
    if (!k.train) continue;
    const std::string err = ErrorOf(grid + k.key + ": not-a-value\n");
    EXPECT_NE(err.find("not-a-value"), std::string::npos) << k.key << ": " << err;
    EXPECT_EQ(err.find("unknown key"), std::string::npos) << k.key << ": " << err;
  }
  // ... and its value reaches every trial's config.
  const Experiment e = ParseExperiment(grid + "eval_episodes: 7\ntest_episodes: 3\n", "keys");
  ASSERT_EQ(e.trials.size(), 1u);
  EXPECT_EQ(e.trials[0].config.eval_episodes, 7);
  EXPECT_EQ(e.trials[0].config.test_episodes, 3);
  // A key outside the table is refused, listing the table's keys.
  const std::string err = ErrorOf(grid + "seed: 3\n");
  EXPECT_NE(err.find("unknown key 'seed'; valid keys: " + ExperimentKeyList()), std::string::npos) << err;
}

TEST(ExperimentKeys, EachKeyIsReadByItsRowInTheTablesOrder) {
  for (const ExperimentKey& k : ExperimentKeys()) EXPECT_NE(k.read, nullptr) << k.key << " has no reader";
  // The table's order, not the file's: spaces are read on the tasks, and a
  // set's critic_space clashes with critic_spaces wherever each stands.
  const std::string grid = "tasks: [inverted_double_pendulum]\nsteps: 1000\n";
  const Experiment a = ParseExperiment("spaces: [rs, oai]\nseeds: [4]\n" + grid, "keys");
  const Experiment b = ParseExperiment(grid + "seeds: [4]\nspaces: [rs, oai]\n", "keys");
  ASSERT_EQ(a.trials.size(), 2u);
  ASSERT_EQ(b.trials.size(), 2u);
  for (size_t i = 0; i < a.trials.size(); ++i) EXPECT_EQ(a.trials[i].id, b.trials[i].id);
  EXPECT_EQ(a.trials[0].config.seed, 4u);
  const std::string clash = "give the critic's space in 'critic_spaces' or in 'set', not both";
  EXPECT_NE(ErrorOf("critic_spaces: [gc]\nset: {critic_space: gc}\nspaces: [rs]\n" + grid).find(clash), std::string::npos);
  EXPECT_NE(ErrorOf("set: {critic_space: gc}\nspaces: [rs]\ncritic_spaces: [gc]\n" + grid).find(clash), std::string::npos);
  // Shapes each reader checks.
  EXPECT_NE(ErrorOf(grid + "spaces: [rs]\nseeds: 2.5\n").find("seeds=2.5 must be a count in [1, 1000] or a list of seeds"),
            std::string::npos);
  EXPECT_NE(ErrorOf("tasks: [inverted_double_pendulum]\nspaces: [rs]\nsteps: [1, 2]\n").find("'steps' must be a step count"),
            std::string::npos);
  EXPECT_NE(ErrorOf(grid + "spaces: [rs]\nrobustness: maybe\n").find("'robustness' must be true, false or a map"),
            std::string::npos);
  EXPECT_TRUE(ParseExperiment(grid + "spaces: [rs]\nrobustness: yes\n", "keys").robustness.has_value());
  // A step count reads alike in every key that takes one: 2e3 or 2_000.
  const Experiment counts = ParseExperiment(
      "tasks: [inverted_double_pendulum]\nspaces: [rs]\nsteps: 1_000\nsearches: {s: {steps: 2_000}}\n"
      "probes: [{task: inverted_double_pendulum, space: rs, steps: 3e3}]\nreport_at: [5_00]\n",
      "keys");
  EXPECT_EQ(counts.trials[0].config.total_steps, 1000);
  EXPECT_EQ(counts.searches[0].steps.begin()->second, 2000);
  EXPECT_EQ(counts.probes[0].base.total_steps, 3000);
  EXPECT_EQ(counts.report_at, (std::vector<int64_t>{500}));
}

TEST(ExperimentKeys, TheDocsTableHasARowPerKeyWithTheTrainKeysDefaults) {
  const std::string md = ExperimentKeysMarkdown();
  for (const ExperimentKey& k : ExperimentKeys())
    EXPECT_NE(md.find(std::string("| `") + k.key + "` |"), std::string::npos) << k.key;
  for (const ConfigKey& c : ConfigKeys()) {
    if (c.key != "eval_freq") continue;
    EXPECT_NE(md.find("| `eval_freq` | " + c.type + " | " + c.default_text + " |"), std::string::npos) << md;
  }
}

}  // namespace
}  // namespace obspace
