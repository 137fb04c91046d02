// The top-level keys of an experiment file (the grid and what comes with it),
// each declared once (ExperimentKeyRows in experiment.cc, beside the reader
// whose functions the rows name): its key, the shape of its value, its
// default, meaning and reader. The experiment reader takes its valid keys,
// the order it reads them in and the keys it hands to every trial's train
// config from this table, and the docs table (`obspace config --experiment
// --markdown`, docs/experiments.md) is printed from it. The nested maps have
// tables of their own: `searches.<name>` (search_settings.h), `probes`
// (probe_settings.h), `robustness` (robustness_settings.h), a reference
// curve's keys (experiment.cc), `set` (any train config key, rl/config.cc).
#pragma once

#include <span>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "obspace/config/schema.h"

namespace obspace {

struct Experiment;
class ExperimentParser;  // study/experiment.cc

// An experiment key (config/schema.h): its type is the value's shape. No key
// is set from text alone: each row carries its reader, which the parser
// calls, in the table's order, for each key the file gives (so a key may
// use those above it: `spaces` is read on the `tasks`). A train key's
// scalar goes to every trial's train config.
struct ExperimentKey : config::Field<Experiment> {
  using Reader = void (*)(ExperimentParser&, const std::string& key, const YAML::Node& value);
  Reader read;
  // A train key: its scalar is every trial's train config key of the same
  // name (type, default, valid values and check are that key's, rl/config.cc).
  bool train = false;
  ExperimentKey(const char* key, const char* type, const char* default_text, const char* doc, Reader read,
                bool train = false)
      : config::Field<Experiment>{key, type, default_text, "", doc, nullptr, nullptr, nullptr}, read(read), train(train) {}
};

// The rows, each with its reader (study/experiment.cc, beside the parser).
std::vector<ExperimentKey> ExperimentKeyRows();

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
