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
#include "obspace/study/robustness_settings.h"
#include "obspace/config/values.h"
#include "obspace/obs/space.h"
#include "obspace/report/experiment_report.h"
#include "obspace/report/plots.h"
#include "obspace/render/render.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/runtime.h"
#include "obspace/rl/robustness.h"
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

int CmdPlay(const std::string& run_dir, int episodes, uint64_t seed, bool robustness,
            const std::vector<std::string>& corruptions, const PlayVideo& video,
            const obspace::KeyValues& robustness_settings) {
  if (episodes < 1 || episodes > 100000) throw std::invalid_argument(fmt::format("--episodes={} must be in 1..100000", episodes));
  const std::unique_ptr<obspace::LoadedPolicy> lp = obspace::LoadPolicy(run_dir);
  const obspace::TrainConfig& cfg = lp->config;
  if (robustness) {
    // The trained policy under failing sensors: each corruption on each
    // channel alone, then on all channels; the same episodes' seeds.
    // Its settings as study/robustness_settings.cc declares and checks them,
    // each error naming its flag; play's --episodes and --seed are theirs.
    obspace::RobustnessOptions opt;
    obspace::KeyValues given = robustness_settings;
    std::string joined;
    for (const std::string& k : corruptions) joined += (joined.empty() ? "" : ",") + k;
    if (!corruptions.empty()) given.emplace_back("corruptions", joined);
    given.emplace_back("episodes", std::to_string(episodes));
    given.emplace_back("seed", std::to_string(seed));
    for (const auto& [key, text] : given) {
      try {
        obspace::SetRobustnessSetting(opt, key, text);
      } catch (const std::invalid_argument& e) {
        const obspace::RobustnessSetting* st = obspace::FindRobustnessSetting(key);
        throw std::invalid_argument(obspace::config::AsFlagError(key, st ? st->flag : nullptr, e.what()));
      }
    }
    const obspace::Robustness rb = obspace::EvaluateRobustness(*lp, opt);
    fmt::print("robustness of {} ({} episodes each, seeds from {}): mean return, and share of the clean {:.2f}\n",
               run_dir, episodes, seed, rb.clean_mean);
    fmt::print("{:<22}", "channel");
    for (const std::string& k : opt.corruptions) fmt::print(" {:>22}", k);
    std::string csv = "channel,corruption,mean_return,std_return,relative_to_clean\n";
    std::string row;
    for (const obspace::RobustnessCell& c : rb.cells) {
      if (c.channel != row) {
        fmt::print("\n{:<22}", c.channel);
        row = c.channel;
      }
      const double rel = rb.clean_mean != 0 ? c.mean / rb.clean_mean : 0.0;
      fmt::print(" {:>13.2f} ({:>5.0f}%)", c.mean, 100.0 * rel);
      csv += fmt::format("{},{},{},{},{}\n", c.channel, c.corruption, c.mean, c.std, rel);
    }
    fmt::print("\n");
    obspace::WriteFileAtomic(run_dir + "/robustness.csv", csv);
    if (!opt.levels) {  // --no-levels: the table alone
      fmt::print("written: {}/robustness.csv\n", run_dir);
      return 0;
    }
    // Return against the level of each kind on every channel at once.
    std::string sweep_csv = "kind,level,mean_return,std_return\n";
    std::string figures;
    for (const obspace::LevelSweep& sw : obspace::RobustnessSweeps()) {
      obspace::LevelSeries ls{sw.kind + " on all channels", {}, {}};
      for (const obspace::LevelPoint& p : rb.levels) {
        if (p.kind != sw.kind) continue;
        ls.x.push_back(p.level);
        ls.y.push_back(p.mean);
        sweep_csv += fmt::format("{},{},{},{}\n", p.kind, p.level, p.mean, p.std);
      }
      try {
        const obspace::FigureFiles f = obspace::PlotLevelCurves(
            {ls}, fmt::format("{}: return under {}", cfg.task, sw.kind), obspace::LevelAxisLabel(sw.kind),
            "mean return", run_dir + "/robustness_" + sw.kind);
        figures += " " + f.png;
      } catch (const std::exception& ex) {
        fmt::print(stderr, "obspace: robustness figure not drawn: {}\n", ex.what());
      }
    }
    obspace::WriteFileAtomic(run_dir + "/robustness_levels.csv", sweep_csv);
    fmt::print("written: {}/robustness.csv, {}/robustness_levels.csv;{}\n", run_dir, run_dir, figures);
    return 0;
  }
  obspace::Env env(lp->task, lp->space);
  // Frames of the same episodes, drawn from copies of the env's state: the
  // returns are the ones without --video.
  std::unique_ptr<obspace::Renderer> renderer;
  std::unique_ptr<obspace::VideoWriter> movie, pngs;
  obspace::StepObserver observe;
  const double rate = 1.0 / lp->task->dt();
  int stride = 1;
  if (!video.path.empty() || !video.frames_dir.empty()) {
    if (video.fps < 0 || !std::isfinite(video.fps)) {
      throw std::invalid_argument(fmt::format("--fps={} must be > 0 (leave it out for the control rate)", video.fps));
    }
    stride = video.fps > 0 ? std::max(1, static_cast<int>(std::lround(rate / video.fps))) : 1;
    renderer = std::make_unique<obspace::Renderer>(env.model(), obspace::RenderOptions{video.width, video.height,
                                                                                        video.camera});
    if (!video.path.empty()) movie = std::make_unique<obspace::VideoWriter>(video.path, video.width, video.height,
                                                                            rate / stride);
    if (!video.frames_dir.empty()) {
      std::filesystem::create_directories(video.frames_dir);
      pngs = std::make_unique<obspace::VideoWriter>(video.frames_dir + "/frame_%05d.png", video.width, video.height,
                                                    rate / stride);
    }
    observe = [&](const obspace::Env& e, int ep, int64_t t, double ret) {
      if (t % stride != 0) return;
      const obspace::Frame f =
          renderer->Render(e.data(), video.caption ? fmt::format("episode {}  step {}  return {:.1f}", ep, t, ret) : "");
      if (movie) movie->Add(f);
      if (pngs) pngs->Add(f);
    };
  }
  const obspace::EvalResult r = obspace::EvaluatePolicy(lp->policy, env, episodes, seed, nullptr, observe);
  if (movie) movie->Close();
  if (pngs) pngs->Close();
  for (size_t i = 0; i < r.returns.size(); ++i) {
    fmt::print("episode {}: return {:.2f} length {}\n", i, r.returns[i], r.lengths[i]);
  }
  fmt::print("{} ({}, space {}): mean return {:.2f} +- {:.2f} over {} episodes\n", run_dir, cfg.task,
             lp->space->spec().ToString(), r.mean, r.std, episodes);
  const int frames = movie ? movie->frames() : (pngs ? pngs->frames() : 0);
  if (movie) {
    fmt::print("video: {} ({} frames, {:g} fps, {}x{})\n", video.path, frames, rate / stride, video.width, video.height);
  }
  if (pngs) fmt::print("frames: {}/frame_00001.png .. ({} PNGs)\n", video.frames_dir, frames);
  return 0;
}

}  // namespace obspace::cli
