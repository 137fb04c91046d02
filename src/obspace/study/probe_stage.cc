// The probe stage (an experiment's `probes:`, the paper's Figure 3) and the
// probe child process (`obspace probe-job`).
#include <chrono>
#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include "obspace/rl/runtime.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/stage_context.h"
#include "obspace/rl/run.h"
#include "obspace/study/probe_settings.h"
#include "obspace/study/trial_runner.h"
#include "obspace/util/files.h"

namespace obspace {

namespace fs = std::filesystem;

ProbeResult ReadProbeResult(const std::string& path) {
  const YAML::Node n = YAML::LoadFile(path);
  ProbeResult r;
  r.base_score = n["base_score"].as<double>();
  r.base_std = n["base_std"].as<double>();
  for (const auto& c : n["channels"]) {
    ChannelImportance ci;
    ci.channel = c["channel"].as<std::string>();
    ci.importance = c["importance"].as<double>();
    ci.score = c["score"].as<double>();
    ci.diff_stderr = c["diff_stderr"].as<double>();
    for (const auto& d : c["dims"]) {
      ci.dim_labels.push_back(d["label"].as<std::string>());
      ci.dim_importance.push_back(d["importance"].as<double>());
    }
    r.channels.push_back(ci);
  }
  for (const auto& c : n["removed"]) r.removed.push_back(c.as<std::string>());
  return r;
}

std::string ProbeResultPath(const std::string& exp_dir, const ProbeSpec& p, double dropout) {
  TrainConfig cfg = p.base;
  return exp_dir + "/probes/" + TrialId(ProbeRequest(cfg, dropout, ProbeOptionsOf(p))) + "/probe_result.yaml";
}

int RunProbeStage(const Experiment& exp, const RunOptions& opt, StageExecutor* exec) {
  if (exp.probes.empty()) return 0;
  StageContext ctx;
  ctx.exp = &exp;
  ctx.opt = opt;
  UseExecutor(ctx, exec);
  std::atomic<int> failed{0};
  std::vector<std::thread> threads;
  for (const ProbeSpec& p : exp.probes) {
    for (double d : p.dropouts) {
      threads.emplace_back([&, d] {
        try {
          RunProbeRequest(ctx, p.base, d, ProbeOptionsOf(p), fmt::format("probe {} d={}", p.name, d));
        } catch (const std::exception& e) {
          ++failed;
          ctx.Print(fmt::format("probe {} dropout {} FAILED: {}", p.name, d, e.what()));
        }
      });
    }
  }
  for (std::thread& t : threads) t.join();
  return failed;
}

int RunProbeChild(const std::string& dir) {
  const std::string path = dir + "/probe.yaml";
  if (!fs::exists(path)) {
    std::fprintf(stderr, "obspace: error: no probe.yaml in '%s'\n", dir.c_str());
    return 2;
  }
  try {
    const YAML::Node n = YAML::LoadFile(path);
    const TrainConfig cfg = FromYaml(n["config"].as<std::string>());
    ConfigureRuntime(cfg.threads);
    ProbeOptions popt;
    popt.episodes = n["episodes"].as<int>();
    popt.threshold = n["threshold"].as<double>();
    popt.per_dimension = n["per_dimension"] && n["per_dimension"].as<bool>();
    if (n["corruption"]) popt.corruption = ParseCorruptionText(n["corruption"].as<std::string>());
    // The dropout policy's training checkpoints in <dir>/run every
    // checkpoint_freq steps (outside the request's identity: a request
    // written before 2026-12-18 has none and trains in one go), so a stopped
    // probe resumes there; the checkpoint goes once the result is written.
    TrainConfig train = cfg;
    train.checkpoint_freq = n["checkpoint_freq"] ? n["checkpoint_freq"].as<int64_t>() : 0;
    const std::string run_dir = dir + "/run";
    const auto t0 = std::chrono::steady_clock::now();
    ProbeResult r;
    double earlier = 0.0;  // what earlier processes of a resumed probe trained
    if (train.checkpoint_freq > 0) {
      const std::unique_ptr<SacLearner> learner = OpenRun("probe " + dir, train, run_dir);
      earlier = learner->earlier_seconds();
      learner->Learn();
      r = ProbeTrainedPolicy(*learner, popt);
    } else {
      r = TrainAndProbe(cfg, cfg.space, cfg.seed, cfg.sac.dropout, cfg.total_steps, popt);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() + earlier;
    YAML::Emitter e;
    // What it cost (the dropout policy's training and the test), for search cost accounting.
    e << YAML::BeginMap << YAML::Key << "train_steps" << YAML::Value << cfg.total_steps << YAML::Key << "wall_seconds"
      << YAML::Value << fmt::format("{:.3f}", wall) << YAML::Key << "base_score" << YAML::Value << fmt::format("{:.17g}", r.base_score)
      << YAML::Key << "base_std" << YAML::Value << fmt::format("{:.17g}", r.base_std) << YAML::Key << "removed"
      << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const std::string& c : r.removed) e << c;
    e << YAML::EndSeq << YAML::Key << "channels" << YAML::Value << YAML::BeginSeq;
    for (const ChannelImportance& c : r.channels) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "channel" << YAML::Value << c.channel << YAML::Key
        << "importance" << YAML::Value << fmt::format("{:.17g}", c.importance) << YAML::Key << "score" << YAML::Value
        << fmt::format("{:.17g}", c.score) << YAML::Key << "diff_stderr" << YAML::Value
        << fmt::format("{:.17g}", c.diff_stderr) << YAML::Key << "dims" << YAML::Value << YAML::BeginSeq;
      for (size_t k = 0; k < c.dim_labels.size(); ++k) {
        e << YAML::BeginMap << YAML::Key << "label" << YAML::Value << c.dim_labels[k] << YAML::Key << "importance"
          << YAML::Value << fmt::format("{:.17g}", c.dim_importance[k]) << YAML::EndMap;
      }
      e << YAML::EndSeq << YAML::EndMap;
    }
    e << YAML::EndSeq << YAML::EndMap;
    WriteFileAtomic(dir + "/probe_result.yaml", std::string(e.c_str()) + "\n");
    std::error_code ec;
    fs::remove(run_dir + "/checkpoint.ckpt", ec);  // its replay buffer is not needed any more
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "obspace: error: probe in '%s': %s\n", dir.c_str(), e.what());
    return 1;
  }
}

}  // namespace obspace
