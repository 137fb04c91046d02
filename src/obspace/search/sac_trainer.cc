#include "obspace/search/sac_trainer.h"

#include <fmt/core.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "obspace/rl/learner.h"

namespace obspace {

SacTrainer::SacTrainer(SacTrainerOptions opt) : opt_(std::move(opt)) {}

double SacTrainer::TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) {
  return TrainAndRace(space, seed, metric, RaceLimits{}).score;  // no limits: K steps
}

RaceOutcome SacTrainer::TrainAndRace(const SpaceSpec& space, uint64_t seed, ScoreMetric metric,
                                     const RaceLimits& limits) {
  TrainConfig cfg = opt_.base;
  cfg.space = space;
  cfg.seed = seed;
  cfg.sac.dropout = 0.0;
  if (metric != ScoreMetric::kTest) cfg.test_episodes = 0;
  cfg.stop_below = StopBelow(limits);
  SacLearner learner(cfg);
  learner.Learn();
  const Scores s = learner.ComputeScores();
  const double score = metric == ScoreMetric::kAll ? s.all : (metric == ScoreMetric::kHalf ? s.half : s.test);
  if (opt_.verbose) {
    std::fprintf(stderr, "  candidate %s: %s score %.2f after %lld steps%s\n", cfg.space.ToString().c_str(),
                 ScoreMetricName(metric), score, static_cast<long long>(learner.steps_done()),
                 learner.stopped_early() ? " (stopped by the race)" : "");
  }
  return RaceOutcome{score, RaceRunning(learner.episodes(), limits)};
}

ProbeResult SacTrainer::Probe(const SpaceSpec& space, uint64_t seed) {
  const int64_t steps = opt_.probe_steps > 0 ? opt_.probe_steps : opt_.base.total_steps;
  ProbeResult r = TrainAndProbe(opt_.base, space, seed, opt_.dropout, steps, opt_.probe);
  if (opt_.verbose) {
    std::string line = fmt::format("  probe (dropout {}): base {:.1f}", opt_.dropout, r.base_score);
    for (const ChannelImportance& c : r.channels) line += fmt::format(" | {} {:+.3f}", c.channel, c.importance);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  return r;
}

ProbeResult TrainAndProbe(const TrainConfig& base, const SpaceSpec& space, uint64_t seed, double dropout,
                          int64_t steps, const ProbeOptions& probe) {
  TrainConfig cfg = base;
  cfg.space = space;
  cfg.seed = seed;
  cfg.total_steps = steps;
  cfg.sac.dropout = dropout;
  cfg.test_episodes = 0;
  cfg.eval_freq = 0;
  SacLearner learner(cfg);
  learner.Learn();
  return ProbeTrainedPolicy(learner, probe);
}

ProbeResult ProbeTrainedPolicy(SacLearner& learner, const ProbeOptions& probe) {
  std::shared_ptr<const ObservationSpace> eval_space = learner.space();
  if (probe.corruption) {
    SpaceSpec spec = eval_space->spec();
    for (ChannelRequest& c : spec.channels) c.options.corruption = c.options.corruption.Overlay(*probe.corruption);
    eval_space = ObservationSpace::Build(*learner.task(), spec);
  }
  Env env(learner.task(), eval_space);
  const ObservedRange range = RangeOf(learner.buffer());
  return DropoutPermutationTest(learner.DeterministicPolicy(), env, *eval_space, range, probe);
}

}  // namespace obspace
