// `obspace channels`: the channel table on a task, and the presets.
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

// The channel table as Markdown (docs/observations.md has it verbatim).
int ChannelsMarkdown() {
  std::string md = "| name | paper | group | search group | hardware | stage | bounds | what |\n"
                   "|---|---|---|---|---|---|---|---|\n";
  auto bound = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{:.4g}", v); };
  for (const obspace::ChannelDef& c : obspace::Channels()) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | [{}, {}] | {} |\n", c.name, c.paper, obspace::GroupName(c.group),
                      c.search_group ? c.search_group : "-", c.hardware ? "yes" : "no", obspace::StageName(c.stage),
                      bound(c.lo), bound(c.hi), c.description);
  }
  md += "\n| preset | channels | what |\n|---|---|---|\n";
  for (const obspace::Preset& p : obspace::Presets()) {
    std::string chans;
    for (const char* c : p.channels) chans += (chans.empty() ? "" : ", ") + std::string(c);
    md += fmt::format("| {} | {} | {} |\n", p.name, chans, p.description);
  }
  fmt::print("{}", md);
  return 0;
}

int CmdChannels(const std::string& task, bool markdown) {
  if (markdown) return ChannelsMarkdown();
  const auto tm = TaskModel::Load(task);
  const obspace::ObsModelInfo info = obspace::ObsModelInfo::Resolve(tm->model(), &tm->rules());
  fmt::print("channels on {} ({}):\n", tm->spec().name, tm->spec().gym_id);
  fmt::print("{:<14} {:<12} {:<16} {:<12} {:>4} {:<8} {:<12} {}\n", "name", "paper", "group", "search group", "dims",
             "hardware", "stage", "labels");
  const obspace::ChannelOptions opt;
  for (const obspace::ChannelDef& c : obspace::Channels()) {
    const int n = c.dim(tm->model(), info, opt);
    std::vector<std::string> labels;
    c.labels(tm->model(), info, opt, labels);
    std::string joined;
    for (const std::string& l : labels) joined += (joined.empty() ? "" : " ") + l;
    fmt::print("{:<14} {:<12} {:<16} {:<12} {:>4} {:<8} {:<12} {}\n", c.name, c.paper, obspace::GroupName(c.group),
               c.search_group ? c.search_group : "-", n, c.hardware ? "yes" : "no", obspace::StageName(c.stage), n ? joined : "(not on this model)");
  }
  fmt::print("\npresets:\n");
  for (const obspace::Preset& p : obspace::Presets()) {
    std::string chans;
    for (const char* c : p.channels) chans += (chans.empty() ? "" : ",") + std::string(c);
    fmt::print("  {:<8} {:<40} {}\n", p.name, chans, p.description);
  }
  return 0;
}

}  // namespace obspace::cli
