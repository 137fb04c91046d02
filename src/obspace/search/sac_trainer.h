// The real Trainer: SAC runs in this process (one thread).
#pragma once

#include <string>

#include "obspace/rl/config.h"
#include "obspace/search/probe.h"
#include "obspace/search/search.h"

namespace obspace {

class SacLearner;

struct SacTrainerOptions {
  TrainConfig base;           // task, SAC settings; total_steps = the search's K
  double dropout = 0.1;       // Algorithm 2's input dropout (the paper: 0.1); 0 = the "no dropout" ablation
  int64_t probe_steps = 0;    // training steps of the probe's dropout policy (0 = base.total_steps)
  ProbeOptions probe;         // episodes, threshold, seeds
  bool verbose = true;        // one line per candidate
};

class SacTrainer final : public Trainer {
 public:
  explicit SacTrainer(SacTrainerOptions opt);
  double TrainAndScore(const SpaceSpec& space, uint64_t seed, ScoreMetric metric) override;
  RaceOutcome TrainAndRace(const SpaceSpec& space, uint64_t seed, ScoreMetric metric, const RaceLimits& limits) override;
  ProbeResult Probe(const SpaceSpec& space, uint64_t seed) override;

 private:
  SacTrainerOptions opt_;
};

// Trains a dropout policy on `space` and runs the Dropout-Permutation test:
// the body of `obspace probe` and of SacTrainer::Probe.
ProbeResult TrainAndProbe(const TrainConfig& base, const SpaceSpec& space, uint64_t seed, double dropout,
                          int64_t steps, const ProbeOptions& probe);
// The test part of it: the Dropout-Permutation test of a trained dropout
// policy (its deterministic policy; the ranges of its replay buffer).
ProbeResult ProbeTrainedPolicy(SacLearner& learner, const ProbeOptions& probe);

}  // namespace obspace
