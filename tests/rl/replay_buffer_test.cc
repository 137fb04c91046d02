// ReplayBuffer: aligned rows, wrap-around, uniform sampling of filled rows, and
// the learner storing time-limit truncations as not terminated.
#include "obspace/rl/replay_buffer.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"
#include "common/point_mass.h"

namespace obspace {

// Defined in trivial_task_test.cc.

namespace {

constexpr int kObs = 3, kAct = 2;

// Transition i: obs = (i, i+0.25, i+0.5), action = (-i, -i-0.5), reward = 10 i,
// next_obs = obs + 1, terminated = i odd.
void AddNumbered(ReplayBuffer& rb, int i) {
  const std::vector<float> obs = {float(i), i + 0.25f, i + 0.5f};
  const std::vector<float> next = {i + 1.0f, i + 1.25f, i + 1.5f};
  const std::vector<float> act = {-float(i), -i - 0.5f};
  rb.Add(obs, act, 10.0 * i, next, i % 2 == 1);
}

// Checks that every row of `b` is one numbered transition and returns its numbers.
std::vector<int> CheckRows(const Batch& b) {
  std::vector<int> ids;
  for (int r = 0; r < b.size; ++r) {
    const float* o = &b.obs[r * kObs];
    const float* n = &b.next_obs[r * kObs];
    const float* a = &b.actions[r * kAct];
    const int i = static_cast<int>(o[0]);
    EXPECT_EQ(o[0], float(i));
    EXPECT_EQ(o[1], i + 0.25f);
    EXPECT_EQ(o[2], i + 0.5f);
    EXPECT_EQ(n[0], i + 1.0f);
    EXPECT_EQ(n[1], i + 1.25f);
    EXPECT_EQ(n[2], i + 1.5f);
    EXPECT_EQ(a[0], -float(i));
    EXPECT_EQ(a[1], -i - 0.5f);
    EXPECT_EQ(b.rewards[r], 10.0f * i);
    EXPECT_EQ(b.terminated[r], i % 2 == 1 ? 1.0f : 0.0f);
    ids.push_back(i);
  }
  return ids;
}

TEST(ReplayBuffer, RowsStayAligned) {
  ReplayBuffer rb(100, kObs, kAct);
  for (int i = 0; i < 37; ++i) AddNumbered(rb, i);
  EXPECT_EQ(rb.size(), 37);
  EXPECT_FALSE(rb.full());
  Batch b;
  b.Resize(256, kObs, kAct);
  Rng rng(1);
  rb.Sample(rng, b);
  const std::vector<int> ids = CheckRows(b);
  const std::set<int> seen(ids.begin(), ids.end());
  // Only written rows are sampled (unwritten rows are zeros, i.e. id 0 with
  // wrong next_obs, which CheckRows would flag).
  EXPECT_GE(*seen.begin(), 0);
  EXPECT_LE(*seen.rbegin(), 36);
  EXPECT_GT(seen.size(), 30u) << "256 draws from 37 rows should hit nearly all";
}

TEST(ReplayBuffer, WrapsAroundAtCapacity) {
  ReplayBuffer rb(4, kObs, kAct);
  for (int i = 0; i < 6; ++i) AddNumbered(rb, i);
  EXPECT_EQ(rb.size(), 4);
  EXPECT_TRUE(rb.full());
  EXPECT_EQ(rb.pos(), 2);
  // Rows 0 and 1 were overwritten by transitions 4 and 5.
  EXPECT_EQ(rb.obs()[0 * kObs], 4.0f);
  EXPECT_EQ(rb.obs()[1 * kObs], 5.0f);
  EXPECT_EQ(rb.obs()[2 * kObs], 2.0f);
  EXPECT_EQ(rb.obs()[3 * kObs], 3.0f);
  Batch b;
  b.Resize(400, kObs, kAct);
  Rng rng(2);
  rb.Sample(rng, b);
  const std::vector<int> ids = CheckRows(b);
  EXPECT_EQ(std::set<int>(ids.begin(), ids.end()), (std::set<int>{2, 3, 4, 5}));
}

TEST(ReplayBuffer, SamplesUniformly) {
  constexpr int kRows = 10, kDraws = 100000;
  ReplayBuffer rb(kRows, kObs, kAct);
  for (int i = 0; i < kRows; ++i) AddNumbered(rb, i);
  Batch b;
  b.Resize(kDraws, kObs, kAct);
  Rng rng(3);
  rb.Sample(rng, b);
  std::vector<int> count(kRows, 0);
  for (int r = 0; r < kDraws; ++r) ++count.at(static_cast<int>(b.obs[r * kObs]));
  // Binomial(1e5, 0.1): sd ~95; allow 5 sd.
  const double sd = std::sqrt(kDraws * 0.1 * 0.9);
  for (int i = 0; i < kRows; ++i) EXPECT_NEAR(count[i], kDraws / kRows, 5 * sd) << "row " << i;
}

TEST(ReplayBuffer, SameRngSameBatch) {
  ReplayBuffer rb(50, kObs, kAct);
  for (int i = 0; i < 50; ++i) AddNumbered(rb, i);
  Batch a, c;
  a.Resize(32, kObs, kAct);
  c.Resize(32, kObs, kAct);
  Rng r1(4), r2(4);
  rb.Sample(r1, a);
  rb.Sample(r2, c);
  EXPECT_EQ(a.obs, c.obs);
  rb.Sample(r1, a);
  EXPECT_NE(a.obs, c.obs) << "the stream advances";
}

// The buffer's own checkpoint entries: with the same capacity the ring comes
// back as it was (the same minibatches from the same RNG state); with a
// smaller one the newest rows are kept, in time order.
TEST(ReplayBuffer, SaveLoadKeepsTheRingOrTheNewestRows) {
  ReplayBuffer rb(6, kObs, kAct);
  for (int i = 0; i < 9; ++i) AddNumbered(rb, i);  // wrapped: rows 6,7,8,3,4,5
  TensorArchive ar("test");
  rb.Save(ar);
  const TensorArchive back = TensorArchive::Parse(ar.Serialize(), "rb.test");

  ReplayBuffer same(6, kObs, kAct);
  same.Load(back);
  EXPECT_EQ(same.pos(), rb.pos());
  EXPECT_EQ(same.full(), rb.full());
  Batch a, c;
  a.Resize(64, kObs, kAct);
  c.Resize(64, kObs, kAct);
  Rng r1(9), r2(9);
  rb.Sample(r1, a);
  same.Sample(r2, c);
  EXPECT_EQ(a.obs, c.obs);
  EXPECT_EQ(a.rewards, c.rewards);

  ReplayBuffer small(4, kObs, kAct);
  small.Load(back);
  EXPECT_TRUE(small.full());
  EXPECT_EQ(small.pos(), 0);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(small.obs()[k * kObs], 5.0f + k) << "row " << k;  // 5,6,7,8

  ReplayBuffer larger(10, kObs, kAct);
  larger.Load(back);
  EXPECT_EQ(larger.size(), 6);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(larger.obs()[k * kObs], 3.0f + k) << "row " << k;  // 3..8

  ReplayBuffer other(6, kObs + 1, kAct);
  EXPECT_THROW(other.Load(back), std::invalid_argument);
}

TEST(ReplayBuffer, CriticRowsTravelWithTheirTransition) {
  // An asymmetric critic's rows: (100 i, 100 i + 1) now, (100 i + 50, ..) next.
  constexpr int kCritic = 2;
  ReplayBuffer rb(5, kObs, kAct, kCritic);
  auto add = [&](int i) {
    const std::vector<float> obs = {float(i), i + 0.25f, i + 0.5f}, next = {i + 1.0f, i + 1.25f, i + 1.5f};
    const std::vector<float> act = {-float(i), -i - 0.5f};
    const std::vector<float> c = {100.0f * i, 100.0f * i + 1}, cn = {100.0f * i + 50, 100.0f * i + 51};
    rb.Add(obs, act, 10.0 * i, next, i % 2 == 1, c, cn);
  };
  for (int i = 0; i < 8; ++i) add(i);  // wrapped
  auto check = [&](const Batch& b) {
    ASSERT_EQ(b.critic_dim, kCritic);
    for (int r = 0; r < b.size; ++r) {
      const int i = static_cast<int>(b.obs[r * kObs]);
      EXPECT_EQ(b.critic_obs[r * kCritic], 100.0f * i);
      EXPECT_EQ(b.critic_obs[r * kCritic + 1], 100.0f * i + 1);
      EXPECT_EQ(b.critic_next_obs[r * kCritic], 100.0f * i + 50);
      EXPECT_EQ(b.critic_next_obs[r * kCritic + 1], 100.0f * i + 51);
    }
    CheckRows(b);
  };
  Batch b;
  b.Resize(64, kObs, kAct);  // no critic rows asked for: Sample sizes them
  Rng rng(3);
  rb.Sample(rng, b);
  check(b);
  // Checkpoint round trip, same and smaller capacity.
  TensorArchive ar("test");
  rb.Save(ar);
  const TensorArchive back = TensorArchive::Parse(ar.Serialize(), "rb.test");
  for (int64_t cap : {5, 3}) {
    ReplayBuffer again(cap, kObs, kAct, kCritic);
    again.Load(back);
    Batch c;
    c.Resize(64, kObs, kAct, kCritic);
    again.Sample(rng, c);
    check(c);
  }
  // A buffer without critic rows, or with another width, refuses the file.
  ReplayBuffer wider(5, kObs, kAct, 3);
  EXPECT_THROW(wider.Load(back), std::invalid_argument);
  // The critic's rows are required.
  const std::vector<float> o = {0, 0, 0}, a = {0, 0};
  EXPECT_THROW(rb.Add(o, a, 0.0, o, false), std::invalid_argument);
}

TEST(ReplayBuffer, StoresTheGivenTerminatedFlag) {
  ReplayBuffer rb(2, 1, 1);
  const std::vector<float> o = {1.0f}, a = {0.0f};
  rb.Add(o, a, 0.0, o, false);
  rb.Add(o, a, 0.0, o, true);
  EXPECT_EQ(rb.terminated()[0], 0.0f);
  EXPECT_EQ(rb.terminated()[1], 1.0f);
}

TEST(ReplayBuffer, BadUse) {
  EXPECT_THROW(ReplayBuffer(0, kObs, kAct), std::invalid_argument);
  ReplayBuffer rb(3, kObs, kAct);
  Batch b;
  b.Resize(1, kObs, kAct);
  Rng rng(0);
  EXPECT_THROW(rb.Sample(rng, b), std::logic_error);
}

// Terminated flags of the learner's replay buffer, read from its checkpoint
// (the buffer is not otherwise exposed).
std::vector<float> StoredTerminated(const SacLearner& learner, const std::string& name) {
  const std::string path = testing::TempDir() + "obspace_rl_rb_" + name;
  learner.SaveCheckpoint(path);
  std::vector<float> t = TensorArchive::ReadFile(path).F32("rb_terminated");
  std::filesystem::remove(path);
  return t;
}

TEST(LearnerReplay, TimeLimitTruncationIsStoredAsNotTerminated) {
  // The point mass never terminates; every episode ends by the time limit.
  TrainConfig cfg = PointMassConfig(300, 0);
  cfg.sac.learning_starts = 300;  // random actions only: this is about the buffer
  SacLearner learner(cfg, "", PointMassTask());
  learner.Learn();
  ASSERT_EQ(learner.episodes().size(), 6u);
  for (const EpisodeRecord& e : learner.episodes()) EXPECT_FALSE(e.terminated);
  const std::vector<float> term = StoredTerminated(learner, "pm.pt");
  ASSERT_EQ(term.size(), 300u);
  for (size_t i = 0; i < term.size(); ++i) EXPECT_EQ(term[i], 0.0f) << "row " << i;
}

TEST(LearnerReplay, TerminationsAreStoredOncePerTerminatedEpisode) {
  // Hopper under random actions falls: each terminated episode leaves exactly
  // one terminated row (its last transition); truncated ones leave none.
  TrainConfig cfg;
  cfg.task = "hopper";
  cfg.total_steps = 400;
  cfg.eval_freq = 0;
  cfg.test_episodes = 0;
  cfg.checkpoint_freq = 0;
  cfg.sac.learning_starts = 400;
  cfg.sac.hidden = {16};
  SacLearner learner(cfg);
  learner.Learn();
  int64_t terminated = 0;
  for (const EpisodeRecord& e : learner.episodes()) terminated += e.terminated ? 1 : 0;
  ASSERT_GT(terminated, 2);
  const std::vector<float> term = StoredTerminated(learner, "hopper.pt");
  ASSERT_EQ(term.size(), 400u);
  double ones = 0;
  for (float v : term) {
    EXPECT_TRUE(v == 0.0f || v == 1.0f);
    ones += v;
  }
  EXPECT_EQ(ones, terminated);
  // The row of each terminated episode's last step (rows are in step order).
  for (const EpisodeRecord& e : learner.episodes()) {
    if (e.terminated) {
      EXPECT_EQ(term[e.step - 1], 1.0f) << "episode ending at step " << e.step;
    }
  }
}

}  // namespace
}  // namespace obspace
