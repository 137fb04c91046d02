// `obspace tasks`: the registered tasks with their dimensions.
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

int CmdTasks() {
  fmt::print("{:<26} {:<27} {:>7} {:>6} {:>4} {:>4} {:>10} {:>7} {:>9}\n", "task", "gym id",
             "obs_dim", "act_dim", "nq", "nv", "frame_skip", "dt", "max_steps");
  std::vector<std::string> names;
  for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) names.push_back(def->spec.name);
  // Task files shipped with obspace (models/tasks/); any other task file is
  // named by its path (--task path/to/robot.yaml, docs/tasks.md).
  const std::string shipped = obspace::ShippedTaskNameList();
  for (size_t a = 0; a < shipped.size();) {
    size_t b = shipped.find(", ", a);
    if (b == std::string::npos) b = shipped.size();
    names.push_back(shipped.substr(a, b - a));
    a = b + 2;
  }
  for (const std::string& name : names) {
    const auto tm = TaskModel::Load(name);
    const mjModel& m = tm->model();
    const obspace::TaskSpec& spec = tm->spec();
    fmt::print("{:<26} {:<27} {:>7} {:>7} {:>4} {:>4} {:>10} {:>7.3f} {:>9}\n", name,
               spec.gym_id.empty() ? "(task file)" : spec.gym_id, tm->default_obs_dim(), tm->action_dim(), m.nq, m.nv,
               spec.frame_skip, tm->dt(), spec.max_episode_steps);
  }
  return 0;
}

}  // namespace obspace::cli
