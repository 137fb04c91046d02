#include "obspace/study/experiment_keys.h"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/study/setting_values.h"

namespace obspace {
namespace {

const std::vector<ExperimentKey>& Table() {
  static const std::vector<ExperimentKey> kTable = {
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
  return kTable;
}

// The train config key of a train entry (its type, default and meaning).
ConfigKey TrainKeyOf(const ExperimentKey& k) {
  for (const ConfigKey& c : ConfigKeys())
    if (c.key == k.key) return c;
  throw std::logic_error(std::string("experiment key '") + k.key + "' is marked train but is no train config key");
}

struct Row {
  std::string key, type, default_text, doc;
};

Row RowOf(const ExperimentKey& k) {
  if (!k.train) return {k.key, k.type, k.default_text, k.doc};
  const ConfigKey c = TrainKeyOf(k);
  return {k.key, c.type, c.default_text, "every trial's train config key " + c.key + ": " + c.doc};
}

}  // namespace

std::span<const ExperimentKey> ExperimentKeys() { return Table(); }

const ExperimentKey* FindExperimentKey(const std::string& key) { return setting_values::Find(ExperimentKeys(), key); }

std::string ExperimentKeyList() { return setting_values::Keys(ExperimentKeys()); }

std::string ExperimentKeysMarkdown() {
  std::string out = "| key | type | default | meaning |\n|---|---|---|---|\n";
  for (const ExperimentKey& k : ExperimentKeys()) {
    const Row r = RowOf(k);
    out += fmt::format("| `{}` | {} | {} | {} |\n", r.key, r.type, r.default_text, r.doc);
  }
  return out;
}

std::string ExperimentKeysListing() {
  size_t w = 0;
  for (const ExperimentKey& k : ExperimentKeys()) w = std::max(w, std::string(k.key).size());
  std::string out;
  for (const ExperimentKey& k : ExperimentKeys()) {
    const Row r = RowOf(k);
    out += fmt::format("{:<{}}  {:<16} default {}\n{:<{}}  {}\n", r.key, w, r.type, r.default_text, "", w, r.doc);
  }
  return out;
}

}  // namespace obspace
