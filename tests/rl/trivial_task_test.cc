// SAC learns a trivial continuous task in seconds: a 1-D point mass that must
// be driven to the origin. The thresholds are set from returns computed here
// (zero and random policies) and from an analytic bound on the optimum, and a
// learner with a negligible step size is shown not to pass them.
//
// The task and PointMassConfig() are in tests/common/point_mass.h.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/tasks/task.h"
#include "obspace/util/rng.h"
#include "common/point_mass.h"

namespace obspace {


namespace {

constexpr int kEvalEpisodes = 10;
constexpr uint64_t kEvalSeed = 777;

// Lower bound on the cost (-return) of any policy for one start x0: the mass
// moves at most kMaxStep per step, so after k steps |x| >= |x0| - k kMaxStep.
// Used to show the learning threshold is reachable, i.e. not vacuous.
double OptimalCostLowerBound(double x0) {
  constexpr double kMaxStep = 0.1 + 1e-9;  // 2 m/s * 0.05 s (terminal speed; never exceeded from rest)
  double cost = 0.0;
  for (int k = 1; k <= kPointMassSteps; ++k) {
    const double x = std::max(0.0, std::abs(x0) - k * kMaxStep);
    cost += x * x;
  }
  return cost;
}

TEST(PointMassTask, EpisodesAreAlwaysTruncatedNeverTerminated) {
  Env env(PointMassTask());
  ASSERT_EQ(env.obs_dim(), 2);
  ASSERT_EQ(env.action_dim(), 1);
  env.Reset(3);
  Rng rng(1);
  std::vector<float> a(1);
  for (int t = 1; t <= kPointMassSteps; ++t) {
    a[0] = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const StepResult r = env.Step(a);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.truncated, t == kPointMassSteps) << "step " << t;
    EXPECT_LE(r.reward, 0.0);
  }
}

TEST(PointMassTask, FullThrottleMovesAtMostATenthPerStep) {
  // Backs the speed limit assumed by OptimalCostLowerBound.
  Env env(PointMassTask());
  const double x0 = env.Reset(0)[0];
  // Towards the far limit (>= 2 away), so the joint limit is never reached.
  const float dir = x0 > 0 ? -1.0f : 1.0f;
  const std::vector<float> a = {dir};
  double x = x0;
  for (int t = 0; t < 15; ++t) {
    const StepResult r = env.Step(a);
    const double moved = dir * (r.observation[0] - x);
    EXPECT_LE(moved, 0.1 + 1e-9) << "step " << t;
    EXPECT_GT(moved, 0.0) << "step " << t;
    x = r.observation[0];
  }
  EXPECT_GT(dir * (x - x0), 1.0) << "full throttle should cross the unit range within 15 steps";
}

// Trains SAC on the point mass and returns the deterministic policy's
// evaluation on kEvalEpisodes fixed starts.
EvalResult TrainAndEvaluate(double learning_rate, uint64_t seed, const std::string& backend = "fused") {
  TrainConfig cfg = PointMassConfig(4000, seed);
  cfg.sac.learning_rate = learning_rate;
  cfg.sac.backend = backend;
  SacLearner learner(cfg, "", PointMassTask());
  learner.Learn();
  Env env(learner.task(), learner.space());
  return EvaluatePolicy(learner.DeterministicPolicy(), env, kEvalEpisodes, kEvalSeed);
}

class PointMassLearning : public testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    auto task = PointMassTask();
    Env env(task);
    zero_ = EvaluatePolicy([](std::span<const float>, std::span<float> a) { a[0] = 0.0f; }, env,
                           kEvalEpisodes, kEvalSeed);
    Rng rng(99);
    random_ = EvaluatePolicy(
        [&](std::span<const float>, std::span<float> a) { a[0] = static_cast<float>(rng.Uniform(-1.0, 1.0)); },
        env, kEvalEpisodes, kEvalSeed);
    // The same starts as the evaluations (reset noise is the first draw).
    bound_ = 0.0;
    for (int i = 0; i < kEvalEpisodes; ++i) {
      Rng r(kEvalSeed + i);
      bound_ -= OptimalCostLowerBound(r.Uniform(-1.0, 1.0)) / kEvalEpisodes;
    }
  }
  // Success: keep at most 20% of the cost of doing nothing.
  static double Threshold() { return 0.2 * zero_.mean; }

  static EvalResult zero_, random_;
  static double bound_;  // upper bound on any policy's mean return on these starts
};
EvalResult PointMassLearning::zero_;
EvalResult PointMassLearning::random_;
double PointMassLearning::bound_ = 0.0;

TEST_P(PointMassLearning, ThresholdIsMeaningful) {
  // Doing nothing costs x0^2 per step: -50 E[x0^2] = -50/3 in expectation.
  EXPECT_LT(zero_.mean, -5.0);
  EXPECT_LT(random_.mean, Threshold()) << "a random policy must not pass";
  // The optimum is well above the threshold, so passing is possible.
  EXPECT_GT(bound_, 0.5 * Threshold());
  // The bound is consistent with a hand-written controller on the same starts.
  Env env(PointMassTask());
  const EvalResult pd = EvaluatePolicy(
      [](std::span<const float> o, std::span<float> a) {
        a[0] = static_cast<float>(std::clamp(-20.0 * o[0] - 0.5 * o[1], -1.0, 1.0));
      },
      env, kEvalEpisodes, kEvalSeed);
  EXPECT_LE(pd.mean, bound_);
  EXPECT_GT(pd.mean, Threshold());
}

TEST_P(PointMassLearning, SacLearnsToReachTheOrigin) {
  const EvalResult trained = TrainAndEvaluate(1e-3, 0, GetParam());
  std::printf("point mass returns (%s): trained %.3f, zero %.3f, random %.3f, threshold %.3f, optimum <= %.3f\n",
              GetParam().c_str(), trained.mean, zero_.mean, random_.mean, Threshold(), bound_);
  EXPECT_GT(trained.mean, Threshold()) << "zero policy " << zero_.mean << ", random " << random_.mean;
  EXPECT_GT(trained.mean, random_.mean);
  EXPECT_LE(trained.mean, bound_ + 1e-9);
  // Every episode, not just the mean, ends near the origin.
  for (size_t i = 0; i < trained.returns.size(); ++i)
    EXPECT_GT(trained.returns[i], 0.5 * zero_.mean) << "episode " << i;
}

TEST_P(PointMassLearning, BrokenUpdateDoesNotPassTheThreshold) {
  // A step size of 1e-9 leaves the networks at their initialization: the same
  // loop, data and evaluation must then fail the bar SacLearnsToReachTheOrigin passes.
  const EvalResult broken = TrainAndEvaluate(1e-9, 0, GetParam());
  EXPECT_LT(broken.mean, Threshold());
}

INSTANTIATE_TEST_SUITE_P(Backends, PointMassLearning, testing::Values("fused", "torch"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

}  // namespace
}  // namespace obspace
