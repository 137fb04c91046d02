// Env layer overhead: env steps/s per task (random actions, reset on episode
// end) beside a raw loop of mj_step x frame_skip on the same model, with the
// same actions and the same reset states, in the same run. Prints the ratio
// raw-time / env-time (1.0 = the env layer is free; target >= 0.95). Every
// task is a task file (the registered four are their shipped files).
//
//   build/bench/env_bench [steps_per_rep=20000] [reps=5]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/tasks/registry.h"

namespace {

using Clock = std::chrono::steady_clock;
using obspace::Env;
using obspace::Rng;
using obspace::TaskModel;

struct Plan {
  std::vector<float> actions;     // steps x nu
  std::vector<int> episode_lens;  // lengths of the episodes, in order
};

// Runs the env once to fix the action sequence and the episode boundaries.
Plan MakePlan(const std::shared_ptr<const TaskModel>& tm, int steps) {
  const mjModel& m = tm->model();
  Plan p;
  p.actions.resize(static_cast<size_t>(steps) * m.nu);
  Rng rng(7);
  for (float& a : p.actions) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
  Env env(tm);
  env.Reset(0);
  int len = 0;
  for (int t = 0; t < steps; ++t) {
    const auto r = env.Step(std::span<const float>(&p.actions[static_cast<size_t>(t) * m.nu], m.nu));
    ++len;
    if (r.terminated || r.truncated) {
      p.episode_lens.push_back(len);
      len = 0;
      env.Reset();
    }
  }
  if (len > 0) p.episode_lens.push_back(len);
  return p;
}

double TimeEnv(const std::shared_ptr<const TaskModel>& tm, const Plan& p) {
  const int nu = tm->action_dim();
  Env env(tm);
  const auto t0 = Clock::now();
  env.Reset(0);
  size_t t = 0;
  for (int len : p.episode_lens) {
    for (int k = 0; k < len; ++k, ++t) {
      const auto r = env.Step(std::span<const float>(&p.actions[t * nu], nu));
      if (r.terminated || r.truncated) env.Reset();
    }
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double TimeRaw(const std::shared_ptr<const TaskModel>& tm, const Plan& p) {
  const mjModel& m = tm->model();
  const int fs = tm->spec().frame_skip;
  obspace::DataPtr data = obspace::MakeData(&m);
  mjData* d = data.get();
  Rng rng(0);  // same reset states as the env: Reset(0), then the stream continues
  const auto t0 = Clock::now();
  size_t t = 0;
  for (int len : p.episode_lens) {
    mj_resetData(&m, d);
    tm->rules().ApplyResetNoise(m, *d, rng);
    mj_forward(&m, d);
    for (int k = 0; k < len; ++k, ++t) {
      for (int i = 0; i < m.nu; ++i) d->ctrl[i] = p.actions[t * m.nu + i];
      for (int s = 0; s < fs; ++s) mj_step(&m, d);
    }
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 20000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  if (steps < 1 || reps < 1) {
    fmt::print(stderr, "usage: env_bench [steps_per_rep>=1] [reps>=1]\n");
    return 2;
  }
  fmt::print("env layer vs raw mj_step loop: {} env steps x {} reps (best rep), 1 thread\n", steps,
             reps);
  fmt::print("{:<26} {:>14} {:>14} {:>12} {:>8}  {}\n", "task", "env steps/s", "raw steps/s",
             "us/step env", "ratio", "target >= 0.95");
  bool all_ok = true;
  // The registered tasks, then the robots known only from files.
  std::vector<std::string> names;
  for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) names.push_back(def->spec.name);
  names.insert(names.end(), {"ant", "strider"});
  for (const std::string& name : names) {
    const auto tm = TaskModel::Load(name);
    const Plan plan = MakePlan(tm, steps);
    double best_env = 1e30, best_raw = 1e30;
    // Interleave the two so drift in machine load hits both alike.
    for (int r = 0; r < reps; ++r) {
      best_env = std::min(best_env, TimeEnv(tm, plan));
      best_raw = std::min(best_raw, TimeRaw(tm, plan));
    }
    const double ratio = best_raw / best_env;
    all_ok = all_ok && ratio >= 0.95;
    fmt::print("{:<26} {:>14.0f} {:>14.0f} {:>12.2f} {:>8.3f}  {}\n", name, steps / best_env, steps / best_raw,
               1e6 * best_env / steps, ratio, ratio >= 0.95 ? "ok" : "MISSED");
  }
  fmt::print("overall: {}\n", all_ok ? "all tasks within 5% of raw MuJoCo" : "target missed");
  return 0;
}
