// The top-level keys of an experiment file (the grid and what comes with it),
// each declared once (experiment_keys.cc): its key, the shape of its value,
// its default and meaning. The experiment reader takes its valid keys and the
// keys it hands to every trial's train config from this table, and the docs
// table (`obspace config --experiment --markdown`, docs/experiments.md) is
// printed from it. The nested maps have tables of their own: `searches.<name>`
// (search_settings.h), `probes` (probe_settings.h), `robustness`
// (robustness_settings.h), `set` (any train config key, rl/config.cc).
#pragma once

#include <span>
#include <string>

namespace obspace {

struct ExperimentKey {
  const char* key;
  const char* type;          // the value's shape; for a train key, "" (its train config key's type)
  const char* default_text;  // for a train key, "" (its train config key's default)
  const char* doc;
  // A train key: its scalar is every trial's train config key of the same
  // name (type, valid values and check are that key's, rl/config.cc).
  bool train = false;
};

// Every key, in the docs table's order.
std::span<const ExperimentKey> ExperimentKeys();

// The entry of `key`, or nullptr.
const ExperimentKey* FindExperimentKey(const std::string& key);

// "checkpoint_freq, critic_spaces, ..." in alphabetical order (unknown-key
// errors list them).
std::string ExperimentKeyList();

// The docs table: | key | type | default | meaning |.
std::string ExperimentKeysMarkdown();

// The listing of `obspace config --experiment`.
std::string ExperimentKeysListing();

}  // namespace obspace
