// The fast search mode (RunSearch with SearchOptions::race) against a
// scripted racing trainer: every candidate has a scripted learning curve (a
// training episode every 50 steps); the trainer stops a candidate exactly
// as the learner does (config stop_below: after a check step, when the mean
// return of the episodes so far is below the limit). Checked: a candidate
// that trails far is rejected at the first check; one within the margin
// early and ahead later is never rejected; a late bloomer behind at K/2 is
// (the rule's documented cost); the decisions equal the paper's search on
// curves that keep their order; a resumed search repeats every decision;
// bad rules and metrics are refused. Also RaceRunning / RunningMeanReturn.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "obspace/search/search.h"

namespace obspace {
namespace {

constexpr int64_t kK = 1000;

// A curve: the return of the episode ending at step s (every 50 steps).
using Curve = std::function<double(int64_t step)>;

std::vector<EpisodeRecord> Episodes(const Curve& c, int64_t until) {
  std::vector<EpisodeRecord> out;
  for (int64_t s = 50; s <= until; s += 50) out.push_back({s, c(s), 50, false});
  return out;
}

// Scores by the candidate's last group channel (the search appends groups).
class RacingTrainer final : public Trainer {
 public:
  explicit RacingTrainer(std::map<std::string, Curve> curves) : curves_(std::move(curves)) {}

  const Curve& CurveOf(const SpaceSpec& space) const {
    std::string key = "start";
    for (const ChannelRequest& r : space.channels)
      if (curves_.count(r.name)) key = r.name;
    return curves_.at(key);
  }

  double TrainAndScore(const SpaceSpec& space, uint64_t, ScoreMetric) override {
    ++calls;
    steps += kK;
    const auto eps = Episodes(CurveOf(space), kK);
    return RunningMeanReturn(eps, kK);
  }

  RaceOutcome TrainAndRace(const SpaceSpec& space, uint64_t, ScoreMetric, const RaceLimits& limits) override {
    ++calls;
    // As SacLearner: train to K unless a check's running All is below its limit.
    int64_t end = kK;
    const auto full = Episodes(CurveOf(space), kK);
    for (size_t i = 0; i < limits.steps.size(); ++i) {
      if (RunningMeanReturn(full, limits.steps[i]) < limits.stop_below[i]) {
        end = limits.steps[i];
        break;
      }
    }
    steps += end;
    trained[space.ToString()] = end;
    const auto eps = Episodes(CurveOf(space), end);
    return RaceOutcome{RunningMeanReturn(eps, end), RaceRunning(eps, limits)};
  }

  ProbeResult Probe(const SpaceSpec&, uint64_t) override { return {}; }

  int calls = 0;
  int64_t steps = 0;
  std::map<std::string, int64_t> trained;  // space -> steps trained (racing)

 private:
  std::map<std::string, Curve> curves_;
};

Curve Flat(double v) {
  return [v](int64_t) { return v; };
}
// Rises linearly from `from` at 0 to `to` at K.
Curve Ramp(double from, double to) {
  return [from, to](int64_t s) { return from + (to - from) * static_cast<double>(s) / kK; };
}

SearchOptions Options(std::vector<ChannelGroupSpec> groups, bool fast) {
  SearchOptions o;
  o.start = ParseSpaceSpec("q_jt,theta");
  o.groups = std::move(groups);
  o.seed = 3;
  o.prune = false;
  o.steps = kK;
  if (fast) o.race = DefaultRace();
  return o;
}

TEST(Race, ParseAndText) {
  EXPECT_EQ(RaceText(DefaultRace()), "0.25:0.1,0.5:0.05");
  EXPECT_EQ(RaceText(ParseRace("default")), "0.25:0.1,0.5:0.05");
  EXPECT_TRUE(ParseRace("none").empty());
  EXPECT_EQ(RaceText(ParseRace("0.2:0.05,0.4:0,0.6:0")), "0.2:0.05,0.4:0,0.6:0");
  for (const char* bad : {"0.5", "0.5:-1", "1.5:0", "0.5:0,0.25:0", "x:0", "0.5:0;0.6:0"}) {
    try {
      ParseRace(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(bad), std::string::npos) << msg;
      EXPECT_NE(msg.find("e.g. 0.25:0.1,0.5:0.05"), std::string::npos) << msg;
    }
  }
}

TEST(Race, RunningMeanAndTheStopRule) {
  const auto eps = Episodes(Ramp(0, 1000), kK);  // returns 50, 100, ..., 1000
  EXPECT_TRUE(std::isnan(RunningMeanReturn(eps, 49)));
  EXPECT_DOUBLE_EQ(RunningMeanReturn(eps, 100), 75.0);
  EXPECT_DOUBLE_EQ(RunningMeanReturn(eps, 120), 75.0);
  RaceLimits lim{{250, 500}, {-std::numeric_limits<double>::infinity(), 1000.0}};
  const std::vector<double> r = RaceRunning(eps, lim);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_DOUBLE_EQ(r[0], 150.0);
  EXPECT_DOUBLE_EQ(r[1], 275.0);
  // Stopped at the first check: the later one is not measured.
  lim.stop_below = {200.0, 0.0};
  const std::vector<double> s = RaceRunning(eps, lim);
  EXPECT_DOUBLE_EQ(s[0], 150.0);
  EXPECT_TRUE(std::isnan(s[1]));
}

TEST(Race, FarBehindIsRejectedAtTheFirstCheckAndCloseButAheadIsKept) {
  // start: flat 100. A: far behind (rejected at K/4). B: 5% behind at K/4
  // (inside the margin), ahead from K/2: accepted, trained fully.
  RacingTrainer t({{"start", Flat(100)}, {"z", Flat(40)}, {"c1_dot", Ramp(90, 200)}});
  const SearchResult r = RunSearch(t, Options({{"A", {"z"}}, {"B", {"c1_dot"}}}, true));
  std::map<std::string, const SearchStep*> by_group;  // the first step of each group
  for (const SearchStep& s : r.steps)
    if (!by_group.count(s.group)) by_group[s.group] = &s;
  ASSERT_TRUE(by_group.count("A"));
  ASSERT_TRUE(by_group.count("B"));
  const SearchStep& a = *by_group["A"];
  EXPECT_FALSE(a.accepted);
  EXPECT_EQ(a.stopped_at, 250);
  EXPECT_DOUBLE_EQ(a.race_score, 40.0);
  // The incumbent's All at step 250 less 10%: the start's (100), or B's
  // (mean of 90 + 110 s / K over s = 50..250: 106.5) when B came first.
  const bool a_first = a.index < by_group["B"]->index;
  EXPECT_DOUBLE_EQ(a.race_limit, a_first ? 90.0 : 106.5 - 10.65);
  const SearchStep& b = *by_group["B"];
  EXPECT_TRUE(b.accepted);
  EXPECT_EQ(b.stopped_at, 0);
  EXPECT_EQ(r.selected_groups, std::vector<std::string>{"B"});
  // The start and B trained K; A a quarter (and A again, against B's curve,
  // in the next round: stopped at once too).
  int64_t expect = 2 * kK;
  for (const SearchStep& s : r.steps)
    if (s.group == "A") expect += s.stopped_at;
  EXPECT_EQ(t.steps, expect);
  EXPECT_LT(t.steps, 4 * kK);
}

TEST(Race, ALateBloomerBehindAtHalfTimeIsTheRulesCost) {
  // C ends ahead of the incumbent but is 10% behind it at K/2: the fast mode
  // rejects it there; the paper's search accepts it. This is what the
  // default rule trades (docs/search.md, "The trade-off").
  const Curve late = [](int64_t s) { return s <= 500 ? 90.0 : 125.0; };
  RacingTrainer fast_t({{"start", Flat(100)}, {"contact", late}});
  RacingTrainer paper_t({{"start", Flat(100)}, {"contact", late}});
  const auto groups = std::vector<ChannelGroupSpec>{{"C", {"contact"}}};
  const SearchResult fast = RunSearch(fast_t, Options(groups, true));
  const SearchResult paper = RunSearch(paper_t, Options(groups, false));
  EXPECT_EQ(paper.selected_groups, std::vector<std::string>{"C"});
  EXPECT_TRUE(fast.selected_groups.empty());
  EXPECT_EQ(fast.steps.at(1).stopped_at, 500);
}

TEST(Race, TheDefaultKeepsACandidateAFewPercentBehindAtHalfTime) {
  // As Hopper seed 1's C_1 dot (2% behind at K/2, 3% ahead at K): the
  // default's 5% margin at K/2 lets it finish, and both modes accept it;
  // the rule without that margin (the default until 2026-12-18) stops it.
  const Curve close = [](int64_t s) { return s <= 500 ? 97.0 : 110.0; };
  const auto groups = std::vector<ChannelGroupSpec>{{"C", {"c1_dot"}}};
  RacingTrainer fast_t({{"start", Flat(100)}, {"c1_dot", close}});
  const SearchResult fast = RunSearch(fast_t, Options(groups, true));
  EXPECT_EQ(fast.selected_groups, std::vector<std::string>{"C"});
  EXPECT_EQ(fast.steps.at(1).stopped_at, 0);
  SearchOptions old = Options(groups, true);
  old.race = ParseRace("0.25:0.1,0.5:0");
  RacingTrainer old_t({{"start", Flat(100)}, {"c1_dot", close}});
  const SearchResult stopped = RunSearch(old_t, old);
  EXPECT_TRUE(stopped.selected_groups.empty());
  EXPECT_EQ(stopped.steps.at(1).stopped_at, 500);
}

TEST(Race, SameDecisionsAsThePapersSearchWhenCurvesKeepTheirOrder) {
  // Five groups with curves that never cross the incumbents they meet: the
  // fast mode accepts and rejects exactly what the paper's search does, with
  // fewer steps.
  std::map<std::string, Curve> curves = {{"start", Ramp(50, 150)},   {"z", Ramp(40, 120)},
                                         {"c1_dot", Ramp(60, 260)},  {"contact", Ramp(20, 80)},
                                         {"prev_action", Ramp(70, 300)}, {"c_i", Ramp(10, 90)}};
  const std::vector<ChannelGroupSpec> groups = {{"A", {"z"}}, {"B", {"c1_dot"}}, {"C", {"contact"}},
                                                {"D", {"prev_action"}}, {"E", {"c_i"}}};
  RacingTrainer paper_t(curves), fast_t(curves);
  const SearchResult paper = RunSearch(paper_t, Options(groups, false));
  const SearchResult fast = RunSearch(fast_t, Options(groups, true));
  ASSERT_EQ(paper.steps.size(), fast.steps.size());
  for (size_t i = 0; i < paper.steps.size(); ++i) {
    EXPECT_EQ(paper.steps[i].space, fast.steps[i].space) << i;
    EXPECT_EQ(paper.steps[i].accepted, fast.steps[i].accepted) << i;
  }
  EXPECT_EQ(paper.best.ToString(), fast.best.ToString());
  EXPECT_EQ(paper.selected_groups, fast.selected_groups);
  EXPECT_LT(fast_t.steps, paper_t.steps);
  int stopped = 0;
  for (const SearchStep& s : fast.steps) stopped += s.stopped_at > 0;
  EXPECT_GT(stopped, 0);
}

TEST(Race, AResumedSearchRepeatsEveryDecision) {
  std::map<std::string, Curve> curves = {{"start", Flat(100)}, {"z", Flat(40)}, {"c1_dot", Ramp(90, 200)},
                                         {"contact", Flat(95)}};
  const std::vector<ChannelGroupSpec> groups = {{"A", {"z"}}, {"B", {"c1_dot"}}, {"C", {"contact"}}};
  RacingTrainer whole_t(curves);
  std::vector<SearchStep> written;
  SearchJournal j1;
  j1.on_step = [&](const SearchStep& s) { written.push_back(s); };
  const SearchResult whole = RunSearch(whole_t, Options(groups, true), &j1);
  ASSERT_GE(written.size(), 3u);
  for (size_t cut = 1; cut < written.size(); ++cut) {
    RacingTrainer resumed_t(curves);
    SearchJournal j2;
    j2.replay.assign(written.begin(), written.begin() + static_cast<long>(cut));
    const SearchResult again = RunSearch(resumed_t, Options(groups, true), &j2);
    ASSERT_EQ(again.steps.size(), whole.steps.size()) << "cut " << cut;
    for (size_t i = 0; i < whole.steps.size(); ++i) {
      EXPECT_EQ(again.steps[i].accepted, whole.steps[i].accepted) << "cut " << cut << " step " << i;
      EXPECT_EQ(again.steps[i].stopped_at, whole.steps[i].stopped_at) << "cut " << cut << " step " << i;
      EXPECT_EQ(again.steps[i].race_limit, whole.steps[i].race_limit) << "cut " << cut << " step " << i;
    }
    EXPECT_EQ(resumed_t.calls, whole_t.calls - static_cast<int>(cut)) << "replayed steps are not retrained";
  }
  // A journal of the paper's search does not resume the fast mode.
  RacingTrainer paper_t(curves);
  std::vector<SearchStep> paper_steps;
  SearchJournal j3;
  j3.on_step = [&](const SearchStep& s) { paper_steps.push_back(s); };
  RunSearch(paper_t, Options(groups, false), &j3);
  SearchJournal j4;
  j4.replay = paper_steps;
  RacingTrainer t4(curves);
  EXPECT_THROW(RunSearch(t4, Options(groups, true), &j4), std::invalid_argument);
}

TEST(Race, AJournalOfAnotherRuleOrKIsRefused) {
  std::map<std::string, Curve> curves = {{"start", Flat(100)}, {"z", Flat(40)}, {"c1_dot", Ramp(90, 200)}};
  const std::vector<ChannelGroupSpec> groups = {{"A", {"z"}}, {"B", {"c1_dot"}}};
  RacingTrainer t(curves);
  std::vector<SearchStep> written;
  SearchJournal j;
  j.on_step = [&](const SearchStep& s) { written.push_back(s); };
  RunSearch(t, Options(groups, true), &j);
  ASSERT_FALSE(written.empty());
  EXPECT_EQ(written[0].race, "0.25:0.1,0.5:0.05 K 1000");
  SearchJournal again;
  again.replay = written;
  SearchOptions other = Options(groups, true);
  other.race = ParseRace("0.3:0.1,0.5:0");
  RacingTrainer t2(curves);
  EXPECT_THROW(RunSearch(t2, other, &again), std::invalid_argument);
  other = Options(groups, true);
  other.steps = 2000;
  EXPECT_THROW(RunSearch(t2, other, &again), std::invalid_argument);
}

TEST(Race, TwoChecksOnOneStepAreRefused) {
  RacingTrainer t({{"start", Flat(1)}});
  SearchOptions o = Options({{"A", {"z"}}}, true);
  o.race = ParseRace("0.25:0.1,0.26:0");
  o.steps = 40;  // both checks at step 10
  try {
    RunSearch(t, o);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("step 10"), std::string::npos) << e.what();
  }
}

TEST(Race, OnlyOnTheAllScore) {
  RacingTrainer t({{"start", Flat(1)}});
  SearchOptions o = Options({{"A", {"z"}}}, true);
  o.metric = ScoreMetric::kHalf;
  EXPECT_THROW(RunSearch(t, o), std::invalid_argument);
  o.metric = ScoreMetric::kAll;
  o.steps = 0;
  EXPECT_THROW(RunSearch(t, o), std::invalid_argument);
}

}  // namespace
}  // namespace obspace
