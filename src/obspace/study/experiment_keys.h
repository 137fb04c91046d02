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

#include "obspace/config/schema.h"

namespace obspace {

struct Experiment;

// An experiment key (config/schema.h): its type is the value's shape; no key
// is set from text alone (the reader parses each value with the tasks in
// hand; a train key's scalar goes to every trial's train config).
struct ExperimentKey : config::Field<Experiment> {
  // A train key: its scalar is every trial's train config key of the same
  // name (type, default, valid values and check are that key's, rl/config.cc).
  bool train = false;
  ExperimentKey(const char* key, const char* type, const char* default_text, const char* doc, bool train = false)
      : config::Field<Experiment>{key, type, default_text, "", doc, nullptr, nullptr, nullptr}, train(train) {}
};

// The table (a train key's type, default and meaning filled in from its
// train config key).
const config::Schema<Experiment, ExperimentKey>& ExperimentKeySchema();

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
