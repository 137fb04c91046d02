#include "obspace/study/experiment.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "obspace/config/values.h"
#include "obspace/env/space_on_task.h"
#include "obspace/obs/channel.h"
#include "obspace/obs/space.h"
#include "obspace/search/one_run.h"
#include "obspace/search/search.h"
#include "obspace/study/experiment_keys.h"
#include "obspace/study/probe_settings.h"
#include "obspace/study/robustness_settings.h"
#include "obspace/study/search_settings.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/files.h"
#include "obspace/util/numbers.h"
#include "obspace/util/yaml.h"

namespace obspace {
namespace {

// The top-level keys are declared once, with their readers: ExperimentKeyRows below.
constexpr const char* kSearchPrefix = "search:";

std::string Scalar(const YAML::Node& n) { return n.as<std::string>(); }

// A YAML list's items as one value text "a,b,c", as a table's reader takes
// a list (an empty item stays one: ["", 1] is ",1").
std::string ListText(const YAML::Node& list) {
  std::string text;
  bool first = true;
  for (const auto& item : list) {
    text += (first ? "" : ",") + Scalar(item);
    first = false;
  }
  return text;
}

// One entry of `spaces`: a space, or "search:<name>" (the space that search selects).
struct SpaceEntry {
  SpaceSpec spec;
  std::string search;  // the variant's name for "search:<name>"; empty for a space
  std::string label() const { return search.empty() ? spec.ToString() : kSearchPrefix + search; }
};

int64_t Scaled(int64_t v, double scale) {
  if (v <= 0) return v;  // 0 keeps its meaning ("never")
  return std::max<int64_t>(1, static_cast<int64_t>(std::llround(static_cast<double>(v) * scale)));
}

std::string Join(const std::set<std::string>& keys) {
  std::string out;
  for (const std::string& v : keys) out += (out.empty() ? "" : ", ") + v;
  return out;
}

// `steps` text of a task from a scalar or a {task: n, default: n} map.
std::string StepsText(const YAML::Node& st, const std::string& task, const std::string& fallback,
                      const std::function<void(const std::string&)>& bad, const std::string& key) {
  if (!st) return fallback;
  if (!st.IsMap()) return Scalar(st);
  if (st[task]) return Scalar(st[task]);
  if (st["default"]) return Scalar(st["default"]);
  bad("'" + key + "' has no entry for task '" + task + "' and no 'default'");
  return fallback;
}

std::vector<uint64_t> ParseSeeds(const YAML::Node& n, const std::function<void(const std::string&)>& bad,
                                 const std::string& key) {
  std::vector<uint64_t> seeds;
  if (!n) return {0};
  if (n.IsSequence()) {
    for (const auto& s : n) {
      try {
        seeds.push_back(ParseSeed(key, s.Scalar()));
      } catch (const std::invalid_argument& e) {
        bad(e.what());
      }
    }
    if (seeds.empty()) bad("'" + key + "' must not be an empty list");
    return seeds;
  }
  const int64_t count = n.IsScalar() ? ReadInteger(n.Scalar()).value_or(0) : 0;
  if (count < 1 || count > 1000) {
    bad(fmt::format("{}={} must be a count in [1, 1000] or a list of seeds", key, n.IsScalar() ? n.Scalar() : "(no count)"));
  }
  for (int64_t i = 0; i < count; ++i) seeds.push_back(static_cast<uint64_t>(i));
  return seeds;
}

// A step count: a whole number >= 0, also written 2e5 or 1_000_000 (as
// the train config's counts).
int64_t ParseCount(const std::string& text, const std::string& key, const std::function<void(const std::string&)>& bad) {
  const std::optional<int64_t> v = ReadInteger(text);
  if (!v || *v < 0 || *v > 1'000'000'000'000) {
    bad(fmt::format("{}='{}' must be a whole number >= 0 (e.g. 200000 or 2e5)", key, text));
  }
  return *v;
}

// Applies --scale to a resolved config.
void ScaleConfig(TrainConfig& c, double scale) {
  c.total_steps = Scaled(c.total_steps, scale);
  c.eval_freq = Scaled(c.eval_freq, scale);
  c.log_interval = Scaled(c.log_interval, scale);
  c.checkpoint_freq = Scaled(c.checkpoint_freq, scale);
  c.sac.learning_starts = std::min<int64_t>(Scaled(c.sac.learning_starts, scale), c.total_steps);
}

}  // namespace

void ResolvePendingTrials(Experiment& exp, const std::vector<SpaceSpec>& selected) {
  if (selected.size() != exp.search_jobs.size()) {
    throw std::invalid_argument("ResolvePendingTrials: one selected space per search job is needed");
  }
  std::set<std::string> ids;
  for (const Trial& t : exp.trials) ids.insert(t.id);
  for (const PendingTrial& p : exp.pending) {
    Trial t = p.proto;
    t.config.space = selected.at(p.job);
    Validate(t.config);
    t.config_yaml = ToYaml(t.config);
    t.id = TrialId(IdentityText(t.config) + "label: " + t.label + "\n");
    if (ids.insert(t.id).second) exp.trials.push_back(std::move(t));
  }
  exp.pending.clear();
}

std::string TrialId(const std::string& config_yaml) {
  // FNV-1a 64 over the resolved config: ids survive restarts and machines.
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : config_yaml) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

namespace {

// A published curve's keys (`reference: {<task>: {...}}`), each declared
// once; the lengths and order are checked by the reader.
struct ReferenceDraft {
  std::string label, source;
  std::vector<double> steps, mean, sd;
};

// "a,b,c" as finite numbers; else "reference.<key>: '<item>' is not a finite number".
std::vector<double> NumberList(const char* key, const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : SplitList(text)) {
    const std::optional<double> x = ReadNumber(item);
    if (!x) throw std::invalid_argument(fmt::format("reference.{}: '{}' is not a finite number", key, item));
    out.push_back(*x);
  }
  return out;
}

std::string NumbersText(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ",") + config::Exact(x);
  return out;
}

#define NUMBER_LIST(member)                                                                  \
  [](ReferenceDraft& d, const std::string& t) { d.member = NumberList(#member, t); },       \
      [](const ReferenceDraft& d) { return NumbersText(d.member); }

const config::Schema<ReferenceDraft>& ReferenceSchema() {
  static const config::Schema<ReferenceDraft> kSchema(
      "reference key",
      {{"label", "text", "required", "a non-empty text", "the curve's name in the figure's legend", nullptr,
        [](ReferenceDraft& d, const std::string& t) { d.label = t; }, [](const ReferenceDraft& d) { return d.label; }},
       {"source", "text", "none", "any text", "where the numbers were published", nullptr,
        [](ReferenceDraft& d, const std::string& t) { d.source = t; }, [](const ReferenceDraft& d) { return d.source; }},
       {"steps", "list of steps", "required", "whole numbers from 0 to 1e15, ascending",
        "the steps of the published points (not scaled)", nullptr, NUMBER_LIST(steps)},
       {"mean", "list of numbers", "required", "finite numbers, one per step", "the published mean return", nullptr,
        NUMBER_LIST(mean)},
       {"sd", "list of numbers", "required", "finite numbers >= 0, one per step", "the published standard deviation",
        nullptr, NUMBER_LIST(sd)}});
  return kSchema;
}

#undef NUMBER_LIST

}  // namespace

// Reads one experiment file: each top-level key by its row's reader
// (ExperimentKeyRows), in the table's order, then the trials; `bad` throws
// naming the experiment.
class ExperimentParser {
 public:
  ExperimentParser(const YAML::Node& root, const std::string& yaml_text, const std::string& name, double scale,
                   const std::string& default_gemm)
      : root(root), yaml_text(yaml_text), name(name), scale(scale), default_gemm(default_gemm) {
    bad = [this](const std::string& what) { throw std::invalid_argument("experiment '" + this->name + "': " + what); };
  }

  // Each key the file gives, read by its row's reader in the table's order
  // (study/experiment_keys.h), then the trials of the grid.
  Experiment Parse() {
    CheckTopLevel();
    if (!root["name"]) ReadName(YAML::Node(name));  // the file's stem, unless the file names it
    exp.source_yaml = yaml_text;
    exp.scale = scale;
    seeds = {0};
    // The folder's GEMM kernel, unless the file sets its own (`set:`, later).
    common.emplace_back("sac.gemm", default_gemm);
    for (const ExperimentKey& k : ExperimentKeys())
      if (root[k.key]) k.read(*this, k.key, root[k.key]);
    Trials();
    return Finish();
  }

  // The readers of the rows (ExperimentKeyRows, below).
  void ReadName(const YAML::Node& n) {
    exp.name = Scalar(n);
    // The name makes the default folder (runs/<name>): never a path.
    try {
      CheckFolderName("name", exp.name);
    } catch (const std::invalid_argument& e) {
      bad(e.what());
    }
  }

  void ReadTasks(const YAML::Node& n) {
    for (const auto& t : n) {
      try {
        tasks.push_back(CanonicalTaskReference(Scalar(t)));
      } catch (const std::invalid_argument& e) {
        bad(e.what());
      }
    }
  }

  void ReadSpaces(const YAML::Node& n) {
    for (const auto& s : n) {
      if (s.IsScalar() && Scalar(s).rfind(kSearchPrefix, 0) == 0) {
        spaces.push_back({{}, Scalar(s).substr(std::string(kSearchPrefix).size())});  // resolved after the search stage
        continue;
      }
      try {
        spaces.push_back({SpaceOf(s), ""});
      } catch (const std::exception& e) {
        bad(std::string("space: ") + e.what());
      }
    }
  }

  void ReadSeeds(const YAML::Node& n) { seeds = ParseSeeds(n, bad, "seeds"); }

  // Read per task with the trials (StepsText); here its shape.
  void ReadSteps(const YAML::Node& n) {
    if (!n.IsScalar() && !n.IsMap()) bad("'steps' must be a step count or a map of tasks to step counts with 'default'");
  }

  void ReadTrainKey(const std::string& key, const YAML::Node& n) { common.emplace_back(key, Scalar(n)); }

  // The critic's space is given in one place: `critic_spaces` or `where`.
  void CheckCriticSpaceOnce(const KeyValues& s, const std::string& where) {
    for (const auto& [k, v] : s) {
      if (k == "critic_space" && root["critic_spaces"]) {
        bad("give the critic's space in 'critic_spaces' or in '" + where + "', not both");
      }
    }
  }

  void ReadSet(const YAML::Node& n) {
    if (!n.IsMap()) bad("'set' must be a map of train config keys");
    const KeyValues s = FlattenYaml(n);
    CheckShared(s);
    CheckCriticSpaceOnce(s, "set");
    common.insert(common.end(), s.begin(), s.end());
  }

  // Train config keys of one task's trials, after `set` (so they override
  // it): {half_cheetah: {sac.gemm: onednn}}. A task is named as in `tasks`
  // (any spelling that resolves to the same task).
  void ReadTaskSet(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) {
      bad("'task_set' must be a map of tasks to maps of train config keys, e.g. {half_cheetah: {sac.gemm: onednn}}");
    }
    for (const auto& kv : n) {
      const std::string given = Scalar(kv.first);
      std::string task;
      try {
        task = CanonicalTaskReference(given);
      } catch (const std::invalid_argument& e) {
        bad("task_set: " + std::string(e.what()));
      }
      if (std::find(tasks.begin(), tasks.end(), task) == tasks.end()) {
        std::set<std::string> listed(tasks.begin(), tasks.end());
        bad("task_set: '" + given + "' is not one of the experiment's tasks (" + Join(listed) + ")");
      }
      if (task_common.count(task)) bad("task_set: '" + given + "' is given twice");
      if (!kv.second.IsMap() || kv.second.size() == 0) {
        bad("task_set." + given + " must be a map of train config keys, e.g. {sac.gemm: onednn}");
      }
      const KeyValues s = FlattenYaml(kv.second);
      CheckShared(s, "task_set." + given + ".");
      CheckCriticSpaceOnce(s, "task_set");
      // A bad key or value of the task's own is named here, with its place;
      // one that `set` already has is left to the trials' message.
      const auto resolves = [&](const KeyValues& extra) {
        KeyValues kvs = {{"task", task}};
        kvs.insert(kvs.end(), common.begin(), common.end());
        kvs.insert(kvs.end(), extra.begin(), extra.end());
        Validate(ResolveTrainConfig(kvs));
      };
      bool shared_ok = true;
      try {
        resolves({});
      } catch (const std::invalid_argument&) {
        shared_ok = false;
      }
      if (shared_ok) {
        try {
          resolves(s);
        } catch (const std::invalid_argument& e) {
          bad("task_set." + given + ": " + e.what());
        }
      }
      task_common[task] = s;
    }
  }

  // The critics' spaces, crossed with `spaces` ("same": the actor's).
  void ReadCriticSpaces(const YAML::Node& n) {
    if (!n.IsSequence() || n.size() == 0) {
      bad("'critic_spaces' must be a non-empty list of spaces (same = the actor's), e.g. [same, gc]");
    }
    critics.clear();
    for (const auto& c : n) critics.push_back(CriticSpace(c, "critic_spaces"));
  }

 private:
  // What holds for the file as a whole before any key is read.
  void CheckTopLevel() const {
    if (!root.IsMap()) bad("must be a YAML map (tasks, spaces, seeds, steps, ...)");
    for (const auto& kv : root) {
      const std::string k = kv.first.as<std::string>();
      if (FindExperimentKey(k) == nullptr) bad("unknown key '" + k + "'; valid keys: " + ExperimentKeyList());
    }
    if (!root["tasks"] || !root["tasks"].IsSequence() || root["tasks"].size() == 0) bad("'tasks' must be a non-empty list");
    if (root["spaces"] && !root["spaces"].IsSequence()) bad("'spaces' must be a list");
    if (!root["searches"] && !root["probes"] && (!root["spaces"] || root["spaces"].size() == 0)) {
      bad("'spaces' must be a non-empty list (or give 'searches' or 'probes')");
    }
  }

  // `set` keys are shared settings; the grid's own keys are refused.
  void CheckShared(const KeyValues& set, const std::string& where = "set.") const {
    for (const auto& [k, v] : set) {
      if (k == "task" || k == "space" || k == "seed" || k == "history" || k == "total_steps") {
        bad(where + k + " is not a shared setting: the grid gives it ('tasks', 'spaces' with @hN for history, "
            "'seeds', 'steps'; for a search its 'start' and 'steps')");
      }
    }
  }

  // A space entry: text is read with the paper's presets and, where those
  // do not name an item, a task file's own presets (env/space_on_task.h).
  SpaceSpec SpaceOf(const YAML::Node& n) const {
    return n.IsScalar() ? ParseSpaceOnTasks(Scalar(n), tasks) : SpaceSpecFromYaml(n);
  }

  // One critic space entry: "same" (unset) or a space.
  std::optional<SpaceSpec> CriticSpace(const YAML::Node& n, const std::string& where) const {
    if (n.IsScalar() && (Scalar(n) == "same" || Scalar(n).empty())) return std::nullopt;
    try {
      return SpaceOf(n);
    } catch (const std::exception& e) {
      bad(where + ": " + e.what() + " (or 'same': the actor's space)");
    }
    return std::nullopt;
  }

  void Check(const TrainConfig& c) const {
    try {
      Validate(c);
    } catch (const std::invalid_argument& e) {
      bad(e.what());
    }
  }

  // A resolved, scaled training config.
  TrainConfig Resolve(const std::string& task, const SpaceSpec& space, uint64_t seed, const std::string& steps) const {
    KeyValues kvs = {{"task", task}, {"seed", std::to_string(seed)}, {"total_steps", steps}};
    kvs.insert(kvs.end(), common.begin(), common.end());
    if (const auto it = task_common.find(task); it != task_common.end()) {
      kvs.insert(kvs.end(), it->second.begin(), it->second.end());
    }
    TrainConfig c;
    try {
      c = ResolveTrainConfig(kvs);
      c.space = space;
      ScaleConfig(c, scale);
      Validate(c);
    } catch (const std::invalid_argument& e) {
      bad(e.what());
    }
    return c;
  }

 public:
  void Searches() {
    // Search variants, and one search job per variant, task and seed.
    if (!root["searches"]) return;
    if (!root["searches"].IsMap() || root["searches"].size() == 0) {
      bad("'searches' must be a map of search names to settings, e.g. {default: {steps: 200000}}");
    }
    for (const auto& kv : root["searches"]) {
      SearchVariant v;
      v.name = Scalar(kv.first);
      const YAML::Node n = kv.second;
      const std::string where = "searches." + v.name;
      try {
        CheckFolderName("search name", v.name);  // searches/<name>/...
      } catch (const std::invalid_argument& e) {
        bad(e.what());
      }
      if (!n.IsMap() && !n.IsNull()) bad("'" + where + "' must be a map of settings");
      // The scalar settings through their one declaration each
      // (search_settings.cc); the structured ones (steps, groups, start,
      // critic_space, seeds) need the tasks or YAML maps, below.
      std::vector<std::string> given;
      if (n.IsMap()) {
        for (const auto& f : n) {
          const std::string k = Scalar(f.first);
          const SearchSetting* setting = FindSearchSetting(k);
          if (setting == nullptr) bad("unknown key '" + where + "." + k + "'; valid keys: " + SearchSettingKeys());
          given.push_back(k);
          if (!setting->set) continue;
          try {
            setting->set(v, Scalar(f.second));
          } catch (const std::invalid_argument& e) {
            bad(fmt::format("{}.{} (line {})", where, e.what(), f.second.Mark().line + 1));
          }
        }
      }
      try {
        if (n["groups"]) {
          if (!n["groups"].IsMap() || n["groups"].size() == 0) {
            bad(where + ".groups must be a map of group names to channel lists, e.g. {vel: [c1_dot, z]}");
          }
          if (n["grouping"] && v.grouping != "custom") bad(where + ": 'groups' needs grouping: custom (or no grouping)");
          for (const auto& g : n["groups"]) {
            std::vector<std::string> chans;
            const YAML::Node list = g.second;
            if (list.IsSequence()) {
              for (const auto& c : list) chans.push_back(Scalar(c));
            } else {
              chans.push_back(Scalar(list));
            }
            v.groups.emplace_back(Scalar(g.first), chans);
          }
        }
        CheckGroups(v, where);
        if (n["start"]) v.start = SpaceOf(n["start"]);
        if (n["critic_space"]) v.critic_space = CriticSpace(n["critic_space"], where + ".critic_space");
        CheckSearchMethod(v, given);
      } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        if (msg.rfind("experiment '", 0) == 0) throw;
        bad(where + ": " + msg);
      }
      v.seeds = n["seeds"] ? ParseSeeds(n["seeds"], bad, where + ".seeds") : seeds;
      std::map<std::string, std::string> steps;
      for (const std::string& task : tasks) {  // each task's K read and checked in turn (AddVariant keeps it)
        steps[task] = StepsText(n["steps"], task, "200000", bad, where + ".steps");
        ParseCount(steps[task], where + ".steps", bad);
      }
      AddVariant(std::move(v), steps);
    }
    for (size_t vi = 0; vi < exp.searches.size(); ++vi) AddSearchJobs(vi);
  }

  // Custom groups name known channels (then grouping is custom); otherwise
  // the grouping is semantic or random.
  void CheckGroups(SearchVariant& v, const std::string& where) const {
    if (!v.groups.empty()) v.grouping = "custom";
    for (const auto& [name, chans] : v.groups) {
      for (const std::string& c : chans) {
        if (FindChannel(c) == nullptr) {
          bad(where + ".groups." + name + ": unknown channel '" + c + "' (obspace channels lists them)");
        }
      }
      if (chans.empty()) bad(where + ".groups." + name + " lists no channel");
    }
    if (v.grouping != "semantic" && v.grouping != "random" && !(v.grouping == "custom" && !v.groups.empty())) {
      bad(where + ".grouping='" + v.grouping + "' must be semantic or random (or custom with 'groups')");
    }
  }

  // A checked variant with its K per task (text, as given): scaled, its
  // race's checks on distinct steps of each K (refused here, before any
  // folder exists).
  void AddVariant(SearchVariant v, const std::map<std::string, std::string>& steps) {
    const std::string where = "searches." + v.name;
    v.probe_steps = Scaled(v.probe_steps, scale);
    for (const std::string& task : tasks) {
      const std::string& k = steps.at(task);
      v.steps[task] = Scaled(ParseCount(k, where + ".steps", bad), scale);
      if (v.steps[task] < 1) bad(fmt::format("{}.steps={} must be >= 1", where, k));
      try {
        RaceCheckSteps(v.race, v.steps[task]);
      } catch (const std::invalid_argument& e) {
        bad(fmt::format("{} on {}: {}", where, task, e.what()));
      }
    }
    variant_index[v.name] = exp.searches.size();
    exp.searches.push_back(std::move(v));
  }

  // One search job per task and seed of variant `vi`.
  void AddSearchJobs(size_t vi) {
    const SearchVariant& v = exp.searches[vi];
    for (const std::string& task : tasks) {
      for (uint64_t seed : v.seeds) {
        SearchJob job;
        job.variant = vi;
        job.task = task;
        job.seed = seed;
        job.base = Resolve(task, v.start, seed, std::to_string(v.steps.at(task)));
        job.base.total_steps = v.steps.at(task);  // K is already scaled
        job.base.sac.learning_starts = std::min(job.base.sac.learning_starts, job.base.total_steps);
        // Candidates checkpoint as the experiment's trials do (a stopped
        // search resumes them), though their ids ignore it (search_stage.cc).
        if (v.critic_space) job.base.critic_space = v.critic_space;
        // A task file's folder is its task name (its path has slashes).
        job.dir = fmt::format("searches/{}/{}/seed-{}", v.name, IsTaskFilePath(task) ? TaskSpecOf(task).name : task, seed);
        exp.search_jobs.push_back(std::move(job));
      }
    }
  }

  size_t FindJob(size_t vi, const std::string& task, uint64_t seed) const {
    for (size_t j = 0; j < exp.search_jobs.size(); ++j) {
      const SearchJob& job = exp.search_jobs[j];
      if (job.variant == vi && job.task == task && job.seed == seed) return j;
    }
    bad(fmt::format("search '{}' has no run for seed {} (its seeds must include the experiment's)",
                    exp.searches[vi].name, seed));
    return 0;
  }

 private:
  void Trials() {
    for (const std::string& task : tasks) {
      const std::string steps_text = StepsText(root["steps"], task, "1000000", bad, "steps");
      for (const SpaceEntry& space : spaces) {
        const bool from_search = !space.search.empty();
        size_t vi = 0;
        if (from_search) {
          if (!variant_index.count(space.search)) {
            std::set<std::string> names;
            for (const auto& [k, i] : variant_index) names.insert(k);
            bad("space '" + space.label() + "' names no search; searches: " + (names.empty() ? "(none: add a 'searches:' map)" : Join(names)));
          }
          vi = variant_index[space.search];
        }
        for (const std::optional<SpaceSpec>& critic : critics) {
          for (uint64_t seed : seeds) {
            Trial t;
            t.config = Resolve(task, from_search ? exp.searches[vi].start : space.spec, seed, steps_text);
            if (critic) {
              t.config.critic_space = critic;
              Check(t.config);
            } else if (from_search && exp.searches[vi].critic_space) {
              // The selected space trains with the critic it was chosen under.
              t.config.critic_space = exp.searches[vi].critic_space;
            }
            if (from_search) {
              t.label = WithCritic(space.label(), t.config.critic_space);
              exp.pending.push_back(PendingTrial{FindJob(vi, task, seed), std::move(t)});
              continue;
            }
            t.config_yaml = ToYaml(t.config);
            t.id = TrialId(IdentityText(t.config));
            exp.trials.push_back(std::move(t));
          }
        }
      }
    }
  }

 public:
  void Probes() {
    if (root["probes"]) {
      if (!root["probes"].IsSequence()) bad("'probes' must be a list of {task, space, dropout, steps, ...}");
      for (const auto& n : root["probes"]) {
        if (!n.IsMap() || !n["task"] || !n["space"]) bad("each 'probes' entry needs task and space");
        for (const auto& f : n) {
          const std::string k = Scalar(f.first);
          if (!FindProbeSetting(k)) bad("unknown key 'probes." + k + "'; valid keys: " + ProbeSettingKeys());
        }
        ProbeSpec p;
        std::string task;
        try {
          task = CanonicalTaskReference(Scalar(n["task"]));
        } catch (const std::invalid_argument& e) {
          bad(std::string("probes: ") + e.what());
        }
        SpaceSpec space;
        try {
          space = n["space"].IsScalar() ? ParseSpaceOnTask(Scalar(n["space"]), task) : SpaceSpecFromYaml(n["space"]);
        } catch (const std::exception& e) {
          bad(std::string("probes: space: ") + e.what());
        }
        const uint64_t seed = n["seed"] ? ParseSeed("probes.seed", Scalar(n["seed"])) : 0;
        const std::string steps = n["steps"] ? Scalar(n["steps"]) : "200000";
        ParseCount(steps, "probes.steps", bad);
        p.base = Resolve(task, space, seed, steps);
        p.name = n["name"] ? Scalar(n["name"]) : task + " " + space.ToString();
        if (n["name"]) {
          try {
            CheckFolderName("probes: name", p.name);
          } catch (const std::invalid_argument& e) {
            bad(e.what());
          }
        }
        // Every setting the table parses (a list of rates as "0.3,0.1"), its
        // error naming the probe.
        for (const ProbeSetting& st : ProbeSettings()) {
          if (!st.set || !n[st.key]) continue;
          std::string text;
          if (n[st.key].IsSequence()) {
            text = n[st.key].size() == 0 ? "(an empty list)" : ListText(n[st.key]);
          } else {
            text = Scalar(n[st.key]);
          }
          try {
            SetProbeSetting(p, st.key, text);
          } catch (const std::invalid_argument& e) {
            bad(fmt::format("probes '{}': {}", p.name, e.what()));
          }
        }
        // Two probes of one space, one under a corruption: names of their own.
        if (!n["name"] && p.corruption) p.name += " under " + CorruptionText(*p.corruption);
        for (const ProbeSpec& other : exp.probes) {
          if (other.name == p.name) {
            bad(fmt::format("two probes are named '{}' (their figures would overwrite each other); give each a name", p.name));
          }
        }
        exp.probes.push_back(std::move(p));
      }
    }
  }

 public:
  void Figures() {
    if (root["figures"]) {
      if (!root["figures"].IsSequence()) bad("'figures' must be a list of {title, spaces}");
      std::set<std::string> known;
      for (const SpaceEntry& s : spaces)
        for (const std::optional<SpaceSpec>& c : critics) known.insert(WithCritic(s.label(), c));
      for (const auto& f : root["figures"]) {
        FigurePanel p;
        if (!f.IsMap() || !f["title"] || !f["spaces"] || !f["spaces"].IsSequence()) {
          bad("each 'figures' entry must be {title: ..., spaces: [...]}");
        }
        p.title = Scalar(f["title"]);
        for (const auto& sp : f["spaces"]) {
          std::string text = Scalar(sp);
          if (text.rfind(kSearchPrefix, 0) != 0 && !known.count(text)) {
            try {
              text = SpaceOf(sp).ToString();
            } catch (const std::exception& e) {
              bad(std::string("figures: ") + e.what());
            }
          }
          if (!known.count(text)) bad("figure '" + p.title + "' shows space '" + text + "', which is not in 'spaces'");
          p.spaces.push_back(text);
        }
        exp.figures.push_back(std::move(p));
      }
    }
  }

  // `report_at: [100000, 200000]`: the report's table of returns at these
  // steps (scaled like `steps`), in ascending order without repeats.
 public:
  void ReportAt() {
    const YAML::Node n = root["report_at"];
    if (!n) return;
    if (!n.IsSequence() || n.size() == 0) bad("'report_at' must be a non-empty list of step counts, e.g. [100000, 200000]");
    for (const auto& v : n) {
      if (!v.IsScalar()) bad("'report_at' must be a non-empty list of step counts, e.g. [100000, 200000]");
      const std::string text = Scalar(v);  // 1_000 reads as 1000, as in every step count
      const std::optional<int64_t> count = ReadInteger(text);
      if (!count || *count < 1 || *count > 1'000'000'000'000) {
        bad(fmt::format("report_at='{}' must be a whole step count >= 1 (e.g. 100000 or 1e5)", text));
      }
      const int64_t at = Scaled(*count, scale);
      if (std::find(exp.report_at.begin(), exp.report_at.end(), at) == exp.report_at.end()) exp.report_at.push_back(at);
    }
    std::sort(exp.report_at.begin(), exp.report_at.end());
  }

  // `reference: {<task>: {label, source, steps, mean, sd}}`: a published
  // curve per task (one of `tasks`), lists of equal length, steps ascending,
  // sd >= 0.
 public:
  void References() {
    const YAML::Node n = root["reference"];
    if (!n) return;
    const std::string form = "'reference' must map a task to {label, source, steps, mean, sd}";
    if (!n.IsMap() || n.size() == 0) bad(form);
    for (const auto& kv : n) {
      Experiment::Reference r;
      try {
        r.task = CanonicalTaskReference(Scalar(kv.first));
      } catch (const std::invalid_argument& e) {
        bad(fmt::format("reference '{}': {}", Scalar(kv.first), e.what()));
      }
      if (std::find(tasks.begin(), tasks.end(), r.task) == tasks.end())
        bad(fmt::format("reference '{}' is not one of the experiment's tasks", Scalar(kv.first)));
      for (const Experiment::Reference& o : exp.references)
        if (o.task == r.task) bad(fmt::format("reference '{}' is given twice", Scalar(kv.first)));
      const YAML::Node v = kv.second;
      if (!v.IsMap()) bad(form);
      const config::Schema<ReferenceDraft>& schema = ReferenceSchema();
      for (const auto& f : v) {
        const std::string k = Scalar(f.first);
        if (!schema.Find(k)) bad(fmt::format("unknown key 'reference.{}'; valid keys: {}", k, schema.Keys()));
      }
      if (!v["label"] || !v["label"].IsScalar() || Scalar(v["label"]).empty()) bad(form + " (a label is missing)");
      // Each key as its row reads it; a list ("list of ...") is handed over as "a,b,c".
      ReferenceDraft d;
      for (const config::Field<ReferenceDraft>& f : schema.fields()) {
        const YAML::Node x = v[f.key];
        const bool list = std::string(f.type).rfind("list", 0) == 0;
        if (!x) {
          if (list) bad(fmt::format("reference.{} must be a non-empty list of numbers", f.key));
          continue;
        }
        std::string text;
        if (list) {
          if (!x.IsSequence() || x.size() == 0) bad(fmt::format("reference.{} must be a non-empty list of numbers", f.key));
          for (const auto& item : x) {
            if (!item.IsScalar()) bad(fmt::format("reference.{} must be a list of numbers, not of lists or maps", f.key));
            // One number per item: an item's own comma or blank is no second number.
            if (!ReadNumber(Scalar(item))) bad(fmt::format("reference.{}: '{}' is not a finite number", f.key, Scalar(item)));
          }
          text = ListText(x);
        } else {
          text = Scalar(x);
        }
        try {
          schema.Set(d, f.key, text);
        } catch (const std::invalid_argument& e) {
          bad(e.what());
        }
      }
      r.label = d.label;
      r.source = d.source;
      const std::vector<double>& steps = d.steps;
      r.mean = d.mean;
      r.sd = d.sd;
      if (r.mean.size() != steps.size() || r.sd.size() != steps.size())
        bad(fmt::format("reference '{}': steps, mean and sd must have the same length ({}, {}, {})", Scalar(kv.first),
                        steps.size(), r.mean.size(), r.sd.size()));
      for (size_t i = 0; i < steps.size(); ++i) {
        if (!(steps[i] >= 0 && steps[i] <= 1e15) || steps[i] != std::floor(steps[i]) || (i > 0 && steps[i] <= steps[i - 1]))
          bad(fmt::format("reference '{}': steps must be whole numbers from 0 to 1e15 in ascending order ('{}' is not)",
                          Scalar(kv.first), steps[i]));
        if (r.sd[i] < 0) bad(fmt::format("reference '{}': sd '{}' is negative", Scalar(kv.first), r.sd[i]));
        r.steps.push_back(static_cast<int64_t>(steps[i]));
      }
      exp.references.push_back(std::move(r));
    }
  }

 public:
  void RobustnessStage() {
    const YAML::Node n = root["robustness"];
    if (!n) return;
    if (n.IsScalar()) {
      bool on = false;
      try {
        on = config::Bool("robustness", Scalar(n));
      } catch (const std::invalid_argument&) {
        bad("'robustness' must be true, false or a map of {" + RobustnessSettingKeys() + "}");
      }
      if (on) exp.robustness = RobustnessOptions{};
      return;
    }
    if (!n.IsMap()) bad("'robustness' must be true, false or a map of {" + RobustnessSettingKeys() + "}");
    RobustnessOptions r;
    for (const auto& f : n) {
      const std::string k = Scalar(f.first);
      if (!FindRobustnessSetting(k)) bad("unknown key 'robustness." + k + "'; valid keys: " + RobustnessSettingKeys());
    }
    // Every setting as the table parses and checks it (a list as "a,b").
    for (const RobustnessSetting& st : RobustnessSettings()) {
      const YAML::Node v = n[st.key];
      if (!v) continue;
      std::string text;
      if (v.IsSequence()) {
        text = ListText(v);
      } else if (v.IsScalar()) {
        text = Scalar(v);
      } else {
        bad(fmt::format("robustness.{} must be {}", st.key, st.valid));
      }
      try {
        SetRobustnessSetting(r, st.key, text);
      } catch (const std::invalid_argument& e) {
        bad(std::string("robustness.") + e.what());
      }
    }
    exp.robustness = r;
  }

  // `obspace search`'s experiment from its values (SearchExperiment): what
  // Grid and Searches make of its record, without reading it.
 public:
  Experiment FromRequest(const SearchRequest& r) {
    std::string ref;
    try {
      ref = CanonicalTaskReference(r.task);
    } catch (const std::invalid_argument& e) {
      bad(e.what());
    }
    exp.name = "search-" + TaskSpecOf(ref).name;
    exp.scale = scale;
    tasks = {ref};
    if (r.seeds.empty()) bad("'seeds' must not be an empty list");
    seeds = r.seeds;
    common = {{"sac.gemm", default_gemm}, {"sac_preset", r.sac_preset}, {"eval_freq", "0"}, {"test_episodes", "10"}};
    CheckShared(r.set);
    // Each key once, as the record (a YAML map) must have it.
    const auto once = [&](const std::string& what, const std::vector<std::string>& keys) {
      std::set<std::string> seen;
      for (const std::string& k : keys)
        if (!seen.insert(k).second) bad(fmt::format("{}.{} is given twice", what, k));
    };
    std::vector<std::string> set_keys, group_names;
    for (const auto& kv : r.set) set_keys.push_back(kv.first);
    for (const auto& g : r.groups) group_names.push_back(g.first);
    once("set", set_keys);
    once("searches.search.groups", group_names);
    common.insert(common.end(), r.set.begin(), r.set.end());
    SearchVariant v;
    v.name = "search";
    const std::string where = "searches.search";
    std::vector<std::string> given = {"steps"};
    for (const auto& [key, text] : r.settings) {
      given.push_back(key);
      try {
        SetSearchSetting(v, key, text);
      } catch (const std::invalid_argument& e) {
        bad(where + "." + e.what());
      }
    }
    if (r.start) given.push_back("start");
    if (!r.groups.empty()) given.push_back("groups");
    try {
      if (!r.groups.empty() && std::find(given.begin(), given.end(), "grouping") != given.end() && v.grouping != "custom") {
        bad(where + ": 'groups' needs grouping: custom (or no grouping)");
      }
      v.groups = r.groups;
      CheckGroups(v, where);
      if (r.start) v.start = *r.start;
      CheckSearchMethod(v, given);
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind("experiment '", 0) == 0) throw;
      bad(where + ": " + msg);
    }
    v.seeds = seeds;
    AddVariant(std::move(v), {{ref, r.steps}});
    AddSearchJobs(0);
    return Finish();
  }

 private:

  Experiment Finish() {
    std::set<std::string> ids;
    for (const Trial& t : exp.trials)
      if (!ids.insert(t.id).second) bad("two trials have the same configuration (space or seed listed twice?)");
    return std::move(exp);
  }

  const YAML::Node& root;
  const std::string& yaml_text;
  std::string name;
  double scale;
  std::function<void(const std::string&)> bad;
  Experiment exp;
  std::vector<std::string> tasks;
  std::vector<SpaceEntry> spaces;
  std::vector<std::optional<SpaceSpec>> critics = {std::nullopt};  // `critic_spaces` (default: same)
  std::vector<uint64_t> seeds;
  std::string default_gemm;                  // sac.gemm where the file sets none (the folder's: study/experiment.h)
  KeyValues common;                          // training keys every trial shares
  std::map<std::string, KeyValues> task_common;  // and one task's trials, over them (task_set)
  std::map<std::string, size_t> variant_index;  // search name -> index in exp.searches
};

// The experiment file's top-level keys, each with its reader, in the order
// they are read (the docs table's order).
std::vector<ExperimentKey> ExperimentKeyRows() {
  using P = ExperimentParser;
  const ExperimentKey::Reader kTrain = [](P& p, const std::string& key, const YAML::Node& n) { p.ReadTrainKey(key, n); };
  return {
      {"name", "text", "the file's stem", "the experiment's name: its default folder runs/<name>, the report's title (never a path)",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadName(n); }},
      {"tasks", "list of tasks", "required",
       "registered names, Gymnasium ids (Hopper-v4), shipped task files (ant) or task file paths",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadTasks(n); }},
      {"spaces", "list of spaces", "required (unless searches or probes)",
       "observation spaces as text (rs, \"ours@h2\", \"ours,noise(dim=3)\"), maps ({preset: rs, add: [z]}) or "
       "search:<name>, the space that search selected",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadSpaces(n); }},
      {"seeds", "count or list", "1 (seed 0)", "a count n (seeds 0..n-1, at most 1000) or a list of seeds",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadSeeds(n); }},
      {"steps", "steps or map", "1000000",
       "training steps per trial: one number (2e5 works) or {task: n, default: n}",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadSteps(n); }},
      {"sac_preset", "", "", "", kTrain, true},
      {"eval_freq", "", "", "", kTrain, true},
      {"eval_episodes", "", "", "", kTrain, true},
      {"test_episodes", "", "", "", kTrain, true},
      {"log_interval", "", "", "", kTrain, true},
      {"checkpoint_freq", "", "", "", kTrain, true},
      {"threads", "", "", "", kTrain, true},
      {"set", "map", "none",
       "any train config key for every trial ({sac.learning_rate: 1e-3}; docs/sac.md), except task, space, seed, "
       "history and total_steps, which the grid gives",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadSet(n); }},
      {"task_set", "map", "none",
       "train config keys for one task's trials, over 'set': {half_cheetah: {sac.gemm: onednn}} (a task as in "
       "'tasks'; the same exceptions as 'set')",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadTaskSet(n); }},
      {"critic_spaces", "list of spaces", "[same]",
       "crossed with spaces: the critics' own space (same = the actor's; an asymmetric critic)",
       [](P& p, const std::string&, const YAML::Node& n) { p.ReadCriticSpaces(n); }},
      {"searches", "map", "none",
       "search variants by name, each a map of search settings (docs/search.md); \"search:<name>\" in spaces "
       "trains the space each seed's search selected",
       [](P& p, const std::string&, const YAML::Node&) { p.Searches(); }},
      {"probes", "list", "none", "Dropout-Permutation studies (Figure 3), each a map of probe settings (docs/search.md)",
       [](P& p, const std::string&, const YAML::Node&) { p.Probes(); }},
      {"robustness", "map or true", "none",
       "after the grid, each finished policy under failing sensors (docs/observations.md); true: the defaults",
       [](P& p, const std::string&, const YAML::Node&) { p.RobustnessStage(); }},
      {"figures", "list", "none",
       "extra learning-curve figures of the report: [{title: \"(a) metric\", spaces: [search:all, search:half]}]",
       [](P& p, const std::string&, const YAML::Node&) { p.Figures(); }},
      {"report_at", "list of steps", "none",
       "the report's table of returns at these steps (scaled by --scale; no training setting, so no trial id changes)",
       [](P& p, const std::string&, const YAML::Node&) { p.ReportAt(); }},
      {"reference", "map", "none",
       "published curves drawn in a task's figure: {Hopper-v4: {label, source, steps, mean, sd}} (not scaled; no "
       "training setting)",
       [](P& p, const std::string&, const YAML::Node&) { p.References(); }},
  };
}


Experiment ParseExperiment(const std::string& yaml_text, const std::string& name, double scale,
                           const std::string& default_gemm) {
  const std::string what = "experiment '" + name + "'";
  if (!(scale > 0.0 && scale <= 1.0)) throw std::invalid_argument(fmt::format("{}: --scale={} must be in (0, 1]", what, scale));
  const YAML::Node root = LoadYamlText(yaml_text, what);
  return WithKeyPaths(root, what, [&] { return ExperimentParser(root, yaml_text, name, scale, default_gemm).Parse(); });
}

std::string SearchRecordYaml(const SearchRequest& r) {
  const std::string ref = CanonicalTaskReference(r.task);  // a task file: its path
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "name" << YAML::Value << "search-" + TaskSpecOf(ref).name;
  e << YAML::Key << "tasks" << YAML::Value << YAML::Flow << std::vector<std::string>{ref};
  e << YAML::Key << "seeds" << YAML::Value << YAML::Flow << r.seeds;
  e << YAML::Key << "sac_preset" << YAML::Value << r.sac_preset << YAML::Key << "eval_freq" << YAML::Value << 0;
  // Candidates checkpoint every 50k steps (the default), so an interrupted
  // search resumes them; their ids ignore it.
  e << YAML::Key << "test_episodes" << YAML::Value << 10;
  e << YAML::Key << "set" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, value] : r.set) e << YAML::Key << key << YAML::Value << value;
  e << YAML::EndMap;
  e << YAML::Key << "searches" << YAML::Value << YAML::BeginMap << YAML::Key << "search" << YAML::Value
    << YAML::BeginMap << YAML::Key << "steps" << YAML::Value << r.steps;
  // The settings as given (a race in its full form).
  for (const auto& [key, text] : r.settings)
    e << YAML::Key << key << YAML::Value << (key == "race" ? RaceText(ParseRace(text)) : text);
  if (r.start) e << YAML::Key << "start" << YAML::Value << r.start->ToString();
  if (!r.groups.empty()) {
    e << YAML::Key << "groups" << YAML::Value << YAML::BeginMap;
    for (const auto& [name, chans] : r.groups) e << YAML::Key << name << YAML::Value << YAML::Flow << chans;
    e << YAML::EndMap;
  }
  e << YAML::EndMap << YAML::EndMap << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

Experiment SearchExperiment(const SearchRequest& request, const std::string& default_gemm) {
  // The request is checked first (errors name the experiment), then its record written.
  static const YAML::Node kNone;
  static const std::string kNoText;
  Experiment exp = ExperimentParser(kNone, kNoText, "search", 1.0, default_gemm).FromRequest(request);
  exp.source_yaml = SearchRecordYaml(request);
  return exp;
}

Experiment LoadExperiment(const std::string& path, double scale, const std::string& default_gemm) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("cannot read experiment file '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseExperiment(ss.str(), std::filesystem::path(path).stem().string(), scale, default_gemm);
}

}  // namespace obspace
