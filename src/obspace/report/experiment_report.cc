#include "obspace/report/experiment_report.h"

#include <fmt/core.h>
#include <fmt/ranges.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/obs/channel.h"
#include "obspace/render/render.h"
#include "obspace/report/plots.h"
#include "obspace/tasks/registry.h"
#include "obspace/report/report.h"
#include "obspace/report/stats.h"
#include "obspace/rl/learner.h"
#include "obspace/search/sac_trainer.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/robustness_stage.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/store.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"
#include "obspace/util/yaml.h"

namespace obspace {
namespace {

// Training-episode returns of each finished search candidate as a curve:
// the mean return of the episodes ending in each of 50 equal step bins
// (candidates are trained without evaluations).
void AddCandidateCurves(const ResultStore& store, const std::string& candidates, std::vector<RunCurve>& runs) {
  constexpr int kBins = 50;
  for (const TrialRow& row : store.Trials(candidates)) {
    if (row.status != TrialStatus::kDone) continue;
    const int64_t width = std::max<int64_t>(1, row.spec.steps / kBins);
    std::map<int64_t, std::pair<double, int>> bins;  // bin end step -> (sum, count)
    for (const EpisodeRecord& e : store.Episodes(row.spec.id)) {
      auto& b = bins[std::min<int64_t>(row.spec.steps, (e.step + width - 1) / width * width)];
      b.first += e.ret;
      ++b.second;
    }
    // A one-run method's masked or gated selector run is not a plain run of its space.
    // Its stored config says which (a config this build cannot read is drawn as a plain run).
    bool masked = false, gated = false;
    try {
      const TrainConfig cfg = FromYaml(row.spec.config_yaml);
      masked = cfg.mask.Active();
      gated = cfg.lasso.Active();
    } catch (const std::exception&) {
    }
    RunCurve c{row.spec.task,
               row.spec.space + (masked ? " (masked selector)" : gated ? " (gates selector)" : ""), row.spec.seed, {},
               row.spec.steps};
    for (const auto& [step, b] : bins) c.points.push_back({step, b.first / b.second});
    if (c.points.empty()) continue;
    // The same space and seed trained twice (the fast mode's race against
    // two incumbents): the longer run's curve.
    auto same = std::find_if(runs.begin(), runs.end(), [&](const RunCurve& r) {
      return r.task == c.task && r.space == c.space && r.seed == c.seed;
    });
    if (same == runs.end()) {
      runs.push_back(std::move(c));
    } else if (same->points.back().step < c.points.back().step) {
      *same = std::move(c);
    }
  }
}

// A metric as the report's note names it: "all" -> "All".
std::string ScoreName(const std::string& metric) {
  std::string s = metric;
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

// A task as a reader knows it: a task file's own name (`name: crawler`)
// rather than its path; a registered task as it is.
std::string TaskDisplayName(const std::string& ref) {
  if (ref.find('/') == std::string::npos && !ref.ends_with(".yaml")) return ref;
  try {
    return TaskSpecOf(ref).name;
  } catch (const std::exception&) {
    return ref;  // a file no longer there: its path
  }
}

// What a search metric's score is (docs/sac.md's All, Half and Test).
std::string ScoreMeaning(const std::string& metric) {
  if (metric == "all") return "All: the mean return of every training episode";
  if (metric == "half") return "Half: the mean return of the training episodes ending in the second half";
  if (metric == "test") return "Test: the mean return of deterministic test episodes after training";
  return "metric " + metric;
}

// Each search job's decisions in order: the group tried, the candidate, its
// score, accepted or rejected, what Algorithm 2 pruned, and the space after.
void AddDecisionTables(const Experiment& exp, const std::string& dir, ReportOptions& opt) {
  for (const SearchJob& job : exp.search_jobs) {
    const std::vector<SearchStep> steps = ReadSearchSteps(dir + "/" + job.dir);
    if (steps.empty()) continue;
    const SearchVariant& v = exp.searches[job.variant];
    const SearchJobResult r = ReadSearchJobResult(dir + "/" + job.dir);
    ReportTable t;
    t.title = fmt::format("Search decisions, search:{} on {}, seed {}", v.name, TaskDisplayName(job.task), job.seed);
    t.note = r.ok ? fmt::format("Selected space: {} (score {:.1f}; groups added: {}).", r.selected_space.ToString(), r.score,
                                r.selected_groups.empty() ? "none" : fmt::format("{}", fmt::join(r.selected_groups, ", ")))
                  : "Still running: the decisions so far.";
    // A one-run method's scores are not a training run's (search/one_run.h).
    const bool threshold_method = v.method == "saliency" || v.method == "gates";
    const std::string score_name = v.method == "masked"     ? "masked evaluation"
                                   : v.method == "saliency" ? "actor saliency / start's"
                                   : v.method == "gates"    ? "column norm / start's"
                                                            : ScoreName(v.metric);
    const std::string score_meaning =
        v.method == "masked"
            ? fmt::format("the mean return of {} deterministic episodes of the one masked selector run, the groups "
                          "outside the candidate hidden; method masked: one run of K = {} steps on every group",
                          v.probe_episodes, job.base.total_steps)
        : v.method == "saliency"
            ? fmt::format("for the start space 1, for a group its actor input saliency over the start space's, kept "
                          "at {} or more; method saliency: one run of K = {} steps on every group",
                          v.saliency_threshold, job.base.total_steps)
        : v.method == "gates"
            ? fmt::format("for the start space 1, for a group its input-layer column norm per input over the start "
                          "space's under the group lasso, kept at {} or more; method gates: one run of K = {} steps on "
                          "every group",
                          v.gate_threshold, job.base.total_steps)
            : fmt::format("{}, over the K = {} steps of the candidate's training run", ScoreMeaning(v.metric),
                          job.base.total_steps);
    t.header = {"step", "group tried", "candidate space", fmt::format("score ({})", score_name), "decision",
                "pruned by Algorithm 2", "space after"};
    // The fast mode: where a candidate stopped, its running All there and the limit it fell below.
    const bool racing = !v.race.empty();
    if (racing) {
      t.note += fmt::format(
          " Fast mode, race {}: a candidate whose running All is below the limit at a check (the incumbent's "
          "running All there, less the margin) stops there.",
          RaceText(v.race));
      t.header.insert(t.header.begin() + 5, {"stopped at", "running All there / limit"});
    }
    if (r.ok) {
      // Channels a real robot does not measure directly (the channel table's hardware flag).
      std::vector<std::string> estimated;
      for (const ChannelRequest& c : r.selected_space.channels) {
        const ChannelDef* def = FindChannel(c.name);
        if (def != nullptr && !def->hardware) estimated.push_back(c.name);
      }
      opt.answers.push_back(fmt::format(
          "search:{} on {}, seed {}: the selected space is {}, score {:.1f} ({}). Groups added to the start space: {}. {}",
          v.name, TaskDisplayName(job.task), job.seed, r.selected_space.ToString(), r.score, score_meaning,
          r.selected_groups.empty() ? "none" : fmt::format("{}", fmt::join(r.selected_groups, ", ")),
          estimated.empty() ? "Every selected channel is one a real robot measures directly."
                            : fmt::format("Not measured directly on a real robot (needs state estimation): {}.",
                                          fmt::join(estimated, ", "))));
    }
    for (const SearchStep& st : steps) {
      std::vector<std::string> row = {std::to_string(st.index), st.group.empty() ? "(start)" : st.group, st.space,
                                      threshold_method ? fmt::format("{:.3g}", st.score) : fmt::format("{:.1f}", st.score),
                                      st.accepted ? "accepted" : "rejected",
                                      fmt::format("{}", fmt::join(st.pruned, ", ")), st.best_after};
      if (racing) {
        row.insert(row.begin() + 5, {st.stopped_at > 0 ? std::to_string(st.stopped_at) : "-",
                                     st.stopped_at > 0 ? fmt::format("{:.1f} / {:.1f}", st.race_score, st.race_limit)
                                                       : "-"});
      }
      t.rows.push_back(std::move(row));
    }
    opt.tables.push_back(std::move(t));
  }
}

// `report_at:`: per task, each space's return at each of the steps (mean
// over seeds with a 95% bootstrap interval), as papers report returns at
// fixed budgets (100k, 200k steps). `value` names what the curves hold.
void AddReturnsAt(const std::vector<RunCurve>& runs, const std::vector<int64_t>& steps, const std::string& value,
                  ReportOptions& opt) {
  std::map<std::string, std::map<std::string, std::vector<const RunCurve*>>> cells;  // task -> space -> runs
  for (const RunCurve& r : runs) cells[r.task][r.space].push_back(&r);
  for (const auto& [task, spaces] : cells) {
    ReportTable t;
    t.title = "Return at fixed steps on " + task;
    t.note = fmt::format("Each seed's {} at that step (its last value at or before it), mean over seeds [95% "
                         "bootstrap interval; with 3 seeds or fewer it is their [min, max]]; (n of N) where only n of the N seeds trained that far and had a "
                         "value by then; - where none did.",
                         value);
    t.header = {"space", "seeds"};
    for (int64_t s : steps) t.header.push_back(fmt::format("return at {} steps", s));
    for (const auto& [space, of] : spaces) {
      std::vector<std::string> row = {space, std::to_string(of.size())};
      for (int64_t s : steps) {
        std::vector<double> v;
        for (const RunCurve* r : of)
          if (const std::optional<double> at = ReturnAtStep(r->points, s, r->steps)) v.push_back(*at);
        if (v.empty()) {
          row.push_back("-");
          continue;
        }
        const Interval ci = StratifiedBootstrapCi({v}, [](std::span<const double> x) { return Mean(x); },
                                                  opt.bootstrap_samples, MixSeed(opt.seed, fmt::format("{}/{}/at{}", task, space, s)));
        row.push_back(fmt::format("{:.1f} [{:.1f}, {:.1f}]", ci.point, ci.lo, ci.hi) +
                      (v.size() < of.size() ? fmt::format(" ({} of {})", v.size(), of.size()) : ""));
      }
      t.rows.push_back(std::move(row));
    }
    opt.tables.push_back(std::move(t));
  }
}

// The robustness stage's results (study/robustness_stage.h): per task, the
// return of each space under each corruption on every channel (mean over
// seeds with a 95% bootstrap interval, and the share of the clean return),
// the share per channel alone, and the return against each sweep's level.
void AddRobustness(const std::string& exp_dir, const std::vector<std::string>& space_order, ReportOptions& opt) {
  const std::vector<TrialRobustness> all = ReadRobustness(exp_dir);
  if (all.empty()) return;
  // Spaces in the experiment's order, then any others.
  auto rank = [&](const std::string& space) {
    const auto it = std::find(space_order.begin(), space_order.end(), space);
    return it - space_order.begin();
  };
  std::map<std::string, std::vector<const TrialRobustness*>> by_task;
  for (const TrialRobustness& r : all) by_task[r.task].push_back(&r);
  for (auto& [task, rs] : by_task) {
    std::vector<std::string> spaces;
    for (const TrialRobustness* r : rs)
      if (std::find(spaces.begin(), spaces.end(), r->space) == spaces.end()) spaces.push_back(r->space);
    std::stable_sort(spaces.begin(), spaces.end(), [&](const std::string& a, const std::string& b) { return rank(a) < rank(b); });
    std::vector<std::string> kinds;  // corruptions on all channels, in the files' order
    for (const RobustnessCell& c : rs.front()->result.cells)
      if (c.channel == kAllChannels) kinds.push_back(c.corruption);
    auto interval = [&](const std::vector<double>& v, const std::string& key) {
      const Interval ci = StratifiedBootstrapCi({v}, [](std::span<const double> x) { return Mean(x); },
                                                opt.bootstrap_samples, MixSeed(opt.seed, key));
      return fmt::format("{:.1f} [{:.1f}, {:.1f}]", ci.point, ci.lo, ci.hi);
    };
    ReportTable t;
    t.title = "Robustness on " + task + ": return with every channel corrupted";
    t.note = fmt::format("Each finished trial's deterministic policy, {} episodes per cell on the same seeds, with the "
                         "corruption laid over every channel of its space (over the space's own corruption); mean "
                         "over seeds [95% bootstrap interval; with 3 seeds or fewer it is their [min, max]], then the "
                         "share of the clean return.",
                         rs.front()->episodes);
    t.header = {"space", "seeds", "clean"};
    for (const std::string& k : kinds) t.header.push_back(k);
    for (const std::string& space : spaces) {
      std::vector<const TrialRobustness*> of;
      for (const TrialRobustness* r : rs)
        if (r->space == space) of.push_back(r);
      std::vector<double> clean;
      for (const TrialRobustness* r : of) clean.push_back(r->result.clean_mean);
      const double clean_mean = Mean(clean);
      std::vector<std::string> row = {space, std::to_string(of.size()), interval(clean, task + space + "clean")};
      for (const std::string& k : kinds) {
        std::vector<double> v;
        for (const TrialRobustness* r : of)
          for (const RobustnessCell& c : r->result.cells)
            if (c.channel == kAllChannels && c.corruption == k) v.push_back(c.mean);
        if (v.empty()) {
          row.push_back("-");
          continue;
        }
        row.push_back(interval(v, task + space + k) +
                      (clean_mean != 0 ? fmt::format(" ({:.0f}%)", 100.0 * Mean(v) / clean_mean) : ""));
      }
      t.rows.push_back(row);
    }
    opt.tables.push_back(std::move(t));
    // Each channel alone: the share of the clean return, mean over seeds.
    for (const std::string& space : spaces) {
      std::vector<const TrialRobustness*> of;
      for (const TrialRobustness* r : rs)
        if (r->space == space) of.push_back(r);
      std::vector<std::string> channels;
      for (const RobustnessCell& c : of.front()->result.cells)
        if (c.channel != kAllChannels && std::find(channels.begin(), channels.end(), c.channel) == channels.end())
          channels.push_back(c.channel);
      if (channels.empty()) continue;
      ReportTable pc;
      pc.title = "Robustness on " + task + ", " + space + ": one channel corrupted at a time";
      pc.note = "Share of the clean return with only that channel corrupted, mean over seeds (each seed's return "
                "divided by its own clean return).";
      pc.header = {"channel"};
      for (const std::string& k : kinds) pc.header.push_back(k);
      for (const std::string& ch : channels) {
        std::vector<std::string> row = {ch};
        for (const std::string& k : kinds) {
          std::vector<double> share;
          for (const TrialRobustness* r : of)
            for (const RobustnessCell& c : r->result.cells)
              if (c.channel == ch && c.corruption == k && r->result.clean_mean != 0) share.push_back(c.mean / r->result.clean_mean);
          row.push_back(share.empty() ? "-" : fmt::format("{:.0f}%", 100.0 * Mean(share)));
        }
        pc.rows.push_back(row);
      }
      opt.tables.push_back(std::move(pc));
    }
    // Return against each sweep's level, one curve per space.
    for (const LevelSweep& sw : RobustnessSweeps()) {
      std::vector<LevelSeries> series;
      for (const std::string& space : spaces) {
        LevelSeries ls{space, {}, {}};
        for (double level : sw.levels) {
          std::vector<double> v;
          for (const TrialRobustness* r : rs)
            if (r->space == space)
              for (const LevelPoint& p : r->result.levels)
                if (p.kind == sw.kind && p.level == level) v.push_back(p.mean);
          if (v.empty()) continue;
          ls.x.push_back(level);
          ls.y.push_back(Mean(v));
        }
        if (!ls.x.empty()) series.push_back(std::move(ls));
      }
      if (series.empty()) continue;
      MakeDirInside(exp_dir, exp_dir + "/report");
      const std::string base = exp_dir + "/report/robustness_" + SanitizeFileName(task) + "_" + sw.kind;
      const FigureFiles f = PlotLevelCurves(series, fmt::format("{}: return under {}", task, sw.kind),
                                            LevelAxisLabel(sw.kind), "mean return (mean over seeds)", base);
      opt.images.push_back({"Robustness on " + task + ": " + sw.kind,
                            "Mean deterministic return over seeds against the level of " + sw.kind +
                                " on every channel at once.",
                            f.svg, f.png});
    }
  }
}

}  // namespace

ResultFolder ReadResultFolder(const std::string& dir) {
  ResultFolder f;
  const std::string run = dir + "/run.yaml", search = dir + "/search.yaml";
  if (std::filesystem::exists(run)) {
    const YAML::Node n = LoadYamlFile(run, "experiment folder record");
    if (!n["name"]) throw std::invalid_argument("'" + run + "' has no 'name' (made by obspace run)");
    f.name = n["name"].as<std::string>();
    f.scale = n["scale"] ? n["scale"].as<double>() : 1.0;
    if (n["gemm"]) f.gemm = n["gemm"].as<std::string>();
    f.source_file = "experiment.yaml";
  } else if (std::filesystem::exists(search)) {
    const YAML::Node n = LoadYamlFile(search, "search folder record");
    if (!n["name"]) throw std::invalid_argument("'" + search + "' has no 'name' (made by obspace search)");
    f.name = n["name"].as<std::string>();
    f.source_file = "search.yaml";
    f.search_folder = true;
  } else {
    throw std::invalid_argument("'" + dir + "' is not an experiment folder (no run.yaml; made by obspace run) "
                                "nor a search folder (no search.yaml; made by obspace search)");
  }
  return f;
}

std::string ExperimentNameOf(const std::string& dir) { return ReadResultFolder(dir).name; }

namespace {

// One clip per (task, space): the seed whose curve ends highest, if its trial
// folder still has its policy. A clip that cannot be made (no OpenGL, no
// ffmpeg) is left out with one line on stderr; the report is made either way.
void AddClips(const ResultStore& store, const std::vector<std::string>& experiments, const std::string& exp_dir,
              const std::vector<RunCurve>& runs, ReportOptions& opt) {
  struct Best {
    double value = -std::numeric_limits<double>::infinity();
    std::string id;
    uint64_t seed = 0;
  };
  std::map<std::pair<std::string, std::string>, Best> best;
  for (const std::string& e : experiments) {
    for (const TrialRow& row : store.Trials(e)) {
      if (row.status != TrialStatus::kDone) continue;
      const std::string dir = TrialDir(exp_dir, row.spec.id);
      if (!std::filesystem::exists(dir + "/checkpoint.ckpt") && !std::filesystem::exists(dir + "/policy.ckpt")) continue;
      for (const RunCurve& c : runs) {
        if (c.task != row.spec.task || c.space != row.spec.space || c.seed != row.spec.seed || c.points.empty()) continue;
        const CurvePoint last = *std::max_element(c.points.begin(), c.points.end(),
                                                  [](const CurvePoint& a, const CurvePoint& b) { return a.step < b.step; });
        Best& b = best[{c.task, c.space}];
        if (last.value > b.value) b = {last.value, row.spec.id, c.seed};
      }
    }
  }
  if (best.empty()) return;
  const std::string dir = exp_dir + "/report/clips";
  MakeDirInside(exp_dir, dir);
  int k = 0;
  for (const auto& [key, b] : best) {
    const std::string path = fmt::format("{}/{}_{}.webm", dir, SafeFolderName(TaskDisplayName(key.first)), k++);
    try {
      ClipOptions co;
      co.seed = kTestSeedOffset;
      const Clip clip = RecordClip(TrialDir(exp_dir, b.id), path, co);
      opt.clips.push_back({key.first, key.second,
                           fmt::format("seed {}, return {:.0f} in {} steps", b.seed, clip.episode_return, clip.length),
                           ReadTextFile(path), "video/webm"});
    } catch (const std::exception& e) {
      fmt::print(stderr, "obspace: no clip of {} on {}: {}\n", key.second, key.first, e.what());
      if (std::string(e.what()).find("OpenGL") != std::string::npos ||
          std::string(e.what()).find("ffmpeg") != std::string::npos) {
        return;  // the same for every clip
      }
    }
  }
}

// Which matrix kernels trained each task's finished runs, from their
// provenance: the BLAS library and, for a run of the fused engine on
// oneDNN, its GEMM kernel, precision and ISA (util/provenance.h,
// ProvenanceBlas). Runs on other kernels give other curves of the same
// distribution, so a reader sees which engine each comparison rests on.
// `experiments`: the experiment's name first, then its search's candidates'.
void AddNumerics(const ResultStore& store, const std::vector<std::string>& experiments, ReportOptions& opt) {
  constexpr const char* kUnrecorded = "not recorded (trained before 2026-12-17)";
  // (task reference, runs: the experiment's trials or its search's candidates) -> kernels -> finished runs
  std::map<std::pair<std::string, std::string>, std::map<std::string, int>> by_task;
  for (const std::string& e : experiments) {
    const std::string what = e == experiments.front() ? "trials" : "search candidates";
    for (const TrialRow& row : store.Trials(e)) {
      if (row.status != TrialStatus::kDone) continue;
      std::vector<std::string> kernels;  // the last program's first, then earlier ones
      for (const std::string& line : ProvenanceLines(row.provenance)) {
        std::string k = ProvenanceBlas(line);
        if (k.empty()) k = kUnrecorded;
        if (std::find(kernels.begin(), kernels.end(), k) == kernels.end()) kernels.push_back(k);
      }
      if (kernels.empty()) kernels.push_back(kUnrecorded);
      std::string all = kernels.front();
      if (kernels.size() > 1) {
        all += " (earlier steps: " + kernels[1];
        for (size_t i = 2; i < kernels.size(); ++i) all += ", " + kernels[i];
        all += ")";
      }
      ++by_task[{row.spec.task, what}][all];
    }
  }
  if (by_task.empty()) return;
  // A task shows under its display name, unless two of its tasks share one
  // (as the report's figures do).
  std::map<std::string, int> uses;
  std::set<std::string> refs;
  for (const auto& [key, kernels] : by_task) refs.insert(key.first);
  for (const std::string& r : refs) ++uses[TaskDisplayName(r)];
  ReportTable t;
  t.title = "Numerics: the kernels that trained each task's runs";
  t.note = "From each finished run's provenance (its store's record; csv/trials.csv has the trials'): the BLAS "
           "library, and for a run of the fused engine on oneDNN its GEMM kernel, precision and instruction set. "
           "The same seed on other kernels gives another curve of the same distribution (docs/reproduction.md, "
           "Numerics).";
  t.header = {"task", "runs", "kernels", "finished"};
  for (const auto& [key, kernels] : by_task) {
    const std::string shown = uses[TaskDisplayName(key.first)] == 1 ? TaskDisplayName(key.first) : key.first;
    for (const auto& [k, n] : kernels) t.rows.push_back({shown, key.second, k, std::to_string(n)});
  }
  opt.tables.push_back(std::move(t));
}

}  // namespace

std::string WriteExperimentReport(const std::string& exp_dir, bool clips) {
  const ResultFolder folder = ReadResultFolder(exp_dir);
  const std::string& name = folder.name;
  // An experiment of probes alone has no store until its probe stage ends
  // (the trial stage makes it): its report is the probes finished so far.
  std::unique_ptr<ResultStore> store;
  if (folder.search_folder || std::filesystem::exists(StorePath(exp_dir)))
    store = ResultStore::Open(StorePath(exp_dir), ResultStore::Mode::kExisting);
  std::vector<RunCurve> runs;
  if (store) {
    for (const TrialRow& row : store->Trials(name)) {
      if (row.status != TrialStatus::kDone) continue;
      RunCurve c{row.spec.task, row.spec.space, row.spec.seed, {}, row.spec.steps};
      for (const EvalPoint& e : store->Evaluations(row.spec.id)) c.points.push_back({e.step, e.mean});
      if (!c.points.empty()) runs.push_back(std::move(c));
    }
  }
  ReportOptions opt;
  opt.title = "obspace: " + name;
  std::vector<std::string> clip_experiments = {name};
  std::vector<std::string> numerics_of = {name};  // the trials, then any search's candidates
  // Figures and searches of the experiment file: panels and Table 3.
  const std::string source = exp_dir + "/" + folder.source_file;
  if (std::filesystem::exists(source)) {
    const Experiment exp = ParseExperiment(ReadTextFile(source), name, folder.scale, folder.gemm);
    if (folder.search_folder) {
      AddCandidateCurves(*store, SearchCandidatesName(exp), runs);
      clip_experiments.push_back(SearchCandidatesName(exp));
      opt.value_label = "training episode return";
    }
    if (folder.search_folder || !exp.searches.empty()) numerics_of.push_back(SearchCandidatesName(exp));
    for (const FigurePanel& p : exp.figures) opt.panels.push_back({p.title, p.spaces});
    for (const Experiment::Reference& r : exp.references) {
      // The legend names the label (a long one would crowd the key out); the source stays in the file.
      opt.references.push_back({r.task, r.label, r.steps, r.mean, r.sd});
    }
    if (!exp.report_at.empty()) {
      AddReturnsAt(runs, exp.report_at,
                   folder.search_folder ? "training episode return (the mean of a bin of episodes)"
                                        : "deterministic evaluation",
                   opt);
    }
    for (const SelectionCount& c : CountSelections(exp, exp_dir)) {
      const SearchVariant* v = nullptr;
      for (const SearchVariant& sv : exp.searches)
        if (sv.name == c.variant) v = &sv;
      ReportTable t;
      t.title = fmt::format("Table 3, search:{} on {}: groups selected", c.variant, TaskDisplayName(c.task));
      t.note = fmt::format("How many of the {} finished searches (seeds) ended with each group in the selected space "
                           "(accepted and not pruned; metric {}, {} grouping, K {}, "
                           "dropout {}, pruning {}{}), then each seed's selected space and its score.",
                           c.runs, v->metric, v->grouping, v->steps.at(c.task), v->dropout, v->prune ? "on" : "off",
                           v->race.empty() ? "" : ", fast mode " + RaceText(v->race));
      t.header = {"seed"};
      for (const auto& [g, n] : c.groups) t.header.push_back(g);
      t.header.push_back("selected space");
      t.header.push_back("score");
      // The first row counts, per group, the seeds whose selected space has it.
      std::vector<std::string> total = {c.runs == 1 ? "all (1 seed)" : fmt::format("all ({} seeds)", c.runs)};
      for (const auto& [g, n] : c.groups) total.push_back(fmt::format("{} of {}", n, c.runs));
      total.push_back("(seeds whose selected space has the group)");
      total.push_back("");
      t.rows.push_back(total);
      for (const SearchJob& job : exp.search_jobs) {
        if (exp.searches[job.variant].name != c.variant || job.task != c.task) continue;
        const SearchJobResult r = ReadSearchJobResult(exp_dir + "/" + job.dir);
        if (!r.ok) continue;
        std::vector<std::string> row = {std::to_string(job.seed)};
        const std::vector<std::string> in_final = GroupsInFinalSpace(exp, job, r);
        for (const auto& [g, n] : c.groups) {
          const bool sel = std::find(in_final.begin(), in_final.end(), g) != in_final.end();
          row.push_back(sel ? "x" : "");
        }
        row.push_back(r.selected_space.ToString());
        row.push_back(fmt::format("{:.1f}", r.score));
        t.rows.push_back(row);
      }
      opt.tables.push_back(std::move(t));
    }
    AddDecisionTables(exp, exp_dir, opt);
    // Figure 3: importance per dimension (rows) by dropout rate (columns).
    MakeDirInside(exp_dir, exp_dir + "/report");
    for (const ProbeSpec& p : exp.probes) {
      std::vector<ProbeResult> res;
      std::vector<std::string> cols;
      for (double d : p.dropouts) {
        const std::string path = ProbeResultPath(exp_dir, p, d);
        if (!std::filesystem::exists(path)) continue;
        res.push_back(ReadProbeResult(path));
        cols.push_back(fmt::format("d={}", d));
      }
      if (res.empty()) continue;
      std::vector<std::string> rows;
      std::vector<std::vector<double>> values;
      ReportTable t;
      t.title = "Figure 3, " + p.name + ": channel importance by dropout rate";
      t.note = fmt::format("importance = (base - score) / |base| with the channel randomized over its observed range, "
                           "{} episodes on common seeds, {} training steps per rate; (standard error of the paired "
                           "differences); * = below the threshold {} (removed by Algorithm 2).{}",
                           p.episodes, p.base.total_steps, p.threshold,
                           p.corruption ? " Tested under " + CorruptionText(*p.corruption) +
                                              " laid over every channel (the policies trained on the space as given)."
                                        : "");
      t.header = {"channel"};
      for (const std::string& c : cols) t.header.push_back(c);
      std::vector<std::string> base_row = {"base score"};
      for (const auto& r : res) base_row.push_back(fmt::format("{:.1f} +- {:.1f}", r.base_score, r.base_std));
      t.rows.push_back(base_row);
      const auto& chans = res.front().channels;
      for (size_t c = 0; c < chans.size(); ++c) {
        std::vector<std::string> row = {chans[c].channel};
        for (const auto& r : res) {
          const auto& ci = r.channels.at(c);
          row.push_back(fmt::format("{:+.3f} ({:.3f}){}", ci.importance, ci.diff_stderr,
                                    ci.importance < p.threshold ? " *" : ""));
        }
        t.rows.push_back(row);
        for (size_t k = 0; k < chans[c].dim_labels.size(); ++k) {
          rows.push_back(chans[c].dim_labels[k]);
          std::vector<double> v;
          for (const auto& r : res) v.push_back(r.channels.at(c).dim_importance.at(k));
          values.push_back(v);
        }
      }
      opt.tables.push_back(std::move(t));
      const std::string base =
          exp_dir + "/report/importance_" + SanitizeFileName(p.name);
      const std::string png = WriteImportanceHeatmap(rows, cols, values, p.name + ": importance per dimension", base);
      opt.images.push_back({"Figure 3, " + p.name, "Importance per observation dimension (rows) by dropout rate "
                            "(columns): green = essential, red = unnecessary or malicious.", base + ".svg", png});
    }
  }
  {
    std::vector<std::string> order;
    if (std::filesystem::exists(source)) {
      for (const Trial& t : ParseExperiment(ReadTextFile(source), name, folder.scale, folder.gemm).trials)
        if (std::find(order.begin(), order.end(), t.SpaceLabel()) == order.end()) order.push_back(t.SpaceLabel());
    }
    AddRobustness(exp_dir, order, opt);
  }
  if (runs.empty() && opt.tables.empty()) {
    if (!store) throw std::invalid_argument("no results store at '" + StorePath(exp_dir) + "' (made by obspace run)");
    throw std::invalid_argument("experiment '" + name + "' in '" + exp_dir + "' has no finished trial, search or probe yet");
  }
  if (store) AddNumerics(*store, numerics_of, opt);
  // A task file shows under the name its file gives (`name: crawler`), not
  // its path, unless two files of the experiment share a name.
  if (clips && store) AddClips(*store, clip_experiments, exp_dir, runs, opt);
  std::map<std::string, std::string> label;
  std::map<std::string, int> uses;
  for (const RunCurve& r : runs) label.emplace(r.task, r.task);
  for (auto& [ref, name] : label) name = TaskDisplayName(ref);
  for (const auto& [ref, name] : label) ++uses[name];
  for (RunCurve& r : runs)
    if (uses[label[r.task]] == 1) r.task = label[r.task];
  for (ReferenceCurve& rc : opt.references)
    if (label.count(rc.task) && uses[label[rc.task]] == 1) rc.task = label[rc.task];
  for (ReportClip& c : opt.clips)
    if (label.count(c.task) && uses[label[c.task]] == 1) c.task = label[c.task];
  return WriteReport(runs, exp_dir + "/report", opt);
}


std::string RenderSelectionTable(const Experiment& exp, const std::string& exp_dir) {
  std::string md;
  for (const SelectionCount& c : CountSelections(exp, exp_dir)) {
    const SearchVariant* v = nullptr;
    for (const SearchVariant& s : exp.searches)
      if (s.name == c.variant) v = &s;
    md += fmt::format("### search:{} on {} ({} finished runs; metric {}, {} grouping, K {})\n\n", c.variant, c.task,
                      c.runs, v->metric, v->grouping, v->steps.at(c.task));
    md += "| task |";
    for (const auto& [g, n] : c.groups) md += " " + g + " |";
    md += "\n|---|";
    for (size_t i = 0; i < c.groups.size(); ++i) md += "---:|";
    md += "\n| " + c.task + " |";
    for (const auto& [g, n] : c.groups) md += fmt::format(" {} |", n);
    md += "\n\n| seed | selected space | score |\n|---:|---|---:|\n";
    for (const SearchJob& job : exp.search_jobs) {
      if (exp.searches[job.variant].name != c.variant || job.task != c.task) continue;
      const SearchJobResult r = ReadSearchJobResult(exp_dir + "/" + job.dir);
      if (r.ok) md += fmt::format("| {} | {} | {:.1f} |\n", job.seed, r.selected_space.ToString(), r.score);
    }
    md += "\n";
  }
  return md;
}

}  // namespace obspace
