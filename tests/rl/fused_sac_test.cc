// FusedSac against TorchSac, the reference: from the same state, batch and
// noise, one update (and several in a row) gives the same parameters, Adam
// moments, temperature and statistics; the acting path equals the LibTorch
// forward; same seed -> bit-identical runs; checkpoints of either backend
// load in either.
#include "common/backend_util.h"
#include "obspace/rl/fused_sac.h"

#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cmath>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/rl/sac_init.h"
#include "obspace/torch/torch_sac.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

struct Case {
  std::string name;
  int obs, act;
  std::vector<int> hidden;
  double dropout = 0.0;
  double log_std_min = -20.0, log_std_max = 2.0;
  // q2 = q1 (and targets), so min(q1, q2) ties everywhere: the update must
  // still match (the split of the tie's gradient is not observable here, as
  // identical twins give the same d/da for any split summing to one).
  bool tied_twins = false;
  std::optional<double> ent_coef;  // fixed entropy coefficient (unset: learned)
  int critic = 0;  // the critics' own observation width (asymmetric); 0: obs
  std::string gemm = "onednn";  // the fused engine's kernel (the default; OpenBlas suite: openblas)
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

SacConfig Config(const Case& c) {
  SacConfig cfg;
  cfg.hidden = c.hidden;
  cfg.dropout = c.dropout;
  cfg.log_std_min = c.log_std_min;
  cfg.log_std_max = c.log_std_max;
  cfg.learning_rate = 1e-3;
  cfg.init_temperature = 0.5;
  cfg.ent_coef = c.ent_coef;
  cfg.tau = 0.05;
  cfg.gemm = c.gemm;
  return cfg;
}

using testing_util::RandomBatch;

UpdateNoise RandomNoise(Rng& rng, int b, int obs, int act, double dropout) {
  UpdateNoise n;
  auto normals = [&](std::vector<float>& v) {
    v.resize(static_cast<size_t>(b) * act);
    for (float& x : v) x = static_cast<float>(rng.Normal());
  };
  auto masks = [&](std::vector<float>& v) {
    v.resize(static_cast<size_t>(b) * obs);
    for (float& x : v) x = rng.Uniform01() < 1.0 - dropout ? 1.0f : 0.0f;
  };
  if (dropout > 0.0) {
    masks(n.mask_next);
    masks(n.mask_cur);
  }
  normals(n.eps_next);
  normals(n.eps_cur);
  return n;
}

// Worst violation of |a - b| <= abs + rel |b| (<= 1 passes); -1 on a size mismatch.
double Violation(const std::vector<float>& a, const std::vector<float>& b, double rel, double abs) {
  if (a.size() != b.size()) return -1.0;
  double worst = 0.0;
  for (size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(double(a[i]) - b[i]) / (abs + rel * std::abs(double(b[i]))));
  return worst;
}

double MaxAbsDiff(const std::vector<float>& a, const std::vector<float>& b) {
  double m = 0.0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(double(a[i]) - b[i]));
  return m;
}

void ExpectClose(const SacState& f, const SacState& t, double rel, double abs, const std::string& where) {
  auto check = [&](const std::vector<float>& a, const std::vector<float>& b, const char* what) {
    const double v = Violation(a, b, rel, abs);
    EXPECT_GE(v, 0.0) << where << ": " << what << " sizes " << a.size() << " vs " << b.size();
    EXPECT_LE(v, 1.0) << where << ": " << what << " differs (max abs diff " << MaxAbsDiff(a, b) << ")";
  };
  check(f.actor, t.actor, "actor");
  check(f.critic, t.critic, "critic");
  check(f.critic_target, t.critic_target, "critic_target");
  check(f.actor_opt.m, t.actor_opt.m, "actor_opt.m");
  check(f.actor_opt.v, t.actor_opt.v, "actor_opt.v");
  check(f.critic_opt.m, t.critic_opt.m, "critic_opt.m");
  check(f.critic_opt.v, t.critic_opt.v, "critic_opt.v");
  check({f.log_alpha}, {t.log_alpha}, "log_alpha");
  check(f.alpha_opt.m, t.alpha_opt.m, "alpha_opt.m");
  EXPECT_EQ(f.actor_opt.step, t.actor_opt.step) << where;
  EXPECT_EQ(f.critic_opt.step, t.critic_opt.step) << where;
  EXPECT_EQ(f.alpha_opt.step, t.alpha_opt.step) << where;
  EXPECT_EQ(f.num_updates, t.num_updates) << where;
}

void ExpectSameStats(const UpdateStats& f, const UpdateStats& t, const std::string& where) {
  auto near = [&](double a, double b, const char* what) {
    EXPECT_LE(std::abs(a - b), 1e-5 + 1e-4 * std::abs(b)) << where << ": " << what << " " << a << " vs " << b;
  };
  near(f.critic_loss, t.critic_loss, "critic_loss");
  near(f.actor_loss, t.actor_loss, "actor_loss");
  near(f.alpha, t.alpha, "alpha");
  near(f.alpha_loss, t.alpha_loss, "alpha_loss");
  near(f.q_mean, t.q_mean, "q_mean");
  near(f.entropy, t.entropy, "entropy");
}

// Both backends in the same state: a few torch updates (non-zero Adam
// moments, target != critic), then imported into the fused one.
struct Pair {
  Pair(const Case& c, uint64_t seed)
      : cfg(Config(c)), torch(cfg, c.obs, c.act, seed, c.critic), fused(cfg, c.obs, c.act, seed, c.critic) {
    Rng rng(seed + 100);
    for (int k = 0; k < 2; ++k) torch.Update(RandomBatch(rng, 64, c.obs, c.act, c.critic));
    SacState s = torch.ExportState();
    if (c.tied_twins) {
      const size_t half = s.critic.size() / 2;
      for (auto* v : {&s.critic, &s.critic_target, &s.critic_opt.m, &s.critic_opt.v})
        std::copy(v->begin(), v->begin() + half, v->begin() + half);
      torch.ImportState(s);
    }
    fused.ImportState(s);
  }
  SacConfig cfg;
  TorchSac torch;
  FusedSac fused;
};

class FusedMatchesTorch : public testing::TestWithParam<Case> {};

TEST_P(FusedMatchesTorch, OneUpdate) {
  const Case& c = GetParam();
  Pair p(c, 1);
  Rng rng(2);
  const Batch batch = RandomBatch(rng, 256, c.obs, c.act, c.critic);
  const UpdateNoise noise = RandomNoise(rng, 256, c.obs, c.act, c.dropout);
  const SacState before = p.torch.ExportState();
  const UpdateStats st = p.torch.UpdateWithNoise(batch, noise);
  const UpdateStats sf = p.fused.UpdateWithNoise(batch, noise);
  const SacState t = p.torch.ExportState(), f = p.fused.ExportState();
  ExpectClose(f, t, 1e-4, 1e-5, "after one update");
  ExpectSameStats(sf, st, "one update");
  // Not vacuous: the update moved every part by far more than the tolerance.
  EXPECT_GT(MaxAbsDiff(before.actor, t.actor), 1e-4);
  EXPECT_GT(MaxAbsDiff(before.critic, t.critic), 1e-4);
  EXPECT_GT(MaxAbsDiff(before.critic_target, t.critic_target), 1e-6);
  if (c.ent_coef) {
    // A fixed coefficient is never moved, and is the one both updates used.
    EXPECT_EQ(before.log_alpha, t.log_alpha);
    EXPECT_EQ(before.log_alpha, f.log_alpha);
    EXPECT_NEAR(st.alpha, *c.ent_coef, 1e-6);
    EXPECT_EQ(st.alpha_loss, 0.0);
  } else {
    EXPECT_NE(before.log_alpha, t.log_alpha);
  }
}

TEST_P(FusedMatchesTorch, SeveralUpdatesStayClose) {
  const Case& c = GetParam();
  Pair p(c, 3);
  Rng rng(4);
  for (int k = 0; k < 5; ++k) {
    const Batch batch = RandomBatch(rng, 128, c.obs, c.act, c.critic);
    const UpdateNoise noise = RandomNoise(rng, 128, c.obs, c.act, c.dropout);
    const UpdateStats st = p.torch.UpdateWithNoise(batch, noise);
    const UpdateStats sf = p.fused.UpdateWithNoise(batch, noise);
    ExpectSameStats(sf, st, "update " + std::to_string(k));
  }
  // Float differences grow through Adam's normalization; still far below one step (lr = 1e-3).
  ExpectClose(p.fused.ExportState(), p.torch.ExportState(), 1e-3, 5e-5, "after 5 updates");
}

TEST_P(FusedMatchesTorch, ActEqualsTheLibTorchForward) {
  const Case& c = GetParam();
  Pair p(c, 5);
  Rng rng(6), unused(0);
  std::vector<float> obs(c.obs), a(c.act), b(c.act);
  for (int k = 0; k < 20; ++k) {
    for (float& v : obs) v = static_cast<float>(2.0 * rng.Normal());
    p.fused.Act(obs, /*deterministic=*/true, unused, a);
    const auto [mean, log_std] =
        p.torch.ActorForwardEval(torch::from_blob(obs.data(), {1, c.obs}, torch::kFloat32).clone());
    for (int i = 0; i < c.act; ++i) EXPECT_NEAR(a[i], std::tanh(mean[0][i].item<double>()), 1e-5) << "obs " << k;
    // Stochastic: the same draws from the caller's generator as TorchSac::Act.
    Rng r1(k), r2(k);
    p.fused.Act(obs, false, r1, a);
    p.torch.Act(obs, false, r2, b);
    for (int i = 0; i < c.act; ++i) EXPECT_NEAR(a[i], b[i], 1e-5) << "obs " << k;
    EXPECT_EQ(r1.state(), r2.state());
  }
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, FusedMatchesTorch,
    testing::Values(Case{"hopper_256", 11, 3, {256, 256}}, Case{"hopper_256_dropout", 11, 3, {256, 256}, 0.2},
                    Case{"idp_64", 11, 1, {64, 64}}, Case{"idp_64_dropout", 11, 1, {64, 64}, 0.2},
                    Case{"three_layers", 7, 2, {32, 16, 8}, 0.1}, Case{"one_layer", 5, 2, {16}},
                    Case{"clamped_log_std", 11, 3, {64, 64}, 0.0, -0.02, 0.02},
                    Case{"tied_twins", 11, 3, {64, 64}, 0.0, -20.0, 2.0, true},
                    Case{"fixed_ent_coef", 11, 3, {64, 64}, 0.0, -20.0, 2.0, false, 0.2},
                    // Asymmetric critics: wider (privileged state) and narrower than the actor's input.
                    Case{"critic_wider", 15, 3, {64, 64}, 0.2, -20.0, 2.0, false, std::nullopt, 27},
                    Case{"critic_narrower", 19, 2, {32, 16}, 0.0, -20.0, 2.0, false, std::nullopt, 6}),
    [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

// The OpenBLAS kernel (the engine's before 2026-12-19, still used by the
// committed experiments) against the same reference.
INSTANTIATE_TEST_SUITE_P(
    OpenBlas, FusedMatchesTorch,
    testing::Values(Case{"hopper_256", 11, 3, {256, 256}, 0.0, -20.0, 2.0, false, std::nullopt, 0, "openblas"},
                    Case{"idp_64_dropout", 11, 1, {64, 64}, 0.2, -20.0, 2.0, false, std::nullopt, 0, "openblas"},
                    Case{"critic_wider", 15, 3, {64, 64}, 0.2, -20.0, 2.0, false, std::nullopt, 27, "openblas"}),
    [](const testing::TestParamInfo<Case>& info) { return info.param.name; });

TEST(FusedSac, ComparisonDetectsADifferentUpdate) {
  // The tolerance above separates right from wrong: the same update with the
  // actor's noise negated (what a sign error in the reparameterization gives)
  // or with another batch fails it.
  const Case c{"hopper", 11, 3, {64, 64}};
  Pair p(c, 7);
  Rng rng(8);
  const Batch batch = RandomBatch(rng, 256, c.obs, c.act);
  const UpdateNoise noise = RandomNoise(rng, 256, c.obs, c.act, 0.0);
  UpdateNoise flipped = noise;
  for (float& e : flipped.eps_cur) e = -e;
  p.torch.UpdateWithNoise(batch, noise);
  p.fused.UpdateWithNoise(batch, flipped);
  const SacState t = p.torch.ExportState(), f = p.fused.ExportState();
  EXPECT_GT(Violation(f.actor, t.actor, 1e-4, 1e-5), 10.0);
}

TEST(FusedSac, InitialStateEqualsTorchForTheSameSeed) {
  SacConfig cfg;
  cfg.hidden = {64, 64};
  TorchSac t(cfg, 11, 3, 42);
  FusedSac f(cfg, 11, 3, 42);
  const SacState a = t.ExportState(), b = f.ExportState();
  EXPECT_EQ(a.actor, b.actor);
  EXPECT_EQ(a.critic, b.critic);
  EXPECT_EQ(a.critic_target, b.critic_target);
  EXPECT_EQ(a.log_alpha, b.log_alpha);
  EXPECT_EQ(b.actor_opt.step, 0);
  FusedSac other(cfg, 11, 3, 43);
  EXPECT_NE(other.ExportState().actor, b.actor);
}

TEST(FusedSac, AsymmetricCriticReadsTheCriticRows) {
  // The critic's rows, not the actor's, enter the critics: changing the
  // actor's observations of the critic step changes only what the actor
  // sees, changing the critic's rows changes the critic's update.
  SacConfig cfg;
  cfg.hidden = {32, 32};
  Rng rng(11);
  const Batch batch = RandomBatch(rng, 64, 5, 2, 9);
  const UpdateNoise noise = RandomNoise(rng, 64, 5, 2, 0.0);
  FusedSac a(cfg, 5, 2, 3, 9), b(cfg, 5, 2, 3, 9);
  EXPECT_EQ(a.ExportState().critic.size(), InitialSacState(cfg, 5, 2, 3, 9).critic.size());
  EXPECT_EQ(a.ExportState().critic.size(), 2u * ((9 + 2) * 32 + 32 + 32 * 32 + 32 + 32 + 1));
  Batch other = batch;
  for (float& v : other.critic_obs) v += 1.0f;
  a.UpdateWithNoise(batch, noise);
  b.UpdateWithNoise(other, noise);
  EXPECT_NE(a.ExportState().critic, b.ExportState().critic);
  // A batch without critic rows is refused by an asymmetric backend.
  const Batch symmetric = RandomBatch(rng, 64, 5, 2);
  EXPECT_THROW(a.UpdateWithNoise(symmetric, noise), std::invalid_argument);
}

TEST(FusedSac, SameSeedIsBitIdentical) {
  SacConfig cfg;
  cfg.hidden = {64, 64};
  cfg.dropout = 0.1;
  FusedSac a(cfg, 11, 3, 9), b(cfg, 11, 3, 9), c(cfg, 11, 3, 10);
  Rng ra(1), rb(1), rc(1);
  for (int k = 0; k < 10; ++k) {
    const UpdateStats sa = a.Update(RandomBatch(ra, 256, 11, 3));
    const UpdateStats sb = b.Update(RandomBatch(rb, 256, 11, 3));
    c.Update(RandomBatch(rc, 256, 11, 3));
    EXPECT_EQ(sa.critic_loss, sb.critic_loss);
    EXPECT_EQ(sa.actor_loss, sb.actor_loss);
  }
  const SacState x = a.ExportState(), y = b.ExportState();
  EXPECT_EQ(x.actor, y.actor);
  EXPECT_EQ(x.critic, y.critic);
  EXPECT_EQ(x.critic_target, y.critic_target);
  EXPECT_EQ(x.actor_opt.m, y.actor_opt.m);
  EXPECT_EQ(x.critic_opt.v, y.critic_opt.v);
  EXPECT_EQ(x.log_alpha, y.log_alpha);
  EXPECT_EQ(a.noise_rng().state(), b.noise_rng().state());
  EXPECT_NE(c.ExportState().actor, x.actor) << "another seed gives another run";
  EXPECT_EQ(a.num_updates(), 10);
}

TEST(FusedSac, UpdateWithNoiseDoesNotAdvanceTheGenerator) {
  SacConfig cfg;
  cfg.hidden = {16, 16};
  FusedSac f(cfg, 11, 3, 1);
  const Rng::State s0 = f.noise_rng().state();
  Rng rng(2);
  f.UpdateWithNoise(RandomBatch(rng, 32, 11, 3), RandomNoise(rng, 32, 11, 3, 0.0));
  EXPECT_EQ(f.noise_rng().state(), s0);
  EXPECT_THROW(f.UpdateWithNoise(RandomBatch(rng, 32, 11, 3), RandomNoise(rng, 16, 11, 3, 0.0)),
               std::invalid_argument);
}

TEST(FusedSac, OwnNoiseIsScalarBoxMullerOfItsGenerator) {
  // Update draws eps for next_obs, then for obs, as Box-Muller pairs (both
  // values used) from noise_rng(); the vectorized draw must give those
  // normals (to float rounding of a few-ulp libm difference).
  SacConfig cfg;
  cfg.hidden = {16, 16};
  const int B = 37, O = 5, A = 3;  // odd B * A: the last pair's second value is dropped
  FusedSac own(cfg, O, A, 4), given(cfg, O, A, 4);
  Rng copy = own.noise_rng();
  auto normals = [&](std::vector<float>& v) {
    v.resize(static_cast<size_t>(B) * A);
    for (size_t i = 0; i < v.size(); i += 2) {
      double u1 = copy.Uniform01();
      while (u1 <= 0.0) u1 = copy.Uniform01();
      const double u2 = copy.Uniform01();
      const double r = std::sqrt(-2.0 * std::log(u1)), th = 2.0 * M_PI * u2;
      v[i] = static_cast<float>(r * std::cos(th));
      if (i + 1 < v.size()) v[i + 1] = static_cast<float>(r * std::sin(th));
    }
  };
  UpdateNoise noise;
  normals(noise.eps_next);
  normals(noise.eps_cur);
  Rng rng(3);
  const Batch batch = RandomBatch(rng, B, O, A);
  const UpdateStats a = own.Update(batch), b = given.UpdateWithNoise(batch, noise);
  EXPECT_NEAR(a.actor_loss, b.actor_loss, 1e-5 * (1.0 + std::abs(b.actor_loss)));
  EXPECT_NEAR(a.entropy, b.entropy, 1e-5 * (1.0 + std::abs(b.entropy)));
  const SacState x = own.ExportState(), y = given.ExportState();
  ASSERT_EQ(x.actor.size(), y.actor.size());
  for (size_t i = 0; i < x.actor.size(); ++i) ASSERT_NEAR(x.actor[i], y.actor[i], 1e-6) << i;
  EXPECT_EQ(own.noise_rng().state(), copy.state()) << "one pair of uniforms per pair of normals";
}

using testing_util::LoadFromString;
using testing_util::SaveToString;

void ExpectEqualState(const SacState& a, const SacState& b) {
  EXPECT_EQ(a.actor, b.actor);
  EXPECT_EQ(a.critic, b.critic);
  EXPECT_EQ(a.critic_target, b.critic_target);
  EXPECT_EQ(a.actor_opt.m, b.actor_opt.m);
  EXPECT_EQ(a.actor_opt.v, b.actor_opt.v);
  EXPECT_EQ(a.critic_opt.m, b.critic_opt.m);
  EXPECT_EQ(a.critic_opt.v, b.critic_opt.v);
  EXPECT_EQ(a.actor_opt.step, b.actor_opt.step);
  EXPECT_EQ(a.critic_opt.step, b.critic_opt.step);
  EXPECT_EQ(a.log_alpha, b.log_alpha);
  EXPECT_EQ(a.alpha_opt.m, b.alpha_opt.m);
  EXPECT_EQ(a.alpha_opt.v, b.alpha_opt.v);
  EXPECT_EQ(a.alpha_opt.step, b.alpha_opt.step);
  EXPECT_EQ(a.num_updates, b.num_updates);
}

TEST(FusedSac, CheckpointsLoadInEitherBackend) {
  SacConfig cfg;
  cfg.hidden = {32, 32};
  Rng rng(3);
  FusedSac fused(cfg, 11, 3, 1);
  for (int k = 0; k < 3; ++k) fused.Update(RandomBatch(rng, 64, 11, 3));
  TorchSac torch_from_fused(cfg, 11, 3, 99);
  LoadFromString(torch_from_fused, SaveToString(fused));
  ExpectEqualState(torch_from_fused.ExportState(), fused.ExportState());

  TorchSac torch(cfg, 11, 3, 2);
  for (int k = 0; k < 4; ++k) torch.Update(RandomBatch(rng, 64, 11, 3));
  FusedSac fused_from_torch(cfg, 11, 3, 98);
  LoadFromString(fused_from_torch, SaveToString(torch));
  ExpectEqualState(fused_from_torch.ExportState(), torch.ExportState());
}

TEST(FusedSac, SaveLoadResumeIsBitIdentical) {
  SacConfig cfg;
  cfg.hidden = {32, 32};
  cfg.dropout = 0.2;
  Rng rng(4);
  FusedSac a(cfg, 11, 3, 5);
  for (int k = 0; k < 3; ++k) a.Update(RandomBatch(rng, 64, 11, 3));
  FusedSac b(cfg, 11, 3, 6);
  LoadFromString(b, SaveToString(a));
  EXPECT_EQ(b.noise_rng().state(), a.noise_rng().state());
  for (int k = 0; k < 3; ++k) {
    const Batch batch = RandomBatch(rng, 64, 11, 3);
    EXPECT_EQ(a.Update(batch).critic_loss, b.Update(batch).critic_loss);
  }
  ExpectEqualState(a.ExportState(), b.ExportState());
  // Saving does not disturb LibTorch's default generator.
  torch::manual_seed(7);
  const torch::Tensor expected = torch::rand({4});
  torch::manual_seed(7);
  (void)SaveToString(a);
  EXPECT_TRUE(torch::equal(torch::rand({4}), expected));
}

TEST(FusedSac, ImportRejectsOtherShapes) {
  SacConfig small, big;
  small.hidden = {16, 16};
  big.hidden = {32, 32};
  FusedSac f(small, 11, 3, 0);
  EXPECT_THROW(f.ImportState(FusedSac(big, 11, 3, 0).ExportState()), std::invalid_argument);
  TorchSac t(small, 11, 3, 0);
  EXPECT_THROW(t.ImportState(FusedSac(big, 11, 3, 0).ExportState()), std::invalid_argument);
}

TEST(FusedSac, LargerBatchThanConfigured) {
  SacConfig cfg;
  cfg.hidden = {16, 16};
  cfg.batch_size = 8;
  FusedSac f(cfg, 11, 3, 0);
  TorchSac t(cfg, 11, 3, 0);
  Rng rng(1);
  const Batch batch = RandomBatch(rng, 100, 11, 3);
  const UpdateNoise noise = RandomNoise(rng, 100, 11, 3, 0.0);
  ExpectSameStats(f.UpdateWithNoise(batch, noise), t.UpdateWithNoise(batch, noise), "batch 100");
  ExpectClose(f.ExportState(), t.ExportState(), 1e-4, 1e-5, "batch 100");
}

TEST(MakeSacBackend, KnowsBothBackendsAndDefaultsToFused) {
  SacConfig cfg;
  EXPECT_EQ(cfg.backend, "fused");
  EXPECT_EQ(MakeSacBackend(cfg, 11, 3, 0)->name(), "fused");
  cfg.backend = "torch";
  EXPECT_EQ(MakeSacBackend(cfg, 11, 3, 0)->name(), "torch");
  cfg.backend = "jax";
  try {
    MakeSacBackend(cfg, 11, 3, 0);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fused, torch"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace obspace
