// Helpers shared by the commands.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <time.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "apps/commands.h"
#include "obspace/obs/space.h"
#include "obspace/report/experiment_report.h"
#include "obspace/report/plots.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/gemm.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/search/probe.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/search/search.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/env/rollout.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/yaml.h"

namespace obspace::cli {

using obspace::TaskModel;

std::string SelfExe() { return obspace::SelfExecutable(); }

// --history N of rollout and space: 0 (as in the space) up to kMaxHistory.
void CheckHistoryFlag(int history) {
  if (history < 0 || history > obspace::kMaxHistory) {
    throw std::invalid_argument(
        fmt::format("--history={} must be in 0..{} (0 = as in the space)", history, obspace::kMaxHistory));
  }
}

// An option given with an empty value (--steps "") is an error, not the default.
void RejectEmptyValues(const CLI::App& cmd) {
  for (const CLI::Option* o : cmd.get_options()) {
    if (o->count() == 0 || o->get_type_size() == 0) continue;  // not given, or a flag
    for (const std::string& v : o->results()) {
      if (v.empty()) throw std::invalid_argument(fmt::format("{}='' needs a value", o->get_name()));
    }
  }
}

void CheckBuilds(const std::vector<const obspace::TrainConfig*>& configs) {
  std::map<std::string, std::shared_ptr<const obspace::TaskModel>> tasks;
  for (const obspace::TrainConfig* c : configs) {
    auto& tm = tasks[c->task];
    if (!tm) tm = obspace::TaskModel::Load(c->task);
    obspace::ObservationSpace::Build(*tm, c->space);
    if (c->critic_space) obspace::ObservationSpace::Build(*tm, *c->critic_space);
  }
}

// This thread's CPU seconds: a calibration that other processes slow down
// still measures what a free core does.
double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

CostEstimate EstimateTrainingCost(const std::vector<const obspace::TrainConfig*>& configs) {
  struct Rate {
    double env_seconds = 0.0, update_seconds = 0.0;  // per env step, per update
  };
  std::map<std::string, Rate> rates;
  std::map<std::string, std::shared_ptr<const obspace::TaskModel>> tasks;
  CostEstimate out;
  obspace::ConfigureRuntime(1);  // as a trial runs: one thread, denormals flushed
  for (const obspace::TrainConfig* c : configs) {
    const obspace::SacConfig& sac = c->sac;
    const std::string key = fmt::format("{}|{}|{}|{}|{}|{}|{}|{}", c->task, c->space.ToString(),
                                        c->critic_space ? c->critic_space->ToString() : "", fmt::join(sac.hidden, ","),
                                        sac.batch_size, sac.backend, sac.gemm, sac.precision);
    auto it = rates.find(key);
    if (it == rates.end()) {
      auto& tm = tasks[c->task];
      if (!tm) tm = obspace::TaskModel::Load(c->task);
      auto space = obspace::ObservationSpace::Build(*tm, c->space);
      auto critic = c->critic_space ? obspace::ObservationSpace::Build(*tm, *c->critic_space) : nullptr;
      obspace::Env env(tm, space, critic);
      obspace::Rng rng(0);
      std::vector<float> action(static_cast<size_t>(env.action_dim()));
      Rate r;
      env.Reset(0);
      constexpr int kEnvSteps = 500, kWarm = 5, kUpdates = 40;
      const double t0 = ThreadCpuSeconds();
      for (int i = 0; i < kEnvSteps; ++i) {
        for (float& a : action) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
        const obspace::StepResult sr = env.Step(action);
        if (sr.terminated || sr.truncated) env.Reset();
      }
      r.env_seconds = (ThreadCpuSeconds() - t0) / kEnvSteps;
      const int critic_dim = critic ? critic->dim() : 0;
      auto backend = obspace::MakeSacBackend(sac, env.obs_dim(), env.action_dim(), 0, critic_dim);
      obspace::Batch batch;
      batch.Resize(sac.batch_size, env.obs_dim(), env.action_dim(), critic_dim);
      for (auto* v : {&batch.obs, &batch.next_obs, &batch.actions, &batch.rewards, &batch.critic_obs,
                      &batch.critic_next_obs}) {
        for (float& x : *v) x = static_cast<float>(rng.Uniform(-1.0, 1.0));
      }
      std::fill(batch.terminated.begin(), batch.terminated.end(), 0.0f);
      for (int i = 0; i < kWarm; ++i) backend->Update(batch);
      const double t2 = ThreadCpuSeconds();
      for (int i = 0; i < kUpdates; ++i) backend->Update(batch);
      r.update_seconds = (ThreadCpuSeconds() - t2) / kUpdates;
      it = rates.emplace(key, r).first;
    }
    const int64_t steps = c->total_steps;
    const int64_t learning = std::max<int64_t>(0, steps - sac.learning_starts);
    const double updates = static_cast<double>(learning) * sac.gradient_steps / std::max(1, sac.train_freq);
    out.env_steps += steps;
    out.core_seconds += static_cast<double>(steps) * it->second.env_seconds + updates * it->second.update_seconds;
  }
  return out;
}

std::string CostLine(const CostEstimate& c, int jobs) {
  const auto duration = [](double s) {
    return s < 5400 ? fmt::format("{:.0f} min", s / 60) : fmt::format("{:.1f} h", s / 3600);
  };
  const std::string steps = c.env_steps >= 1'000'000 ? fmt::format("{:.1f}M", c.env_steps / 1e6)
                                                     : fmt::format("{}", c.env_steps);
  const std::string cost = c.core_seconds < 3600 ? fmt::format("{:.0f} core-minutes", c.core_seconds / 60)
                                                 : fmt::format("{:.1f} core-hours", c.core_seconds / 3600);
  return fmt::format("{} env steps, about {}: {} on {} job{} (rates calibrated on this machine, "
                     "one free core each; evaluations not counted)",
                     steps, cost, duration(c.core_seconds / std::max(1, jobs)), jobs, jobs == 1 ? "" : "s");
}

// Refuses a backend this program does not have, or bf16 on a CPU without
// bf16 units, before anything is written.
void RequireBackend(const obspace::TrainConfig& c) {
  if (c.sac.backend == "fused" && c.sac.precision == "bf16") obspace::RequireBf16Units();
  if (!obspace::SacBackendAvailable(c.sac.backend)) {
    throw std::invalid_argument("sac.backend=" + c.sac.backend +
                                ": the LibTorch backend is not in this program; run obspace-torch, built beside obspace");
  }
}

}  // namespace obspace::cli
