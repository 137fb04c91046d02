// `obspace train`: one SAC run, resumable (only a longer --steps may change on resume).
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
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
#include "obspace/rl/run.h"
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

// The key=value pairs of a YAML config file (refusing duplicate keys). A
// run's own config.yaml leaves sac.gemm out where that run trained on
// openblas (trial ids stay those of older runs); given such a file, the key
// is put back, so the file retrains the run's kernel, not today's default,
// and a note says so (unless `given_later`, the command line's keys, sets it).
obspace::KeyValues ReadConfigFile(const std::string& config_file, const obspace::KeyValues& given_later) {
  obspace::KeyValues kvs = obspace::FlattenYaml(obspace::LoadYamlFile(config_file, "config"));
  const std::vector<std::string> omitted = obspace::OmittedKeysOfWrittenConfig(kvs);
  if (omitted.empty()) return kvs;
  const obspace::KeyValues stored = obspace::WithOmittedKeys(kvs);
  // Name the keys whose stored value is not what today's default would give
  // (the fused engine's kernel; LibTorch runs have none).
  std::vector<std::string> put;
  try {
    const obspace::TrainConfig with = obspace::ResolveTrainConfig(stored, /*check_task=*/false);
    if (with.sac.backend != "fused") return stored;  // no kernel to name
    std::map<std::string, std::string> was, now;
    for (auto& [k, v] : FlatConfig(with)) was[k] = v;
    for (auto& [k, v] : FlatConfig(obspace::ResolveTrainConfig(kvs, /*check_task=*/false))) now[k] = v;
    for (const std::string& k : omitted) {
      const bool overridden = std::any_of(given_later.begin(), given_later.end(), [&](const auto& kv) { return kv.first == k; });
      if (!overridden && was[k] != now[k]) put.push_back(k + " (" + was[k] + " in that run)");
    }
  } catch (const std::exception&) {
    return stored;  // the caller's resolve names what is wrong
  }
  if (!put.empty()) {
    fmt::print(stderr, "obspace: '{}' is a run's config.yaml, which leaves out {}: training with {} as that run did "
               "(--set to choose otherwise)\n", config_file, fmt::join(put, ", "), put.size() == 1 ? "it" : "them");
  }
  return stored;
}

// A config as the key=value pairs of its config.yaml, with the keys
// config.yaml leaves out at their omitted value (sac.gemm: openblas).
obspace::KeyValues FlatConfig(const obspace::TrainConfig& c) { return obspace::StoredKeyValues(obspace::ToYaml(c)); }

// Keys whose values differ between two configs, as "key: old -> new".
std::vector<std::string> ChangedKeys(const obspace::TrainConfig& a, const obspace::TrainConfig& b) {
  std::map<std::string, std::string> va, vb;
  for (const auto& [k, v] : FlatConfig(a)) va[k] = v;
  for (const auto& [k, v] : FlatConfig(b)) vb[k] = v;
  for (const auto& [k, v] : vb) va.emplace(k, "(default)");
  std::vector<std::string> out;
  for (const auto& [k, v] : va) {
    const auto it = vb.find(k);
    const std::string w = it == vb.end() ? "(default)" : it->second;
    if (v != w) out.push_back(fmt::format("{}: {} -> {}", k, v, w));
  }
  return out;
}

int CmdTrain(const std::string& config_file, const std::vector<std::string>& sets, const obspace::KeyValues& flags,
             std::string run_dir, bool resume, bool wait) {
  obspace::KeyValues later = flags;
  for (auto& kv : obspace::ParseSetFlags(sets)) later.push_back(std::move(kv));
  obspace::KeyValues kvs;
  if (!config_file.empty()) kvs = ReadConfigFile(config_file, later);
  kvs.insert(kvs.end(), later.begin(), later.end());
  obspace::TrainConfig cfg = obspace::ResolveTrainConfig(kvs);
  obspace::Validate(cfg);
  if (run_dir.empty()) {
    std::string space = cfg.space.ToString();
    for (char& c : space)
      if (c == ',' || c == '(' || c == ')' || c == '@' || c == '=' || c == ';') c = '_';
    run_dir = "runs/" + obspace::SafeFolderName(fmt::format("{}-{}-s{}", obspace::TaskSpecOf(cfg.task).name, space, cfg.seed));
  }
  RequireBackend(cfg);
  // The task file and the spaces are checked before the folder exists.
  CheckBuilds({&cfg});
  // Every check of the folder below is made while holding it.
  const obspace::FolderLock lock(run_dir, wait);
  const std::string ckpt = run_dir + "/checkpoint.ckpt";
  if (!resume && std::filesystem::exists(ckpt)) {
    throw std::invalid_argument("run folder '" + run_dir + "' already has a checkpoint; pass --resume to continue it "
                                "or --run to choose another folder");
  }
  // Resume continues the run the folder describes (its checkpoint's config,
  // or config.yaml when the checkpoint is torn or not written yet): what the
  // command line leaves out comes from there; anything it changes is
  // refused, except a longer total_steps, which extends the run. A torn
  // checkpoint is set aside by OpenRun below, and the run starts over.
  if (resume) {
    std::optional<obspace::TrainConfig> saved;
    if (std::filesystem::exists(ckpt)) {
      try {
        saved = obspace::ReadCheckpointConfig(ckpt);
      } catch (const obspace::UnreadableCheckpoint&) {
      }
    }
    if (!saved) {
      const std::string text = obspace::ReadTextFile(run_dir + "/config.yaml");
      if (!text.empty()) saved = obspace::FromYaml(text);
    }
    if (saved) {
      obspace::KeyValues given = FlatConfig(*saved);
      given.insert(given.end(), kvs.begin(), kvs.end());
      obspace::TrainConfig wanted = obspace::ResolveTrainConfig(given, /*check_task=*/false);
      obspace::Validate(wanted);
      obspace::TrainConfig same_length = wanted;
      same_length.total_steps = saved->total_steps;
      const std::vector<std::string> changed = ChangedKeys(*saved, same_length);
      if (!changed.empty()) {
        throw std::invalid_argument(fmt::format(
            "--resume of '{}' would change the run it continues ({}); only a longer --steps may be given, "
            "or use --run for a new folder", run_dir, fmt::join(changed, "; ")));
      }
      if (wanted.total_steps < saved->total_steps) {
        throw std::invalid_argument(fmt::format("--resume of '{}': --steps={} is shorter than the run's {}; "
                                                "only a longer --steps extends a run",
                                                run_dir, wanted.total_steps, saved->total_steps));
      }
      if (wanted.total_steps > saved->total_steps) {
        fmt::print(stderr, "obspace: extending {} from {} to {} steps\n", run_dir, saved->total_steps,
                   wanted.total_steps);
      }
      cfg = wanted;
      RequireBackend(cfg);  // the resumed run's kernel and precision, before anything is moved
    }
  }
  const obspace::RuntimeInfo rt = obspace::ConfigureRuntime(cfg.threads);
  spdlog::info("BLAS: {}; allocator: {}; threads: {}; {}", rt.blas, rt.allocator, rt.torch_threads,
               cfg.sac.backend == "fused" ? fmt::format("matmuls: {} {}", cfg.sac.gemm, cfg.sac.precision)
                                          : "backend: " + cfg.sac.backend);
  // The run lifecycle every trainer shares (rl/run.h): open (resume or start
  // over), learn, finish (scores.yaml and policy.ckpt).
  const std::unique_ptr<obspace::SacLearner> learner = obspace::OpenRun("obspace: " + run_dir, cfg, run_dir);
  learner->Learn();
  const obspace::Scores s = obspace::FinishRun(*learner);
  fmt::print("{}: {} steps, {} episodes; scores all {:.1f} half {:.1f} test {:.1f}\n", run_dir, learner->steps_done(),
             s.episodes, s.all, s.half, s.test);
  return 0;
}

}  // namespace obspace::cli
