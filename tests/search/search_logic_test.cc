// Algorithm 1 (RunSearch) against a scripted Trainer: acceptance, pruning,
// convergence, retries, proposal order, journal replay; and the candidate
// groups (SemanticGroups, RandomGroups) on the built-in models.
//
// The proposal order is a seeded shuffle the tests do not hard-code: they
// read it from a run in which nothing is accepted (one round that tries every
// group) and script the scores by position in that order, so each expected
// sequence of candidates is worked out from the documented rule alone.
#include "obspace/search/search.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "obspace/obs/channel.h"
#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {
namespace {

using ChannelSet = std::set<std::string>;

ChannelSet ChannelsOf(const SpaceSpec& s) {
  ChannelSet out;
  for (const ChannelRequest& r : s.channels) out.insert(r.name);
  return out;
}

bool Contains(const ChannelSet& s, const std::string& c) { return s.count(c) > 0; }

// A Trainer whose scores and probe results are functions of the candidate's
// channel set; it records every call.
class FakeTrainer final : public Trainer {
 public:
  struct ScoreCall {
    ChannelSet channels;
    std::string space;
    uint64_t seed = 0;
    ScoreMetric metric = ScoreMetric::kAll;
  };
  struct ProbeCall {
    ChannelSet channels;
    std::string space;
    uint64_t seed = 0;
  };

  explicit FakeTrainer(std::function<double(const ChannelSet&)> score,
                       std::function<std::vector<std::string>(const ChannelSet&)> removed = nullptr)
      : score_(std::move(score)), removed_(std::move(removed)) {}

  double TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) override {
    score_calls.push_back(ScoreCall{ChannelsOf(space), space.ToString(), seed, metric});
    return score_(ChannelsOf(space));
  }

  ProbeResult Probe(const SpaceSpec& space, uint64_t seed) override {
    probe_calls.push_back(ProbeCall{ChannelsOf(space), space.ToString(), seed});
    prefetch_before_probe.push_back(prefetch_calls.size());
    ProbeResult r;
    if (removed_) r.removed = removed_(ChannelsOf(space));
    return r;
  }

  void Prefetch(const std::vector<SpaceSpec>& spaces, uint64_t seed, ScoreMetric metric) override {
    std::vector<std::string> texts;
    for (const SpaceSpec& s : spaces) texts.push_back(s.ToString());
    prefetch_calls.push_back(texts);
    prefetch_before_score.push_back(score_calls.size());
    if (expected_seed >= 0) {
      EXPECT_EQ(static_cast<int64_t>(seed), expected_seed);
    }
    (void)metric;
  }

  std::vector<ScoreCall> score_calls;
  std::vector<ProbeCall> probe_calls;
  std::vector<std::vector<std::string>> prefetch_calls;  // each call's spaces
  std::vector<size_t> prefetch_before_score;             // score calls made before it
  std::vector<size_t> prefetch_before_probe;             // per probe call: prefetch calls made before it
  int64_t expected_seed = -1;  // checked when set

 private:
  std::function<double(const ChannelSet&)> score_;
  std::function<std::vector<std::string>(const ChannelSet&)> removed_;
};

// Start space and single-channel groups with real channel names (the search
// never builds the spaces, but the names keep the texts realistic).
SpaceSpec Start() { return ParseSpaceSpec("q_jt,theta"); }

std::vector<ChannelGroupSpec> FourGroups() {
  return {{"A", {"z"}}, {"B", {"c1_dot"}}, {"C", {"contact"}}, {"D", {"prev_action"}}};
}

std::vector<ChannelGroupSpec> FiveGroups() {
  std::vector<ChannelGroupSpec> g = FourGroups();
  g.push_back({"E", {"c_i"}});
  return g;
}

SearchOptions Options(std::vector<ChannelGroupSpec> groups, uint64_t seed, bool prune = true) {
  SearchOptions o;
  o.start = Start();
  o.groups = std::move(groups);
  o.seed = seed;
  o.prune = prune;
  return o;
}

// The channel of a single-channel group, by name.
std::string ChannelOfGroup(const std::vector<ChannelGroupSpec>& groups, const std::string& name) {
  for (const ChannelGroupSpec& g : groups)
    if (g.name == name) return g.channels.at(0);
  ADD_FAILURE() << "no group " << name;
  return "";
}

// Group names of the candidates after the start step.
std::vector<std::string> ProposedGroups(const SearchResult& r) {
  std::vector<std::string> out;
  for (size_t i = 1; i < r.steps.size(); ++i) out.push_back(r.steps[i].group);
  return out;
}

// The seeded proposal order: with every candidate scoring the same as the
// start, nothing is accepted and the single round tries every group in order.
std::vector<std::string> ProposalOrder(const std::vector<ChannelGroupSpec>& groups, uint64_t seed) {
  FakeTrainer flat([](const ChannelSet&) { return 1.0; });
  const SearchResult r = RunSearch(flat, Options(groups, seed));
  EXPECT_TRUE(r.selected_groups.empty());
  EXPECT_EQ(flat.score_calls.size(), groups.size() + 1);
  return ProposedGroups(r);
}

void ExpectSameStep(const SearchStep& a, const SearchStep& b, size_t i) {
  EXPECT_EQ(a.index, b.index) << "step " << i;
  EXPECT_EQ(a.group, b.group) << "step " << i;
  EXPECT_EQ(a.space, b.space) << "step " << i;
  EXPECT_EQ(a.score, b.score) << "step " << i;
  EXPECT_EQ(a.accepted, b.accepted) << "step " << i;
  EXPECT_EQ(a.pruned, b.pruned) << "step " << i;
  EXPECT_EQ(a.best_after, b.best_after) << "step " << i;
}

void ExpectSameResult(const SearchResult& a, const SearchResult& b) {
  EXPECT_EQ(a.best.ToString(), b.best.ToString());
  EXPECT_EQ(a.best_score, b.best_score);
  EXPECT_EQ(a.selected_groups, b.selected_groups);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t i = 0; i < a.steps.size(); ++i) ExpectSameStep(a.steps[i], b.steps[i], i);
}

// ---------------------------------------------------------------------------

TEST(ProposalOrderTest, IsAPermutationOfTheGroups) {
  const std::vector<ChannelGroupSpec> groups = FiveGroups();
  std::vector<std::string> order = ProposalOrder(groups, 3);
  std::sort(order.begin(), order.end());
  EXPECT_EQ(order, (std::vector<std::string>{"A", "B", "C", "D", "E"}));
}

TEST(RunSearchTest, StartSpaceIsScoredFirstAndEveryCallGetsTheSeedAndMetric) {
  FakeTrainer t([](const ChannelSet& s) { return static_cast<double>(s.size()); });
  SearchOptions opt = Options(FourGroups(), 17);
  opt.metric = ScoreMetric::kHalf;
  const SearchResult r = RunSearch(t, opt);
  ASSERT_FALSE(t.score_calls.empty());
  EXPECT_EQ(t.score_calls[0].channels, ChannelsOf(Start()));
  ASSERT_FALSE(r.steps.empty());
  EXPECT_EQ(r.steps[0].index, 0);
  EXPECT_EQ(r.steps[0].group, "");
  EXPECT_EQ(r.steps[0].space, Start().ToString());
  EXPECT_TRUE(r.steps[0].accepted);
  EXPECT_EQ(r.steps[0].score, 2.0);
  for (const FakeTrainer::ScoreCall& c : t.score_calls) {
    EXPECT_EQ(c.seed, 17u);
    EXPECT_EQ(c.metric, ScoreMetric::kHalf);
  }
  for (const FakeTrainer::ProbeCall& c : t.probe_calls) EXPECT_EQ(c.seed, 17u);
  // One step per training run, in call order, indexed 0, 1, 2, ...
  ASSERT_EQ(r.steps.size(), t.score_calls.size());
  for (size_t i = 0; i < r.steps.size(); ++i) {
    EXPECT_EQ(r.steps[i].index, static_cast<int>(i));
    EXPECT_EQ(r.steps[i].space, t.score_calls[i].space);
  }
}

TEST(RunSearchTest, EmptyStartSpaceThrows) {
  FakeTrainer t([](const ChannelSet&) { return 0.0; });
  SearchOptions opt = Options(FourGroups(), 0);
  opt.start = SpaceSpec{};
  EXPECT_THROW(RunSearch(t, opt), std::invalid_argument);
  EXPECT_TRUE(t.score_calls.empty());
}

// (a) Only a strictly greater score is accepted.
TEST(RunSearchTest, AcceptsOnlyStrictImprovement) {
  // Start 1.0; A ties, B is worse, C is better by a hair, D ties with the new best.
  const std::vector<ChannelGroupSpec> groups = FourGroups();
  FakeTrainer t([](const ChannelSet& s) {
    double v = 1.0;
    if (Contains(s, "c1_dot")) v -= 0.5;  // B
    if (Contains(s, "contact")) v += 1e-9;  // C
    return v;  // A (z) and D (prev_action) change nothing
  });
  const SearchResult r = RunSearch(t, Options(groups, 5, /*prune=*/false));
  EXPECT_EQ(r.selected_groups, std::vector<std::string>{"C"});
  EXPECT_EQ(ChannelsOf(r.best), (ChannelSet{"q_jt", "theta", "contact"}));
  EXPECT_EQ(r.best_score, 1.0 + 1e-9);
  // Every step is accepted iff it beat the best score before it.
  double best = r.steps.at(0).score;
  int accepted = 0;
  for (size_t i = 1; i < r.steps.size(); ++i) {
    const SearchStep& s = r.steps[i];
    EXPECT_EQ(s.accepted, s.score > best) << "step " << i << " (" << s.group << ")";
    if (s.group == "A" || s.group == "D") {
      EXPECT_FALSE(s.accepted) << "a tie must be rejected: " << s.space;
    }
    if (s.accepted) {
      best = s.score;
      ++accepted;
    }
  }
  EXPECT_EQ(accepted, 1);
  // A and D tie both before and after C's acceptance: they were tried and rejected.
  const std::vector<std::string> proposed = ProposedGroups(r);
  EXPECT_NE(std::find(proposed.begin(), proposed.end(), "A"), proposed.end());
  EXPECT_NE(std::find(proposed.begin(), proposed.end(), "D"), proposed.end());
}

TEST(RunSearchTest, NothingBetterKeepsTheStartAfterOneRound) {
  const std::vector<ChannelGroupSpec> groups = FourGroups();
  FakeTrainer t([](const ChannelSet& s) { return s.size() == 2 ? 3.0 : 2.0; });  // every addition hurts
  const SearchResult r = RunSearch(t, Options(groups, 1));
  EXPECT_EQ(r.best.ToString(), Start().ToString());
  EXPECT_EQ(r.best_score, 3.0);
  EXPECT_TRUE(r.selected_groups.empty());
  EXPECT_EQ(t.score_calls.size(), 1u + groups.size());
  EXPECT_TRUE(t.probe_calls.empty());
  for (const SearchStep& s : r.steps) EXPECT_EQ(s.best_after, Start().ToString());
}

// (b) Algorithm 2 runs once per acceptance, on the accepted candidate, and
// its removed channels leave the best space.
TEST(RunSearchTest, ProbeAfterAcceptancePrunesTheBestSpace) {
  const std::vector<ChannelGroupSpec> groups = {
      {"A", {"z"}}, {"B", {"c1_dot", "contact"}}, {"C", {"prev_action"}}};
  // Only B helps; the probe of B's candidate finds its contact and the start's
  // theta unnecessary.
  auto score = [](const ChannelSet& s) { return Contains(s, "c1_dot") ? 2.0 : 1.0; };
  auto removed = [](const ChannelSet& s) {
    return Contains(s, "c1_dot") ? std::vector<std::string>{"contact", "theta"} : std::vector<std::string>{};
  };
  FakeTrainer t(score, removed);
  const SearchResult r = RunSearch(t, Options(groups, 2));

  EXPECT_EQ(r.selected_groups, std::vector<std::string>{"B"});
  ASSERT_EQ(t.probe_calls.size(), 1u);
  EXPECT_EQ(t.probe_calls[0].channels, (ChannelSet{"q_jt", "theta", "c1_dot", "contact"}));
  EXPECT_EQ(t.probe_calls[0].seed, 2u);
  // The probed space is exactly the accepted candidate.
  const auto acc = std::find_if(r.steps.begin() + 1, r.steps.end(), [](const SearchStep& s) { return s.accepted; });
  ASSERT_NE(acc, r.steps.end());
  EXPECT_EQ(acc->group, "B");
  EXPECT_EQ(t.probe_calls[0].space, acc->space);
  EXPECT_EQ(acc->pruned, (std::vector<std::string>{"contact", "theta"}));
  EXPECT_EQ(acc->best_after, r.best.ToString());

  EXPECT_EQ(ChannelsOf(r.best), (ChannelSet{"q_jt", "c1_dot"}));
  EXPECT_FALSE(r.best.Has("contact"));
  EXPECT_FALSE(r.best.Has("theta"));
  EXPECT_EQ(r.best_score, 2.0);
  // Candidates after the acceptance grow the pruned space.
  for (auto it = acc + 1; it != r.steps.end(); ++it) {
    const ChannelSet c = ChannelsOf(ParseSpaceSpec(it->space));
    EXPECT_FALSE(Contains(c, "theta")) << it->space;
    EXPECT_TRUE(Contains(c, "c1_dot")) << it->space;
    // B was accepted: it is not proposed again even though its contact was pruned.
    EXPECT_NE(it->group, "B");
  }
}

TEST(RunSearchTest, WithoutPruneProbeIsNeverCalled) {
  const std::vector<ChannelGroupSpec> groups = {
      {"A", {"z"}}, {"B", {"c1_dot", "contact"}}, {"C", {"prev_action"}}};
  // Every addition helps, so there are three acceptances.
  FakeTrainer t([](const ChannelSet& s) { return static_cast<double>(s.size()); },
                [](const ChannelSet&) { return std::vector<std::string>{"theta"}; });
  const SearchResult r = RunSearch(t, Options(groups, 2, /*prune=*/false));
  EXPECT_EQ(r.selected_groups.size(), 3u);
  EXPECT_TRUE(t.probe_calls.empty());
  EXPECT_EQ(ChannelsOf(r.best), (ChannelSet{"q_jt", "theta", "z", "c1_dot", "contact", "prev_action"}));
  for (const SearchStep& s : r.steps) EXPECT_TRUE(s.pruned.empty());
}

TEST(RunSearchTest, ProbeRemovingEverythingKeepsTheCandidate) {
  const std::vector<ChannelGroupSpec> groups = {{"A", {"z"}}};
  FakeTrainer t([](const ChannelSet& s) { return static_cast<double>(s.size()); },
                [](const ChannelSet& s) { return std::vector<std::string>(s.begin(), s.end()); });
  const SearchResult r = RunSearch(t, Options(groups, 0));
  ASSERT_EQ(t.probe_calls.size(), 1u);
  EXPECT_EQ(ChannelsOf(r.best), (ChannelSet{"q_jt", "theta", "z"}));
  EXPECT_FALSE(r.best.channels.empty());
}

// (c) Convergence, worked out by hand. With the order o0 o1 o2 o3:
//   o1 helps; o3 helps only once o1 is in the space; o0 and o2 never help.
//   start                         1 run
//   round 1: o0 (no), o1 (yes)    2 runs, restart
//   round 2: o0 (no), o2 (no), o3 (yes: o1 is in)   3 runs, restart
//   round 3: o0 (no), o2 (no)     2 runs, no acceptance: converged
//   total 8 runs.
TEST(RunSearchTest, ConvergesAfterAFullRoundWithoutAcceptance) {
  const std::vector<ChannelGroupSpec> groups = FourGroups();
  for (uint64_t seed : {0u, 1u, 9u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::vector<std::string> o = ProposalOrder(groups, seed);
    ASSERT_EQ(o.size(), 4u);
    const std::string c1 = ChannelOfGroup(groups, o[1]), c3 = ChannelOfGroup(groups, o[3]);
    FakeTrainer t([&](const ChannelSet& s) {
      double v = 1.0;
      if (Contains(s, c1)) v += 1.0;
      if (Contains(s, c1) && Contains(s, c3)) v += 1.0;
      return v;
    });
    const SearchResult r = RunSearch(t, Options(groups, seed, /*prune=*/false));

    EXPECT_EQ(t.score_calls.size(), 8u);
    EXPECT_EQ(ProposedGroups(r), (std::vector<std::string>{o[0], o[1], o[0], o[2], o[3], o[0], o[2]}));
    std::vector<bool> accepted;
    for (size_t i = 1; i < r.steps.size(); ++i) accepted.push_back(r.steps[i].accepted);
    EXPECT_EQ(accepted, (std::vector<bool>{false, true, false, false, true, false, false}));
    EXPECT_EQ(r.selected_groups, (std::vector<std::string>{o[1], o[3]}));
    EXPECT_EQ(r.best_score, 3.0);
    EXPECT_EQ(ChannelsOf(r.best), (ChannelSet{"q_jt", "theta", c1, c3}));

    // The last round (after the last acceptance) tried every remaining group exactly once.
    size_t last_acc = 0;
    for (size_t i = 0; i < r.steps.size(); ++i)
      if (r.steps[i].accepted) last_acc = i;
    std::multiset<std::string> last_round;
    for (size_t i = last_acc + 1; i < r.steps.size(); ++i) {
      last_round.insert(r.steps[i].group);
      EXPECT_FALSE(r.steps[i].accepted);
    }
    std::multiset<std::string> remaining;
    for (const ChannelGroupSpec& g : groups)
      if (std::find(r.selected_groups.begin(), r.selected_groups.end(), g.name) == r.selected_groups.end())
        remaining.insert(g.name);
    EXPECT_EQ(last_round, remaining);
  }
}

TEST(RunSearchTest, StopsWhenNoGroupRemains) {
  // Every addition helps: each round accepts its first group; after the last
  // acceptance no group remains, so the search ends with 1 + n runs.
  const std::vector<ChannelGroupSpec> groups = FiveGroups();
  FakeTrainer t([](const ChannelSet& s) { return static_cast<double>(s.size()); });
  const SearchResult r = RunSearch(t, Options(groups, 4, /*prune=*/false));
  EXPECT_EQ(t.score_calls.size(), 1u + groups.size());
  EXPECT_EQ(r.selected_groups, ProposalOrder(groups, 4));
  for (const SearchStep& s : r.steps) EXPECT_TRUE(s.accepted);
  EXPECT_EQ(r.best_score, 2.0 + groups.size());
}

// (d) A group rejected before an acceptance is proposed again afterwards.
//   o0 helps only once o1 is in the space; o1 helps.
//   start; round 1: o0 (no), o1 (yes); round 2: o0 (yes, now);
//   round 3: o2 (no), o3 (no): converged.  1 + 2 + 1 + 2 = 6 runs.
TEST(RunSearchTest, RejectedGroupIsRetriedAfterALaterAcceptance) {
  const std::vector<ChannelGroupSpec> groups = FourGroups();
  for (uint64_t seed : {0u, 6u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const std::vector<std::string> o = ProposalOrder(groups, seed);
    ASSERT_EQ(o.size(), 4u);
    const std::string c0 = ChannelOfGroup(groups, o[0]), c1 = ChannelOfGroup(groups, o[1]);
    FakeTrainer t([&](const ChannelSet& s) {
      double v = 1.0;
      if (Contains(s, c1)) v += 1.0;
      if (Contains(s, c0) && Contains(s, c1)) v += 0.5;
      return v;
    });
    const SearchResult r = RunSearch(t, Options(groups, seed, /*prune=*/false));
    EXPECT_EQ(ProposedGroups(r), (std::vector<std::string>{o[0], o[1], o[0], o[2], o[3]}));
    ASSERT_EQ(r.steps.size(), 6u);
    EXPECT_FALSE(r.steps[1].accepted);
    EXPECT_TRUE(r.steps[2].accepted);
    EXPECT_TRUE(r.steps[3].accepted) << "the retried group must be accepted";
    EXPECT_EQ(r.selected_groups, (std::vector<std::string>{o[1], o[0]}));
    EXPECT_EQ(r.best_score, 2.5);
    EXPECT_EQ(t.score_calls.size(), 6u);
  }
}

TEST(RunSearchTest, GroupsAlreadyInTheBestSpaceAreNotProposed) {
  // "theta" is in the start; "Z2" only repeats what "ZV" adds.
  const std::vector<ChannelGroupSpec> groups = {
      {"T", {"theta"}}, {"ZV", {"z", "c1_dot"}}, {"Z2", {"z"}}, {"TC", {"theta", "contact"}}};
  FakeTrainer t([](const ChannelSet& s) { return Contains(s, "c1_dot") ? 2.0 : 1.0; });
  const SearchResult r = RunSearch(t, Options(groups, 8, /*prune=*/false));
  const std::vector<std::string> proposed = ProposedGroups(r);
  EXPECT_EQ(std::count(proposed.begin(), proposed.end(), "T"), 0);
  EXPECT_EQ(r.selected_groups, std::vector<std::string>{"ZV"});
  // After ZV's acceptance Z2 adds nothing: it is not proposed any more.
  const auto acc = std::find(proposed.begin(), proposed.end(), "ZV");
  ASSERT_NE(acc, proposed.end());
  EXPECT_EQ(std::count(acc, proposed.end(), "Z2"), 0);
  // TC adds only its missing channel.
  for (size_t i = 1; i < r.steps.size(); ++i) {
    if (r.steps[i].group != "TC") continue;
    const SpaceSpec cand = ParseSpaceSpec(r.steps[i].space);
    EXPECT_EQ(std::count_if(cand.channels.begin(), cand.channels.end(),
                            [](const ChannelRequest& c) { return c.name == "theta"; }),
              1)
        << r.steps[i].space;
    EXPECT_TRUE(cand.Has("contact"));
  }
}

// (e) The proposal order depends on the seed only.
TEST(RunSearchTest, ProposalOrderIsDeterministicPerSeed) {
  const std::vector<ChannelGroupSpec> groups = FiveGroups();
  const std::vector<std::string> first = ProposalOrder(groups, 0);
  EXPECT_EQ(ProposalOrder(groups, 0), first);
  bool differs = false;
  std::set<std::string> leaders;
  for (uint64_t seed = 0; seed < 50; ++seed) {
    const std::vector<std::string> o = ProposalOrder(groups, seed);
    EXPECT_EQ(ProposalOrder(groups, seed), o) << "seed " << seed;
    differs = differs || o != first;
    leaders.insert(o.at(0));
  }
  EXPECT_TRUE(differs) << "50 seeds gave the same order";
  EXPECT_EQ(leaders.size(), groups.size()) << "every group should lead the order for some seed";
  // The order does not depend on the scores: with acceptances, the first
  // candidate is still the order's first group.
  FakeTrainer t([](const ChannelSet& s) { return static_cast<double>(s.size()); });
  const SearchResult r = RunSearch(t, Options(groups, 0));
  EXPECT_EQ(r.selected_groups, first);
}

// A scripted search with acceptances, pruning, retries and rejections.
double RichScore(const ChannelSet& s) {
  double v = 1.0;
  if (Contains(s, "c1_dot")) v += 2.0;                         // B
  if (Contains(s, "z") && Contains(s, "c1_dot")) v += 1.0;     // A, after B
  if (Contains(s, "contact")) v -= 0.5;                        // C hurts
  if (Contains(s, "c_i")) v += 0.25;                           // E
  return v;                                                    // D (prev_action) ties
}
std::vector<std::string> RichRemoved(const ChannelSet& s) {
  if (Contains(s, "c_i")) return {"theta"};
  return {};
}

// (f) Resuming from any prefix of the journal gives the uninterrupted result
// and trains only the steps after the prefix.
TEST(RunSearchTest, ResumeFromJournalMatchesUninterruptedRun) {
  const std::vector<ChannelGroupSpec> groups = FiveGroups();
  const uint64_t seed = 11;
  FakeTrainer full_trainer(RichScore, RichRemoved);
  std::vector<SearchStep> journal_steps;
  SearchJournal journal;
  journal.on_step = [&](const SearchStep& s) { journal_steps.push_back(s); };
  const SearchResult full = RunSearch(full_trainer, Options(groups, seed), &journal);
  ASSERT_GE(full.steps.size(), 6u);
  ASSERT_EQ(full_trainer.probe_calls.size(), full.selected_groups.size());
  ASSERT_GE(full.selected_groups.size(), 2u);
  ASSERT_EQ(journal_steps.size(), full.steps.size());
  for (size_t i = 0; i < full.steps.size(); ++i) ExpectSameStep(journal_steps[i], full.steps[i], i);

  for (size_t k = 0; k <= full.steps.size(); ++k) {
    SCOPED_TRACE("resume after " + std::to_string(k) + " steps");
    FakeTrainer fresh(RichScore, RichRemoved);
    std::vector<SearchStep> new_steps;
    SearchJournal resume;
    resume.replay.assign(journal_steps.begin(), journal_steps.begin() + k);
    resume.on_step = [&](const SearchStep& s) { new_steps.push_back(s); };
    const SearchResult r = RunSearch(fresh, Options(groups, seed), &resume);
    ExpectSameResult(r, full);
    EXPECT_EQ(fresh.score_calls.size(), full.steps.size() - k);
    // The fresh runs are exactly the steps after the prefix.
    for (size_t i = 0; i < fresh.score_calls.size() && k + i < full.steps.size(); ++i)
      EXPECT_EQ(fresh.score_calls[i].space, full.steps[k + i].space);
    size_t probes = 0;
    for (size_t i = k; i < full.steps.size(); ++i) probes += full.steps[i].accepted && i > 0;
    EXPECT_EQ(fresh.probe_calls.size(), probes);
    // Only new steps are persisted.
    ASSERT_EQ(new_steps.size(), full.steps.size() - k);
    for (size_t i = 0; i < new_steps.size(); ++i) ExpectSameStep(new_steps[i], full.steps[k + i], k + i);
  }
}

TEST(RunSearchTest, ResumeUsesTheJournalScoresNotFreshOnes) {
  // The journal's results stand even if training would now score differently.
  const std::vector<ChannelGroupSpec> groups = FiveGroups();
  FakeTrainer first(RichScore, RichRemoved);
  std::vector<SearchStep> steps;
  SearchJournal j1;
  j1.on_step = [&](const SearchStep& s) { steps.push_back(s); };
  const SearchResult full = RunSearch(first, Options(groups, 11), &j1);
  FakeTrainer never([](const ChannelSet&) -> double {
    ADD_FAILURE() << "a fully replayed search must not train";
    return 0.0;
  });
  SearchJournal j2;
  j2.replay = steps;
  const SearchResult r = RunSearch(never, Options(groups, 11), &j2);
  ExpectSameResult(r, full);
  EXPECT_TRUE(never.probe_calls.empty());
}

TEST(RunSearchTest, MismatchedJournalThrows) {
  const std::vector<ChannelGroupSpec> groups = FiveGroups();
  auto run = [&](uint64_t seed) {
    FakeTrainer t(RichScore, RichRemoved);
    return RunSearch(t, Options(groups, seed));
  };
  const SearchResult a = run(11);
  ASSERT_GE(a.steps.size(), 3u);
  // Another seed whose first candidate differs.
  uint64_t other = 0;
  for (uint64_t s = 12; s < 100 && !other; ++s)
    if (run(s).steps.at(1).group != a.steps[1].group) other = s;
  ASSERT_NE(other, 0u);

  SearchJournal j;
  j.replay.assign(a.steps.begin(), a.steps.begin() + 3);
  FakeTrainer t(RichScore, RichRemoved);
  try {
    RunSearch(t, Options(groups, other), &j);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("journal"), std::string::npos) << e.what();
  }
  // It fails at the first differing step, before training anything.
  EXPECT_TRUE(t.score_calls.empty());

  // A journal of another start space fails on step 0.
  SearchOptions other_start = Options(groups, 11);
  other_start.start = ParseSpaceSpec("q_jt");
  SearchJournal j0;
  j0.replay.assign(a.steps.begin(), a.steps.begin() + 1);
  FakeTrainer t0(RichScore, RichRemoved);
  EXPECT_THROW(RunSearch(t0, other_start, &j0), std::invalid_argument);
  EXPECT_TRUE(t0.score_calls.empty());
}

// ---------------------------------------------------------------------------
// (g) Candidate groups and score metrics.

std::vector<std::string> Names(const std::vector<ChannelGroupSpec>& groups) {
  std::vector<std::string> out;
  for (const ChannelGroupSpec& g : groups) out.push_back(g.name);
  return out;
}

TEST(SemanticGroupsTest, HopperHasAllFiveGroups) {
  const auto task = TaskModel::Load("hopper");
  const std::vector<ChannelGroupSpec> g = SemanticGroups(task->model(), &task->rules());
  EXPECT_EQ(Names(g), (std::vector<std::string>{"C_1", "C_1_dot", "cartesian", "contact", "prev_action"}));
  std::map<std::string, std::vector<std::string>> channels;
  for (const ChannelGroupSpec& s : g) channels[s.name] = s.channels;
  EXPECT_EQ(channels["C_1"], std::vector<std::string>{"c1"});
  EXPECT_EQ(channels["C_1_dot"], std::vector<std::string>{"c1_dot"});
  EXPECT_EQ(channels["cartesian"], std::vector<std::string>{"c_i"});
  EXPECT_EQ(channels["contact"], std::vector<std::string>{"contact"});
  EXPECT_EQ(channels["prev_action"], std::vector<std::string>{"prev_action"});
}

TEST(SemanticGroupsTest, InvertedDoublePendulumHasNoContactGroup) {
  const auto task = TaskModel::Load("inverted_double_pendulum");
  const std::vector<ChannelGroupSpec> g = SemanticGroups(task->model(), &task->rules());
  const std::vector<std::string> names = Names(g);
  EXPECT_EQ(std::count(names.begin(), names.end(), "contact"), 0);
  EXPECT_FALSE(g.empty());
  // Every listed group can be added to RS on this model.
  for (const ChannelGroupSpec& s : g) {
    SpaceSpec spec = ParseSpaceSpec("rs");
    for (const std::string& c : s.channels) spec.channels.push_back(ChannelRequest{c, {}, false});
    EXPECT_NO_THROW(ObservationSpace::Build(*task, spec)) << s.name;
  }
}

// The pool RandomGroups documents: non-probe channels with dimensions, not in start.
std::set<std::string> RandomPool(const TaskModel& task, const SpaceSpec& start) {
  const ObsModelInfo info = ObsModelInfo::Resolve(task.model(), &task.rules());
  std::set<std::string> pool;
  for (const ChannelDef& c : Channels()) {
    if (c.group == ChannelGroup::kProbe || c.group == ChannelGroup::kDefault) continue;
    if (start.Has(c.name) || c.dim(task.model(), info, {}) == 0) continue;
    pool.insert(c.name);
  }
  return pool;
}

TEST(RandomGroupsTest, PartitionTheNonProbeChannelsOutsideTheStart) {
  for (const char* name : {"hopper", "inverted_double_pendulum"}) {
    SCOPED_TRACE(name);
    const auto task = TaskModel::Load(name);
    const SpaceSpec rs = ParseSpaceSpec("rs");
    const size_t n_semantic = SemanticGroups(task->model(), &task->rules()).size();
    const std::vector<ChannelGroupSpec> g = RandomGroups(task->model(), &task->rules(), rs, 7);
    EXPECT_EQ(g.size(), n_semantic);
    std::set<std::string> seen, names;
    size_t total = 0;
    for (const ChannelGroupSpec& s : g) {
      EXPECT_FALSE(s.channels.empty()) << s.name;
      names.insert(s.name);
      for (const std::string& c : s.channels) {
        ++total;
        seen.insert(c);
        EXPECT_FALSE(rs.Has(c)) << c << " is an RS channel";
        const ChannelDef* def = FindChannel(c);
        ASSERT_NE(def, nullptr) << c;
        EXPECT_NE(def->group, ChannelGroup::kProbe) << c << " is a probe channel";
        EXPECT_NE(def->group, ChannelGroup::kDefault) << c;
      }
    }
    EXPECT_EQ(names.size(), g.size()) << "group names must be distinct";
    EXPECT_EQ(total, seen.size()) << "groups must be disjoint";
    EXPECT_EQ(seen, RandomPool(*task, rs));
    // The whole of RS plus all random groups is a valid space on this model.
    SpaceSpec all = rs;
    for (const std::string& c : seen) all.channels.push_back(ChannelRequest{c, {}, false});
    EXPECT_NO_THROW(ObservationSpace::Build(*task, all));
  }
}

TEST(RandomGroupsTest, DeterministicPerSeed) {
  const auto task = TaskModel::Load("hopper");
  const SpaceSpec rs = ParseSpaceSpec("rs");
  auto dealt = [&](uint64_t seed) {
    std::vector<std::vector<std::string>> out;
    for (const ChannelGroupSpec& s : RandomGroups(task->model(), &task->rules(), rs, seed))
      out.push_back(s.channels);
    return out;
  };
  EXPECT_EQ(dealt(3), dealt(3));
  bool differs = false;
  for (uint64_t seed = 4; seed < 20 && !differs; ++seed) differs = dealt(seed) != dealt(3);
  EXPECT_TRUE(differs) << "the grouping should depend on the seed";
}

TEST(ScoreMetricTest, ParsesAndNamesEveryMetric) {
  for (ScoreMetric m : {ScoreMetric::kAll, ScoreMetric::kHalf, ScoreMetric::kTest})
    EXPECT_EQ(ParseScoreMetric(ScoreMetricName(m)), m);
  EXPECT_EQ(ParseScoreMetric("all"), ScoreMetric::kAll);
  EXPECT_EQ(ParseScoreMetric("half"), ScoreMetric::kHalf);
  EXPECT_EQ(ParseScoreMetric("test"), ScoreMetric::kTest);
}

TEST(ScoreMetricTest, BadTextThrowsListingTheValidOnes) {
  for (const char* bad : {"best", "", "All "}) {
    try {
      ParseScoreMetric(bad);
      ADD_FAILURE() << "expected std::invalid_argument for '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("'" + std::string(bad) + "'"), std::string::npos) << msg;
      for (const char* valid : {"all", "half", "test"}) EXPECT_NE(msg.find(valid), std::string::npos) << msg;
    }
  }
}


// ---------------------------------------------------------------------------
// Prefetch: the hint a parallel trainer uses to train a round at once.

// A scripted search with two acceptances and pruning.
SearchResult PrefetchRun(FakeTrainer& t, uint64_t seed) {
  t.expected_seed = static_cast<int64_t>(seed);
  return RunSearch(t, Options(FiveGroups(), seed));
}

FakeTrainer TwoAcceptances() {
  return FakeTrainer(
      [](const ChannelSet& s) {
        double v = 1.0;
        if (Contains(s, "c1_dot")) v += 1.0;
        if (Contains(s, "c_i")) v += 0.5;
        if (Contains(s, "contact")) v -= 0.2;
        return v;
      },
      [](const ChannelSet& s) {
        return Contains(s, "theta") ? std::vector<std::string>{"theta"} : std::vector<std::string>{};
      });
}

TEST(PrefetchTest, EveryScoredCandidateWasAnnouncedInProposalOrder) {
  for (uint64_t seed : {1u, 2u, 7u}) {
    FakeTrainer t = TwoAcceptances();
    const SearchResult r = PrefetchRun(t, seed);
    ASSERT_GE(t.prefetch_calls.size(), 2u);
    // The first call announces the start and the whole first round.
    EXPECT_EQ(t.prefetch_before_score.front(), 0u);
    EXPECT_EQ(t.prefetch_calls.front().at(0), Start().ToString());
    EXPECT_EQ(t.prefetch_calls.front().size(), FiveGroups().size() + 1);
    // The last call withdraws everything.
    EXPECT_TRUE(t.prefetch_calls.back().empty());
    // Every scored space appears in the latest announcement before it, and
    // the scored spaces of one announcement come in its order.
    for (size_t i = 0; i < t.score_calls.size(); ++i) {
      int latest = -1;
      for (size_t k = 0; k < t.prefetch_calls.size(); ++k)
        if (t.prefetch_before_score[k] <= i) latest = static_cast<int>(k);
      ASSERT_GE(latest, 0) << "score call " << i << " was never announced";
      const auto& list = t.prefetch_calls[latest];
      EXPECT_NE(std::find(list.begin(), list.end(), t.score_calls[i].space), list.end())
          << "seed " << seed << ": " << t.score_calls[i].space << " was not in the latest announcement";
    }
    // The start (with round 1), then one per round (acceptances + 1 rounds,
    // round 1 again, already in flight), a withdrawal before each probe
    // (the round is over), then the final withdrawal.
    EXPECT_EQ(t.prefetch_calls.size(), 2 * r.selected_groups.size() + 3) << "seed " << seed;
    ASSERT_EQ(t.prefetch_before_probe.size(), r.selected_groups.size());
    for (size_t k : t.prefetch_before_probe) {
      ASSERT_GT(k, 0u);
      EXPECT_TRUE(t.prefetch_calls[k - 1].empty()) << "seed " << seed << ": a round still announced during a probe";
    }
  }
}

TEST(PrefetchTest, AnnouncementsNeverChangeTheDecisions) {
  // A trainer that ignores Prefetch (the default) and one that records it
  // give the same search.
  class Plain final : public Trainer {
   public:
    explicit Plain(FakeTrainer& f) : f_(f) {}
    double TrainAndScore(const SpaceSpec& s, uint64_t seed, ScoreMetric m) override { return f_.TrainAndScore(s, seed, m); }
    ProbeResult Probe(const SpaceSpec& s, uint64_t seed) override { return f_.Probe(s, seed); }

   private:
    FakeTrainer& f_;
  };
  FakeTrainer a = TwoAcceptances(), b = TwoAcceptances();
  Plain plain(b);
  const SearchResult ra = PrefetchRun(a, 3);
  const SearchResult rb = RunSearch(plain, Options(FiveGroups(), 3));
  ExpectSameResult(ra, rb);
  EXPECT_FALSE(a.prefetch_calls.empty());
  EXPECT_TRUE(b.prefetch_calls.empty());
}

TEST(PrefetchTest, ResumedSearchAnnouncesOnlyWhatIsLeft) {
  FakeTrainer full = TwoAcceptances();
  const SearchResult ref = PrefetchRun(full, 4);
  ASSERT_GE(ref.steps.size(), 4u);
  SearchJournal j;
  j.replay.assign(ref.steps.begin(), ref.steps.begin() + 3);
  FakeTrainer rest = TwoAcceptances();
  rest.expected_seed = 4;
  const SearchResult r = RunSearch(rest, Options(FiveGroups(), 4), &j);
  ExpectSameResult(ref, r);
  // Nothing of the replayed part is announced or trained again.
  for (const auto& list : rest.prefetch_calls) {
    for (size_t i = 0; i < 3; ++i) {
      if (ref.steps[i].index == 0) continue;
      const bool later_again = std::any_of(ref.steps.begin() + 3, ref.steps.end(),
                                           [&](const SearchStep& s) { return s.space == ref.steps[i].space; });
      if (!later_again) {
        EXPECT_EQ(std::find(list.begin(), list.end(), ref.steps[i].space), list.end()) << ref.steps[i].space;
      }
    }
  }
  EXPECT_EQ(rest.score_calls.size(), ref.steps.size() - 3);
}

}  // namespace
}  // namespace obspace
