// The Dropout-Permutation test (Algorithm 2's scoring half) with hand-written
// policies on a real env: a 1-D point mass observed through "oai" (x, xdot)
// and a 2-D noise probe. A policy that ignores a channel must give it
// importance exactly 0 (common random numbers make the returns identical),
// a channel it needs must score high, and one that misleads it must score
// below 0. Also RangeOf on small replay buffers.
#include "obspace/search/probe.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/tasks/task.h"
#include "obspace/util/rng.h"
#include "common/point_mass.h"

namespace obspace {
namespace {

// The task: tests/common/point_mass.h.

float Clamp1(double v) { return static_cast<float>(std::clamp(v, -1.0, 1.0)); }

// Reads x and xdot (offsets 0 and 1) only.
void PdPolicy(std::span<const float> o, std::span<float> a) { a[0] = Clamp1(-20.0 * o[0] - 0.5 * o[1]); }
// Reads x (offset 0) only.
void XOnlyPolicy(std::span<const float> o, std::span<float> a) { a[0] = Clamp1(-10.0 * o[0]); }

// The observed range of `env`'s observations under uniformly random actions
// (what SAC's warm-up fills its buffer with).
ObservedRange RandomRolloutRange(Env& env, int steps) {
  ReplayBuffer buf(steps, env.obs_dim(), env.action_dim());
  Rng rng(5);
  std::vector<float> obs(env.obs_dim()), a(env.action_dim());
  auto o = env.Reset(1);
  for (int t = 0; t < steps; ++t) {
    std::copy(o.begin(), o.end(), obs.begin());
    a[0] = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const StepResult r = env.Step(a);
    buf.Add(obs, a, r.reward, r.observation, r.terminated);
    o = (r.terminated || r.truncated) ? env.Reset() : r.observation;
  }
  return RangeOf(buf);
}

class ProbeTest : public testing::Test {
 protected:
  void Build(const std::string& space_text) {
    task_ = PointMassTask();
    space_ = ObservationSpace::Build(*task_, ParseSpaceSpec(space_text));
    env_ = std::make_unique<Env>(task_, space_);
    range_ = RandomRolloutRange(*env_, 2000);
  }
  void SetUp() override { Build("oai,noise(dim=2)"); }

  const ChannelImportance& Channel(const ProbeResult& r, const std::string& name) {
    for (const ChannelImportance& c : r.channels)
      if (c.channel == name) return c;
    ADD_FAILURE() << "no channel " << name;
    static const ChannelImportance none;
    return none;
  }

  std::shared_ptr<const TaskModel> task_;
  std::shared_ptr<const ObservationSpace> space_;
  std::unique_ptr<Env> env_;
  ObservedRange range_;
};

TEST_F(ProbeTest, RangeCoversTheRolloutObservations) {
  ASSERT_EQ(range_.lo.size(), 4u);
  ASSERT_EQ(range_.hi.size(), 4u);
  EXPECT_LT(range_.lo[0], -0.5);  // starts in [-1, 1], random actions
  EXPECT_GT(range_.hi[0], 0.5);
  EXPECT_LT(range_.lo[1], -0.5);
  EXPECT_GT(range_.hi[1], 0.5);
  for (int k = 2; k < 4; ++k) {  // noise in [-1, 1]
    EXPECT_GE(range_.lo[k], -1.0f);
    EXPECT_LT(range_.lo[k], -0.9f);
    EXPECT_LE(range_.hi[k], 1.0f);
    EXPECT_GT(range_.hi[k], 0.9f);
  }
}

TEST_F(ProbeTest, IgnoredChannelHasExactlyZeroImportance) {
  ProbeOptions opt;
  opt.episodes = 10;
  opt.threshold = 0.05;
  const ProbeResult r = DropoutPermutationTest(PdPolicy, *env_, *space_, range_, opt);

  // The base score is the plain evaluation on the probe's episode seeds.
  const EvalResult plain = EvaluatePolicy(PdPolicy, *env_, opt.episodes, opt.eval_seed);
  EXPECT_EQ(r.base_score, plain.mean);
  EXPECT_EQ(r.base_std, plain.std);
  EXPECT_LT(r.base_score, 0.0);

  ASSERT_EQ(r.channels.size(), 2u);
  EXPECT_EQ(r.channels[0].channel, "oai");  // space order
  EXPECT_EQ(r.channels[1].channel, "noise");
  const ChannelImportance& noise = r.channels[1];
  EXPECT_EQ(noise.importance, 0.0);
  EXPECT_EQ(noise.score, r.base_score);
  EXPECT_EQ(noise.diff_stderr, 0.0);

  const ChannelImportance& oai = r.channels[0];
  EXPECT_GT(oai.importance, 1.0) << "a PD controller fed random positions must do much worse";
  EXPECT_LT(oai.score, r.base_score);
  EXPECT_NEAR(oai.importance, (r.base_score - oai.score) / std::abs(r.base_score), 1e-12);
  EXPECT_GT(oai.diff_stderr, 0.0);
  EXPECT_LT(oai.diff_stderr, oai.importance);

  EXPECT_EQ(r.removed, std::vector<std::string>{"noise"});
  for (const ChannelImportance& c : r.channels) {
    EXPECT_TRUE(c.dim_importance.empty());
    EXPECT_TRUE(c.dim_labels.empty());
  }
}

TEST_F(ProbeTest, SameInputsGiveTheSameResult) {
  ProbeOptions opt;
  const ProbeResult a = DropoutPermutationTest(PdPolicy, *env_, *space_, range_, opt);
  const ProbeResult b = DropoutPermutationTest(PdPolicy, *env_, *space_, range_, opt);
  EXPECT_EQ(a.base_score, b.base_score);
  ASSERT_EQ(a.channels.size(), b.channels.size());
  for (size_t i = 0; i < a.channels.size(); ++i) EXPECT_EQ(a.channels[i].score, b.channels[i].score);
}

TEST_F(ProbeTest, PerDimensionScoresEachDimensionWithItsLabel) {
  ProbeOptions opt;
  opt.per_dimension = true;
  // This policy reads x but not xdot.
  const ProbeResult r = DropoutPermutationTest(XOnlyPolicy, *env_, *space_, range_, opt);
  const ChannelImportance& oai = Channel(r, "oai");
  ASSERT_EQ(oai.dim_importance.size(), 2u);
  EXPECT_EQ(oai.dim_labels, (std::vector<std::string>{"qpos[x]", "qvel[x]"}));
  EXPECT_GT(oai.dim_importance[0], 1.0);
  EXPECT_EQ(oai.dim_importance[1], 0.0);
  // Randomizing the whole channel hurts at least as much as x alone here
  // (xdot is unused, so they are the same perturbation of what the policy reads).
  EXPECT_GT(oai.importance, 1.0);

  const ChannelImportance& noise = Channel(r, "noise");
  ASSERT_EQ(noise.dim_importance.size(), 2u);
  EXPECT_EQ(noise.dim_labels, (std::vector<std::string>{"noise[0]", "noise[1]"}));
  EXPECT_EQ(noise.dim_importance[0], 0.0);
  EXPECT_EQ(noise.dim_importance[1], 0.0);
  EXPECT_EQ(r.removed, std::vector<std::string>{"noise"});
}

TEST_F(ProbeTest, PermutedRunsSeeTheSameNoiseAsTheBaseRun) {
  // This policy reacts to the noise probe. Randomizing xdot, which it does
  // not read, changes nothing only if every permuted run replays the base
  // run's starts and noise values (common random numbers).
  const Policy noisy = [](std::span<const float> o, std::span<float> a) {
    a[0] = Clamp1(-10.0 * o[0] + 0.3 * o[2] - 0.2 * o[3]);
  };
  ProbeOptions opt;
  opt.per_dimension = true;
  const ProbeResult r = DropoutPermutationTest(noisy, *env_, *space_, range_, opt);
  const ChannelImportance& oai = Channel(r, "oai");
  ASSERT_EQ(oai.dim_importance.size(), 2u);
  EXPECT_EQ(oai.dim_importance[1], 0.0);
  EXPECT_GT(oai.dim_importance[0], 1.0);
  // The noise is now read, so randomizing it does change the returns.
  const ChannelImportance& noise = Channel(r, "noise");
  EXPECT_NE(noise.score, r.base_score);
  EXPECT_GT(noise.diff_stderr, 0.0);
}

TEST_F(ProbeTest, ChannelIsRandomizedInEveryHistoryLag) {
  Build("oai,noise(dim=2)@h2");
  const std::vector<const ChannelSlice*> slices = space_->Find("oai");
  ASSERT_EQ(slices.size(), 2u);
  ASSERT_EQ(slices[1]->lag, 1);
  const int lagged_x = slices[1]->offset;
  // Drives on the previous frame's x only.
  const Policy lagged = [lagged_x](std::span<const float> o, std::span<float> a) {
    a[0] = Clamp1(-10.0 * o[lagged_x]);
  };
  ProbeOptions opt;
  opt.per_dimension = true;
  const ProbeResult r = DropoutPermutationTest(lagged, *env_, *space_, range_, opt);
  const ChannelImportance& oai = Channel(r, "oai");
  EXPECT_GT(oai.importance, 1.0) << "x@t-1 must be randomized with the channel";
  ASSERT_EQ(oai.dim_importance.size(), 2u) << "one value per base dimension, not per lag";
  EXPECT_EQ(oai.dim_labels, (std::vector<std::string>{"qpos[x]", "qvel[x]"}));
  EXPECT_GT(oai.dim_importance[0], 1.0);
  EXPECT_EQ(oai.dim_importance[1], 0.0);
  EXPECT_EQ(Channel(r, "noise").importance, 0.0);
}

TEST_F(ProbeTest, MisleadingChannelGetsNegativeImportance) {
  // The policy adds noise[0] to its position estimate, which hurts. Its
  // observed range is a single value, 0, so randomizing it feeds 0 and the
  // policy becomes the clean controller: better without the channel.
  ObservedRange range = range_;
  range.lo[2] = range.hi[2] = 0.0f;
  const Policy misled = [](std::span<const float> o, std::span<float> a) {
    a[0] = Clamp1(-10.0 * (o[0] + 0.5 * o[2]));
  };
  ProbeOptions opt;
  const ProbeResult r = DropoutPermutationTest(misled, *env_, *space_, range, opt);
  const ChannelImportance& noise = Channel(r, "noise");
  EXPECT_GT(noise.score, r.base_score);
  EXPECT_LT(noise.importance, -0.1);
  EXPECT_GT(Channel(r, "oai").importance, 0.5);
  // Below the threshold: removed, like an unnecessary channel.
  EXPECT_EQ(r.removed, std::vector<std::string>{"noise"});
  // Randomizing it equals running the clean controller on the same starts.
  const EvalResult clean = EvaluatePolicy(XOnlyPolicy, *env_, opt.episodes, opt.eval_seed);
  EXPECT_NEAR(noise.score, clean.mean, 1e-9);
}

TEST_F(ProbeTest, ThresholdDecidesRemoval) {
  ProbeOptions opt;
  opt.threshold = -1.0;  // nothing scores below -1 here
  EXPECT_TRUE(DropoutPermutationTest(PdPolicy, *env_, *space_, range_, opt).removed.empty());
  opt.threshold = 1e9;  // everything does
  EXPECT_EQ(DropoutPermutationTest(PdPolicy, *env_, *space_, range_, opt).removed,
            (std::vector<std::string>{"oai", "noise"}));
}

// ---------------------------------------------------------------------------

TEST(RangeOfTest, PerDimensionMinAndMaxOfStoredObservations) {
  // 3 of 8 rows used; the values exclude 0, so the unused (zero) rows would show.
  ReplayBuffer buf(8, 2, 1);
  const std::vector<float> a = {0.0f};
  const std::vector<float> next = {100.0f, -100.0f};  // next_obs is not an observation "seen"
  buf.Add(std::vector<float>{1.0f, -2.0f}, a, 0.0, next, false);
  buf.Add(std::vector<float>{3.0f, -5.0f}, a, 0.0, next, false);
  buf.Add(std::vector<float>{0.5f, -0.25f}, a, 0.0, next, true);
  const ObservedRange r = RangeOf(buf);
  EXPECT_EQ(r.lo, (std::vector<float>{0.5f, -5.0f}));
  EXPECT_EQ(r.hi, (std::vector<float>{3.0f, -0.25f}));
}

TEST(RangeOfTest, OnlyTheLiveRowsOfAWrappedBuffer) {
  ReplayBuffer buf(2, 1, 1);
  const std::vector<float> a = {0.0f};
  for (float v : {50.0f, 1.0f, 2.0f}) buf.Add(std::vector<float>{v}, a, 0.0, std::vector<float>{v}, false);
  ASSERT_EQ(buf.size(), 2);
  const ObservedRange r = RangeOf(buf);
  EXPECT_EQ(r.lo, std::vector<float>{1.0f});
  EXPECT_EQ(r.hi, std::vector<float>{2.0f});
}

TEST(RangeOfTest, EmptyBufferGivesZeros) {
  ReplayBuffer buf(4, 3, 1);
  const ObservedRange r = RangeOf(buf);
  EXPECT_EQ(r.lo, (std::vector<float>{0.0f, 0.0f, 0.0f}));
  EXPECT_EQ(r.hi, (std::vector<float>{0.0f, 0.0f, 0.0f}));
}

}  // namespace
}  // namespace obspace
