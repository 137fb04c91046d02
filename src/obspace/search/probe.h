// The Dropout-Permutation test (the paper's Algorithm 2) on a trained policy.
#pragma once

#include <optional>
#include <vector>

#include "obspace/rl/learner.h"
#include "obspace/search/search.h"

namespace obspace {

struct ProbeOptions {
  int episodes = 10;            // evaluation episodes per score (common random numbers)
  uint64_t eval_seed = 4242;    // seeds of those episodes: the same for base and every permutation
  double threshold = 0.05;      // remove channels with importance below this
  bool per_dimension = false;   // also score each dimension alone (the heatmap)
  // Laid over every channel's own corruption while the probe evaluates (the
  // policy trains on its space as given): importance under failing sensors.
  std::optional<Corruption> corruption;
};

// Per-dimension [lo, hi] of the observations seen in training (the replay buffer).
struct ObservedRange {
  std::vector<float> lo, hi;
};
ObservedRange RangeOf(const ReplayBuffer& buffer);

// Scores the policy with each channel (all of its history lags) replaced by
// values drawn uniformly from its observed range, on the same episode seeds as
// the base score. importance = (base - score) / |base|.
ProbeResult DropoutPermutationTest(const Policy& policy, Env& env, const ObservationSpace& space,
                                   const ObservedRange& range, const ProbeOptions& opt);

}  // namespace obspace
