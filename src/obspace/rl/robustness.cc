#include "obspace/rl/robustness.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "obspace/env/env.h"
#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/util/tensor_archive.h"

namespace obspace {

std::unique_ptr<LoadedPolicy> LoadPolicy(const std::string& run_dir) {
  if (!std::filesystem::is_directory(run_dir)) {
    throw std::invalid_argument("run folder '" + run_dir + "' does not exist (a folder written by obspace train)");
  }
  std::string path = run_dir + "/policy.ckpt";
  if (!std::filesystem::exists(path)) path = run_dir + "/checkpoint.ckpt";
  if (!std::filesystem::exists(path)) {
    throw std::invalid_argument("run folder '" + run_dir + "' has no policy.ckpt or checkpoint.ckpt");
  }
  auto lp = std::make_unique<LoadedPolicy>();
  TensorArchive ar;
  try {
    ar = TensorArchive::ReadFile(path);
    lp->config = FromYaml(ar.Text("config"));
  } catch (const ArchiveError& e) {
    throw std::invalid_argument(std::string(e.what()) + "; not a readable obspace policy");
  }
  TrainConfig& cfg = lp->config;
  cfg.sac.backend = "fused";  // archives of either backend load into either; acting needs no LibTorch
  ConfigureRuntime(1);
  lp->task = TaskModel::Load(cfg.task);
  lp->space = ObservationSpace::Build(*lp->task, cfg.space.Canonical());
  // An asymmetric critic's networks are in the archive too (acting reads the actor only).
  const int critic_dim = cfg.critic_space ? ObservationSpace::Build(*lp->task, cfg.critic_space->Canonical())->dim() : 0;
  // A run trained with mask groups (config mask) reads one visibility input
  // per group after the space's: acted here with every group visible.
  const int groups = static_cast<int>(cfg.mask.groups.size());
  lp->backend = MakeSacBackend(cfg.sac, lp->space->dim() + groups, lp->task->action_dim(), cfg.seed, critic_dim);
  GetBackend(ar, *lp->backend);
  SacBackend* backend = lp->backend.get();
  const mjModel* m = &lp->task->model();
  auto squashed = std::make_shared<std::vector<float>>(lp->task->action_dim());
  auto padded = std::make_shared<std::vector<float>>(groups > 0 ? lp->space->dim() + groups : 0, 1.0f);
  lp->policy = [backend, m, squashed, padded](std::span<const float> obs, std::span<float> action) {
    Rng unused(0);  // deterministic: never drawn from
    if (!padded->empty()) {
      std::copy(obs.begin(), obs.end(), padded->begin());
      backend->Act(*padded, /*deterministic=*/true, unused, *squashed);
    } else {
      backend->Act(obs, /*deterministic=*/true, unused, *squashed);
    }
    for (int i = 0; i < m->nu; ++i) {
      const double lo = m->actuator_ctrlrange[2 * i], hi = m->actuator_ctrlrange[2 * i + 1];
      action[i] = static_cast<float>(lo + 0.5 * ((*squashed)[i] + 1.0) * (hi - lo));
    }
  };
  return lp;
}

Corruption ParseCorruption(const std::string& options) { return ParseCorruptionText(options); }

const std::vector<LevelSweep>& RobustnessSweeps() {
  static const std::vector<LevelSweep> kSweeps = {
      {"noise", {0, 0.01, 0.03, 0.1, 0.3}}, {"dropout", {0, 0.1, 0.3, 0.5, 0.8}}, {"delay", {0, 1, 2, 4}}};
  return kSweeps;
}

namespace {

EvalResult EvaluateOn(const LoadedPolicy& lp, const SpaceSpec& spec, const RobustnessOptions& opt) {
  Env env(lp.task, ObservationSpace::Build(*lp.task, spec));
  return EvaluatePolicy(lp.policy, env, opt.episodes, opt.seed);
}

}  // namespace

Robustness EvaluateRobustness(const LoadedPolicy& lp, const RobustnessOptions& opt) {
  if (opt.episodes < 1) throw std::invalid_argument("robustness episodes=" + std::to_string(opt.episodes) + " must be >= 1");
  std::vector<Corruption> parsed;
  for (const std::string& k : opt.corruptions) parsed.push_back(ParseCorruption(k));
  const SpaceSpec base = lp.space->spec();
  Robustness out;
  const EvalResult clean = EvaluateOn(lp, base, opt);
  out.clean_mean = clean.mean;
  out.clean_std = clean.std;
  // Rows: each channel alone (optional), then every channel at once.
  std::vector<int> rows;
  if (opt.per_channel)
    for (int c = 0; c < static_cast<int>(base.channels.size()); ++c) rows.push_back(c);
  rows.push_back(-1);
  for (int row : rows) {
    for (size_t k = 0; k < parsed.size(); ++k) {
      SpaceSpec spec = base;
      for (size_t c = 0; c < spec.channels.size(); ++c) {
        if (row < 0 || static_cast<int>(c) == row) {
          // The corruption on top of any the space already has.
          Corruption& cur = spec.channels[c].options.corruption;
          cur = cur.Overlay(parsed[k]);
        }
      }
      const EvalResult e = EvaluateOn(lp, spec, opt);
      out.cells.push_back({row < 0 ? kAllChannels : base.channels[row].name, opt.corruptions[k], e.mean, e.std});
    }
  }
  if (opt.levels) {
    for (const LevelSweep& sw : RobustnessSweeps()) {
      for (double level : sw.levels) {
        SpaceSpec spec = base;
        for (ChannelRequest& c : spec.channels) {
          Corruption& cur = c.options.corruption;
          if (sw.kind == "noise") cur.noise = std::max(cur.noise, level);
          if (sw.kind == "dropout") cur.dropout = std::max(cur.dropout, level);
          if (sw.kind == "delay") cur.delay = std::max(cur.delay, static_cast<int>(level));
        }
        const EvalResult e = EvaluateOn(lp, spec, opt);
        out.levels.push_back({sw.kind, level, e.mean, e.std});
      }
    }
  }
  return out;
}

}  // namespace obspace
