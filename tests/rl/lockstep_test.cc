// Lockstep training is a schedule only: each member of a group ends with the
// same episodes, evaluations, weights, optimizer state and noise stream as
// its own single-agent run with the same config (both backends, mixed seeds,
// spaces and network sizes), and a member that stops early leaves the others
// unchanged.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/lockstep.h"
#include "common/point_mass.h"

namespace obspace {
namespace {

TrainConfig Small(uint64_t seed, const std::string& backend) { return ShortPointMassConfig(500, seed, backend); }

void ExpectSameRun(SacLearner& a, SacLearner& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(a.steps_done(), b.steps_done());
  ASSERT_EQ(a.episodes().size(), b.episodes().size());
  for (size_t i = 0; i < a.episodes().size(); ++i) {
    EXPECT_EQ(a.episodes()[i].ret, b.episodes()[i].ret) << "episode " << i;
    EXPECT_EQ(a.episodes()[i].step, b.episodes()[i].step) << "episode " << i;
  }
  ASSERT_EQ(a.evaluations().size(), b.evaluations().size());
  for (size_t i = 0; i < a.evaluations().size(); ++i) EXPECT_EQ(a.evaluations()[i].returns, b.evaluations()[i].returns);
  const SacState sa = a.backend().ExportState(), sb = b.backend().ExportState();
  EXPECT_EQ(sa.actor, sb.actor);
  EXPECT_EQ(sa.critic, sb.critic);
  EXPECT_EQ(sa.critic_target, sb.critic_target);
  EXPECT_EQ(sa.actor_opt.v, sb.actor_opt.v);
  EXPECT_EQ(sa.log_alpha, sb.log_alpha);
  EXPECT_EQ(sa.num_updates, sb.num_updates);
  EXPECT_GT(sa.num_updates, 0);
}

std::unique_ptr<SacLearner> Make(const TrainConfig& cfg) {
  return std::make_unique<SacLearner>(cfg, "", PointMassTask());
}

TEST(Lockstep, EveryMemberEqualsItsSingleRun) {
  std::vector<TrainConfig> cfgs = {Small(1, "fused"), Small(2, "fused"), Small(3, "fused"),
                                   Small(4, "torch"), Small(5, "fused"), Small(6, "torch")};
  cfgs[1].sac.hidden = {16, 24};  // other networks
  cfgs[2].space = ParseSpaceSpec("oai,noise(dim=2)@h2");  // another observation space of the same task
  cfgs[2].sac.dropout = 0.1;
  // Asymmetric critics in both backends.
  for (int i : {4, 5}) cfgs[i].critic_space = ParseSpaceSpec("oai,noise(dim=3)");
  std::vector<std::unique_ptr<SacLearner>> single, group;
  std::vector<LockstepMember> members;
  for (const TrainConfig& c : cfgs) {
    single.push_back(Make(c));
    single.back()->Learn();
    group.push_back(Make(c));
    members.push_back({group.back().get(), nullptr});
  }
  const int64_t steps = LearnLockstep(members);
  EXPECT_EQ(steps, 6 * 500);
  for (size_t i = 0; i < cfgs.size(); ++i) ExpectSameRun(*single[i], *group[i], "member " + std::to_string(i));
  // And the members really are different runs.
  EXPECT_NE(single[0]->episodes()[5].ret, single[2]->episodes()[5].ret);
}

TEST(Lockstep, MemberStoppedEarlyLeavesTheOthersUnchanged) {
  struct StopAt : TrainCallback {
    int64_t at;
    explicit StopAt(int64_t s) : at(s) {}
    bool OnStep(int64_t step) override { return step < at; }
  } stop(250);
  auto a_single = Make(Small(7, "fused")), b_single = Make(Small(8, "fused"));
  StopAt stop_single(250);
  a_single->Learn(&stop_single);
  b_single->Learn();
  auto a = Make(Small(7, "fused")), b = Make(Small(8, "fused"));
  const std::vector<LockstepMember> members = {{a.get(), &stop}, {b.get(), nullptr}};
  EXPECT_EQ(LearnLockstep(members), 250 + 500);
  EXPECT_EQ(a->steps_done(), 250);
  ExpectSameRun(*a_single, *a, "stopped member");
  ExpectSameRun(*b_single, *b, "other member");
}

TEST(Lockstep, ResumedMemberContinuesItsOwnRun) {
  // A member that starts from a checkpoint (a killed group resumed) ends
  // where its uninterrupted single run ends.
  const TrainConfig cfg = Small(9, "fused");
  auto full = Make(cfg);
  full->Learn();
  auto half = Make(cfg);
  struct StopAt : TrainCallback {
    bool OnStep(int64_t step) override { return step < 300; }
  } stop;
  half->Learn(&stop);
  const std::string ckpt = ::testing::TempDir() + "/lockstep_resume.pt";
  half->SaveCheckpoint(ckpt);
  auto resumed = Make(cfg);
  resumed->LoadCheckpoint(ckpt);
  auto other = Make(Small(10, "fused"));
  const std::vector<LockstepMember> members = {{resumed.get(), nullptr}, {other.get(), nullptr}};
  EXPECT_EQ(LearnLockstep(members), 200 + 500);
  ExpectSameRun(*full, *resumed, "resumed member");
}

TEST(Lockstep, CompatibilityIsTaskStepsAndBackend) {
  const TrainConfig a = Small(1, "fused");
  TrainConfig b = Small(2, "fused");
  b.space = ParseSpaceSpec("oai,noise(dim=2)");
  b.sac.hidden = {8};
  EXPECT_TRUE(LockstepCompatible(a, b));
  TrainConfig c = a;
  c.total_steps = 400;
  EXPECT_FALSE(LockstepCompatible(a, c));
  TrainConfig d = a;
  d.sac.backend = "torch";
  EXPECT_FALSE(LockstepCompatible(a, d));
  TrainConfig e = a;
  e.task = a.task == "walker2d" ? "hopper" : "walker2d";
  EXPECT_FALSE(LockstepCompatible(a, e));
}

}  // namespace
}  // namespace obspace
