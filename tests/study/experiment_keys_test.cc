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

TEST(ExperimentKeys, TaskSetGivesOneTasksTrialsTheirOwnKeysOverSet) {
  const std::string grid =
      "tasks: [inverted_double_pendulum, hopper]\nspaces: [rs]\nsteps: 1000\nset: {sac.gemm: openblas, "
      "sac.learning_rate: 1e-3}\n";
  const Experiment plain = ParseExperiment(grid, "keys");
  const Experiment per = ParseExperiment(grid + "task_set: {Hopper-v4: {sac.gemm: onednn, sac.batch_size: 64}}\n", "keys");
  ASSERT_EQ(plain.trials.size(), 2u);
  ASSERT_EQ(per.trials.size(), 2u);
  // The other task's trials are the same trials (same ids, same config).
  EXPECT_EQ(per.trials[0].config.task, "inverted_double_pendulum");
  EXPECT_EQ(per.trials[0].id, plain.trials[0].id);
  EXPECT_EQ(per.trials[0].config.sac.gemm, "openblas");
  // The named task's trials take its keys over `set`'s, and keep the rest.
  EXPECT_EQ(per.trials[1].config.task, "hopper");
  EXPECT_NE(per.trials[1].id, plain.trials[1].id);
  EXPECT_EQ(per.trials[1].config.sac.gemm, "onednn");
  EXPECT_EQ(per.trials[1].config.sac.batch_size, 64);
  EXPECT_DOUBLE_EQ(per.trials[1].config.sac.learning_rate, 1e-3);
  // A search's candidates and a probe's policy of that task take them too.
  const Experiment s = ParseExperiment(
      "tasks: [hopper]\nsearches: {a: {steps: 1000}}\nprobes: [{task: hopper, space: rs, steps: 1000}]\n"
      "task_set: {hopper: {sac.gemm: onednn}}\n",
      "keys");
  ASSERT_FALSE(s.search_jobs.empty());
  EXPECT_EQ(s.search_jobs[0].base.sac.gemm, "onednn");
  EXPECT_EQ(s.probes[0].base.sac.gemm, "onednn");
  // Bad input, each named.
  EXPECT_NE(ErrorOf(grid + "task_set: {walker2d: {sac.gemm: onednn}}\n")
                .find("task_set: 'walker2d' is not one of the experiment's tasks (hopper, inverted_double_pendulum)"),
            std::string::npos)
      << ErrorOf(grid + "task_set: {walker2d: {sac.gemm: onednn}}\n");
  EXPECT_NE(ErrorOf(grid + "task_set: {hopper: {sac.gemm: openblas}, Hopper-v4: {sac.gemm: onednn}}\n")
                .find("task_set: 'Hopper-v4' is given twice"),
            std::string::npos);
  EXPECT_NE(ErrorOf(grid + "task_set: {hopper: onednn}\n").find("task_set.hopper must be a map of train config keys"),
            std::string::npos);
  EXPECT_NE(ErrorOf(grid + "task_set: [hopper]\n").find("'task_set' must be a map of tasks"), std::string::npos);
  EXPECT_NE(ErrorOf(grid + "task_set: {hopper: {seed: 3}}\n").find("task_set.hopper.seed is not a shared setting"),
            std::string::npos);
  EXPECT_NE(ErrorOf(grid + "task_set: {hopper: {sac.gemm: cublas}}\n").find("task_set.hopper: sac.gemm=cublas"),
            std::string::npos)
      << ErrorOf(grid + "task_set: {hopper: {sac.gemm: cublas}}\n");
  EXPECT_NE(ErrorOf(grid + "task_set: {hopper: {sac.nope: 1}}\n").find("task_set.hopper: unknown"), std::string::npos)
      << ErrorOf(grid + "task_set: {hopper: {sac.nope: 1}}\n");
  const std::string critic = grid + "critic_spaces: [gc]\ntask_set: {hopper: {critic_space: gc}}\n";
  EXPECT_NE(ErrorOf(critic).find("give the critic's space in 'critic_spaces' or in 'task_set', not both"),
            std::string::npos)
      << ErrorOf(critic);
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
