// Cost of computing an observation space per env step, relative to the env
// step itself, in the same run. For every task and preset (and MC with
// 2-step history, the largest), it times (a) env steps observing only Gym's
// default (OAI) and (b) the same steps with the preset, same actions and
// resets: end-to-end overhead = (b - a) / a (noisy: two timings' difference);
// and (c) the observation alone (Refresh + Observe in a tight loop) relative
// to the OAI env step: the number the target is checked on. Target: even
// MC@h2 adds under 10%.
//
//   build/bench/obs_bench [steps_per_rep=10000] [reps=5]
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/env/env.h"
#include "obspace/tasks/registry.h"

namespace {

using Clock = std::chrono::steady_clock;

double TimeSteps(const std::shared_ptr<const obspace::TaskModel>& tm,
                 const std::shared_ptr<const obspace::ObservationSpace>& space,
                 const std::vector<float>& actions, int steps) {
  const int nu = tm->action_dim();
  obspace::Env env(tm, space);
  env.Reset(0);
  const auto t0 = Clock::now();
  for (int t = 0; t < steps; ++t) {
    const auto r = env.Step(std::span<const float>(&actions[static_cast<size_t>(t) * nu], nu));
    if (r.terminated || r.truncated) env.Reset();
  }
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Direct cost of one observation (Refresh + Observe) on a mid-episode state.
double TimeObserve(const std::shared_ptr<const obspace::TaskModel>& tm,
                   const std::shared_ptr<const obspace::ObservationSpace>& space, int calls) {
  const mjModel& m = tm->model();
  obspace::Env env(tm);
  env.Reset(0);
  std::vector<float> action(tm->action_dim(), 0.1f);
  for (int t = 0; t < 5; ++t) env.Step(action);
  obspace::DataPtr d = obspace::MakeData(&m);
  mj_copyData(d.get(), &m, &env.data());
  obspace::ObsRuntime rt;
  space->InitRuntime(rt);
  std::vector<float> out(space->dim());
  space->Reset(m, *d, rt, out);
  const auto t0 = Clock::now();
  for (int i = 0; i < calls; ++i) {
    space->Refresh(m, *d);
    space->Observe(m, *d, rt, action, out);
  }
  return std::chrono::duration<double>(Clock::now() - t0).count() / calls;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int reps = argc > 2 ? std::atoi(argv[2]) : 5;
  if (steps < 1 || reps < 1) {
    fmt::print(stderr, "usage: obs_bench [steps_per_rep>=1] [reps>=1]\n");
    return 2;
  }
  std::vector<std::string> spaces;
  for (const obspace::Preset& p : obspace::Presets()) spaces.push_back(p.name);
  spaces.push_back("mc@h2");
  spaces.push_back("ours+x@h2");
  fmt::print("observation cost per env step vs the OAI-only env step: {} steps x {} reps (best)\n",
             steps, reps);
  fmt::print("{:<26} {:<10} {:>5} {:>9} {:>10} {:>9} {:>9}  {}\n", "task", "space", "dim", "us/step",
             "end2end", "obs us", "obs/step", "target < 10%");
  bool ok = true;
  for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) {
    const auto tm = obspace::TaskModel::Load(def->spec.name);
    std::vector<float> actions(static_cast<size_t>(steps) * tm->action_dim());
    obspace::Rng rng(3);
    for (float& a : actions) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const auto base_space = obspace::ObservationSpace::Build(*tm, obspace::ParseSpaceSpec("oai"));
    for (const std::string& name : spaces) {
      const auto space = obspace::ObservationSpace::Build(*tm, obspace::ParseSpaceSpec(name));
      double best_base = 1e30, best = 1e30;
      for (int r = 0; r < reps; ++r) {  // interleaved so load drift hits both
        best_base = std::min(best_base, TimeSteps(tm, base_space, actions, steps));
        best = std::min(best, TimeSteps(tm, space, actions, steps));
      }
      const double overhead = (best - best_base) / best_base;
      const double obs_s = TimeObserve(tm, space, 20000);
      const double frac = obs_s / (best_base / steps);
      const bool big = name == "mc@h2";
      if (big) ok = ok && frac < 0.10;
      fmt::print("{:<26} {:<10} {:>5} {:>9.2f} {:>9.1f}% {:>9.3f} {:>8.1f}%  {}\n", def->spec.name, name,
                 space->dim(), 1e6 * best / steps, 100.0 * overhead, 1e6 * obs_s, 100.0 * frac,
                 big ? (frac < 0.10 ? "ok" : "MISSED") : "");
    }
  }
  fmt::print("overall: {}\n", ok ? "MC with history under 10% on every task" : "target missed");

  // The corruption pipeline (issue 16): every channel of ours@h2 with noise,
  // uniform noise, bias, quantisation, a 2-step delay, dropout, clip and
  // scale, against the same space clean; the difference of the observation
  // alone, relative to the OAI env step. Target: under 5%.
  fmt::print("\ncorruption cost: every channel of ours@h2 corrupted, vs clean, per OAI env step\n");
  fmt::print("{:<26} {:>12} {:>14} {:>10}  {}\n", "task", "clean obs us", "corrupt obs us", "of step", "target < 5%");
  bool corr_ok = true;
  for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) {
    const auto tm = obspace::TaskModel::Load(def->spec.name);
    std::vector<float> actions(static_cast<size_t>(steps) * tm->action_dim());
    obspace::Rng rng(3);
    for (float& a : actions) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
    const auto base_space = obspace::ObservationSpace::Build(*tm, obspace::ParseSpaceSpec("oai"));
    obspace::SpaceSpec spec = obspace::ParseSpaceSpec("ours@h2");
    const auto clean = obspace::ObservationSpace::Build(*tm, spec);
    for (obspace::ChannelRequest& r : spec.channels) {
      r.options.corruption = {.noise = 0.01, .noise_uniform = 0.01, .bias = 0.01, .quant = 0.001, .delay = 2,
                              .dropout = 0.1, .clip = 100.0, .scale = 0.5};
    }
    const auto corrupt = obspace::ObservationSpace::Build(*tm, spec);
    double best_base = 1e30, best_clean = 1e30, best_corrupt = 1e30;
    for (int r = 0; r < reps; ++r) {
      best_base = std::min(best_base, TimeSteps(tm, base_space, actions, steps));
      best_clean = std::min(best_clean, TimeObserve(tm, clean, 20000));
      best_corrupt = std::min(best_corrupt, TimeObserve(tm, corrupt, 20000));
    }
    const double frac = (best_corrupt - best_clean) / (best_base / steps);
    corr_ok = corr_ok && frac < 0.05;
    fmt::print("{:<26} {:>12.3f} {:>14.3f} {:>9.1f}%  {}\n", def->spec.name, 1e6 * best_clean, 1e6 * best_corrupt,
               100.0 * frac, frac < 0.05 ? "ok" : "MISSED");
  }
  fmt::print("overall: {}\n", corr_ok ? "corruption under 5% of an env step on every task" : "target missed");
  return 0;
}
