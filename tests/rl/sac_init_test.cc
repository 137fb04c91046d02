// InitialSacState reproduces LibTorch's initialization of TorchSac exactly,
// so the fused engine can start without LibTorch and give the same runs.
#include "obspace/rl/sac_init.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "obspace/torch/torch_sac.h"

namespace obspace {
namespace {

struct Shape {
  int obs, act;
  std::vector<int> hidden;
  uint64_t seed;
};

void ExpectSameMoments(const AdamMoments& a, const AdamMoments& b, const std::string& what) {
  EXPECT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.m.size(), b.m.size()) << what;
  EXPECT_EQ(a.v.size(), b.v.size()) << what;
  for (float x : a.m) EXPECT_EQ(x, 0.0f) << what;
}

TEST(InitialSacState, EqualsLibTorchsInitializationBitForBit) {
  for (const Shape& sh : {Shape{11, 3, {256, 256}, 0}, Shape{11, 1, {64, 64}, 7}, Shape{17, 6, {256, 256}, 123456789},
                          Shape{5, 2, {32, 16, 8}, 1ull << 40 | 5}, Shape{3, 1, {4}, 42}}) {
    SacConfig cfg;
    cfg.hidden = sh.hidden;
    cfg.init_temperature = 0.3;
    const std::string where = "obs " + std::to_string(sh.obs) + " seed " + std::to_string(sh.seed);
    const SacState t = TorchSac(cfg, sh.obs, sh.act, sh.seed).ExportState();
    const SacState f = InitialSacState(cfg, sh.obs, sh.act, sh.seed);
    EXPECT_EQ(f.actor, t.actor) << where;
    EXPECT_EQ(f.critic, t.critic) << where;
    EXPECT_EQ(f.critic_target, t.critic_target) << where;
    EXPECT_EQ(f.log_alpha, t.log_alpha) << where;
    EXPECT_EQ(f.num_updates, t.num_updates) << where;
    ExpectSameMoments(f.actor_opt, t.actor_opt, where + " actor_opt");
    ExpectSameMoments(f.critic_opt, t.critic_opt, where + " critic_opt");
    ExpectSameMoments(f.alpha_opt, t.alpha_opt, where + " alpha_opt");
  }
}

TEST(InitialSacState, AsymmetricCriticEqualsLibTorchs) {
  SacConfig cfg;
  cfg.hidden = {64, 64};
  const SacState t = TorchSac(cfg, 15, 3, 9, 27).ExportState();
  const SacState f = InitialSacState(cfg, 15, 3, 9, 27);
  EXPECT_EQ(f.actor, t.actor);
  EXPECT_EQ(f.critic, t.critic);
  EXPECT_EQ(f.critic_target, t.critic_target);
  // The actor is that of the symmetric learner; the critics read 27 + 3 inputs.
  EXPECT_EQ(f.actor, InitialSacState(cfg, 15, 3, 9).actor);
  EXPECT_EQ(f.critic.size(), 2u * ((27 + 3) * 64 + 64 + 64 * 64 + 64 + 64 + 1));
}

TEST(InitialSacState, FixedEntropyCoefficientAndOtherSeeds) {
  SacConfig cfg;
  cfg.hidden = {64, 64};
  cfg.ent_coef = 0.2;
  EXPECT_EQ(InitialSacState(cfg, 11, 3, 5).log_alpha, TorchSac(cfg, 11, 3, 5).ExportState().log_alpha);
  EXPECT_NE(InitialSacState(cfg, 11, 3, 5).actor, InitialSacState(cfg, 11, 3, 6).actor);
}

}  // namespace
}  // namespace obspace
