#include "obspace/env/rollout.h"

#include <chrono>
#include <cmath>

#include "obspace/env/env.h"

namespace obspace {

RolloutSummary RandomRollout(const std::shared_ptr<const TaskModel>& task,
                             const std::shared_ptr<const ObservationSpace>& space, int episodes,
                             uint64_t seed) {
  Env env(task, space);
  const mjModel& m = task->model();
  Rng action_rng(seed ^ 0xA5A5A5A5ULL);
  std::vector<float> action(m.nu);
  std::vector<double> returns;
  RolloutSummary s;
  s.task = task->spec().name;
  s.obs_dim = env.obs_dim();
  s.episodes = episodes;
  int64_t total_len = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int ep = 0; ep < episodes; ++ep) {
    env.Reset(seed + ep);
    double ret = 0.0;
    for (;;) {
      for (int i = 0; i < m.nu; ++i) {
        action[i] = static_cast<float>(
            action_rng.Uniform(m.actuator_ctrlrange[2 * i], m.actuator_ctrlrange[2 * i + 1]));
      }
      const StepResult r = env.Step(action);
      ret += r.reward;
      ++s.steps;
      if (r.terminated || r.truncated) {
        if (r.terminated) ++s.terminated; else ++s.truncated;
        break;
      }
    }
    total_len += env.elapsed_steps();
    returns.push_back(ret);
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  double sum = 0.0, sq = 0.0;
  for (double r : returns) sum += r;
  s.mean_return = episodes > 0 ? sum / episodes : 0.0;
  for (double r : returns) sq += (r - s.mean_return) * (r - s.mean_return);
  s.std_return = episodes > 1 ? std::sqrt(sq / episodes) : 0.0;
  s.mean_length = episodes > 0 ? static_cast<double>(total_len) / episodes : 0.0;
  s.unstable = env.unstable_count();
  s.steps_per_second = secs > 0 ? s.steps / secs : 0.0;
  return s;
}

}  // namespace obspace
