// `obspace run`: an experiment file on the local pool or MPI, then its report.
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
#include "obspace/study/robustness_stage.h"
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

int CmdRun(const std::string& file, double scale, int jobs, int lockstep, bool dry_run, std::string out, bool no_report,
           bool wait) {
  obspace::Experiment exp = obspace::LoadExperiment(file, scale);
  if (out.empty()) out = scale == 1.0 ? "runs/" + exp.name : fmt::format("runs/{}-scale{}", exp.name, scale);
  // A folder made before oneDNN became the default kernel (its run.yaml
  // names no `gemm`) continues with OpenBLAS, the kernel that trained it.
  std::string gemm = obspace::kDefaultGemm;
  if (std::filesystem::exists(out + "/run.yaml")) {
    gemm = obspace::ReadResultFolder(out).gemm;
    if (gemm != obspace::kDefaultGemm) exp = obspace::LoadExperiment(file, scale, gemm);
  }
  if (dry_run) {
    fmt::print("experiment {}: {} trials{} (scale {}), folder {}\n", exp.name, exp.trials.size() + exp.pending.size(),
               exp.search_jobs.empty() ? "" : fmt::format(" after {} searches", exp.search_jobs.size()), scale, out);
    for (const obspace::SearchJob& j : exp.search_jobs) {
      const obspace::SearchVariant& v = exp.searches[j.variant];
      fmt::print("search {:<14} {:<26} seed {:>3}  K {:>8}  metric {}, {} grouping, prune {}, dropout {}{}{}\n",
                 v.name, j.task, j.seed, j.base.total_steps, v.metric, v.grouping, v.prune ? "on" : "off", v.dropout,
                 v.race.empty() ? "" : ", race " + obspace::RaceText(v.race),
                 v.critic_space ? ", critic " + v.critic_space->ToString() : "");
    }
    fmt::print("{:<16} {:<26} {:<40} {:>5} {:>9}\n", "id", "task", "space", "seed", "steps");
    for (const obspace::Trial& t : exp.trials) {
      fmt::print("{:<16} {:<26} {:<40} {:>5} {:>9}\n", t.id, t.config.task, t.SpaceLabel(), t.config.seed,
                 t.config.total_steps);
    }
    for (const obspace::PendingTrial& p : exp.pending) {
      fmt::print("{:<16} {:<26} {:<40} {:>5} {:>9}\n", "(after search)", p.proto.config.task, p.proto.label,
                 p.proto.config.seed, p.proto.config.total_steps);
    }
    // What it costs: the trials, and each probe's trainings (one per dropout
    // rate); a search's candidates depend on its decisions and are not counted.
    std::vector<const obspace::TrainConfig*> costed;
    for (const obspace::Trial& t : exp.trials) costed.push_back(&t.config);
    for (const obspace::PendingTrial& p : exp.pending) costed.push_back(&p.proto.config);
    for (const obspace::ProbeSpec& p : exp.probes) {
      fmt::print("probe {:<20} {:<26} {:<30} seed {:>3}  {} trainings of {} steps (dropout {})\n", p.name,
                 p.base.task, p.base.space.ToString(), p.base.seed, p.dropouts.size(), p.base.total_steps,
                 fmt::join(p.dropouts, ", "));
      for (size_t i = 0; i < p.dropouts.size(); ++i) costed.push_back(&p.base);
    }
    if (!costed.empty()) {
      const int n = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      fmt::print("cost: {} trainings, {}\n", costed.size(), CostLine(EstimateTrainingCost(costed), n));
    }
    if (!exp.search_jobs.empty()) {
      fmt::print("and {} searches, each training one candidate of K steps per group it tries (not estimated)\n",
                 exp.search_jobs.size());
    }
    return 0;
  }
  for (const obspace::Trial& t : exp.trials) RequireBackend(t.config);
  for (const obspace::SearchJob& j : exp.search_jobs) RequireBackend(j.base);
  for (const obspace::ProbeSpec& p : exp.probes) RequireBackend(p.base);
  {
    // Every task and space is checked before the folder exists.
    std::vector<const obspace::TrainConfig*> configs;
    for (const obspace::Trial& t : exp.trials) configs.push_back(&t.config);
    for (const obspace::SearchJob& j : exp.search_jobs) configs.push_back(&j.base);
    for (const obspace::ProbeSpec& p : exp.probes) configs.push_back(&p.base);
    CheckBuilds(configs);
  }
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
    // A search folder of other settings (a changed K, metric, ...) is refused
    // before anything is written.
    for (const obspace::SearchJob& j : exp.search_jobs) obspace::CheckSearchJobFolder(exp, j, out);
    obspace::WriteFileAtomic(out + "/experiment.yaml", exp.source_yaml);
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << exp.name << YAML::Key << "scale" << YAML::Value
      << fmt::format("{}", scale) << YAML::Key << "source" << YAML::Value << file << YAML::Key << "gemm"
      << YAML::Value << gemm << YAML::EndMap;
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
    std::vector<obspace::SpaceSpec> selected;
    std::vector<bool> found;
    std::vector<obspace::PendingTrial> ok;
    for (const obspace::SearchJob& j : exp.search_jobs) {
      const obspace::SearchJobResult r = obspace::ReadSearchJobResult(out + "/" + j.dir);
      selected.push_back(r.selected_space);
      found.push_back(r.ok);
    }
    for (const obspace::PendingTrial& p : exp.pending) {
      if (!found[p.job]) {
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
  fmt::print("experiment {}: {} trials, {} already done, {} completed now{}, {} failed; store {}\n", exp.name,
             sum.total, sum.already_done, sum.completed,
             sum.same_run > 0 ? fmt::format(" ({} the same run as another trial: record taken)", sum.same_run) : "",
             sum.failed, obspace::StorePath(out));
  int robustness_failed = 0;
  if (exp.robustness) {
    // Stage 3: each finished trial's policy under failing sensors.
    const obspace::RobustnessStageSummary rs = obspace::RunRobustnessStage(exp, out);
    fmt::print("experiment {}: robustness of {} trials now, {} before, {} without a policy, {} failed; {}/robustness/\n",
               exp.name, rs.evaluated, rs.skipped, rs.missing, rs.failed, out);
    if (rs.kept_old > 0)
      fmt::print("experiment {}: {} robustness files are of other or unrecorded options and their policies are gone: "
                 "kept as they are (the report shows them)\n",
                 exp.name, rs.kept_old);
    robustness_failed = rs.failed;
  }
  const bool has_stages = !exp.search_jobs.empty() || !exp.probes.empty();
  if (!no_report && (sum.already_done + sum.completed > 0 || has_stages)) {
    fmt::print("report: {}\n", obspace::WriteExperimentReport(out));
  }
  return sum.failed > 0 || search_failed > 0 || probe_failed > 0 || robustness_failed > 0 ? 1 : 0;
}

}  // namespace obspace::cli
