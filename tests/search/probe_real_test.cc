// Algorithm 2 for real, CI-sized: SAC with input dropout learns a 1-D point
// mass observed through "oai" (x, xdot) plus two noise dimensions, then the
// Dropout-Permutation test must rank the task's own observation important and
// the noise unnecessary.
//
// TrainAndProbe loads its task from the registry (cfg.task), so the test task
// is wired by hand with the same pieces TrainAndProbe uses: SacLearner with
// cfg.sac.dropout, Learn, RangeOf(buffer), DropoutPermutationTest of the
// deterministic policy on a fresh Env.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/search/probe.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/tasks/task.h"
#include "obspace/util/rng.h"
#include "common/point_mass.h"

namespace obspace {
namespace {

// The task: tests/common/point_mass.h.

// Small SAC for the point mass, with Algorithm 2's input dropout.
TrainConfig ProbeConfig(int64_t steps, uint64_t seed) {
  TrainConfig cfg = PointMassConfig(steps, seed);
  cfg.space = ParseSpaceSpec("oai,noise(dim=2)");
  cfg.sac.dropout = 0.1;  // the paper's rate
  return cfg;
}

TEST(ProbeRealTest, SacWithDropoutRanksTheTaskObservationAboveNoise) {
  SacLearner learner(ProbeConfig(3000, 0), "", PointMassTask());
  learner.Learn();
  ASSERT_EQ(learner.space()->dim(), 4);
  Env env(learner.task(), learner.space());
  const ObservedRange range = RangeOf(learner.buffer());
  ProbeOptions opt;
  opt.episodes = 10;
  opt.threshold = 0.05;
  opt.per_dimension = true;
  const ProbeResult r = DropoutPermutationTest(learner.DeterministicPolicy(), env, *learner.space(), range, opt);

  std::printf("probe: base %.3f", r.base_score);
  for (const ChannelImportance& c : r.channels) {
    std::printf(" | %s %+.3f (stderr %.3f)", c.channel.c_str(), c.importance, c.diff_stderr);
    for (size_t k = 0; k < c.dim_importance.size(); ++k)
      std::printf(" %s %+.3f", c.dim_labels[k].c_str(), c.dim_importance[k]);
  }
  std::printf("\n");

  // The policy learned the task: far better than doing nothing (about -50/3).
  EXPECT_GT(r.base_score, -5.0);
  ASSERT_EQ(r.channels.size(), 2u);
  ASSERT_EQ(r.channels[0].channel, "oai");
  ASSERT_EQ(r.channels[1].channel, "noise");
  EXPECT_GT(r.channels[0].importance, 0.2) << "the task's own observation must be important";
  EXPECT_LT(std::abs(r.channels[1].importance), 0.05) << "the noise must be unimportant";
  EXPECT_EQ(r.removed, std::vector<std::string>{"noise"});
  // Per dimension: the position drives the policy; no noise dimension matters.
  ASSERT_EQ(r.channels[0].dim_labels, (std::vector<std::string>{"qpos[x]", "qvel[x]"}));
  EXPECT_GT(r.channels[0].dim_importance[0], 0.2);
  ASSERT_EQ(r.channels[1].dim_importance.size(), 2u);
  for (double v : r.channels[1].dim_importance) EXPECT_LT(std::abs(v), 0.05);
}

}  // namespace
}  // namespace obspace

namespace obspace {
namespace {

// ProbeOptions::corruption: the same trained policy (same seed) probed with
// every channel noisier scores differently from the clean probe, which a
// second clean probe repeats exactly; the layout (channels) is the same.
TEST(ProbeRealTest, ImportanceUnderAChosenCorruption) {
  TrainConfig base;
  base.task = "inverted_double_pendulum";
  base.test_episodes = 0;
  base.sac.hidden = {32, 32};
  base.sac.learning_starts = 200;
  ProbeOptions popt;
  popt.episodes = 2;
  const SpaceSpec rs = ParseSpaceSpec("rs");
  const ProbeResult clean = TrainAndProbe(base, rs, 3, 0.1, 600, popt);
  const ProbeResult again = TrainAndProbe(base, rs, 3, 0.1, 600, popt);
  popt.corruption = ParseSpaceSpec("t(noise=0.5)").channels.at(0).options.corruption;
  const ProbeResult noisy = TrainAndProbe(base, rs, 3, 0.1, 600, popt);
  EXPECT_EQ(clean.base_score, again.base_score);
  EXPECT_NE(clean.base_score, noisy.base_score);
  ASSERT_EQ(clean.channels.size(), noisy.channels.size());
  for (size_t c = 0; c < clean.channels.size(); ++c) EXPECT_EQ(clean.channels[c].channel, noisy.channels[c].channel);
}

}  // namespace
}  // namespace obspace
