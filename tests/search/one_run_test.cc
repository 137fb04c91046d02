// The one-run search methods (search/one_run.h): masked training in the
// learner (zero-filled groups, visibility inputs, its checkpoint), the exact
// input gradients of saliency against finite differences, the selection
// records, and the mask's config key. Nothing here depends on what training
// learns (the numbers of a seed change with the CPU's kernels).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/sac_init.h"
#include "obspace/search/one_run.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

TrainConfig SmallMaskedIdp() {
  TrainConfig cfg;
  cfg.task = "inverted_double_pendulum";
  cfg.space = ParseSpaceSpec("rs,c1_dot,prev_action");
  cfg.total_steps = 400;
  cfg.sac.learning_starts = 100;
  cfg.sac.hidden = {16, 16};
  cfg.sac.batch_size = 32;
  cfg.eval_freq = 0;
  cfg.test_episodes = 1;
  cfg.checkpoint_freq = 0;
  cfg.mask = ParseGroupMaskText("vel=c1_dot;act=prev_action");
  return cfg;
}

TEST(OneRun, MaskKeyRoundTripsAndStaysOutOfOldIds) {
  TrainConfig plain;
  const std::string before = IdentityText(plain);
  EXPECT_EQ(before.find("mask"), std::string::npos);  // ids of every stored trial unchanged
  TrainConfig cfg = SmallMaskedIdp();
  cfg.mask.rate = 0.3;
  const TrainConfig back = FromYaml(ToYaml(cfg));
  EXPECT_EQ(back.mask, cfg.mask);
  EXPECT_EQ(GroupMaskText(back.mask), "vel=c1_dot;act=prev_action");
  EXPECT_NE(IdentityText(back), IdentityText(SmallMaskedIdp()));  // the rate is part of the identity
  TrainConfig via_set = ResolveTrainConfig({{"task", "inverted_double_pendulum"},
                                            {"space", "rs,c1_dot,prev_action"},
                                            {"mask_groups", "vel=c1_dot;act=prev_action"},
                                            {"mask_rate", "0.3"}});
  EXPECT_EQ(via_set.mask, cfg.mask);
}

TEST(OneRun, MaskKeyRefusesBadText) {
  EXPECT_THROW(ParseGroupMaskText("vel"), std::invalid_argument);
  EXPECT_THROW(ParseGroupMaskText("vel=c1_dot;vel=z"), std::invalid_argument);
  EXPECT_THROW(ParseGroupMaskText("vel=c1_dot,"), std::invalid_argument);
  TrainConfig cfg = SmallMaskedIdp();
  cfg.mask = ParseGroupMaskText("vel=z");  // z is not in the space
  EXPECT_THROW(Validate(cfg), std::invalid_argument);
  cfg = SmallMaskedIdp();
  cfg.mask.rate = 1.0;
  try {
    Validate(cfg);
    FAIL() << "mask_rate 1 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mask_rate=1 is invalid"), std::string::npos) << e.what();
  }
}

TEST(OneRun, MaskedTrainingHidesWholeGroupsPerEpisode) {
  const TrainConfig cfg = SmallMaskedIdp();
  SacLearner l(cfg);
  l.Learn();
  const ReplayBuffer& buf = l.buffer();
  const ObservationSpace& space = *l.space();
  const int D = space.dim();
  ASSERT_EQ(buf.obs_dim(), D + 2);
  const auto dims = [&](const char* c) {
    std::vector<int> out;
    for (const ChannelSlice* s : space.Find(c))
      for (int k = 0; k < s->size; ++k) out.push_back(s->offset + k);
    return out;
  };
  const std::vector<int> vel = dims("c1_dot"), act = dims("prev_action");
  int seen[2][2] = {{0, 0}, {0, 0}};
  for (int64_t i = 0; i < buf.size(); ++i) {
    const float* o = buf.obs().data() + i * buf.obs_dim();
    for (int g = 0; g < 2; ++g) {
      const float bit = o[D + g];
      ASSERT_TRUE(bit == 0.0f || bit == 1.0f) << "row " << i;
      ++seen[g][bit == 1.0f];
      if (bit == 0.0f) {
        for (int d : g == 0 ? vel : act) {
          ASSERT_EQ(o[d], 0.0f) << "row " << i << " group " << g;
        }
      }
    }
  }
  // At rate 0.5 over this many episodes both states of both groups occur.
  for (int g = 0; g < 2; ++g) {
    EXPECT_GT(seen[g][0], 0) << "group " << g << " never hidden";
    EXPECT_GT(seen[g][1], 0) << "group " << g << " never visible";
  }
  // Evaluation with a mask: every flag count but the group count is refused.
  EXPECT_NO_THROW(l.EvaluateMasked({0, 1}, 1, 7));
  EXPECT_THROW(l.EvaluateMasked({1}, 1, 7), std::invalid_argument);
  MaskedScorer scorer(l, 1, 7);
  scorer.TrainAndScore(ParseSpaceSpec("rs,c1_dot"), 0, ScoreMetric::kAll);
  EXPECT_GT(scorer.evaluation_steps(), 0);
  EXPECT_THROW(scorer.Probe(ParseSpaceSpec("rs"), 0), std::logic_error);
}

TEST(OneRun, MaskedRunResumedFromItsCheckpointIsTheSameRun) {
  TrainConfig cfg = SmallMaskedIdp();
  SacLearner whole(cfg);
  whole.Learn();
  const std::string path = (std::filesystem::temp_directory_path() / "obspace_one_run_masked.ckpt").string();
  {
    struct StopAt final : TrainCallback {
      bool OnStep(int64_t step) override { return step < 230; }
    } stop;
    SacLearner a(cfg);
    a.Learn(&stop);
    ASSERT_EQ(a.steps_done(), 230);
    a.SaveCheckpoint(path);
  }
  SacLearner b(cfg);
  b.LoadCheckpoint(path);
  b.Learn();
  std::filesystem::remove(path);
  ASSERT_EQ(whole.episodes().size(), b.episodes().size());
  for (size_t i = 0; i < whole.episodes().size(); ++i) {
    EXPECT_EQ(whole.episodes()[i].ret, b.episodes()[i].ret) << "episode " << i;
    EXPECT_EQ(whole.episodes()[i].length, b.episodes()[i].length) << "episode " << i;
  }
  ASSERT_EQ(whole.buffer().size(), b.buffer().size());
  EXPECT_EQ(whole.buffer().obs(), b.buffer().obs());
}

// Forward passes in double, written out here independently of one_run.cc.
double Relu(double x) { return x > 0 ? x : 0; }
std::vector<double> Layer(const std::vector<float>& p, size_t& off, const std::vector<double>& x, int out, bool relu) {
  std::vector<double> y(out);
  const size_t in = x.size();
  for (int o = 0; o < out; ++o) {
    double s = p[off + static_cast<size_t>(out) * in + o];
    for (size_t i = 0; i < in; ++i) s += p[off + o * in + i] * x[i];
    y[o] = relu ? Relu(s) : s;
  }
  off += static_cast<size_t>(out) * in + out;
  return y;
}
std::vector<double> Action(const SacState& s, const std::vector<int>& hidden, std::vector<double> x, int A) {
  size_t off = 0;
  for (int h : hidden) x = Layer(s.actor, off, x, h, true);
  std::vector<double> mu = Layer(s.actor, off, x, A, false);
  for (double& m : mu) m = std::tanh(m);
  return mu;
}
double MinQ(const SacState& s, const std::vector<int>& hidden, std::vector<double> xa) {
  double best = 0;
  size_t off = 0;
  for (int twin = 0; twin < 2; ++twin) {
    std::vector<double> h = xa;
    for (int n : hidden) h = Layer(s.critic, off, h, n, true);
    const double q = Layer(s.critic, off, h, 1, false)[0];
    best = twin == 0 ? q : std::min(best, q);
  }
  return best;
}

TEST(OneRun, InputGradientsMatchFiniteDifferences) {
  SacConfig sc;
  sc.hidden = {12, 9};
  const int D = 5, A = 2;
  const SacState s = InitialSacState(sc, D, A, 11);
  Rng rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<float> obs(D), act(A);
    for (float& v : obs) v = static_cast<float>(rng.Uniform(-2, 2));
    for (float& v : act) v = static_cast<float>(rng.Uniform(-1, 1));
    const InputGradients g = GradientsAt(s, sc.hidden, D, A, obs.data(), act.data());
    ASSERT_EQ(g.actor_grad.size(), static_cast<size_t>(A * D));
    ASSERT_EQ(g.critic_grad.size(), static_cast<size_t>(D));
    const double h = 1e-6;
    for (int d = 0; d < D; ++d) {
      std::vector<double> up(obs.begin(), obs.end()), down = up;
      up[d] += h;
      down[d] -= h;
      const auto au = Action(s, sc.hidden, up, A), ad = Action(s, sc.hidden, down, A);
      for (int a = 0; a < A; ++a) EXPECT_NEAR(g.actor_grad[a * D + d], (au[a] - ad[a]) / (2 * h), 1e-6) << d << " " << a;
      up.insert(up.end(), act.begin(), act.end());
      down.insert(down.end(), act.begin(), act.end());
      EXPECT_NEAR(g.critic_grad[d], (MinQ(s, sc.hidden, up) - MinQ(s, sc.hidden, down)) / (2 * h), 1e-6) << d;
    }
  }
}

// The masked margin (mask_margin): 0 is Algorithm 1's strict rule, the
// same decisions as without it; a margin no gain can clear accepts nothing.
TEST(OneRun, MaskMarginAcceptsOnlyGainsBeyondTheEpisodesNoise) {
  TrainConfig cfg = SmallMaskedIdp();
  SacLearner l(cfg);
  l.Learn();
  SearchOptions so;
  so.start = ParseSpaceSpec("rs");
  so.groups = {{"vel", {"c1_dot"}}, {"act", {"prev_action"}}};
  so.prune = false;
  so.steps = cfg.total_steps;
  MaskedScorer plain(l, 3, 7);
  MaskedScorer zero(l, 3, 7, 0.0);
  MaskedScorer huge(l, 3, 7, 1e12);
  const SearchResult a = RunSearch(plain, so), b = RunSearch(zero, so), c = RunSearch(huge, so);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].space, b.steps[i].space);
    EXPECT_EQ(a.steps[i].accepted, b.steps[i].accepted);
  }
  EXPECT_TRUE(c.selected_groups.empty());
  EXPECT_EQ(c.best.ToString(), "rs");
  // Every group was scored against the start once (one round, nothing accepted).
  EXPECT_EQ(c.steps.size(), 3u);
  // The rule itself, on two scored spaces: a vanishing margin decides as
  // the difference of the means does; an unscored space is a logic error.
  MaskedScorer tiny(l, 3, 7, 1e-12);
  const double s0 = tiny.TrainAndScore(ParseSpaceSpec("rs"), 0, ScoreMetric::kAll);
  const double s1 = tiny.TrainAndScore(ParseSpaceSpec("rs,c1_dot"), 0, ScoreMetric::kAll);
  EXPECT_EQ(tiny.Beats("rs,c1_dot", s1, "rs", s0), s1 > s0);
  EXPECT_EQ(tiny.Beats("rs", s0, "rs,c1_dot", s1), s0 > s1);
  EXPECT_FALSE(tiny.Beats("rs", s0, "rs", s0));
  EXPECT_THROW(tiny.Beats("rs,prev_action", 0.0, "rs", s0), std::logic_error);
  EXPECT_TRUE(zero.Beats("anything", 2.0, "else", 1.0));  // margin 0: the scores alone
}

TEST(OneRun, ThresholdSelectionKeepsGroupsAtTheThreshold) {
  GroupScores r;
  r.start_actor = 2.0;
  r.groups = {{"c1_dot", 2, 1.0, 0.0, 0.5, 0.0, true}, {"c_i", 4, 0.1, 0.0, 0.05, 0.0, false},
              {"prev_action", 1, 0.6, 0.0, 0.3, 0.0, true}};
  const std::vector<ChannelGroupSpec> groups = {{"c1_dot", {"c1_dot"}}, {"c_i", {"c_i"}}, {"prev_action", {"prev_action"}}};
  const SearchResult res = ThresholdSelection(r, ParseSpaceSpec("rs"), groups);
  ASSERT_EQ(res.steps.size(), 4u);
  EXPECT_EQ(res.selected_groups, (std::vector<std::string>{"c1_dot", "prev_action"}));
  EXPECT_TRUE(res.best.Has("c1_dot"));
  EXPECT_TRUE(res.best.Has("prev_action"));
  EXPECT_FALSE(res.best.Has("c_i"));
  EXPECT_FALSE(res.steps[2].accepted);
  EXPECT_DOUBLE_EQ(res.steps[3].score, 0.3);
}

TEST(OneRun, SelectorConfigsCoverEveryGroup) {
  TrainConfig base;
  base.task = "inverted_double_pendulum";
  base.space = ParseSpaceSpec("rs");
  const std::vector<ChannelGroupSpec> groups = {{"c1_dot", {"c1_dot"}}, {"prev_action", {"prev_action"}}};
  const TrainConfig m = SelectorConfig(base, SelectMethod::kMasked, base.space, groups, 0.4);
  EXPECT_TRUE(m.space.Has("c1_dot"));
  EXPECT_TRUE(m.space.Has("prev_action"));
  EXPECT_EQ(GroupMaskText(m.mask), "c1_dot=c1_dot;prev_action=prev_action");
  EXPECT_EQ(m.mask.rate, 0.4);
  const TrainConfig s = SelectorConfig(base, SelectMethod::kSaliency, base.space, groups, 0.4);
  EXPECT_FALSE(s.mask.Active());
  EXPECT_EQ(s.space.ToString(), m.space.ToString());
  const TrainConfig g = SelectorConfig(base, SelectMethod::kGates, base.space, groups, 0.7);
  EXPECT_FALSE(g.mask.Active());
  EXPECT_EQ(InputGroupsText(g.lasso.groups), "c1_dot=c1_dot;prev_action=prev_action");
  EXPECT_EQ(g.lasso.penalty, 0.7);
  EXPECT_EQ(ParseSelectMethod("gates"), SelectMethod::kGates);
  EXPECT_THROW(ParseSelectMethod("lasso"), std::invalid_argument);
}

// A custom group may be called anything; the selector's config names it so
// that its text round-trips (the child process reads it back).
TEST(OneRun, SelectorGroupNamesSurviveTheConfigText) {
  TrainConfig base;
  base.task = "inverted_double_pendulum";
  base.space = ParseSpaceSpec("rs");
  const std::vector<ChannelGroupSpec> groups = {{"joint vel", {"c1_dot"}}, {"joint;vel", {"prev_action"}}};
  const TrainConfig m = SelectorConfig(base, SelectMethod::kMasked, base.space, groups, 0.5);
  EXPECT_EQ(GroupMaskText(m.mask), "joint_vel=c1_dot;joint_vel_1=prev_action");
  EXPECT_EQ(FromYaml(ToYaml(m)).mask, m.mask);
  try {
    ParseInputGroupsText("mask_groups", "a/b=c1_dot");
    FAIL() << "a/b accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mask_groups group name 'a/b' must be"), std::string::npos) << e.what();
  }
}

TEST(OneRun, LassoKeysStayOutOfOldIdsAndRefuseMasksBesideThem) {
  EXPECT_EQ(IdentityText(TrainConfig{}).find("lasso"), std::string::npos);
  TrainConfig cfg = SmallMaskedIdp();
  cfg.lasso.groups = cfg.mask.groups;
  EXPECT_THROW(Validate(cfg), std::invalid_argument);  // mask and lasso at once
  cfg.mask = GroupMask{};
  cfg.lasso.penalty = 0.3;
  const TrainConfig back = FromYaml(ToYaml(cfg));
  EXPECT_EQ(back.lasso, cfg.lasso);
  cfg.lasso.penalty = 0.0;
  EXPECT_THROW(Validate(cfg), std::invalid_argument);
}

// The proximal step: a group whose columns the losses do not push back ends
// at exactly zero; the start's columns are never shrunk.
TEST(OneRun, LassoShrinksGroupColumnsToZero) {
  TrainConfig cfg = SmallMaskedIdp();
  cfg.mask = GroupMask{};
  cfg.lasso.groups = ParseInputGroupsText("lasso_groups", "vel=c1_dot;act=prev_action");
  cfg.lasso.penalty = 1e4;  // shrinks any column to zero at the first update
  SacLearner l(cfg);
  l.Learn();
  const GroupScores g = MeasureGates(l, ParseSpaceSpec("rs"), {{"vel", {"c1_dot"}}, {"act", {"prev_action"}}}, 0.1);
  ASSERT_EQ(g.groups.size(), 2u);
  EXPECT_GT(g.start_actor, 0.0);
  EXPECT_GT(g.start_critic, 0.0);
  for (const GroupScore& s : g.groups) {
    EXPECT_EQ(s.actor, 0.0) << s.group;
    EXPECT_EQ(s.critic, 0.0) << s.group;
    EXPECT_FALSE(s.selected) << s.group;
  }
  // Without the lasso the same groups keep their weight.
  cfg.lasso = GroupLasso{};
  SacLearner plain(cfg);
  plain.Learn();
  EXPECT_THROW(MeasureGates(plain, ParseSpaceSpec("rs"), {{"vel", {"c1_dot"}}}, 0.1), std::invalid_argument);
  const GroupScores sal = MeasureSaliency(plain, ParseSpaceSpec("rs"), {{"vel", {"c1_dot"}}, {"act", {"prev_action"}}},
                                          64, 1, 0.25);
  EXPECT_EQ(sal.samples, 64);
  EXPECT_GT(sal.start_actor, 0.0);
  EXPECT_GT(sal.groups[0].actor, 0.0);
}

}  // namespace
}  // namespace obspace
