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
#include <set>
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

// The channel table as Markdown (docs/observations.md has it verbatim).
int ChannelsMarkdown() {
  std::string md = "| name | paper | group | search group | hardware | stage | bounds | units | what |\n"
                   "|---|---|---|---|---|---|---|---|---|\n";
  auto bound = [](double v) { return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : fmt::format("{:.4g}", v); };
  for (const obspace::ChannelDef& c : obspace::Channels()) {
    md += fmt::format("| {} | {} | {} | {} | {} | {} | [{}, {}] | {} | {} |\n", c.name, c.paper,
                      obspace::GroupName(c.group), c.search_group ? c.search_group : "-", c.hardware ? "yes" : "no",
                      obspace::StageName(c.stage), bound(c.lo), bound(c.hi), obspace::UnitsText(c), c.description);
  }
  md += "\n| corruption option | meaning | valid |\n|---|---|---|\n";
  for (const obspace::CorruptionField& f : obspace::CorruptionFields()) {
    md += fmt::format("| {} | {} | {} |\n", f.key, f.doc, f.valid);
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

namespace {

// The declared bounds of one channel on a model (a sensor: its cutoff).
std::pair<double, double> Bounds(const mjModel& m, const obspace::ChannelSlice& s) {
  if (s.def->group == obspace::ChannelGroup::kSensor) {
    const int id = s.options.object;
    const double c = m.sensor_cutoff[id];
    if (c <= 0) return {-INFINITY, INFINITY};
    return {m.sensor_type[id] == mjSENS_TOUCH ? 0.0 : -c, c};
  }
  return {s.def->lo, s.def->hi};
}

// The presets as this task reads them (a task file may redefine RS).
void PrintPresets(const TaskModel& tm) {
  fmt::print("\npresets on {}:\n", tm.spec().name);
  std::vector<std::string> names;
  for (const obspace::Preset& p : obspace::Presets()) names.push_back(p.name);
  for (const obspace::NamedChannels& p : tm.rules().TaskPresets())
    if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
  for (const std::string& name : names) {
    std::string chans;
    try {
      const auto space = obspace::ObservationSpace::Build(tm, obspace::ParseSpaceSpec(name, &tm.rules().TaskPresets()));
      for (const obspace::ChannelRequest& r : space->spec().channels) chans += (chans.empty() ? "" : ",") + r.name;
      chans = fmt::format("{} ({} dims)", chans, space->dim());
    } catch (const std::exception& e) {
      chans = std::string("(not on this model: ") + e.what() + ")";
    }
    const bool own = std::any_of(tm.rules().TaskPresets().begin(), tm.rules().TaskPresets().end(),
                                 [&](const obspace::NamedChannels& p) { return p.name == name; });
    fmt::print("  {:<8} {}{}\n", name, chans, own ? "  [the task's own]" : "");
  }
  if (!tm.rules().SearchGroups().empty()) {
    fmt::print("\nsearch groups of the task file:\n");
    for (const obspace::NamedChannels& g : tm.rules().SearchGroups()) {
      std::string items;
      for (const std::string& c : g.items) items += (items.empty() ? "" : ",") + c;
      fmt::print("  {:<16} {}\n", g.name, items);
    }
  }
}

// Rolls out uniform random actions and flags every dimension that is
// constant, non-finite or outside its channel's declared bounds.
int CheckChannels(const TaskModel& tm_ref, const std::shared_ptr<const TaskModel>& tm, int steps, uint64_t seed) {
  const mjModel& m = tm->model();
  const obspace::ObsModelInfo info = obspace::ObsModelInfo::Resolve(m, &tm->rules());
  obspace::SpaceSpec spec;
  for (const std::string& n : obspace::ChannelNamesOn(m, info)) spec.channels.push_back({n, {}, false});
  const auto space = obspace::ObservationSpace::Build(tm_ref, spec);
  obspace::Env env(tm, space);
  const int n = space->dim();
  std::vector<double> lo(n, INFINITY), hi(n, -INFINITY);
  std::vector<int64_t> nonfinite(n, 0), outside(n, 0);
  std::vector<std::pair<double, double>> bounds(n);
  for (const obspace::ChannelSlice& s : space->layout())
    for (int k = 0; k < s.size; ++k) bounds[s.offset + k] = Bounds(m, s);
  obspace::Rng rng(seed ^ 0xC4EC4ULL);
  std::vector<float> a(m.nu);
  int64_t samples = 0, episodes = 0;
  auto record = [&](std::span<const float> o) {
    ++samples;
    for (int i = 0; i < n; ++i) {
      const double v = o[i];
      if (!std::isfinite(v)) {
        ++nonfinite[i];
        continue;
      }
      lo[i] = std::min(lo[i], v);
      hi[i] = std::max(hi[i], v);
      // Outside by more than float rounding (float pi is above double pi).
      const double slack = 1e-6 * std::max(1.0, std::max(std::fabs(bounds[i].first), std::fabs(bounds[i].second)));
      if (v < bounds[i].first - slack || v > bounds[i].second + slack) ++outside[i];
    }
  };
  record(env.Reset(seed));
  for (int t = 0; t < steps; ++t) {
    for (int u = 0; u < m.nu; ++u) {
      const bool limited = m.actuator_ctrllimited[u];
      a[u] = static_cast<float>(limited ? rng.Uniform(m.actuator_ctrlrange[2 * u], m.actuator_ctrlrange[2 * u + 1])
                                        : rng.Uniform(-1.0, 1.0));
    }
    const obspace::StepResult r = env.Step(a);
    record(r.observation);
    if (r.terminated || r.truncated) {
      ++episodes;
      record(env.Reset());
    }
  }
  const std::vector<std::string> labels = space->Labels();
  // What a search or a preset would feed a policy comes first: the channels
  // of the paper's presets and the task's own, and of its search groups.
  std::set<std::string> used;
  std::vector<std::string> preset_names;
  for (const obspace::Preset& p : obspace::Presets()) preset_names.emplace_back(p.name);
  for (const obspace::NamedChannels& p : tm->rules().TaskPresets()) preset_names.push_back(p.name);
  for (const std::string& p : preset_names) {
    try {
      for (const obspace::ChannelRequest& c : obspace::ParseSpaceOnTask(p, tm_ref).channels) used.insert(c.name);
    } catch (const std::exception&) {
      // a preset this task lacks a channel of
    }
  }
  for (const obspace::NamedChannels& g : tm->rules().SearchGroups()) used.insert(g.items.begin(), g.items.end());
  for (const obspace::ChannelGroupSpec& g : obspace::SemanticGroups(m, &tm->rules()))
    used.insert(g.channels.begin(), g.channels.end());
  std::vector<std::string> channel_of(n);
  for (const obspace::ChannelSlice& s : space->layout())
    for (int k = 0; k < s.size; ++k) channel_of[s.offset + k] = s.channel;
  fmt::print("dead-channel check on {}: {} random-action steps ({} episodes ended), {} observations of {} dims\n",
             tm->spec().name, steps, episodes, samples, n);
  int flagged = 0, flagged_used = 0;
  for (const bool first : {true, false}) {
    bool header = false;
    for (int i = 0; i < n; ++i) {
      if ((used.count(channel_of[i]) > 0) != first) continue;
      std::string why;
      if (nonfinite[i] > 0) why += fmt::format("non-finite {}x; ", nonfinite[i]);
      if (nonfinite[i] < samples && lo[i] == hi[i]) why += fmt::format("constant {:.6g}; ", lo[i]);
      if (outside[i] > 0) {
        why += fmt::format("{:.1f}% of values outside its nominal range [{:.6g}, {:.6g}] (seen [{:.6g}, {:.6g}]); ",
                           100.0 * outside[i] / samples, bounds[i].first, bounds[i].second, lo[i], hi[i]);
      }
      if (why.empty()) continue;
      if (!header) {
        fmt::print("{}\n", first ? "channels of the presets and search groups:" : "other channels (in no preset or group):");
        header = true;
      }
      ++flagged;
      flagged_used += first ? 1 : 0;
      fmt::print("  {:<5} {:<36} {}\n", i, labels[i], why.substr(0, why.size() - 2));
    }
  }
  fmt::print("{} of {} dimensions flagged, {} of them in a preset or search group{}\n", flagged, n, flagged_used,
             flagged ? " (constant = the policy learns nothing from it, as a planar model's out-of-plane axes; "
                       "outside the nominal range = values beyond the channel's declared scale, which the "
                       "policy still sees)"
                     : "");
  return 0;
}

}  // namespace

int CmdChannels(const std::string& task, bool markdown, bool check, int steps, uint64_t seed) {
  if (markdown) return ChannelsMarkdown();
  if (steps < 1) throw std::invalid_argument(fmt::format("--steps {} must be >= 1", steps));
  const auto tm = TaskModel::Load(task);
  if (check) return CheckChannels(*tm, tm, steps, seed);
  const mjModel& m = tm->model();
  const obspace::ObsModelInfo info = obspace::ObsModelInfo::Resolve(m, &tm->rules());
  fmt::print("channels on {}{}:\n", tm->spec().name, tm->spec().gym_id.empty() ? "" : " (" + tm->spec().gym_id + ")");
  fmt::print("{:<20} {:<12} {:<16} {:<14} {:>4} {:<8} {:<12} {:<10} {}\n", "name", "paper", "group", "search group",
             "dims", "hardware", "stage", "units", "labels");
  const std::vector<std::string> on = obspace::ChannelNamesOn(m, info);
  auto print_row = [&](const std::string& name, const obspace::ChannelDef& c, int n, const std::string& units,
                       const std::string& labels) {
    fmt::print("{:<20} {:<12} {:<16} {:<14} {:>4} {:<8} {:<12} {:<10} {}\n", name, c.paper, obspace::GroupName(c.group),
               c.search_group ? c.search_group : "-", n, c.hardware ? "yes" : "no", obspace::StageName(c.stage), units,
               labels);
  };
  for (const obspace::ChannelDef& c : obspace::Channels()) {
    if (c.group == obspace::ChannelGroup::kSensor) {
      for (const std::string& name : on) {
        if (!name.starts_with(obspace::kSensorPrefix)) continue;
        const int id = obspace::ResolveChannelObject(m, name);
        obspace::ChannelOptions opt;
        opt.object = id;
        std::vector<std::string> labels;
        c.labels(m, info, opt, labels);
        std::string joined;
        for (const std::string& l : labels) joined += (joined.empty() ? "" : " ") + l;
        const int type = m.sensor_type[id];
        const char* tname = obspace::SensorTypeName(type);
        print_row(name, c, m.sensor_dim[id], obspace::SensorUnits(m, id),
                  fmt::format("{}  [{}{}{}]", joined, tname,
                              m.sensor_noise[id] > 0
                                  ? fmt::format(", noise {:g} under @realistic only", m.sensor_noise[id])
                                  : "",
                              m.sensor_cutoff[id] > 0 ? fmt::format(", cutoff {:g}", m.sensor_cutoff[id]) : ""));
      }
      if (std::none_of(on.begin(), on.end(), [](const std::string& n) { return n.starts_with(obspace::kSensorPrefix); }))
        print_row("sensor:<name>", c, 0, "-", "(the model has no named <sensor>)");
      continue;
    }
    const obspace::ChannelOptions opt;
    const int n = c.dim(m, info, opt);
    std::vector<std::string> labels;
    if (n) c.labels(m, info, opt, labels);
    std::string joined;
    for (const std::string& l : labels) joined += (joined.empty() ? "" : " ") + l;
    obspace::ChannelSlice slice;
    slice.channel = c.name;
    slice.size = n;
    slice.def = &c;
    print_row(c.name, c, n, n ? obspace::ShortUnits(obspace::DimensionUnits(m, info, slice)) : "-",
              n ? joined : "(not on this model)");
  }
  PrintPresets(*tm);
  return 0;
}

}  // namespace obspace::cli
