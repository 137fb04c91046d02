// `obspace play`: a trained policy rolled out deterministically.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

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

int CmdPlay(const std::string& run_dir, int episodes, uint64_t seed) {
  if (episodes < 1) throw std::invalid_argument(fmt::format("--episodes={} must be >= 1", episodes));
  std::string path = run_dir + "/policy.ckpt";
  if (!std::filesystem::exists(path)) path = run_dir + "/checkpoint.ckpt";
  if (!std::filesystem::exists(path)) {
    throw std::invalid_argument("run folder '" + run_dir + "' has no policy.ckpt or checkpoint.ckpt");
  }
  obspace::TensorArchive ar;
  obspace::TrainConfig cfg;
  try {
    ar = obspace::TensorArchive::ReadFile(path);
    cfg = obspace::FromYaml(ar.Text("config"));
  } catch (const obspace::ArchiveError& e) {
    throw std::invalid_argument(std::string(e.what()) + "; not a readable obspace policy");
  }
  cfg.total_steps = 1;
  cfg.sac.backend = "fused";  // archives of either backend load into either; acting needs no LibTorch
  obspace::ConfigureRuntime(1);
  const auto task = TaskModel::Load(cfg.task);
  const auto space = obspace::ObservationSpace::Build(*task, cfg.space.Canonical());
  auto backend = obspace::MakeSacBackend(cfg.sac, space->dim(), task->action_dim(), cfg.seed);
  obspace::GetBackend(ar, *backend);
  obspace::Env env(task, space);
  obspace::Rng unused(0);
  std::vector<float> sq(task->action_dim());
  const mjModel& m = task->model();
  obspace::Policy policy = [&](std::span<const float> obs, std::span<float> action) {
    backend->Act(obs, true, unused, sq);
    for (int i = 0; i < m.nu; ++i) {
      const double lo = m.actuator_ctrlrange[2 * i], hi = m.actuator_ctrlrange[2 * i + 1];
      action[i] = static_cast<float>(lo + 0.5 * (sq[i] + 1.0) * (hi - lo));
    }
  };
  const obspace::EvalResult r = obspace::EvaluatePolicy(policy, env, episodes, seed);
  for (size_t i = 0; i < r.returns.size(); ++i) {
    fmt::print("episode {}: return {:.2f} length {}\n", i, r.returns[i], r.lengths[i]);
  }
  fmt::print("{} ({}, space {}): mean return {:.2f} +- {:.2f} over {} episodes\n", run_dir, cfg.task,
             space->spec().ToString(), r.mean, r.std, episodes);
  return 0;
}

}  // namespace obspace::cli
