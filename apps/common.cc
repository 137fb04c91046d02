// Helpers shared by the commands.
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
