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

namespace {

// The Corruption written as channel options ("dropout=0.5;delay=2").
obspace::Corruption ParseCorruption(const std::string& opts) {
  try {
    const obspace::SpaceSpec one = obspace::ParseSpaceSpec("t(" + opts + ")");
    return one.channels.at(0).options.corruption;
  } catch (const std::invalid_argument& e) {
    std::string msg = e.what();
    const std::string prefix = "channel 't': ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    throw std::invalid_argument("--corruption '" + opts + "': " + msg);
  }
}

}  // namespace

int CmdPlay(const std::string& run_dir, int episodes, uint64_t seed, bool robustness,
            const std::vector<std::string>& corruptions) {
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
  // An asymmetric critic's networks are in the archive too (acting reads the actor only).
  const int critic_dim =
      cfg.critic_space ? obspace::ObservationSpace::Build(*task, cfg.critic_space->Canonical())->dim() : 0;
  auto backend = obspace::MakeSacBackend(cfg.sac, space->dim(), task->action_dim(), cfg.seed, critic_dim);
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
  if (robustness) {
    // The trained policy under failing sensors: each corruption on each
    // channel alone, then on all channels; the same episodes' seeds.
    std::vector<std::string> kinds = corruptions;
    if (kinds.empty()) kinds = {"dropout=0.5", "delay=2", "noise=0.1", "noise=0.5"};
    std::vector<obspace::Corruption> parsed;
    for (const std::string& k : kinds) parsed.push_back(ParseCorruption(k));
    const obspace::SpaceSpec base = space->spec();
    std::vector<std::string> rows;
    for (const obspace::ChannelRequest& c : base.channels) rows.push_back(c.name);
    rows.push_back("(all channels)");
    std::string csv = "channel,corruption,mean_return,std_return,relative_to_clean\n";
    fmt::print("robustness of {} ({} episodes each, seeds from {}): mean return, and share of the clean {:.2f}\n",
               run_dir, episodes, seed, r.mean);
    fmt::print("{:<22}", "channel");
    for (const std::string& k : kinds) fmt::print(" {:>22}", k);
    fmt::print("\n");
    for (size_t row = 0; row < rows.size(); ++row) {
      fmt::print("{:<22}", rows[row]);
      for (size_t k = 0; k < kinds.size(); ++k) {
        obspace::SpaceSpec spec = base;
        for (size_t c = 0; c < spec.channels.size(); ++c) {
          if (row == rows.size() - 1 || c == row) {
            // The corruption on top of any the space already has.
            obspace::Corruption& cur = spec.channels[c].options.corruption;
            cur = cur.Overlay(parsed[k]);
          }
        }
        obspace::Env bad(task, obspace::ObservationSpace::Build(*task, spec));
        const obspace::EvalResult e = obspace::EvaluatePolicy(policy, bad, episodes, seed);
        const double rel = r.mean != 0 ? e.mean / r.mean : 0.0;
        fmt::print(" {:>13.2f} ({:>5.0f}%)", e.mean, 100.0 * rel);
        csv += fmt::format("{},{},{},{},{}\n", rows[row], kinds[k], e.mean, e.std, rel);
      }
      fmt::print("\n");
    }
    obspace::WriteFileAtomic(run_dir + "/robustness.csv", csv);
    // Return against the level of each kind on every channel at once.
    struct Sweep {
      const char* key;
      std::vector<double> levels;
    };
    const Sweep sweeps[] = {{"noise", {0, 0.01, 0.03, 0.1, 0.3}}, {"dropout", {0, 0.1, 0.3, 0.5, 0.8}},
                            {"delay", {0, 1, 2, 4}}};
    std::vector<obspace::LevelSeries> series;
    std::string sweep_csv = "kind,level,mean_return,std_return\n";
    for (const Sweep& sw : sweeps) {
      obspace::LevelSeries ls{std::string(sw.key) + " on all channels", {}, {}};
      for (double level : sw.levels) {
        obspace::SpaceSpec spec = base;
        for (obspace::ChannelRequest& c : spec.channels) {
          obspace::Corruption& cur = c.options.corruption;
          if (std::string(sw.key) == "noise") cur.noise = std::max(cur.noise, level);
          if (std::string(sw.key) == "dropout") cur.dropout = std::max(cur.dropout, level);
          if (std::string(sw.key) == "delay") cur.delay = std::max(cur.delay, static_cast<int>(level));
        }
        obspace::Env bad(task, obspace::ObservationSpace::Build(*task, spec));
        const obspace::EvalResult e = obspace::EvaluatePolicy(policy, bad, episodes, seed);
        ls.x.push_back(sw.key == std::string("delay") ? level : level);
        ls.y.push_back(e.mean);
        sweep_csv += fmt::format("{},{},{},{}\n", sw.key, level, e.mean, e.std);
      }
      series.push_back(std::move(ls));
    }
    obspace::WriteFileAtomic(run_dir + "/robustness_levels.csv", sweep_csv);
    std::string figures;
    for (const obspace::LevelSeries& ls : series) {
      const std::string kind = ls.label.substr(0, ls.label.find(' '));
      try {
        const obspace::FigureFiles f = obspace::PlotLevelCurves(
            {ls}, fmt::format("{}: return under {}", cfg.task, kind),
            kind == "noise" ? "noise std (added to every channel)" : kind == "dropout" ? "dropout probability per step"
                                                                                        : "delay (control steps)",
            "mean return", run_dir + "/robustness_" + kind);
        figures += " " + f.png;
      } catch (const std::exception& ex) {
        fmt::print(stderr, "obspace: robustness figure not drawn: {}\n", ex.what());
      }
    }
    fmt::print("written: {}/robustness.csv, {}/robustness_levels.csv;{}\n", run_dir, run_dir, figures);
    return 0;
  }
  for (size_t i = 0; i < r.returns.size(); ++i) {
    fmt::print("episode {}: return {:.2f} length {}\n", i, r.returns[i], r.lengths[i]);
  }
  fmt::print("{} ({}, space {}): mean return {:.2f} +- {:.2f} over {} episodes\n", run_dir, cfg.task,
             space->spec().ToString(), r.mean, r.std, episodes);
  return 0;
}

}  // namespace obspace::cli
