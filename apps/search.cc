// `obspace search`: Algorithm 1 as a small experiment in its own folder, then its report.
// The flags become a SearchRequest, and the experiment is built from those
// values (study/experiment.h), not from YAML.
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
#include "obspace/config/values.h"
#include "obspace/env/space_on_task.h"
#include "obspace/obs/space.h"
#include "obspace/report/experiment_report.h"
#include "obspace/report/plots.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/runtime.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/search/one_run.h"
#include "obspace/search/probe.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/search/search.h"
#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/env/rollout.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/search_settings.h"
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

// `obspace search`: one search variant as a small experiment in the folder
// `out` (candidates in its store, run by the local pool; resumable), then
// Table 3 over the seeds.
int CmdSearch(const std::string& task, const std::string& steps, const std::string& preset,
              const std::vector<std::string>& sets, const std::vector<uint64_t>& seeds,
              const obspace::KeyValues& settings, const std::vector<std::string>& groups, int jobs, std::string out,
              bool wait, const std::string& start, bool dry_run) {
  // Each setting checked as its declaration says, the error naming the flag.
  obspace::SearchVariant given;
  std::vector<std::string> keys;
  const auto flag_error = [](const std::string& key, const std::invalid_argument& ex) {
    const obspace::SearchSetting* st = obspace::FindSearchSetting(key);
    return std::invalid_argument(obspace::config::AsFlagError(key, st ? st->flag : nullptr, ex.what()));
  };
  for (const auto& [key, text] : settings) {
    keys.push_back(key);
    try {
      obspace::SetSearchSetting(given, key, text);
    } catch (const std::invalid_argument& ex) {
      throw flag_error(key, ex);
    }
  }
  // A setting of another method than --method's (its message starts with the key).
  for (const std::string& key : keys) {
    try {
      obspace::SearchVariant check = given;
      obspace::CheckSearchMethod(check, {key});
    } catch (const std::invalid_argument& ex) {
      throw flag_error(key, ex);
    }
  }
  const std::string metric = given.metric, method = given.method;
  const std::string grouping = groups.empty() ? given.grouping : "custom";
  const bool racing = !given.race.empty();
  obspace::CheckTask(task);  // a bad task file stops here, with its one line
  const std::string name = obspace::TaskSpecOf(task).name;
  const std::string ref = obspace::CanonicalTaskReference(task);  // a task file: its path
  obspace::SearchRequest request;
  request.task = task;
  request.seeds = seeds;
  request.sac_preset = preset;
  request.steps = steps;
  request.settings = settings;
  if (out.empty()) {
    const std::string how = std::string(racing ? "-fast" : "") + (method == "paper" ? "" : "-" + method);
    out = seeds.size() == 1 ? fmt::format("runs/search-{}-{}-{}{}-s{}", name, metric, grouping, how, seeds[0])
                            : fmt::format("runs/search-{}-{}-{}{}", name, metric, grouping, how);
  }
  // The GEMM kernel is written into the folder's search.yaml; a folder whose
  // search.yaml names none was made before oneDNN became the default and
  // continues with OpenBLAS, the kernel that trained it.
  std::string gemm = obspace::kDefaultGemm;
  if (std::filesystem::exists(out + "/search.yaml")) {
    const YAML::Node before = obspace::LoadYamlFile(out + "/search.yaml", "search folder record");
    gemm = before["set"] && before["set"]["sac.gemm"] ? before["set"]["sac.gemm"].as<std::string>() : "openblas";
  }
  request.set = obspace::ParseSetFlags(sets);
  for (size_t i = 0; i < request.set.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (request.set[j].first == request.set[i].first)
        throw std::invalid_argument("--set " + request.set[i].first + " is given twice (give each key once)");
  if (std::none_of(request.set.begin(), request.set.end(), [](const auto& kv) { return kv.first == "sac.gemm"; }))
    request.set.emplace_back("sac.gemm", gemm);
  if (start != "rs") {
    try {
      request.start = obspace::ParseSpaceOnTask(start, ref);  // parsed once; a value from here on
    } catch (const std::invalid_argument& ex) {
      throw std::invalid_argument("--start '" + start + "': " + ex.what());
    }
  }
  for (const std::string& g : groups) {
    const size_t eq = g.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == g.size()) {
      throw std::invalid_argument("--group '" + g + "' must be NAME=channel[,channel...], e.g. vel=c1_dot,z");
    }
    std::vector<std::string> chans;
    std::stringstream ss(g.substr(eq + 1));
    for (std::string c; std::getline(ss, c, ',');) chans.push_back(c);
    for (const auto& [other, _] : request.groups)
      if (other == g.substr(0, eq)) throw std::invalid_argument("--group " + other + " is given twice (one NAME per group)");
    request.groups.emplace_back(g.substr(0, eq), chans);
  }
  // The experiment as values; its record (search.yaml) reads back to it.
  const obspace::Experiment exp = obspace::SearchExperiment(request);
  for (const obspace::SearchJob& j : exp.search_jobs) RequireBackend(j.base);
  {
    std::vector<const obspace::TrainConfig*> configs;
    for (const obspace::SearchJob& j : exp.search_jobs) configs.push_back(&j.base);
    CheckBuilds(configs);  // the task file and the start space, before the folder exists
  }
  if (dry_run) {
    // Algorithm 1 trains the start space and, each round, every group not
    // yet added: between 1 + G trainings (no group helps) and 1 + G(G+1)/2
    // (each round accepts one), plus an Algorithm 2 policy per acceptance.
    CostEstimate least, most;
    if (method != "paper") {
      // One selector run of K steps per seed (the masked method's evaluations
      // come on top: a few episodes per candidate, no training).
      std::vector<obspace::TrainConfig> selectors;
      for (const obspace::SearchJob& j : exp.search_jobs) {
        const obspace::SearchVariant& v = exp.searches[j.variant];
        const auto groups = obspace::VariantGroups(v, j.task, j.seed);
        std::vector<std::string> names;
        for (const auto& gr : groups) names.push_back(gr.name);
        fmt::print("seed {}: start {} + {} candidate groups ({}); one {} selector run of K = {} on all of them\n", j.seed,
                   j.base.space.ToString(), groups.size(), fmt::join(names, ", "), method, j.base.total_steps);
        const obspace::SelectMethod method = obspace::ParseSelectMethod(v.method);
        selectors.push_back(obspace::SelectorConfig(j.base, method, j.base.space, groups,
                                                    method == obspace::SelectMethod::kGates ? v.gate_penalty
                                                                                           : v.mask_rate));
      }
      std::vector<const obspace::TrainConfig*> configs;
      for (const obspace::TrainConfig& c : selectors) configs.push_back(&c);
      const int n = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      fmt::print("cost: {}\n", CostLine(EstimateTrainingCost(configs), n));
      fmt::print("dry run: nothing written ({} would be the folder)\n", out);
      return 0;
    }
    for (const obspace::SearchJob& j : exp.search_jobs) {
      const obspace::SearchVariant& v = exp.searches[j.variant];
      const auto groups = obspace::VariantGroups(v, j.task, j.seed);
      const int64_t g = static_cast<int64_t>(groups.size());
      const CostEstimate one = EstimateTrainingCost({&j.base});
      const int64_t probe_k = v.probe_steps > 0 ? v.probe_steps : j.base.total_steps;
      const double per_step = one.core_seconds / static_cast<double>(std::max<int64_t>(1, one.env_steps));
      const int64_t lo = (1 + g) * j.base.total_steps;
      const int64_t hi = (1 + g * (g + 1) / 2) * j.base.total_steps + (v.prune ? g * probe_k : 0);
      least.env_steps += lo;
      least.core_seconds += per_step * static_cast<double>(lo);
      most.env_steps += hi;
      most.core_seconds += per_step * static_cast<double>(hi);
      std::vector<std::string> names;
      for (const auto& gr : groups) names.push_back(gr.name);
      fmt::print("seed {}: start {} + {} candidate groups ({}); between {} and {} trainings of K = {}{}\n", j.seed,
                 j.base.space.ToString(), g, fmt::join(names, ", "), 1 + g, 1 + g * (g + 1) / 2, j.base.total_steps,
                 v.prune ? fmt::format(", plus up to {} Algorithm 2 policies of {} steps", g, probe_k) : "");
    }
    const int n = jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    fmt::print("cost, if no group is accepted: {}\n", CostLine(least, n));
    fmt::print("cost, if every round accepts one: {}\n", CostLine(most, n));
    fmt::print("dry run: nothing written ({} would be the folder)\n", out);
    return 0;
  }
  const obspace::FolderLock lock(out, wait);
  // A folder of other settings is refused before its record is touched.
  for (const obspace::SearchJob& j : exp.search_jobs) obspace::CheckSearchJobFolder(exp, j, out);
  obspace::WriteFileAtomic(out + "/search.yaml", exp.source_yaml);
  obspace::RunOptions opt;
  opt.exp_dir = out;
  opt.jobs = jobs;
  opt.self_exe = SelfExe();
  fmt::print(stderr, "search {} in {}: {} seed(s), K {}, metric {}, {} grouping, {} parallel trainings\n", name, out,
             seeds.size(), exp.searches[0].steps.at(ref), metric, grouping,
             jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  const obspace::SearchStageSummary sum = obspace::RunSearchStage(exp, opt);
  for (size_t i = 0; i < exp.search_jobs.size(); ++i) {
    const obspace::SearchJob& job = exp.search_jobs[i];
    const obspace::SearchJobResult& r = sum.results[i];
    if (!r.ok) continue;
    const std::string dir = out + "/" + job.dir;
    fmt::print("seed {}: selected space {} (score {:.2f}; groups added: {})\n", job.seed, r.selected_space.ToString(), r.score,
               r.selected_groups.empty() ? "none" : fmt::format("{}", fmt::join(r.selected_groups, ", ")));
    const std::vector<obspace::SearchStep> steps =
        r.race != "none" && r.candidate_steps > 0 ? obspace::ReadSearchSteps(dir) : std::vector<obspace::SearchStep>{};
    if (!steps.empty()) {
      // What the fast mode saved on this seed: its candidates' steps against all of them trained to K.
      int candidates = 0, stopped = 0;
      for (const obspace::SearchStep& st : steps) {
        if (st.index == 0) continue;
        ++candidates;
        stopped += st.stopped_at > 0;
      }
      // candidate_steps counts the start space too (result.yaml).
      const int64_t full = static_cast<int64_t>(candidates + 1) * job.base.total_steps;
      fmt::print("        fast mode: {} of {} candidates stopped early; start and candidates trained {} env steps, "
                 "{:.0f}% of the {} they would train to K\n",
                 stopped, candidates, r.candidate_steps, 100.0 * static_cast<double>(r.candidate_steps) / full, full);
    }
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

}  // namespace obspace::cli
