// `obspace space`: an observation space's layout (and observations); the --space/--space-file/--history resolution shared with rollout.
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
#include "obspace/env/space_on_task.h"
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

// --space text or --space-file YAML, plus --history.
obspace::SpaceSpec ResolveSpace(const std::string& text, const std::string& file, int history, const std::string& task) {
  // A task file's own presets are read on its task ("all": the paper's only).
  obspace::SpaceSpec spec = file.empty() ? obspace::ParseSpaceOnTask(text, task == "all" ? std::string() : task)
                                         : obspace::LoadSpaceSpecFile(file);
  if (history > 0) spec.history = history;
  return spec;
}

int CmdSpace(const std::string& task, const obspace::SpaceSpec& spec, int rollout, uint64_t seed) {
  if (rollout < 0) throw std::invalid_argument(fmt::format("--rollout={} must be >= 0", rollout));
  const auto tm = TaskModel::Load(task);
  const auto space = obspace::ObservationSpace::Build(*tm, spec);
  std::string channels;
  for (const obspace::ChannelRequest& r : space->spec().channels) channels += (channels.empty() ? "" : ",") + r.name;
  // The text as asked ("rs"), then the channels this task makes of it.
  fmt::print("space '{}' = {} on {}: {} dims ({} per frame, history {}), stage {}\n", spec.Canonical().ToString(),
             channels, tm->spec().name, space->dim(), space->base_dim(), space->history(),
             obspace::StageName(space->stage()));
  fmt::print("{:<16} {:>4} {:>7} {:>5}  {}\n", "channel", "lag", "offset", "size", "labels");
  for (const obspace::ChannelSlice& s : space->layout()) {
    std::string joined;
    for (const std::string& l : s.labels) joined += (joined.empty() ? "" : " ") + l;
    fmt::print("{:<16} {:>4} {:>7} {:>5}  {}\n", s.channel, s.lag, s.offset, s.size, joined);
  }
  if (rollout > 0) {
    obspace::Env env(tm, space);
    obspace::Rng rng(seed ^ 0xA5A5A5A5ULL);
    std::vector<float> action(env.action_dim());
    std::span<const float> obs = env.Reset(seed);
    for (int t = 0; t <= rollout; ++t) {
      std::string row;
      for (float v : obs) row += fmt::format(" {:9.4f}", v);
      fmt::print("o[{}]{}\n", t, row);
      if (t == rollout) break;
      for (float& a : action) a = static_cast<float>(rng.Uniform(-1.0, 1.0));
      const obspace::StepResult r = env.Step(action);
      obs = r.observation;
      if (r.terminated || r.truncated) {
        fmt::print("episode ended at step {}\n", t + 1);
        break;
      }
    }
  }
  return 0;
}

}  // namespace obspace::cli
