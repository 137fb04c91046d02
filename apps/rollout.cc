// `obspace rollout`: a random policy on each task, summarized.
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

int CmdRollout(const std::string& task, const std::string& model, const obspace::SpaceSpec& spec,
               int episodes, uint64_t seed) {
  if (episodes < 1 || episodes > 100000) throw std::invalid_argument(fmt::format("--episodes={} must be in 1..100000", episodes));
  if (!model.empty() && task == "all") {
    throw std::invalid_argument("--model needs one --task (it replaces that task's built-in model)");
  }
  std::vector<std::string> names;
  if (task == "all") {
    for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) names.push_back(def->spec.name);
  } else {
    names.push_back(task);
  }
  // Resolve every task first so a bad name fails before any output.
  std::vector<std::shared_ptr<const TaskModel>> models;
  std::vector<std::shared_ptr<const obspace::ObservationSpace>> spaces;
  for (const std::string& name : names) {
    models.push_back(TaskModel::Load(name, model));
    spaces.push_back(obspace::ObservationSpace::Build(*models.back(), spec));
  }
  fmt::print("random-policy rollout: {} episode(s) per task, seed {}, space {}\n", episodes, seed,
             spec.ToString());
  fmt::print("{:<26} {:>7} {:>8} {:>18} {:>10} {:>6} {:>6} {:>8} {:>10}\n", "task", "obs_dim", "episodes",
             "return mean+-std", "mean len", "term", "trunc", "unstable", "steps/s");
  for (size_t i = 0; i < models.size(); ++i) {
    const obspace::RolloutSummary s = obspace::RandomRollout(models[i], spaces[i], episodes, seed);
    fmt::print("{:<26} {:>7} {:>8} {:>9.2f} +-{:>7.2f} {:>10.1f} {:>6} {:>6} {:>8} {:>10.0f}\n", s.task,
               s.obs_dim, s.episodes, s.mean_return, s.std_return, s.mean_length, s.terminated,
               s.truncated, s.unstable, s.steps_per_second);
  }
  return 0;
}

}  // namespace obspace::cli
