// The obspace command line: parse, validate, call the library.
#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <fmt/ranges.h>
#include <spdlog/spdlog.h>

#include <yaml-cpp/yaml.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <thread>
#include <filesystem>
#include <fstream>
#include <exception>
#include <sstream>
#include <string>

#include "obspace/obs/space.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/report/plots.h"
#include "obspace/report/experiment_report.h"
#include "obspace/report/report.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/yaml.h"
#ifdef OBSPACE_WITH_TORCH
#include "obspace/torch/torch_backend.h"
#endif
#include "obspace/search/probe.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/search/search.h"
#include "obspace/sim/env.h"
#include "obspace/sim/model.h"
#include "obspace/sim/rollout.h"
#include "obspace/tasks/registry.h"

namespace {

using obspace::TaskModel;

int CmdTasks() {
  fmt::print("{:<26} {:<27} {:>7} {:>6} {:>4} {:>4} {:>10} {:>7} {:>9}\n", "task", "gym id",
             "obs_dim", "act_dim", "nq", "nv", "frame_skip", "dt", "max_steps");
  for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) {
    const auto tm = TaskModel::Load(def->spec.name);
    const mjModel& m = tm->model();
    fmt::print("{:<26} {:<27} {:>7} {:>7} {:>4} {:>4} {:>10} {:>7.3f} {:>9}\n", def->spec.name,
               def->spec.gym_id, tm->default_obs_dim(), tm->action_dim(), m.nq, m.nv,
               def->spec.frame_skip, tm->dt(), def->spec.max_episode_steps);
  }
  return 0;
}

int CmdRollout(const std::string& task, const std::string& model, const obspace::SpaceSpec& spec,
               int episodes, uint64_t seed) {
  if (episodes < 1) throw std::invalid_argument(fmt::format("--episodes={} must be >= 1", episodes));
  if (!model.empty() && task == "all") {
    throw std::invalid_argument("--model needs one --task (it replaces that task's built-in model)");
  }
  std::vector<std::string> names;
  if (task == "all") {
    for (const obspace::TaskDefinition* def : obspace::RegisteredTasks()) names.push_back(def->spec.name);
  } else {
    names.push_back(task);
  }
  // Resolve every task first so a bad name fails before any output.
  std::vector<std::shared_ptr<const TaskModel>> models;
  std::vector<std::shared_ptr<const obspace::ObservationSpace>> spaces;
  for (const std::string& name : names) {
    models.push_back(TaskModel::Load(name, model));
    spaces.push_back(obspace::ObservationSpace::Build(*models.back(), spec));
  }
  fmt::print("random-policy rollout: {} episode(s) per task, seed {}, space {}\n", episodes, seed,
             spec.ToString());
  fmt::print("{:<26} {:>7} {:>8} {:>18} {:>10} {:>6} {:>6} {:>8} {:>10}\n", "task", "obs_dim", "episodes",
             "return mean+-std", "mean len", "term", "trunc", "unstable", "steps/s");
  for (size_t i = 0; i < models.size(); ++i) {
    const obspace::RolloutSummary s = obspace::RandomRollout(models[i], spaces[i], episodes, seed);
    fmt::print("{:<26} {:>7} {:>8} {:>9.2f} +-{:>7.2f} {:>10.1f} {:>6} {:>6} {:>8} {:>10.0f}\n", s.task,
               s.obs_dim, s.episodes, s.mean_return, s.std_return, s.mean_length, s.terminated,
               s.truncated, s.unstable, s.steps_per_second);
  }
  return 0;
}

// --space text or --space-file YAML, plus --history.
obspace::SpaceSpec ResolveSpace(const std::string& text, const std::string& file, int history) {
  obspace::SpaceSpec spec = file.empty() ? obspace::ParseSpaceSpec(text) : obspace::LoadSpaceSpecFile(file);
  if (history > 0) spec.history = history;
  return spec;
}

int CmdChannels(const std::string& task) {
  const auto tm = TaskModel::Load(task);
  const obspace::ObsModelInfo info = obspace::ObsModelInfo::Resolve(tm->model(), &tm->rules());
  fmt::print("channels on {} ({}):\n", tm->spec().name, tm->spec().gym_id);
  fmt::print("{:<14} {:<12} {:<16} {:>4} {:<8} {:<12} {}\n", "name", "paper", "group", "dims",
             "hardware", "stage", "labels");
  const obspace::ChannelOptions opt;
  for (const obspace::ChannelDef& c : obspace::Channels()) {
    const int n = c.dim(tm->model(), info, opt);
    std::vector<std::string> labels;
    c.labels(tm->model(), info, opt, labels);
    std::string joined;
    for (const std::string& l : labels) joined += (joined.empty() ? "" : " ") + l;
    fmt::print("{:<14} {:<12} {:<16} {:>4} {:<8} {:<12} {}\n", c.name, c.paper, obspace::GroupName(c.group),
               n, c.hardware ? "yes" : "no", obspace::StageName(c.stage), n ? joined : "(not on this model)");
  }
  fmt::print("\npresets:\n");
  for (const obspace::Preset& p : obspace::Presets()) {
    std::string chans;
    for (const char* c : p.channels) chans += (chans.empty() ? "" : ",") + std::string(c);
    fmt::print("  {:<8} {:<40} {}\n", p.name, chans, p.description);
  }
  return 0;
}

int CmdSpace(const std::string& task, const obspace::SpaceSpec& spec, int rollout, uint64_t seed) {
  if (rollout < 0) throw std::invalid_argument(fmt::format("--rollout={} must be >= 0", rollout));
  const auto tm = TaskModel::Load(task);
  const auto space = obspace::ObservationSpace::Build(*tm, spec);
  std::string channels;
  for (const obspace::ChannelRequest& r : space->spec().channels) channels += (channels.empty() ? "" : ",") + r.name;
  fmt::print("space '{}' = {} on {}: {} dims ({} per frame, history {}), stage {}\n", space->spec().ToString(),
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

// The key=value pairs of a YAML config file (refusing duplicate keys).
obspace::KeyValues ReadConfigFile(const std::string& config_file) {
  return obspace::FlattenYaml(obspace::LoadYamlFile(config_file, "config"));
}

// A config as the key=value pairs of its config.yaml.
obspace::KeyValues FlatConfig(const obspace::TrainConfig& c) {
  return obspace::FlattenYaml(YAML::Load(obspace::ToYaml(c)));
}

// Refuses a backend this program does not have, before anything is written.
void RequireBackend(const obspace::TrainConfig& c) {
  if (!obspace::SacBackendAvailable(c.sac.backend)) {
    throw std::invalid_argument("sac.backend=" + c.sac.backend +
                                ": the LibTorch backend is not in this program; run obspace-torch, built beside obspace");
  }
}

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
  obspace::KeyValues kvs;
  if (!config_file.empty()) kvs = ReadConfigFile(config_file);
  kvs.insert(kvs.end(), flags.begin(), flags.end());
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--set '" + s + "' must be key=value (e.g. sac.learning_rate=1e-3)");
    }
    kvs.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  obspace::TrainConfig cfg = obspace::ResolveTrainConfig(kvs);
  obspace::Validate(cfg);
  if (run_dir.empty()) {
    std::string space = cfg.space;
    for (char& c : space)
      if (c == ',' || c == '(' || c == ')' || c == '@' || c == '=' || c == ';') c = '_';
    run_dir = fmt::format("runs/{}-{}-s{}", obspace::FindTask(cfg.task).spec.name, space, cfg.seed);
  }
  RequireBackend(cfg);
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
  // refused, except a longer total_steps, which extends the run.
  bool set_aside = false;
  if (resume) {
    std::optional<obspace::TrainConfig> saved;
    if (std::filesystem::exists(ckpt)) {
      try {
        saved = obspace::ReadCheckpointConfig(ckpt);
      } catch (const obspace::UnreadableCheckpoint&) {
        set_aside = true;  // torn: the run restarts from step 0
      }
    } else if (std::filesystem::exists(run_dir + "/checkpoint.pt")) {
      fmt::print(stderr, "obspace: {}/checkpoint.pt is a LibTorch checkpoint of an older obspace, which this version "
                 "does not read; it is kept and {} starts from step 0\n", run_dir, run_dir);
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
    }
  }
  if (set_aside) {
    const std::string aside = obspace::SetAsideCheckpoint(ckpt);
    fmt::print(stderr, "obspace: '{}' is not a readable checkpoint (torn or truncated?); moved it to {} and "
               "starting {} from step 0\n", ckpt, aside, run_dir);
  }
  const obspace::RuntimeInfo rt = obspace::ConfigureRuntime(cfg.threads);
  spdlog::info("BLAS: {}; allocator: {}; threads: {}", rt.blas, rt.allocator, rt.torch_threads);
  obspace::SacLearner learner(cfg, run_dir);
  if (resume && std::filesystem::exists(ckpt)) {
    learner.LoadCheckpoint(ckpt);
    spdlog::info("resumed {} at step {}", run_dir, learner.steps_done());
  }
  learner.Learn();
  const obspace::Scores s = learner.ComputeScores();
  obspace::WriteFileAtomic(run_dir + "/scores.yaml",
                           fmt::format("steps: {}\nepisodes: {}\nall: {:.6g}\nhalf: {:.6g}\ntest: {:.6g}\n",
                                       learner.steps_done(), s.episodes, s.all, s.half, s.test));
  {
    // The policy: the backend's state and the config (no replay buffer).
    obspace::TensorArchive ar("policy");
    obspace::PutBackend(ar, learner.backend());
    ar.PutText("config", obspace::ToYaml(cfg));
    ar.PutText("provenance", obspace::ProvenanceYaml(obspace::CurrentProvenance()));
    obspace::WriteFileAtomic(run_dir + "/policy.ckpt", ar.Serialize());
  }
  fmt::print("{}: {} steps, {} episodes; scores all {:.1f} half {:.1f} test {:.1f}\n", run_dir, learner.steps_done(),
             s.episodes, s.all, s.half, s.test);
  return 0;
}

int CmdPlay(const std::string& run_dir, int episodes, uint64_t seed) {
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
  obspace::SpaceSpec spec = obspace::ParseSpaceSpec(cfg.space);
  if (cfg.history > 0) spec.history = cfg.history;
  const auto space = obspace::ObservationSpace::Build(*task, spec);
  auto backend = obspace::MakeSacBackend(cfg.sac, space->dim(), task->action_dim(), cfg.seed);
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
  for (size_t i = 0; i < r.returns.size(); ++i) {
    fmt::print("episode {}: return {:.2f} length {}\n", i, r.returns[i], r.lengths[i]);
  }
  fmt::print("{} ({}, space {}): mean return {:.2f} +- {:.2f} over {} episodes\n", run_dir, cfg.task,
             space->spec().ToString(), r.mean, r.std, episodes);
  return 0;
}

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

int CmdRun(const std::string& file, double scale, int jobs, int lockstep, bool dry_run, std::string out, bool no_report,
           bool wait) {
  obspace::Experiment exp = obspace::LoadExperiment(file, scale);
  if (out.empty()) out = scale == 1.0 ? "runs/" + exp.name : fmt::format("runs/{}-scale{}", exp.name, scale);
  if (dry_run) {
    fmt::print("experiment {}: {} trials{} (scale {}), folder {}\n", exp.name, exp.trials.size() + exp.pending.size(),
               exp.search_jobs.empty() ? "" : fmt::format(" after {} searches", exp.search_jobs.size()), scale, out);
    for (const obspace::SearchJob& j : exp.search_jobs) {
      const obspace::SearchVariant& v = exp.searches[j.variant];
      fmt::print("search {:<14} {:<26} seed {:>3}  K {:>8}  metric {}, {} grouping, prune {}, dropout {}\n", v.name,
                 j.task, j.seed, j.base.total_steps, v.metric, v.grouping, v.prune ? "on" : "off", v.dropout);
    }
    fmt::print("{:<16} {:<26} {:<40} {:>5} {:>9}\n", "id", "task", "space", "seed", "steps");
    for (const obspace::Trial& t : exp.trials) {
      fmt::print("{:<16} {:<26} {:<40} {:>5} {:>9}\n", t.id, t.config.task, t.config.space, t.config.seed,
                 t.config.total_steps);
    }
    for (const obspace::PendingTrial& p : exp.pending) {
      fmt::print("{:<16} {:<26} {:<40} {:>5} {:>9}\n", "(after search)", p.proto.config.task, p.proto.label,
                 p.proto.config.seed, p.proto.config.total_steps);
    }
    return 0;
  }
  for (const obspace::Trial& t : exp.trials) RequireBackend(t.config);
  for (const obspace::SearchJob& j : exp.search_jobs) RequireBackend(j.base);
  for (const obspace::ProbeSpec& p : exp.probes) RequireBackend(p.base);
  const bool mpi = obspace::LaunchedUnderMpi();
  // Rank 0 (or the local pool) is the folder's only writer; it checks the
  // folder while holding it, and writes nothing before the folder is known
  // to be this experiment's.
  std::unique_ptr<obspace::FolderLock> lock;
  if (!mpi || obspace::MpiRankFromEnvironment() == 0) {
    lock = std::make_unique<obspace::FolderLock>(out, wait);
    const std::string run_yaml = out + "/run.yaml";
    if (std::filesystem::exists(run_yaml)) {
      const obspace::ResultFolder prev = obspace::ReadResultFolder(out);
      if (prev.name != exp.name || prev.scale != scale) {
        throw std::invalid_argument(fmt::format(
            "folder '{}' holds experiment '{}' (scale {}); '{}' is experiment '{}' (scale {}): "
            "choose another --out, or rerun the file that made it",
            out, prev.name, prev.scale, file, exp.name, scale));
      }
    }
    obspace::WriteFileAtomic(out + "/experiment.yaml", exp.source_yaml);
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << exp.name << YAML::Key << "scale" << YAML::Value
      << fmt::format("{}", scale) << YAML::Key << "source" << YAML::Value << file << YAML::EndMap;
    obspace::WriteFileAtomic(run_yaml, std::string(e.c_str()) + "\n");
  }
  obspace::RunOptions opt;
  opt.exp_dir = out;
  opt.jobs = jobs;
  opt.lockstep = lockstep;
  opt.self_exe = SelfExe();
  if (mpi && lockstep > 1) {
    fmt::print(stderr, "obspace: note: --lockstep={} applies to the local pool; MPI ranks train one trial each\n",
               lockstep);
  }
  int search_failed = 0;
  if (!exp.search_jobs.empty()) {
    // Stage 1: the searches (candidates on the local pool, or under MPI on
    // the worker ranks), then their selected spaces join the grid.
    obspace::SearchStageSummary st;
    const bool root = !mpi ? (st = obspace::RunSearchStage(exp, opt), true)
                           : obspace::RunStagesMpi(opt, [&](obspace::StageExecutor* ex) {
                               st = obspace::RunSearchStage(exp, opt, ex);
                             });
    if (root) {
      fmt::print("experiment {}: {} searches, {} done before, {} now, {} failed\n", exp.name, st.jobs,
                 st.already_done, st.completed, st.failed);
    }
    // Every rank needs the selected spaces: they are read back from the files.
    std::vector<std::string> selected;
    std::vector<obspace::PendingTrial> ok;
    for (const obspace::SearchJob& j : exp.search_jobs) {
      selected.push_back(obspace::ReadSearchJobResult(out + "/" + j.dir).selected_space);
    }
    for (const obspace::PendingTrial& p : exp.pending) {
      if (selected[p.job].empty()) {
        ++search_failed;
      } else {
        ok.push_back(p);
      }
    }
    exp.pending = ok;
    obspace::ResolvePendingTrials(exp, selected);
    if (search_failed > 0 && root) {
      fmt::print(stderr, "experiment {}: {} trials skipped because their search failed\n", exp.name, search_failed);
    }
  }
  int probe_failed = 0;
  if (!exp.probes.empty()) {
    if (!mpi) {
      probe_failed = obspace::RunProbeStage(exp, opt);
    } else {
      obspace::RunStagesMpi(opt, [&](obspace::StageExecutor* ex) { probe_failed = obspace::RunProbeStage(exp, opt, ex); });
    }
  }
  const obspace::RunSummary sum = mpi ? obspace::RunMpi(exp, opt) : obspace::RunLocal(exp, opt);
  if (!sum.is_root) return 0;
  fmt::print("experiment {}: {} trials, {} already done, {} completed now, {} failed; store {}\n", exp.name, sum.total,
             sum.already_done, sum.completed, sum.failed, obspace::StorePath(out));
  const bool has_stages = !exp.search_jobs.empty() || !exp.probes.empty();
  if (!no_report && (sum.already_done + sum.completed > 0 || has_stages)) {
    fmt::print("report: {}\n", obspace::WriteExperimentReport(out));
  }
  return sum.failed > 0 || search_failed > 0 || probe_failed > 0 ? 1 : 0;
}

// Base training config of search / probe from the common flags.
obspace::TrainConfig SearchBaseConfig(const std::string& task, const std::string& preset, const std::string& steps,
                                      const std::vector<std::string>& sets) {
  obspace::KeyValues kvs = {{"task", task}, {"sac_preset", preset}, {"total_steps", steps},
                            {"eval_freq", "0"}, {"checkpoint_freq", "0"}, {"test_episodes", "10"}};
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set '" + s + "' must be key=value");
    kvs.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  obspace::TrainConfig cfg = obspace::ResolveTrainConfig(kvs);
  obspace::Validate(cfg);
  return cfg;
}

std::vector<double> ParseRates(const std::string& text) {
  std::vector<double> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    const std::string item = text.substr(start, end - start);
    size_t used = 0;
    double v = -1;
    try {
      v = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(v >= 0.0 && v < 1.0)) {
      throw std::invalid_argument("--dropout item '" + item + "' must be a rate in [0, 1), e.g. 0.3,0.1,0.05,0.01");
    }
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

int CmdProbe(const obspace::TrainConfig& base, const obspace::SpaceSpec& spec, const std::vector<double>& rates,
             const obspace::ProbeOptions& popt, std::string out) {
  if (out.empty()) out = fmt::format("runs/probe-{}-{}-s{}", obspace::FindTask(base.task).spec.name, spec.ToString(), base.seed);
  for (char& c : out)
    if (c == ',' || c == '(' || c == ')' || c == '@' || c == '=' || c == ';') c = '_';
  RequireBackend(base);
  const obspace::FolderLock lock(out);
  obspace::ConfigureRuntime(1);
  std::vector<obspace::ProbeResult> results;
  for (double d : rates) {
    fmt::print(stderr, "probe: training {} on {} with dropout {} for {} steps\n", spec.ToString(), base.task, d,
               base.total_steps);
    results.push_back(obspace::TrainAndProbe(base, spec, base.seed, d, base.total_steps, popt));
  }
  // Tables: per channel and per dimension, one column per dropout rate.
  std::vector<std::string> rows, cols;
  std::vector<std::vector<double>> values;
  for (double d : rates) cols.push_back(fmt::format("{}", d));
  std::ostringstream csv;
  csv << "kind,name";
  for (const std::string& c : cols) csv << ",d=" << c;
  csv << "\n";
  fmt::print("{:<32}", "channel (importance; stderr)");
  for (const std::string& c : cols) fmt::print(" {:>18}", "d=" + c);
  fmt::print("\n{:<32}", "base score");
  for (const auto& r : results) fmt::print(" {:>10.1f} +-{:<6.1f}", r.base_score, r.base_std);
  fmt::print("\n");
  const auto& chans = results.front().channels;
  for (size_t c = 0; c < chans.size(); ++c) {
    fmt::print("{:<32}", chans[c].channel);
    csv << "channel," << chans[c].channel;
    for (const auto& r : results) {
      fmt::print(" {:>+10.3f} ({:.3f}){}", r.channels[c].importance, r.channels[c].diff_stderr,
                 r.channels[c].importance < popt.threshold ? "*" : " ");
      csv << "," << fmt::format("{:.6g}", r.channels[c].importance);
    }
    fmt::print("\n");
    csv << "\n";
    for (size_t k = 0; k < chans[c].dim_labels.size(); ++k) {
      rows.push_back(chans[c].dim_labels[k]);
      std::vector<double> row;
      csv << "dimension," << chans[c].dim_labels[k];
      for (const auto& r : results) {
        row.push_back(r.channels[c].dim_importance[k]);
        csv << "," << fmt::format("{:.6g}", r.channels[c].dim_importance[k]);
      }
      csv << "\n";
      values.push_back(row);
    }
  }
  obspace::WriteFileAtomic(out + "/importance.csv", csv.str());
  fmt::print("* = below the threshold {} (removed by Algorithm 2)\n", popt.threshold);
  for (size_t i = 0; i < results.size(); ++i) {
    std::string rem;
    for (const std::string& r : results[i].removed) rem += (rem.empty() ? "" : ", ") + r;
    fmt::print("dropout {}: remove {{{}}}\n", rates[i], rem);
  }
  const std::string png = obspace::WriteImportanceHeatmap(
      rows, cols, values, fmt::format("{} {}: importance per dimension", base.task, spec.ToString()), out + "/heatmap");
  fmt::print("heatmap: {} (and .svg); table: {}/importance.csv\n", png, out);
  return 0;
}

// `obspace search`: one search variant as a small experiment in the folder
// `out` (candidates in its store, run by the local pool; resumable), then
// Table 3 over the seeds.
int CmdSearch(const std::string& task, const std::string& steps, const std::string& preset,
              const std::vector<std::string>& sets, const std::vector<uint64_t>& seeds, const std::string& metric,
              std::string grouping, bool prune, double dropout, const std::string& probe_steps,
              const obspace::ProbeOptions& popt, const std::vector<std::string>& groups, int jobs, std::string out,
              bool wait) {
  if (!groups.empty()) grouping = "custom";
  const std::string name = obspace::FindTask(task).spec.name;
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << "search-" + name;
  e << YAML::Key << "tasks" << YAML::Value << YAML::Flow << std::vector<std::string>{name};
  e << YAML::Key << "seeds" << YAML::Value << YAML::Flow << seeds;
  e << YAML::Key << "sac_preset" << YAML::Value << preset << YAML::Key << "eval_freq" << YAML::Value << 0;
  e << YAML::Key << "checkpoint_freq" << YAML::Value << 0 << YAML::Key << "test_episodes" << YAML::Value << 10;
  if (!sets.empty()) {
    e << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
    for (const std::string& s : sets) {
      const size_t eq = s.find('=');
      if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--set '" + s + "' must be key=value");
      e << YAML::Key << s.substr(0, eq) << YAML::Value << s.substr(eq + 1);
    }
    e << YAML::EndMap;
  }
  e << YAML::Key << "searches" << YAML::Value << YAML::BeginMap << YAML::Key << "search" << YAML::Value
    << YAML::BeginMap << YAML::Key << "steps" << YAML::Value << steps << YAML::Key << "metric" << YAML::Value << metric
    << YAML::Key << "grouping" << YAML::Value << grouping << YAML::Key << "prune" << YAML::Value << prune << YAML::Key
    << "dropout" << YAML::Value << fmt::format("{}", dropout) << YAML::Key << "threshold" << YAML::Value
    << fmt::format("{}", popt.threshold) << YAML::Key << "probe_steps" << YAML::Value << probe_steps << YAML::Key
    << "probe_episodes" << YAML::Value << popt.episodes;
  if (!groups.empty()) {
    e << YAML::Key << "groups" << YAML::Value << YAML::BeginMap;
    for (const std::string& g : groups) {
      const size_t eq = g.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == g.size()) {
        throw std::invalid_argument("--group '" + g + "' must be NAME=channel[,channel...], e.g. vel=c1_dot,z");
      }
      std::vector<std::string> chans;
      std::stringstream ss(g.substr(eq + 1));
      for (std::string c; std::getline(ss, c, ',');) chans.push_back(c);
      e << YAML::Key << g.substr(0, eq) << YAML::Value << YAML::Flow << chans;
    }
    e << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  const obspace::Experiment exp = obspace::ParseExperiment(std::string(e.c_str()) + "\n", "search");
  if (out.empty()) {
    out = seeds.size() == 1 ? fmt::format("runs/search-{}-{}-{}-s{}", name, metric, grouping, seeds[0])
                            : fmt::format("runs/search-{}-{}-{}", name, metric, grouping);
  }
  for (const obspace::SearchJob& j : exp.search_jobs) RequireBackend(j.base);
  const obspace::FolderLock lock(out, wait);
  obspace::WriteFileAtomic(out + "/search.yaml", exp.source_yaml);
  obspace::RunOptions opt;
  opt.exp_dir = out;
  opt.jobs = jobs;
  opt.self_exe = SelfExe();
  fmt::print(stderr, "search {} in {}: {} seed(s), K {}, metric {}, {} grouping, {} parallel trainings\n", name, out,
             seeds.size(), exp.searches[0].steps.at(name), metric, grouping,
             jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const obspace::SearchStageSummary sum = obspace::RunSearchStage(exp, opt);
  for (size_t i = 0; i < exp.search_jobs.size(); ++i) {
    const obspace::SearchJob& job = exp.search_jobs[i];
    const obspace::SearchJobResult& r = sum.results[i];
    if (!r.ok) continue;
    const std::string dir = out + "/" + job.dir;
    fmt::print("seed {}: selected space {} (score {:.2f}; groups added: {})\n", job.seed, r.selected_space, r.score,
               r.selected_groups.empty() ? "none" : fmt::format("{}", fmt::join(r.selected_groups, ", ")));
    fmt::print("        record: {}/search.csv, {}/result.yaml\n", dir, dir);
  }
  const std::string table = obspace::RenderSelectionTable(exp, out);
  obspace::WriteFileAtomic(out + "/table3.md", "# Table 3: groups selected by the search\n\n" + table);
  if (seeds.size() > 1) fmt::print("\n{}", table);
  fmt::print("{} search(es): {} done before, {} now, {} failed; {} candidates trained, {} reused, {} probes; table: {}/table3.md\n",
             sum.jobs, sum.already_done, sum.completed, sum.failed, sum.candidates_trained, sum.candidates_reused,
             sum.probes, out);
  if (sum.already_done + sum.completed > 0) fmt::print("report: {}\n", obspace::WriteExperimentReport(out));
  return sum.failed > 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
#ifdef OBSPACE_WITH_TORCH
  obspace::RegisterTorchBackend();
#endif
  CLI::App app{"obspace: find the observation space a deep-RL policy should see"};
  app.set_version_flag("--version", std::string("obspace 0.1.0 (MuJoCo ") +
                                        obspace::MujocoVersion() + ")");
  app.require_subcommand(1);

  auto* tasks = app.add_subcommand("tasks", "List the registered tasks with their dimensions");

  auto* rollout = app.add_subcommand("rollout", "Roll out a uniform random policy and summarize");
  std::string task = "all", model;
  int episodes = 5;
  uint64_t seed = 0;
  rollout->add_option("--task", task, "Task name or Gymnasium id, or 'all'")->capture_default_str();
  rollout->add_option("--model", model, "MJCF file replacing the task's built-in model");
  rollout->add_option("--episodes", episodes, "Episodes per task")->capture_default_str();
  rollout->add_option("--seed", seed, "Seed of the first episode")->capture_default_str();
  std::string ro_space = "oai", ro_space_file;
  int ro_history = 0;
  rollout->add_option("--space", ro_space, "Observation space: preset or channel list")->capture_default_str();
  rollout->add_option("--space-file", ro_space_file, "YAML file with a space (overrides --space)");
  rollout->add_option("--history", ro_history, "History length N (0 = as in the space, at most 64)");

  auto* channels = app.add_subcommand("channels", "Print the channel table on a task, and the presets");
  std::string ch_task = "hopper";
  channels->add_option("--task", ch_task, "Task name or Gymnasium id")->capture_default_str();

  auto* space_cmd = app.add_subcommand("space", "Print an observation space's layout (and observations)");
  std::string sp_task = "hopper", sp_text = "ours", sp_file;
  int sp_history = 0, sp_rollout = 0;
  uint64_t sp_seed = 0;
  space_cmd->add_option("--task", sp_task, "Task name or Gymnasium id")->capture_default_str();
  space_cmd->add_option("--space", sp_text, "Preset (rs, gc, mc, oai, rs+c, rs+cp, ours, ours+x) or channel list")
      ->capture_default_str();
  space_cmd->add_option("--space-file", sp_file, "YAML file with a space (overrides --space)");
  space_cmd->add_option("--history", sp_history, "History length N (o_t..o_{t-N+1}, a_{t-1}..)");
  space_cmd->add_option("--rollout", sp_rollout, "Print this many observations of a random rollout");
  space_cmd->add_option("--seed", sp_seed, "Seed of the rollout")->capture_default_str();

  auto* train = app.add_subcommand("train", "Train one SAC agent");
  std::string tr_config, tr_run, tr_task, tr_space, tr_steps, tr_seed, tr_preset, tr_backend;
  std::vector<std::string> tr_sets;
  bool tr_resume = false;
  train->add_option("--task", tr_task, "Task name or Gymnasium id (default hopper)");
  train->add_option("--space", tr_space, "Observation space (default oai)");
  train->add_option("--steps", tr_steps, "Total env steps, e.g. 1e6 (default 1e6)");
  train->add_option("--seed", tr_seed, "Seed (default 0)");
  train->add_option("--sac", tr_preset, "SAC preset: sb3 (default), sb3-zoo, paper");
  train->add_option("--backend", tr_backend, "Learner backend: fused (default) or torch");
  train->add_option("--config", tr_config, "YAML config file (keys as in config.yaml of a run)");
  train->add_option("--set", tr_sets, "Override key=value, e.g. --set sac.learning_rate=1e-3 (repeatable)");
  train->add_option("--run", tr_run, "Run folder (default runs/<task>-<space>-s<seed>)");
  train->add_flag("--resume", tr_resume, "Continue the run folder's checkpoint");
  bool tr_wait = false;
  train->add_flag("--wait", tr_wait, "If another process uses the run folder, wait for it instead of failing");

  auto* play = app.add_subcommand("play", "Roll out a trained policy deterministically and print returns");
  std::string pl_run;
  int pl_episodes = 5;
  uint64_t pl_seed = 12345;
  play->add_option("--run", pl_run, "Run folder written by obspace train")->required();
  play->add_option("--episodes", pl_episodes, "Episodes")->capture_default_str();
  play->add_option("--seed", pl_seed, "Seed of the first episode")->capture_default_str();

  auto* run_cmd = app.add_subcommand("run", "Run an experiment file (local pool, or MPI under mpirun)");
  std::string run_file, run_out;
  double run_scale = 1.0;
  int run_jobs = 0, run_lockstep = 1;
  bool run_dry = false, run_no_report = false;
  run_cmd->add_option("experiment", run_file, "Experiment YAML (see experiments/)")->required();
  run_cmd->add_option("--scale", run_scale, "Shorten every run by this factor in (0, 1]")->capture_default_str();
  run_cmd->add_option("--jobs", run_jobs, "Parallel trials (default: one per core)");
  run_cmd->add_option("--lockstep", run_lockstep,
                      "Train up to N compatible grid trials per pool slot in lockstep, one process each (local pool)")
      ->capture_default_str();
  run_cmd->add_option("--out", run_out, "Experiment folder (default runs/<name>[-scale<F>])");
  run_cmd->add_flag("--dry-run", run_dry, "List the trials and exit");
  run_cmd->add_flag("--no-report", run_no_report, "Do not write the report at the end");
  bool run_wait = false;
  run_cmd->add_flag("--wait", run_wait, "If another process uses the experiment folder, wait for it instead of failing");

  auto* trial_cmd = app.add_subcommand("trial", "Internal: run one trial of an experiment folder");
  std::string tc_dir;
  std::vector<std::string> tc_id;
  trial_cmd->add_option("--exp-dir", tc_dir)->required();
  trial_cmd->add_option("--id", tc_id)->required();
  trial_cmd->group("");

  auto* probe_job_cmd = app.add_subcommand("probe-job", "Internal: run one probe of a search stage");
  std::string pj_dir;
  probe_job_cmd->add_option("--dir", pj_dir)->required();
  probe_job_cmd->group("");

  auto* report_cmd = app.add_subcommand("report", "Write figures, tables and report.html of an experiment folder");
  std::string rep_dir;
  report_cmd->add_option("exp_dir", rep_dir, "Experiment folder (made by obspace run)")->required();

  auto* export_cmd = app.add_subcommand("export", "Export an experiment's store as flat CSV files");
  std::string exp_dir_arg, exp_out;
  bool exp_csv = true;
  export_cmd->add_option("exp_dir", exp_dir_arg, "Experiment folder")->required();
  export_cmd->add_flag("--csv", exp_csv, "CSV (the only format)");
  export_cmd->add_option("--out", exp_out, "Output folder (default <exp_dir>/csv)");

  auto* probe_cmd = app.add_subcommand("probe", "Dropout-Permutation test (Algorithm 2): importance of each channel");
  std::string pb_task = "hopper", pb_space = "ours+x", pb_rates = "0.1", pb_steps = "200000", pb_preset = "paper", pb_out;
  uint64_t pb_seed = 0;
  std::vector<std::string> pb_sets;
  obspace::ProbeOptions pb_opt;
  pb_opt.per_dimension = true;
  probe_cmd->add_option("--task", pb_task, "Task")->capture_default_str();
  probe_cmd->add_option("--space", pb_space, "Observation space to test")->capture_default_str();
  probe_cmd->add_option("--dropout", pb_rates, "Dropout rates, comma-separated (paper: 0.3,0.1,0.05,0.01)")->capture_default_str();
  probe_cmd->add_option("--steps", pb_steps, "Training steps of each dropout policy")->capture_default_str();
  probe_cmd->add_option("--episodes", pb_opt.episodes, "Evaluation episodes per score")->capture_default_str();
  probe_cmd->add_option("--threshold", pb_opt.threshold, "Remove channels with importance below this")->capture_default_str();
  probe_cmd->add_option("--seed", pb_seed, "Seed")->capture_default_str();
  probe_cmd->add_option("--sac", pb_preset, "SAC preset")->capture_default_str();
  probe_cmd->add_option("--set", pb_sets, "Training override key=value (repeatable)");
  probe_cmd->add_option("--out", pb_out, "Output folder");

  auto* search_cmd = app.add_subcommand("search", "Observation-space search (Algorithm 1) from RS");
  std::string se_task = "inverted_double_pendulum", se_steps = "30000", se_preset = "paper", se_metric = "all",
              se_grouping = "semantic", se_out, se_probe_steps = "0";
  uint64_t se_seed = 0;
  double se_dropout = 0.1;
  bool se_no_prune = false;
  std::vector<std::string> se_sets;
  obspace::ProbeOptions se_opt;
  search_cmd->add_option("--task", se_task, "Task")->capture_default_str();
  search_cmd->add_option("--steps", se_steps, "K: training steps per candidate (paper: 200k, 30k for IDP)")->capture_default_str();
  search_cmd->add_option("--metric", se_metric, "Score: all, half, test")->capture_default_str();
  search_cmd->add_option("--grouping", se_grouping, "Candidate groups: semantic or random")->capture_default_str();
  std::vector<std::string> se_groups;
  search_cmd->add_option("--group", se_groups, "Custom candidate group NAME=ch1,ch2 (repeatable; replaces --grouping)");
  search_cmd->add_option("--dropout", se_dropout, "Dropout of Algorithm 2's policy")->capture_default_str();
  search_cmd->add_option("--threshold", se_opt.threshold, "Importance threshold of Algorithm 2")->capture_default_str();
  search_cmd->add_option("--probe-steps", se_probe_steps, "Training steps of Algorithm 2's policy (0 = K)")->capture_default_str();
  search_cmd->add_flag("--no-prune", se_no_prune, "Skip Algorithm 2 (ablation)");
  search_cmd->add_option("--seed", se_seed, "Seed (proposal order and training)")->capture_default_str();
  search_cmd->add_option("--sac", se_preset, "SAC preset")->capture_default_str();
  search_cmd->add_option("--set", se_sets, "Training override key=value (repeatable)");
  search_cmd->add_option("--out", se_out, "Search folder (a rerun resumes it)");
  bool se_wait = false;
  search_cmd->add_flag("--wait", se_wait, "If another process uses the search folder, wait for it instead of failing");
  int se_seeds = 1, se_jobs = 0;
  search_cmd->add_option("--seeds", se_seeds, "Search seeds 0..N-1 (side by side) and write Table 3")->capture_default_str();
  search_cmd->add_option("--jobs", se_jobs, "Parallel trainings (default: one per core)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    obspace::InstallMujocoHandlers();
    if (*tasks) return CmdTasks();
    if (*rollout) {
      CheckHistoryFlag(ro_history);
      return CmdRollout(task, model, ResolveSpace(ro_space, ro_space_file, ro_history), episodes, seed);
    }
    if (*channels) return CmdChannels(ch_task);
    if (*train) {
      RejectEmptyValues(*train);
      obspace::KeyValues flags;
      if (!tr_task.empty()) flags.emplace_back("task", tr_task);
      if (!tr_space.empty()) flags.emplace_back("space", tr_space);
      if (!tr_steps.empty()) flags.emplace_back("total_steps", tr_steps);
      if (!tr_seed.empty()) flags.emplace_back("seed", tr_seed);
      if (!tr_preset.empty()) flags.emplace_back("sac_preset", tr_preset);
      if (!tr_backend.empty()) flags.emplace_back("sac.backend", tr_backend);
      return CmdTrain(tr_config, tr_sets, flags, tr_run, tr_resume, tr_wait);
    }
    if (*play) return CmdPlay(pl_run, pl_episodes, pl_seed);
    if (*run_cmd) {
      RejectEmptyValues(*run_cmd);
      if (run_cmd->count("--jobs") && run_jobs < 1)
        throw std::invalid_argument(fmt::format("--jobs={} must be >= 1 (leave it out for one per core)", run_jobs));
      if (run_lockstep < 1 || run_lockstep > 64)
        throw std::invalid_argument(fmt::format("--lockstep={} must be in 1..64 (1 = off)", run_lockstep));
      return CmdRun(run_file, run_scale, run_jobs, run_lockstep, run_dry, run_out, run_no_report, run_wait);
    }
    if (*trial_cmd) return obspace::RunTrialChild(tc_dir, tc_id);
    if (*probe_cmd) {
      RejectEmptyValues(*probe_cmd);
      obspace::TrainConfig base = SearchBaseConfig(pb_task, pb_preset, pb_steps, pb_sets);
      base.seed = pb_seed;
      if (!std::isfinite(pb_opt.threshold))
        throw std::invalid_argument(fmt::format("--threshold={} must be a finite number", pb_opt.threshold));
      if (pb_opt.episodes < 1) throw std::invalid_argument(fmt::format("--episodes={} must be >= 1", pb_opt.episodes));
      return CmdProbe(base, obspace::ParseSpaceSpec(pb_space), ParseRates(pb_rates), pb_opt, pb_out);
    }
    if (*search_cmd) {
      if (se_seeds < 1) throw std::invalid_argument(fmt::format("--seeds={} must be >= 1", se_seeds));
      RejectEmptyValues(*search_cmd);
      if (search_cmd->count("--jobs") && se_jobs < 1)
        throw std::invalid_argument(fmt::format("--jobs={} must be >= 1 (leave it out for one per core)", se_jobs));
      obspace::ParseScoreMetric(se_metric);
      if (!std::isfinite(se_opt.threshold))
        throw std::invalid_argument(fmt::format("--threshold={} must be a finite number", se_opt.threshold));
      if (se_grouping != "semantic" && se_grouping != "random" && se_groups.empty()) {
        throw std::invalid_argument("--grouping '" + se_grouping + "' must be semantic or random");
      }
      if (!(se_dropout >= 0 && se_dropout < 1)) {
        throw std::invalid_argument(fmt::format("--dropout={} must be in [0, 1)", se_dropout));
      }
      for (const auto& [flag, text] : {std::pair{"--steps", se_steps}, std::pair{"--probe-steps", se_probe_steps}}) {
        obspace::TrainConfig probe;
        bool ok = true;
        try {
          obspace::SetConfigValue(probe, "total_steps", text);
        } catch (const std::invalid_argument&) {
          ok = false;
        }
        if (!ok || probe.total_steps < (std::string(flag) == "--steps" ? 1 : 0)) {
          throw std::invalid_argument(fmt::format("{}='{}' must be a whole number of steps, e.g. 30000 or 3e4", flag, text));
        }
      }
      std::vector<uint64_t> seeds;
      if (se_seeds > 1) {
        for (int i = 0; i < se_seeds; ++i) seeds.push_back(static_cast<uint64_t>(i));
      } else {
        seeds.push_back(se_seed);
      }
      return CmdSearch(se_task, se_steps, se_preset, se_sets, seeds, se_metric, se_grouping, !se_no_prune, se_dropout,
                       se_probe_steps, se_opt, se_groups, se_jobs, se_out, se_wait);
    }
    if (*probe_job_cmd) return obspace::RunProbeChild(pj_dir);
    if (*report_cmd) {
      fmt::print("report: {}\n", obspace::WriteExperimentReport(rep_dir));
      return 0;
    }
    if (*export_cmd) {
      const std::string name = obspace::ExperimentNameOf(exp_dir_arg);
      if (exp_out.empty()) exp_out = exp_dir_arg + "/csv";
      obspace::ResultStore::Open(obspace::StorePath(exp_dir_arg), obspace::ResultStore::Mode::kExisting)
          ->ExportCsv(name, exp_out);
      fmt::print("wrote {}/trials.csv, evaluations.csv, episodes.csv\n", exp_out);
      return 0;
    }
    if (*space_cmd) {
      CheckHistoryFlag(sp_history);
      return CmdSpace(sp_task, ResolveSpace(sp_text, sp_file, sp_history), sp_rollout, sp_seed);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "obspace: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
