// Experiment files: a grid of tasks x observation spaces x seeds with shared
// training settings, expanded into trials with stable content-derived ids.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "obspace/rl/config.h"

namespace obspace {

// One trial: a fully resolved training run.
struct Trial {
  std::string id;  // 16 hex digits of a hash of the resolved config: same content, same id
  TrainConfig config;
  std::string config_yaml;
};

// A parsed experiment file.
struct Experiment {
  std::string name;                 // `name:` (default: the file's stem)
  std::string source_yaml;          // the file as given
  double scale = 1.0;               // --scale applied to steps and frequencies
  std::vector<Trial> trials;        // task-major, then space, then seed
};

// Reads and expands an experiment file. Keys:
//   name: fig1
//   tasks: [hopper, inverted_double_pendulum]        (names or Gymnasium ids)
//   spaces: [rs, oai, "ours@h2", {preset: rs, add: [z]}]
//   seeds: 10 | [0, 3, 7]
//   steps: 1e6 | {inverted_double_pendulum: 30000, default: 1e6}
//   sac_preset, eval_freq, eval_episodes, test_episodes, log_interval, checkpoint_freq: as train
//   set: {sac.learning_rate: 1e-3, ...}          (any train config key)
// `scale` (0 < scale <= 1) multiplies steps, eval_freq, log_interval,
// checkpoint_freq and learning_starts (each at least 1) for a quick look.
// Throws std::invalid_argument naming the file, the key and the bad value.
Experiment LoadExperiment(const std::string& path, double scale = 1.0);
Experiment ParseExperiment(const std::string& yaml_text, const std::string& name, double scale = 1.0);

// Stable trial id of a resolved config.
std::string TrialId(const std::string& config_yaml);

}  // namespace obspace
