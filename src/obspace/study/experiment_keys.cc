#include "obspace/study/experiment_keys.h"

#include <fmt/core.h>

#include <deque>
#include <stdexcept>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/study/experiment.h"

namespace obspace {
namespace {

// A train key's row: its type, default and meaning from the train config
// key of that name (the strings live as long as the table).
ExperimentKey WithTrainKey(ExperimentKey k) {
  if (!k.train) return k;
  static std::deque<std::string> texts;
  for (const ConfigKey& c : ConfigKeys()) {
    if (c.key != k.key) continue;
    k.type = texts.emplace_back(c.type).c_str();
    k.default_text = texts.emplace_back(c.default_text).c_str();
    k.doc = texts.emplace_back("every trial's train config key " + c.key + ": " + c.doc).c_str();
    return k;
  }
  throw std::logic_error(std::string("experiment key '") + k.key + "' is marked train but is no train config key");
}

const config::Schema<Experiment, ExperimentKey>& Table() {
  static const config::Schema<Experiment, ExperimentKey> kTable = [] {
    std::vector<ExperimentKey> rows = {
      {"name", "text", "the file's stem", "the experiment's name: its default folder runs/<name>, the report's title (never a path)"},
      {"tasks", "list of tasks", "required",
       "registered names, Gymnasium ids (Hopper-v4), shipped task files (ant) or task file paths"},
      {"spaces", "list of spaces", "required (unless searches or probes)",
       "observation spaces as text (rs, \"ours@h2\", \"ours,noise(dim=3)\"), maps ({preset: rs, add: [z]}) or "
       "search:<name>, the space that search selected"},
      {"seeds", "count or list", "1 (seed 0)", "a count n (seeds 0..n-1, at most 1000) or a list of seeds"},
      {"steps", "steps or map", "1000000",
       "training steps per trial: one number (2e5 works) or {task: n, default: n}"},
      {"sac_preset", "", "", "", true},
      {"eval_freq", "", "", "", true},
      {"eval_episodes", "", "", "", true},
      {"test_episodes", "", "", "", true},
      {"log_interval", "", "", "", true},
      {"checkpoint_freq", "", "", "", true},
      {"threads", "", "", "", true},
      {"set", "map", "none",
       "any train config key for every trial ({sac.learning_rate: 1e-3}; docs/sac.md), except task, space, seed, "
       "history and total_steps, which the grid gives"},
      {"critic_spaces", "list of spaces", "[same]",
       "crossed with spaces: the critics' own space (same = the actor's; an asymmetric critic)"},
      {"searches", "map", "none",
       "search variants by name, each a map of search settings (docs/search.md); \"search:<name>\" in spaces "
       "trains the space each seed's search selected"},
      {"probes", "list", "none", "Dropout-Permutation studies (Figure 3), each a map of probe settings (docs/search.md)"},
      {"robustness", "map or true", "none",
       "after the grid, each finished policy under failing sensors (docs/observations.md); true: the defaults"},
      {"figures", "list", "none",
       "extra learning-curve figures of the report: [{title: \"(a) metric\", spaces: [search:all, search:half]}]"},
      {"report_at", "list of steps", "none",
       "the report's table of returns at these steps (scaled by --scale; no training setting, so no trial id changes)"},
      {"reference", "map", "none",
       "published curves drawn in a task's figure: {Hopper-v4: {label, source, steps, mean, sd}} (not scaled; no "
       "training setting)"},
    };
    for (ExperimentKey& k : rows) k = WithTrainKey(k);
    return config::Schema<Experiment, ExperimentKey>("experiment key", std::move(rows));
  }();
  return kTable;
}

}  // namespace

const config::Schema<Experiment, ExperimentKey>& ExperimentKeySchema() { return Table(); }

std::span<const ExperimentKey> ExperimentKeys() { return Table().fields(); }

const ExperimentKey* FindExperimentKey(const std::string& key) { return Table().Find(key); }

std::string ExperimentKeyList() { return Table().Keys(); }

std::string ExperimentKeysMarkdown() { return Table().Markdown({}, /*with_flag=*/false, /*with_valid=*/false); }

std::string ExperimentKeysListing() { return Table().Listing(); }

}  // namespace obspace
