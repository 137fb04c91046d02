#include "obspace/search/search.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>

#include "obspace/util/numbers.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

// Deterministic Fisher-Yates with the project's RNG (std::shuffle's result
// depends on the standard library).
template <typename T>
void Shuffle(std::vector<T>& v, Rng& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.Next() % i]);
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += (out.empty() ? "" : ",") + s;
  return out;
}

bool Same(const SearchStep& a, const std::string& group, const std::string& space) {
  return a.group == group && a.space == space;
}

}  // namespace

std::vector<RaceCheck> DefaultRace() { return {{0.25, 0.10}, {0.5, 0.05}}; }

std::vector<RaceCheck> ParseRace(const std::string& text) {
  if (text == "default" || text == "fast") return DefaultRace();
  if (text == "none" || text.empty()) return {};
  std::vector<RaceCheck> out;
  const auto bad = [&](const std::string& why) {
    throw std::invalid_argument("race '" + text + "': " + why +
                                "; valid: default, none, or fraction:margin pairs with increasing fractions in (0, 1) "
                                "and margins in [0, 10], e.g. 0.25:0.1,0.5:0.05");
  };
  for (const std::string& item : SplitList(text, ',', /*trim=*/false)) {
    const size_t colon = item.find(':');
    if (colon == std::string::npos) bad("item '" + item + "' is not fraction:margin");
    const std::optional<double> fraction = ReadNumber(item.substr(0, colon), /*allow_inf=*/true);
    const std::optional<double> margin = ReadNumber(item.substr(colon + 1), /*allow_inf=*/true);
    if (!fraction || !margin) bad("item '" + item + "' is not two numbers");
    RaceCheck c;
    c.fraction = *fraction;
    c.margin = *margin;
    if (!(c.fraction > 0.0 && c.fraction < 1.0)) bad("fraction in '" + item + "' is outside (0, 1)");
    if (!(c.margin >= 0.0 && c.margin <= 10.0)) bad("margin in '" + item + "' is outside [0, 10]");
    if (!out.empty() && c.fraction <= out.back().fraction) bad("fractions must increase");
    out.push_back(c);
  }
  return out;
}

std::string RaceText(const std::vector<RaceCheck>& race) {
  if (race.empty()) return "none";
  std::string out;
  for (const RaceCheck& c : race) out += fmt::format("{}{}:{}", out.empty() ? "" : ",", c.fraction, c.margin);
  return out;
}

std::vector<double> RaceRunning(const std::vector<EpisodeRecord>& episodes, const RaceLimits& limits) {
  std::vector<double> out;
  bool stopped = false;
  for (size_t i = 0; i < limits.steps.size(); ++i) {
    const double r = stopped ? std::numeric_limits<double>::quiet_NaN() : RunningMeanReturn(episodes, limits.steps[i]);
    stopped = stopped || r < limits.stop_below[i];
    out.push_back(r);
  }
  return out;
}

std::vector<std::pair<int64_t, double>> StopBelow(const RaceLimits& limits) {
  std::vector<std::pair<int64_t, double>> out;
  for (size_t i = 0; i < limits.steps.size(); ++i)
    if (std::isfinite(limits.stop_below[i])) out.emplace_back(limits.steps[i], limits.stop_below[i]);
  return out;
}

RaceOutcome Trainer::TrainAndRace(const SpaceSpec&, uint64_t, ScoreMetric, const RaceLimits&) {
  throw std::logic_error("this trainer cannot race candidates (the fast search mode)");
}

ScoreMetric ParseScoreMetric(const std::string& text) {
  if (text == "all") return ScoreMetric::kAll;
  if (text == "half") return ScoreMetric::kHalf;
  if (text == "test") return ScoreMetric::kTest;
  throw std::invalid_argument("unknown score metric '" + text + "'; valid metrics: all, half, test");
}

const char* ScoreMetricName(ScoreMetric m) {
  switch (m) {
    case ScoreMetric::kAll: return "all";
    case ScoreMetric::kHalf: return "half";
    case ScoreMetric::kTest: return "test";
  }
  return "?";
}

std::vector<ChannelGroupSpec> SemanticGroups(const mjModel& m, const DefaultObservationSource* task) {
  // A task's own groups (a task file's `groups`), as given: a group naming
  // a channel the model lacks is an error, not silently dropped.
  if (task && !task->SearchGroups().empty()) {
    std::vector<ChannelGroupSpec> out;
    for (const NamedChannels& g : task->SearchGroups()) {
      ChannelGroupSpec spec{g.name, {}};
      try {
        for (const ChannelRequest& c : ParseSpaceSpec(Join(g.items), &task->TaskPresets()).channels) {
          spec.channels.push_back(c.name);
        }
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument("the task's search group '" + g.name + "' (groups." + g.name + "): " + e.what());
      }
      out.push_back(std::move(spec));
    }
    return out;
  }
  // The paper's candidate groups (section "Optimization of Observation
  // Spaces"): the channel table's search_group column, in table order.
  std::vector<ChannelGroupSpec> all;
  for (const ChannelDef& c : Channels()) {
    if (c.search_group == nullptr) continue;
    auto g = std::find_if(all.begin(), all.end(), [&](const ChannelGroupSpec& x) { return x.name == c.search_group; });
    if (g == all.end()) {
      all.push_back({c.search_group, {c.name}});
    } else {
      g->channels.push_back(c.name);
    }
  }
  const ObsModelInfo info = ObsModelInfo::Resolve(m, task);
  std::vector<ChannelGroupSpec> out;
  for (const ChannelGroupSpec& g : all) {
    bool has_dims = true;
    for (const std::string& c : g.channels) has_dims = has_dims && FindChannel(c)->dim(m, info, {}) > 0;
    if (has_dims) out.push_back(g);
  }
  return out;
}

std::vector<ChannelGroupSpec> RandomGroups(const mjModel& m, const DefaultObservationSource* task, const SpaceSpec& start,
                                           uint64_t seed) {
  const ObsModelInfo info = ObsModelInfo::Resolve(m, task);
  std::vector<std::string> pool;
  // The model's sensors join the pool on tasks that define their own
  // presets or groups (task files); on the paper's tasks their touch sensors
  // are the contact channel already, and the pool stays the paper's.
  const bool sensors = task && (!task->SearchGroups().empty() || !task->TaskPresets().empty());
  for (const std::string& name : ChannelNamesOn(m, info)) {
    const ChannelGroup g = FindChannel(name)->group;
    if (g == ChannelGroup::kProbe || g == ChannelGroup::kDefault || start.Has(name)) continue;
    if (g == ChannelGroup::kSensor && !sensors) continue;
    pool.push_back(name);
  }
  Rng rng(seed ^ 0x6A0F5ULL);
  Shuffle(pool, rng);
  const size_t n = std::max<size_t>(1, SemanticGroups(m, task).size());
  std::vector<ChannelGroupSpec> out(std::min(n, pool.size()));
  for (size_t i = 0; i < out.size(); ++i) out[i].name = "random_" + std::to_string(i);
  for (size_t i = 0; i < pool.size(); ++i) out[i % out.size()].channels.push_back(pool[i]);
  return out;
}

std::vector<int64_t> RaceCheckSteps(const std::vector<RaceCheck>& race, int64_t steps) {
  std::vector<int64_t> check_steps;
  for (const RaceCheck& c : race) {
    const int64_t s = std::max<int64_t>(1, std::llround(c.fraction * static_cast<double>(steps)));
    if (!check_steps.empty() && s <= check_steps.back()) {
      throw std::invalid_argument(fmt::format("search: race '{}' has two checks at step {} with K = {}; use fewer "
                                              "checks or a larger K",
                                              RaceText(race), s, steps));
    }
    check_steps.push_back(s);
  }
  return check_steps;
}

SearchResult RunSearch(Trainer& trainer, const SearchOptions& opt, SearchJournal* journal) {
  if (opt.start.channels.empty()) throw std::invalid_argument("search: the start space is empty");
  const bool racing = !opt.race.empty();
  if (racing && opt.metric != ScoreMetric::kAll) {
    throw std::invalid_argument(std::string("search: the fast mode races on the All score; metric '") +
                                ScoreMetricName(opt.metric) + "' needs the paper's search (race: none)");
  }
  if (racing && opt.steps < 1) throw std::invalid_argument("search: the fast mode needs K (SearchOptions::steps)");
  // The race's check steps, and the incumbent's running All at each (the
  // curve of the trial whose score is the best score).
  const std::vector<int64_t> check_steps = RaceCheckSteps(opt.race, opt.steps);
  // What a journal of this race must have been written under.
  const std::string race_key = racing ? fmt::format("{} K {}", RaceText(opt.race), opt.steps) : "";
  std::vector<double> incumbent;
  auto limits = [&] {
    RaceLimits l;
    l.steps = check_steps;
    for (size_t i = 0; i < check_steps.size(); ++i) {
      const double inc = i < incumbent.size() ? incumbent[i] : std::numeric_limits<double>::quiet_NaN();
      // No incumbent value (no episode had ended by then): no stop there.
      l.stop_below.push_back(std::isfinite(inc) ? inc - opt.race[i].margin * std::abs(inc)
                                                : -std::numeric_limits<double>::infinity());
    }
    return l;
  };
  auto prefetch = [&](const std::vector<SpaceSpec>& spaces) {
    if (racing) {
      trainer.PrefetchRacing(spaces, opt.seed, opt.metric, limits());
    } else {
      trainer.Prefetch(spaces, opt.seed, opt.metric);
    }
  };
  SearchResult res;
  size_t replayed = 0;
  // Runs one candidate, or takes its result from the journal of an
  // interrupted search (it must match what this search proposes).
  auto evaluate = [&](SearchStep step, const SpaceSpec& space) -> SearchStep {
    if (journal && replayed < journal->replay.size()) {
      const SearchStep& old = journal->replay[replayed];
      if (!Same(old, step.group, step.space)) {
        throw std::invalid_argument("search journal does not match this search (step " + std::to_string(replayed) +
                                    " was '" + old.space + "', now '" + step.space + "'); use a new folder");
      }
      if (old.running.empty() == racing) {
        throw std::invalid_argument(std::string("search journal is of the ") + (racing ? "paper's search" : "fast mode") +
                                    ", this search is " + (racing ? "the fast mode" : "the paper's") +
                                    "; use a new folder");
      }
      if (!old.race.empty() && old.race != race_key) {  // (journals before 2026-12-18 do not say)
        throw std::invalid_argument("search journal was raced under '" + old.race + "', this search races '" +
                                    race_key + "'; use a new folder");
      }
      ++replayed;
      return old;
    }
    if (!racing) {
      step.score = trainer.TrainAndScore(space, opt.seed, opt.metric);
      return step;
    }
    const RaceLimits lim = limits();
    const RaceOutcome o = trainer.TrainAndRace(space, opt.seed, opt.metric, lim);
    step.race = race_key;
    step.score = o.score;
    step.running = o.running;
    // The first check it fell behind at (the trainer stopped it there).
    for (size_t i = 0; i < lim.steps.size() && i < o.running.size(); ++i) {
      if (o.running[i] < lim.stop_below[i]) {
        step.stopped_at = lim.steps[i];
        step.race_score = o.running[i];
        step.race_limit = lim.stop_below[i];
        break;
      }
    }
    return step;
  };
  auto record = [&](const SearchStep& s, bool fresh) {
    res.steps.push_back(s);
    if (fresh && journal && journal->on_step) journal->on_step(s);
  };

  std::vector<ChannelGroupSpec> order = opt.groups;
  Rng rng(opt.seed ^ 0x5EA4C4ULL);
  Shuffle(order, rng);
  // The candidates a round will propose from `best`, starting at group
  // `from`, in proposal order (what a parallel trainer may start at once).
  auto round_candidates = [&](const SpaceSpec& best, const ChannelGroupSpec* from,
                              const std::set<std::string>& used_groups) {
    std::vector<SpaceSpec> out;
    bool on = from == nullptr;
    for (const ChannelGroupSpec& h : order) {
      on = on || &h == from;
      if (!on || used_groups.count(h.name)) continue;
      SpaceSpec c2 = best;
      for (const std::string& c : h.channels)
        if (!best.Has(c)) c2.channels.push_back(ChannelRequest{c, {}, false});
      if (c2.channels.size() == best.channels.size()) continue;
      c2.name = "custom";
      out.push_back(c2);
    }
    return out;
  };

  SearchStep first;
  first.index = 0;
  first.space = opt.start.ToString();
  const bool fresh0 = !(journal && replayed < journal->replay.size());
  if (fresh0) {
    // The start space and the first round do not depend on each other's
    // scores (in the fast mode they do: the round races the start's curve).
    std::vector<SpaceSpec> ahead = {opt.start};
    if (!racing)
      for (SpaceSpec& c : round_candidates(opt.start, nullptr, {})) ahead.push_back(std::move(c));
    prefetch(ahead);
  }
  first = evaluate(first, opt.start);
  incumbent = first.running;
  first.accepted = true;
  first.best_after = first.space;
  record(first, fresh0);
  res.best = opt.start;
  res.best_score = first.score;
  std::string best_scored = first.space;  // the space whose score best_score is

  std::set<std::string> used;  // groups accepted (even if later pruned) are not proposed again
  int index = 1;
  bool accepted_in_round = true;
  while (accepted_in_round) {
    accepted_in_round = false;
    bool prefetched = false;
    for (const ChannelGroupSpec& g : order) {
      if (used.count(g.name)) continue;
      std::vector<ChannelRequest> add;
      for (const std::string& c : g.channels)
        if (!res.best.Has(c)) add.push_back(ChannelRequest{c, {}, false});
      if (add.empty()) {
        used.insert(g.name);  // already fully in the best space
        continue;
      }
      SpaceSpec cand = res.best;
      for (const ChannelRequest& r : add) cand.channels.push_back(r);
      cand.name = "custom";
      SearchStep step;
      step.index = index++;
      step.group = g.name;
      step.space = cand.ToString();
      const bool fresh = !(journal && replayed < journal->replay.size());
      if (fresh && !prefetched) {
        // This and the round's remaining candidates, in proposal order, for
        // a parallel trainer to start at once.
        const std::vector<SpaceSpec> ahead = round_candidates(res.best, &g, used);
        prefetch(ahead);
        prefetched = true;
      }
      step = evaluate(step, cand);
      // A candidate stopped by the race is rejected; the others decide as
      // in the paper.
      if (step.stopped_at == 0 && trainer.Beats(step.space, step.score, best_scored, res.best_score)) {
        // Accepted: prune with Algorithm 2, then restart the round.
        step.accepted = true;
        used.insert(g.name);
        res.selected_groups.push_back(g.name);
        if (opt.prune && fresh) {
          // The round is over: its candidates not started yet are dropped
          // now, not kept wanted (and started) while Algorithm 2 trains.
          prefetch({});
          const ProbeResult pr = trainer.Probe(cand, opt.seed);
          step.pruned = pr.removed;
        }
        SpaceSpec kept = cand;
        std::erase_if(kept.channels, [&](const ChannelRequest& r) {
          return std::find(step.pruned.begin(), step.pruned.end(), r.name) != step.pruned.end();
        });
        if (kept.channels.empty()) kept = cand;  // never prune to nothing
        res.best = kept;
        res.best_score = step.score;
        best_scored = step.space;
        incumbent = step.running;
        step.best_after = kept.ToString();
        record(step, fresh);
        accepted_in_round = true;
        break;
      }
      step.best_after = res.best.ToString();
      record(step, fresh);
    }
    // A round without acceptance tried every remaining group: converged.
    if (!accepted_in_round) break;
    // Groups rejected before this acceptance may help the new best space:
    // they stay eligible (only accepted groups are used up).
  }
  prefetch({});  // nothing more will be asked
  return res;
}

}  // namespace obspace
