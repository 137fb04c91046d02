// Observation-space optimization (the paper's Algorithms 1 and 2).
//
// Algorithm 1 (RunSearch) grows a space from RS by semantic groups of
// channels, keeping a candidate only when its learning score improves, and
// after every accepted step removes the channels the Dropout-Permutation test
// (Algorithm 2, RunProbe in probe.h) finds unnecessary. Both talk to training
// through the small Trainer interface, so the logic is tested with scripted
// scores and runs for real on SAC.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/evaluation.h"

namespace obspace {

// Which score of a candidate run decides acceptance (the paper's ablation).
enum class ScoreMetric { kAll, kHalf, kTest };
ScoreMetric ParseScoreMetric(const std::string& text);  // "all" | "half" | "test"
const char* ScoreMetricName(ScoreMetric m);

// A named group of channels the search may add at once.
struct ChannelGroupSpec {
  std::string name;                  // e.g. "C_1", "contact", or "random_2"
  std::vector<std::string> channels;
};

// The outcome of the Dropout-Permutation test on one space.
struct ChannelImportance {
  std::string channel;
  double importance = 0.0;      // (base - score) / |base|: > 0 when randomizing hurts
  double score = 0.0;           // mean return with the channel randomized
  double diff_stderr = 0.0;     // standard error of the paired per-episode differences / |base|
  std::vector<double> dim_importance;  // per dimension (empty unless requested)
  std::vector<std::string> dim_labels;
};
struct ProbeResult {
  double base_score = 0.0, base_std = 0.0;
  std::vector<ChannelImportance> channels;  // in space order
  std::vector<std::string> removed;         // importance < threshold
};

// The fast mode's race (docs/search.md): at each check, a candidate whose
// All score so far (the mean return of its training episodes ended by that
// step) is below the incumbent's at the same step, less `margin` times its
// magnitude, stops there and is rejected.
struct RaceCheck {
  double fraction = 0.5;  // of K, in (0, 1)
  double margin = 0.0;    // >= 0: how far behind the incumbent a candidate may be
};
// The default rule, from the search records of InvertedDoublePendulum and
// Hopper (docs/search.md, "The trade-off"): a quarter of K with a 10%
// margin, then half of K with 5% (until 2026-12-18: 0.25:0.1,0.5:0).
std::vector<RaceCheck> DefaultRace();
// "default", "none" (the paper's search: empty) or "0.25:0.1,0.5:0.05"
// (fraction:margin, increasing fractions). Throws std::invalid_argument.
std::vector<RaceCheck> ParseRace(const std::string& text);
std::string RaceText(const std::vector<RaceCheck>& race);  // "none" when empty
// The race's check steps with K = `steps` (fraction times K, at least 1);
// throws std::invalid_argument when two checks fall on one step.
std::vector<int64_t> RaceCheckSteps(const std::vector<RaceCheck>& race, int64_t steps);

// The limits a racing candidate trains under: stop after steps[i] when its
// running All is below stop_below[i] (-inf: no stop at that check).
struct RaceLimits {
  std::vector<int64_t> steps;
  std::vector<double> stop_below;
};
// A racing candidate's outcome: its score (over the episodes it trained) and
// its running All at each check step (NaN past the step it stopped at).
struct RaceOutcome {
  double score = 0.0;
  std::vector<double> running;
};
// The running All of a run's episodes at each check of `limits`, up to the
// first check it fell below (the learner stopped there: later ones NaN).
std::vector<double> RaceRunning(const std::vector<EpisodeRecord>& episodes, const RaceLimits& limits);
// The limits as config stop_below pairs (checks without a limit left out).
std::vector<std::pair<int64_t, double>> StopBelow(const RaceLimits& limits);

// Training as the search sees it.
class Trainer {
 public:
  virtual ~Trainer() = default;
  // Trains a fresh agent on `space` for the search's K steps and returns its score.
  virtual double TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) = 0;
  // Algorithm 2 on `space`: trains with input dropout, then tests each channel.
  virtual ProbeResult Probe(const SpaceSpec& space, uint64_t seed) = 0;
  // A hint: these candidates (in proposal order) are the ones the search will
  // ask for next, unless one of them is accepted first. A parallel trainer
  // starts them speculatively; TrainAndScore then returns their scores. A new
  // call replaces the previous list (candidates no longer listed and not yet
  // started are dropped). Decisions never depend on it.
  virtual void Prefetch(const std::vector<SpaceSpec>& /*spaces*/, uint64_t /*seed*/, ScoreMetric /*metric*/) {}
  // The fast mode: trains `space` under `limits` (config stop_below) and
  // returns its score and running All at the check steps. Trainers that
  // cannot race throw std::logic_error (the default).
  virtual RaceOutcome TrainAndRace(const SpaceSpec& space, uint64_t seed, ScoreMetric metric, const RaceLimits& limits);
  // Prefetch for racing candidates: they start under `limits`.
  virtual void PrefetchRacing(const std::vector<SpaceSpec>& spaces, uint64_t seed, ScoreMetric metric,
                              const RaceLimits& /*limits*/) {
    Prefetch(spaces, seed, metric);
  }
  // Whether `candidate` (scored `score`) is accepted over the best space so
  // far (the one scored `best_score`). The paper's rule: strictly greater.
  // A scorer that knows each score's episodes may ask for more (the masked
  // method's margin: search/one_run.h).
  virtual bool Beats(const std::string& /*candidate*/, double score, const std::string& /*best*/, double best_score) {
    return score > best_score;
  }
};

struct SearchOptions {
  SpaceSpec start;                         // the paper: RS
  std::vector<ChannelGroupSpec> groups;    // candidate groups (SemanticGroups or RandomGroups)
  ScoreMetric metric = ScoreMetric::kAll;  // the paper's choice
  bool prune = true;                       // run Algorithm 2 after each acceptance
  uint64_t seed = 0;                       // proposal order and training seeds
  std::vector<RaceCheck> race;             // the fast mode (empty: the paper's search); needs metric all
  int64_t steps = 0;                       // K (the race's check steps are fractions of it)
};

// One evaluated candidate.
struct SearchStep {
  int index = 0;                      // 0 = the start space
  std::string group;                  // group added ("" for the start)
  std::string space;                  // candidate space text
  double score = 0.0;
  bool accepted = false;
  std::vector<std::string> pruned;    // channels removed by Algorithm 2 after acceptance
  std::string best_after;             // best space after this step
  // The fast mode: the candidate's running All at each check step (NaN past
  // its stop), and when it was stopped early, the step, its running All there
  // and the limit it fell below (stopped_at 0: trained all K steps).
  std::vector<double> running;
  int64_t stopped_at = 0;
  double race_score = 0.0, race_limit = 0.0;
  std::string race;  // the rule and K it raced under ("0.25:0.1,0.5:0.05 K 30000"; empty: not raced)
};

struct SearchResult {
  SpaceSpec best;
  double best_score = 0.0;
  std::vector<SearchStep> steps;
  std::vector<std::string> selected_groups;  // accepted groups, in order
};

// Journal of finished steps, so that an interrupted search resumes without
// retraining: `replay` holds the steps done before; `on_step` is called after
// every new step (to persist it).
struct SearchJournal {
  std::vector<SearchStep> replay;
  std::function<void(const SearchStep&)> on_step;
};

// Algorithm 1. In the fast mode (opt.race) every candidate races the
// incumbent's curve and a losing one is rejected at the check where it falls
// behind; otherwise the decisions are the paper's. Proposal order: the groups shuffled by `seed` once; each round
// tries, in that order, every group not yet tried since the last acceptance
// and not already in the best space. A candidate is accepted only if its
// score is strictly greater than the best score; after an acceptance the
// round restarts with the remaining groups. Converged when a full round
// accepts nothing (or no group remains).
SearchResult RunSearch(Trainer& trainer, const SearchOptions& opt, SearchJournal* journal = nullptr);

// The paper's semantic groups that have dimensions on this model: C_1,
// C_1 dot, Cartesian coordinates (C_i), contact flags, previous action.
std::vector<ChannelGroupSpec> SemanticGroups(const mjModel& m, const DefaultObservationSource* task);

// The "random grouping" ablation: the candidate channels (all non-probe
// channels with dimensions, not in `start`) shuffled by `seed` and dealt into
// as many groups as there are semantic groups.
std::vector<ChannelGroupSpec> RandomGroups(const mjModel& m, const DefaultObservationSource* task, const SpaceSpec& start,
                                           uint64_t seed);

}  // namespace obspace
