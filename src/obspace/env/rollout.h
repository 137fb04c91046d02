// Random-policy rollouts: the smallest end-to-end use of an Env.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {

// Summary of random-policy episodes on one task.
struct RolloutSummary {
  std::string task;
  int obs_dim = 0;
  int episodes = 0;
  int64_t steps = 0;
  double mean_return = 0.0, std_return = 0.0;
  double mean_length = 0.0;
  int terminated = 0;  // episodes ended by termination
  int truncated = 0;   // episodes ended by the time limit
  int64_t unstable = 0;
  double steps_per_second = 0.0;
};

// Runs `episodes` episodes with actions uniform in each actuator's ctrlrange
// (seeded by `seed`; episode i resets with seed + i), observing `space`
// (null = Gym's default).
RolloutSummary RandomRollout(const std::shared_ptr<const TaskModel>& task,
                             const std::shared_ptr<const ObservationSpace>& space, int episodes,
                             uint64_t seed);

}  // namespace obspace
