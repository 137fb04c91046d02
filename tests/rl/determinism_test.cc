// Same config and seed -> bit-identical training: episodes, evaluations and
// network parameters. A different seed gives a different run.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/torch/torch_sac.h"
#include "obspace/tasks/registry.h"
#include "common/point_mass.h"

namespace obspace {

// Defined in trivial_task_test.cc.

namespace {

TrainConfig SmallConfig(uint64_t seed) {
  // torch: the checks below read TorchSac's modules (fused: fused_sac_test.cc).
  return ShortPointMassConfig(600, seed, "torch");
}

std::unique_ptr<SacLearner> Train(const TrainConfig& cfg) {
  auto learner = std::make_unique<SacLearner>(cfg, "", PointMassTask());
  learner->Learn();
  return learner;
}

TorchSac& Torch(SacLearner& l) {
  auto* t = dynamic_cast<TorchSac*>(&l.backend());
  if (t == nullptr) throw std::logic_error("backend is not TorchSac");
  return *t;
}

std::vector<torch::Tensor> AllParams(SacLearner& l) {
  TorchSac& t = Torch(l);
  std::vector<torch::Tensor> out = t.actor()->parameters();
  for (const auto& p : t.critic()->parameters()) out.push_back(p);
  for (const auto& p : t.critic_target()->parameters()) out.push_back(p);
  out.push_back(t.log_alpha());
  return out;
}

bool SameParams(SacLearner& a, SacLearner& b) {
  const auto pa = AllParams(a), pb = AllParams(b);
  if (pa.size() != pb.size()) return false;
  for (size_t i = 0; i < pa.size(); ++i)
    if (!torch::equal(pa[i], pb[i])) return false;
  return true;
}

std::vector<double> Returns(const SacLearner& l) {
  std::vector<double> out;
  for (const EpisodeRecord& e : l.episodes()) out.push_back(e.ret);
  return out;
}

TEST(SacDeterminism, SameSeedGivesBitIdenticalRuns) {
  const TrainConfig cfg = SmallConfig(5);
  auto a = Train(cfg);
  auto b = Train(cfg);
  ASSERT_EQ(a->steps_done(), 600);
  ASSERT_GT(Torch(*a).num_updates(), 0);
  // 600 steps / 50 per episode.
  ASSERT_EQ(a->episodes().size(), 12u);
  ASSERT_EQ(a->episodes().size(), b->episodes().size());
  for (size_t i = 0; i < a->episodes().size(); ++i) {
    EXPECT_EQ(a->episodes()[i].ret, b->episodes()[i].ret) << "episode " << i;  // exact
    EXPECT_EQ(a->episodes()[i].step, b->episodes()[i].step);
    EXPECT_EQ(a->episodes()[i].length, b->episodes()[i].length);
  }
  ASSERT_EQ(a->evaluations().size(), 3u);
  ASSERT_EQ(b->evaluations().size(), 3u);
  for (size_t i = 0; i < a->evaluations().size(); ++i) {
    EXPECT_EQ(a->evaluations()[i].step, b->evaluations()[i].step);
    EXPECT_EQ(a->evaluations()[i].returns, b->evaluations()[i].returns) << "evaluation " << i;
  }
  ASSERT_EQ(a->log_rows().size(), b->log_rows().size());
  for (size_t i = 0; i < a->log_rows().size(); ++i) {
    EXPECT_EQ(a->log_rows()[i].train.critic_loss, b->log_rows()[i].train.critic_loss) << "row " << i;
    EXPECT_EQ(a->log_rows()[i].train.actor_loss, b->log_rows()[i].train.actor_loss) << "row " << i;
  }
  EXPECT_TRUE(SameParams(*a, *b));
}

TEST(SacDeterminism, DifferentSeedsDiffer) {
  auto a = Train(SmallConfig(5));
  auto b = Train(SmallConfig(6));
  EXPECT_NE(Returns(*a), Returns(*b));
  EXPECT_FALSE(torch::equal(Torch(*a).actor()->parameters()[0], Torch(*b).actor()->parameters()[0]));
  EXPECT_FALSE(SameParams(*a, *b));
}

TEST(SacDeterminism, DropoutRunsAreReproducibleToo) {
  // Dropout masks come from the learner's own generator, not a global one.
  TrainConfig cfg = SmallConfig(5);
  cfg.sac.dropout = 0.2;
  auto a = Train(cfg);
  SacLearner b_learner(cfg, "", PointMassTask());
  // Draws from LibTorch's global generator after construction: training must not use it.
  (void)torch::rand({100});
  b_learner.Learn();
  SacLearner* b = &b_learner;
  EXPECT_EQ(Returns(*a), Returns(*b));
  EXPECT_TRUE(SameParams(*a, *b));
}

}  // namespace
}  // namespace obspace
