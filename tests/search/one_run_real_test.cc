// The one-run methods for real, CI-sized (as probe_real_test.cc does for
// Algorithm 2): a 1-D point mass started from its velocity alone
// (q_jt_dot), with two candidate groups, its position (q_jt: what the
// reward is made of) and a pure-noise input. Each method's selector run
// trains SAC for 4000 steps on all three inputs; the position must be kept
// and, where the method can tell, the noise dropped. The margins are wide
// (the values measured are printed; on an AVX2 EPYC, 2026-12-22: saliency
// relative to the strongest block 1.0 against 0.04, gates 0.89 against
// 0.012), so that another CPU's kernels, which change a seed's numbers, do
// not change the verdicts. What the defaults do here is in docs/search.md
// ("A tiny case"): saliency relative to the start keeps the noise (0.35:
// the velocity start carries little), the gates' default penalty 0.1
// shrinks nothing in 4000 steps, and masked accepts the noise in 5 of 6
// seeds (its Algorithm 1 rounds accept any gain, however small).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/search/one_run.h"
#include "obspace/search/search.h"
#include "common/point_mass.h"

namespace obspace {
namespace {

const SpaceSpec& Start() {
  static const SpaceSpec s = ParseSpaceSpec("q_jt_dot");
  return s;
}

const std::vector<ChannelGroupSpec>& Groups() {
  static const std::vector<ChannelGroupSpec> g = {{"position", {"q_jt"}}, {"noise", {"noise"}}};
  return g;
}

TrainConfig Selector(SelectMethod method, double setting) {
  TrainConfig base = PointMassConfig(4000, 0);
  base.space = Start();
  return SelectorConfig(base, method, Start(), Groups(), setting);
}

void Print(const char* what, const GroupScores& s) {
  std::printf("%s: start actor %.4g critic %.4g", what, s.start_actor, s.start_critic);
  for (const GroupScore& g : s.groups)
    std::printf(" | %s actor %.4g (relative %.3f) critic %.4g (relative %.3f)%s", g.group.c_str(), g.actor,
                g.relative_actor, g.critic, g.relative_critic, g.selected ? " kept" : "");
  std::printf("\n");
}

TEST(OneRunRealTest, MaskedKeepsThePosition) {
  SacLearner run(Selector(SelectMethod::kMasked, 0.5), "", PointMassTask());
  run.Learn();
  MaskedScorer scorer(run, 10, 12345);
  SearchOptions so;
  so.start = Start();
  so.groups = Groups();
  so.prune = false;
  so.steps = 4000;
  const SearchResult r = RunSearch(scorer, so);
  for (const SearchStep& st : r.steps)
    std::printf("masked: %s -> %.3f %s\n", st.space.c_str(), st.score, st.accepted ? "accepted" : "rejected");
  EXPECT_TRUE(r.best.Has("q_jt")) << r.best.ToString();
  // Seeing the position is worth far more than the velocity alone (-10 to
  // -18 without it, -0.7 to -1.5 with it over seeds 0-5; the noise, which
  // seeds 0-5 accepted in 5, is not checked).
  bool position = false;
  for (const SearchStep& st : r.steps)
    if (st.group == "position" && st.accepted) {
      position = true;
      EXPECT_GT(st.score, r.steps.front().score + 3.0);
    }
  EXPECT_TRUE(position);
}

TEST(OneRunRealTest, SaliencyAgainstTheStrongestBlockKeepsThePositionAndDropsTheNoise) {
  SacLearner run(Selector(SelectMethod::kSaliency, 0.5), "", PointMassTask());
  run.Learn();
  const GroupScores s = MeasureSaliency(run, Start(), Groups(), 4096, 0, 0.25, /*to_strongest=*/true);
  Print("saliency (strongest)", s);
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_TRUE(s.groups[0].selected);
  EXPECT_FALSE(s.groups[1].selected);
  EXPECT_LT(s.groups[1].relative_actor, 0.12);
  // Relative to the velocity start, which carries little, both look salient.
  const GroupScores st = MeasureSaliency(run, Start(), Groups(), 4096, 0, 0.25);
  Print("saliency (start)", st);
  EXPECT_GT(st.groups[0].relative_actor, 10.0 * st.groups[1].relative_actor);
}

TEST(OneRunRealTest, GatesKeepThePositionAndDropTheNoise) {
  // Penalty 1 over 3500 updates at lr 1e-3: a total shrink of 3.5 per
  // column, about what the default 0.1 gives over IDP's K = 30k at lr 3e-3.
  SacLearner run(Selector(SelectMethod::kGates, 1.0), "", PointMassTask());
  run.Learn();
  const GroupScores s = MeasureGates(run, Start(), Groups(), 0.1);
  Print("gates", s);
  ASSERT_EQ(s.groups.size(), 2u);
  EXPECT_TRUE(s.groups[0].selected);
  EXPECT_GT(s.groups[0].relative_actor, 0.4);
  EXPECT_FALSE(s.groups[1].selected);
  EXPECT_LT(s.groups[1].relative_actor, 0.05);
}

}  // namespace
}  // namespace obspace
