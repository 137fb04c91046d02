// TorchSac: the fast single-observation acting path against LibTorch's own
// forward, dropout train/eval behaviour, the update's bookkeeping (finite
// losses, Polyak targets, requires_grad) and Save/Load.
#include "common/backend_util.h"
#include "obspace/torch/torch_sac.h"

#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

constexpr int kObsDim = 11;
constexpr int kActDim = 3;

SacConfig Config(std::vector<int> hidden) {
  SacConfig c;
  c.hidden = std::move(hidden);
  return c;
}

std::vector<float> RandomObs(Rng& rng, int n = kObsDim) {
  std::vector<float> o(n);
  for (float& v : o) v = static_cast<float>(2.0 * rng.Normal());
  return o;
}

torch::Tensor AsRow(const std::vector<float>& v) {
  return torch::from_blob(const_cast<float*>(v.data()), {1, static_cast<int64_t>(v.size())}, torch::kFloat32)
      .clone();
}

// A random minibatch with some terminations.
Batch RandomBatch(Rng& rng, int b = 64) { return testing_util::RandomBatch(rng, b, kObsDim, kActDim); }

std::vector<torch::Tensor> Clone(const std::vector<torch::Tensor>& ps) {
  std::vector<torch::Tensor> out;
  for (const auto& p : ps) out.push_back(p.detach().clone());
  return out;
}

bool AllEqual(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!torch::equal(a[i], b[i])) return false;
  return true;
}

double MaxAbsDiff(const std::vector<torch::Tensor>& a, const std::vector<torch::Tensor>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, (a[i] - b[i]).abs().max().item<double>());
  return m;
}

// Act(deterministic) == tanh(mean) of ActorForwardEval, on `n` random observations.
void ExpectActMatchesForward(TorchSac& sac, Rng& rng, int n = 20) {
  Rng unused(0);
  std::vector<float> a(kActDim);
  for (int k = 0; k < n; ++k) {
    const std::vector<float> obs = RandomObs(rng);
    sac.Act(obs, /*deterministic=*/true, unused, a);
    const torch::Tensor ref = torch::tanh(sac.ActorForwardEval(AsRow(obs)).first);
    for (int i = 0; i < kActDim; ++i)
      EXPECT_NEAR(a[i], ref[0][i].item<float>(), 1e-5) << "obs " << k << " dim " << i;
  }
}

using testing_util::LoadFromString;
using testing_util::SaveToString;

class ActMatchesForward : public testing::TestWithParam<std::vector<int>> {};

TEST_P(ActMatchesForward, Deterministic) {
  TorchSac sac(Config(GetParam()), kObsDim, kActDim, 1);
  Rng rng(10);
  ExpectActMatchesForward(sac, rng);
}

TEST_P(ActMatchesForward, Stochastic) {
  TorchSac sac(Config(GetParam()), kObsDim, kActDim, 1);
  Rng obs_rng(11), rng(12);
  std::vector<float> a(kActDim), det(kActDim);
  Rng unused(0);
  for (int k = 0; k < 20; ++k) {
    const std::vector<float> obs = RandomObs(obs_rng);
    Rng copy = rng;  // the noise Act will draw, one N(0,1) per action dim in order
    sac.Act(obs, /*deterministic=*/false, rng, a);
    const auto [mean, log_std] = sac.ActorForwardEval(AsRow(obs));
    for (int i = 0; i < kActDim; ++i) {
      const double z = copy.Normal();
      const double ref = std::tanh(mean[0][i].item<double>() + std::exp(log_std[0][i].item<double>()) * z);
      EXPECT_NEAR(a[i], ref, 1e-5) << "obs " << k << " dim " << i;
    }
    EXPECT_EQ(copy.state(), rng.state()) << "Act must draw exactly act_dim normals";
    sac.Act(obs, /*deterministic=*/true, unused, det);
    EXPECT_NE(a, det);
  }
}

INSTANTIATE_TEST_SUITE_P(Hidden, ActMatchesForward,
                         testing::Values(std::vector<int>{256, 256}, std::vector<int>{64, 64},
                                         std::vector<int>{32, 16, 8}, std::vector<int>{16}));

TEST(TorchSac, StochasticActUsesTheClampedLogStd) {
  // Clamp [1, 1.5]: the initial log std (near 0) is clamped up to 1.
  SacConfig cfg = Config({64, 64});
  cfg.log_std_min = 1.0;
  cfg.log_std_max = 1.5;
  TorchSac sac(cfg, kObsDim, kActDim, 2);
  Rng obs_rng(3), rng(4);
  std::vector<float> a(kActDim);
  for (int k = 0; k < 10; ++k) {
    const std::vector<float> obs = RandomObs(obs_rng);
    Rng copy = rng;
    sac.Act(obs, false, rng, a);
    const auto [mean, log_std] = sac.ActorForwardEval(AsRow(obs));
    EXPECT_GE(log_std.min().item<float>(), 1.0f);
    EXPECT_LE(log_std.max().item<float>(), 1.5f);
    for (int i = 0; i < kActDim; ++i) {
      const double ref = std::tanh(mean[0][i].item<double>() + std::exp(log_std[0][i].item<double>()) * copy.Normal());
      EXPECT_NEAR(a[i], ref, 1e-5);
    }
  }
}

TEST(TorchSac, ActStaysCorrectAfterUpdates) {
  TorchSac sac(Config({64, 64}), kObsDim, kActDim, 5);
  const auto before = Clone(sac.actor()->parameters());
  Rng rng(6);
  for (int k = 0; k < 5; ++k) sac.Update(RandomBatch(rng));
  EXPECT_EQ(sac.num_updates(), 5);
  ASSERT_FALSE(AllEqual(before, Clone(sac.actor()->parameters()))) << "updates must change the actor";
  ExpectActMatchesForward(sac, rng);
}

TEST(TorchSac, SaveLoadIntoAFreshLearner) {
  TorchSac a(Config({64, 64}), kObsDim, kActDim, 7);
  Rng rng(8);
  for (int k = 0; k < 3; ++k) a.Update(RandomBatch(rng));
  const std::string bytes = SaveToString(a);

  TorchSac b(Config({64, 64}), kObsDim, kActDim, 99);  // other initial weights
  ASSERT_FALSE(AllEqual(Clone(a.actor()->parameters()), Clone(b.actor()->parameters())));
  LoadFromString(b, bytes);
  EXPECT_EQ(b.num_updates(), 3);
  EXPECT_TRUE(AllEqual(Clone(a.actor()->parameters()), Clone(b.actor()->parameters())));
  EXPECT_TRUE(AllEqual(Clone(a.critic()->parameters()), Clone(b.critic()->parameters())));
  EXPECT_TRUE(AllEqual(Clone(a.critic_target()->parameters()), Clone(b.critic_target()->parameters())));
  EXPECT_TRUE(torch::equal(a.log_alpha(), b.log_alpha()));
  // The fast path reads the loaded weights.
  ExpectActMatchesForward(b, rng);
  Rng unused(0);
  std::vector<float> x(kActDim), y(kActDim);
  for (int k = 0; k < 5; ++k) {
    const std::vector<float> obs = RandomObs(rng);
    a.Act(obs, true, unused, x);
    b.Act(obs, true, unused, y);
    EXPECT_EQ(x, y);
  }
  // Optimizer moments and the generator are restored: the next update is identical.
  const Batch batch = RandomBatch(rng);
  const UpdateStats sa = a.Update(batch), sb = b.Update(batch);
  EXPECT_EQ(sa.critic_loss, sb.critic_loss);
  EXPECT_EQ(sa.actor_loss, sb.actor_loss);
  EXPECT_EQ(sa.alpha_loss, sb.alpha_loss);
  EXPECT_TRUE(AllEqual(Clone(a.actor()->parameters()), Clone(b.actor()->parameters())));
  EXPECT_TRUE(AllEqual(Clone(a.critic()->parameters()), Clone(b.critic()->parameters())));
  EXPECT_TRUE(torch::equal(a.log_alpha(), b.log_alpha()));
  ExpectActMatchesForward(b, rng);
  for (const auto& p : b.critic()->parameters()) EXPECT_TRUE(p.requires_grad());
  for (const auto& p : b.critic_target()->parameters()) EXPECT_FALSE(p.requires_grad());
}

TEST(TorchSac, DropoutOnlyInTrainMode) {
  SacConfig with = Config({64, 64});
  with.dropout = 0.5;
  TorchSac drop(with, kObsDim, kActDim, 3);
  TorchSac plain(Config({64, 64}), kObsDim, kActDim, 4);
  {
    // Same weights in both.
    torch::NoGradGuard ng;
    auto src = drop.actor()->parameters();
    auto dst = plain.actor()->parameters();
    for (size_t i = 0; i < src.size(); ++i) dst[i].copy_(src[i]);
  }
  Rng rng(5);
  const torch::Tensor obs = torch::randn({8, kObsDim});
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(123);
  torch::NoGradGuard ng;

  drop.actor()->train();
  const torch::Tensor t1 = drop.actor()->forward(obs, gen).first;
  const torch::Tensor t2 = drop.actor()->forward(obs, gen).first;
  EXPECT_FALSE(torch::equal(t1, t2)) << "train mode: a new mask per call";

  drop.actor()->eval();
  const torch::Tensor e1 = drop.actor()->forward(obs, gen).first;
  const torch::Tensor e2 = drop.actor()->forward(obs, gen).first;
  EXPECT_TRUE(torch::equal(e1, e2)) << "eval mode: no dropout";
  EXPECT_FALSE(torch::equal(t1, e1));
  plain.actor()->eval();
  EXPECT_TRUE(torch::allclose(e1, plain.actor()->forward(obs, gen).first, 0.0, 0.0));
  // Train mode without dropout is deterministic as well.
  plain.actor()->train();
  EXPECT_TRUE(torch::equal(plain.actor()->forward(obs, gen).first, plain.actor()->forward(obs, gen).first));

  // ActorForwardEval (and Act) ignore dropout whatever mode the actor is in.
  drop.actor()->train();
  EXPECT_TRUE(torch::equal(drop.ActorForwardEval(obs).first, e1));
  EXPECT_TRUE(drop.actor()->is_training()) << "ActorForwardEval restores the mode";
  ExpectActMatchesForward(drop, rng);
  Rng unused(0);
  std::vector<float> x(kActDim), y(kActDim);
  const std::vector<float> o = RandomObs(rng);
  drop.Act(o, true, unused, x);
  plain.Act(o, true, unused, y);
  EXPECT_EQ(x, y);
}

TEST(TorchSac, DropoutKeepsTheExpectedInput) {
  // Inverted dropout: kept inputs are scaled by 1 / (1 - p). Make the actor
  // linear on the inputs used (positive weights and a large bias keep every
  // ReLU active) and positive downstream, so the mean output over many masks
  // must equal the eval-mode output, while unscaled masking would shift it.
  SacConfig with = Config({16});
  with.dropout = 0.5;
  TorchSac drop(with, kObsDim, kActDim, 3);
  torch::NoGradGuard ng;
  auto& fc = drop.actor()->trunk->layers[0];
  fc->weight.abs_();
  fc->bias.fill_(10.0);
  drop.actor()->mu->weight.abs_();
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(7);
  const torch::Tensor obs = torch::ones({20000, kObsDim});
  drop.actor()->eval();
  const torch::Tensor e = drop.actor()->forward(obs.slice(0, 0, 1), gen).first[0];
  drop.actor()->train();
  const torch::Tensor t = drop.actor()->forward(obs, gen).first;
  const torch::Tensor mean = t.mean(0);
  // Half the inputs dropped without rescaling would move each output by
  // 0.5 * sum(mu_w W x) (~1 here); sampling error of the mean is ~0.01.
  const torch::Tensor unscaled_shift = 0.5 * torch::matmul(drop.actor()->mu->weight, fc->weight.sum(1));
  for (int i = 0; i < kActDim; ++i) {
    EXPECT_NEAR(mean[i].item<double>(), e[i].item<double>(), 0.05) << "dim " << i;
    EXPECT_GT(unscaled_shift[i].item<double>(), 0.2) << "probe too weak in dim " << i;
  }
  EXPECT_GT(t.std(0).min().item<double>(), 0.05) << "masks must vary between rows";
}

TEST(TorchSac, UpdateReturnsFiniteStatsAndMovesEverything) {
  SacConfig cfg = Config({64, 64});
  cfg.init_temperature = 0.5;
  TorchSac sac(cfg, kObsDim, kActDim, 9);
  const auto actor0 = Clone(sac.actor()->parameters());
  const auto critic0 = Clone(sac.critic()->parameters());
  const torch::Tensor la0 = sac.log_alpha().detach().clone();
  Rng rng(10);
  const UpdateStats st = sac.Update(RandomBatch(rng));
  for (double v : {st.critic_loss, st.actor_loss, st.alpha, st.alpha_loss, st.q_mean, st.entropy})
    EXPECT_TRUE(std::isfinite(v));
  EXPECT_GT(st.critic_loss, 0.0);
  EXPECT_NEAR(st.alpha, 0.5, 1e-6) << "the first update uses the initial temperature";
  EXPECT_FALSE(AllEqual(actor0, Clone(sac.actor()->parameters())));
  EXPECT_FALSE(AllEqual(critic0, Clone(sac.critic()->parameters())));
  EXPECT_FALSE(torch::equal(la0, sac.log_alpha()));
  EXPECT_TRUE(sac.log_alpha().requires_grad());
  for (const auto& p : sac.critic()->parameters()) EXPECT_TRUE(p.requires_grad()) << "critic unfrozen after the actor step";
  for (const auto& p : sac.actor()->parameters()) EXPECT_TRUE(p.requires_grad());
  for (const auto& p : sac.critic_target()->parameters()) EXPECT_FALSE(p.requires_grad());
  // The next update reports the temperature the previous one left.
  const double alpha1 = std::exp(sac.log_alpha().item<double>());
  const UpdateStats st2 = sac.Update(RandomBatch(rng));
  EXPECT_NEAR(st2.alpha, alpha1, 1e-6);
  EXPECT_NE(st2.alpha, st.alpha);
}

TEST(TorchSac, TargetStartsEqualToCritic) {
  TorchSac sac(Config({32, 32}), kObsDim, kActDim, 11);
  EXPECT_TRUE(AllEqual(Clone(sac.critic()->parameters()), Clone(sac.critic_target()->parameters())));
  // Separate storage, not an alias.
  EXPECT_NE(sac.critic()->parameters()[0].data_ptr(), sac.critic_target()->parameters()[0].data_ptr());
}

TEST(TorchSac, TauOneCopiesTheCritic) {
  SacConfig cfg = Config({32, 32});
  cfg.tau = 1.0;
  TorchSac sac(cfg, kObsDim, kActDim, 12);
  Rng rng(13);
  sac.Update(RandomBatch(rng));
  EXPECT_TRUE(AllEqual(Clone(sac.critic()->parameters()), Clone(sac.critic_target()->parameters())));
}

TEST(TorchSac, PolyakStepUsesTheUpdatedCritic) {
  SacConfig cfg = Config({32, 32});
  cfg.tau = 0.05;
  cfg.learning_rate = 1e-3;
  TorchSac sac(cfg, kObsDim, kActDim, 14);
  Rng rng(15);
  sac.Update(RandomBatch(rng));  // make target != critic first
  const auto target0 = Clone(sac.critic_target()->parameters());
  const auto critic0 = Clone(sac.critic()->parameters());
  sac.Update(RandomBatch(rng));
  const auto critic1 = Clone(sac.critic()->parameters());
  const auto target1 = Clone(sac.critic_target()->parameters());
  std::vector<torch::Tensor> expected, with_old_critic;
  for (size_t i = 0; i < target0.size(); ++i) {
    expected.push_back(target0[i] + cfg.tau * (critic1[i] - target0[i]));
    with_old_critic.push_back(target0[i] + cfg.tau * (critic0[i] - target0[i]));
  }
  EXPECT_LT(MaxAbsDiff(target1, expected), 1e-6);
  // Adam moves each weight by ~lr, so tau * lr = 5e-5 separates the two orders.
  EXPECT_GT(MaxAbsDiff(target1, with_old_critic), 1e-5);
  EXPECT_GT(MaxAbsDiff(target1, target0), 1e-3 * cfg.tau);
}

TEST(TorchSac, TargetUpdateInterval) {
  SacConfig cfg = Config({32, 32});
  cfg.tau = 1.0;
  cfg.target_update_interval = 2;
  TorchSac sac(cfg, kObsDim, kActDim, 16);
  const auto target0 = Clone(sac.critic_target()->parameters());
  Rng rng(17);
  sac.Update(RandomBatch(rng));
  EXPECT_TRUE(AllEqual(target0, Clone(sac.critic_target()->parameters()))) << "no Polyak step after update 1";
  EXPECT_FALSE(AllEqual(target0, Clone(sac.critic()->parameters())));
  sac.Update(RandomBatch(rng));
  EXPECT_TRUE(AllEqual(Clone(sac.critic()->parameters()), Clone(sac.critic_target()->parameters())));
}

TEST(TorchSac, TerminatedRowsDoNotBootstrap) {
  // gamma = 0 vs gamma = 1 on an all-terminated batch: the TD target is the
  // reward either way, so the critic loss (before any step) is identical.
  Rng rng(18);
  Batch batch = RandomBatch(rng);
  for (float& v : batch.terminated) v = 1.0f;
  SacConfig c0 = Config({32, 32}), c1 = Config({32, 32});
  c0.gamma = 0.0;
  c1.gamma = 1.0;
  TorchSac s0(c0, kObsDim, kActDim, 19), s1(c1, kObsDim, kActDim, 19);
  EXPECT_EQ(s0.Update(batch).critic_loss, s1.Update(batch).critic_loss);
  // And with no terminations the discount matters.
  for (float& v : batch.terminated) v = 0.0f;
  TorchSac u0(c0, kObsDim, kActDim, 19), u1(c1, kObsDim, kActDim, 19);
  EXPECT_NE(u0.Update(batch).critic_loss, u1.Update(batch).critic_loss);
}

TEST(MakeSacBackend, UnknownBackendThrows) {
  SacConfig cfg;
  cfg.backend = "jax";
  EXPECT_THROW(MakeSacBackend(cfg, kObsDim, kActDim, 0), std::invalid_argument);
  cfg.backend = "torch";
  EXPECT_EQ(MakeSacBackend(cfg, kObsDim, kActDim, 0)->name(), "torch");
  cfg.backend = "fused";
  EXPECT_EQ(MakeSacBackend(cfg, kObsDim, kActDim, 0)->name(), "fused");
}

}  // namespace
}  // namespace obspace
