// Episodes, evaluations and the paper's scores: the records a training run
// produces, and the rollout of a fixed policy.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/util/rng.h"

namespace obspace {

// One finished training episode.
struct EpisodeRecord {
  int64_t step = 0;  // env steps when it ended
  double ret = 0.0;
  int64_t length = 0;
  bool terminated = false;
};

// The mean return of the training episodes that ended by `step` (NaN when
// none did): the All score so far, which the fast search races on
// (config stop_below, search/search.h). Summed in episode order.
double RunningMeanReturn(const std::vector<EpisodeRecord>& episodes, int64_t step);

// One evaluation: deterministic episodes on fixed seeds.
struct EvalResult {
  int64_t step = 0;
  std::vector<double> returns;
  std::vector<int64_t> lengths;
  double mean = 0.0, std = 0.0;
  double mean_length = 0.0;
};

// The paper's three scores of a run.
struct Scores {
  double all = 0.0;   // mean return of all training episodes
  double half = 0.0;  // mean return of the training episodes ending in the second half
  double test = 0.0;  // mean return of test_episodes deterministic rollouts at the end
  int64_t episodes = 0;
};

// A policy: observation -> action in the env's action box.
using Policy = std::function<void(std::span<const float> obs, std::span<float> action)>;
// Optional change to each observation before the policy sees it (Algorithm 2
// substitutes channels); gets the episode's own RNG.
using ObsOverride = std::function<void(std::span<float> obs, Rng& rng)>;

// Rolls out `episodes` episodes of `policy` on `env`, episode i reset with
// seed + i (common random numbers across calls with the same seed).
// Called with the env after each episode's reset (step 0) and after each of
// its steps, with the episode's index, its steps so far and its return so
// far (videos: render/); it must not change the env.
using StepObserver = std::function<void(const Env& env, int episode, int64_t step, double ret)>;
EvalResult EvaluatePolicy(const Policy& policy, Env& env, int episodes, uint64_t seed,
                          const ObsOverride& override_obs = nullptr, const StepObserver& observe = nullptr);

// Mean and population standard deviation (0, 0 for no values).
void MeanStd(const std::vector<double>& x, double& mean, double& std);

// Fills mean, std and mean_length of an evaluation from its episodes.
void Summarize(EvalResult& r);

}  // namespace obspace
