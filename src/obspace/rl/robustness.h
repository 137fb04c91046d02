// Robustness of a trained policy to failing sensors: its deterministic
// return when a corruption (rl/../obs/channel.h Corruption: noise, delay,
// dropout, ...) is laid over one channel or over all of them, and the return
// against the level of noise, dropout and delay on every channel. The body of
// `obspace play --robustness` and of an experiment's `robustness:` stage.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/evaluation.h"
#include "obspace/tasks/registry.h"

namespace obspace {

// A trained actor read from a run or trial folder (policy.ckpt, else
// checkpoint.ckpt), on the fused backend (archives of either backend load).
struct LoadedPolicy {
  TrainConfig config;
  std::shared_ptr<const TaskModel> task;
  std::shared_ptr<const ObservationSpace> space;  // the space it was trained on
  std::unique_ptr<SacBackend> backend;
  Policy policy;  // deterministic, actions scaled to the actuators' ranges
};
// Throws std::invalid_argument naming the folder when it holds no readable policy.
std::unique_ptr<LoadedPolicy> LoadPolicy(const std::string& run_dir);

// A corruption written as channel options, e.g. "dropout=0.5" or
// "noise=0.1;delay=1"; throws std::invalid_argument with one line naming it.
Corruption ParseCorruption(const std::string& options);

struct RobustnessOptions {
  // The corruptions of the table (each on each channel, and on all at once).
  std::vector<std::string> corruptions = {"dropout=0.5", "delay=2", "noise=0.1", "noise=0.5"};
  int episodes = 5;           // deterministic episodes per cell, seeds seed .. seed + episodes - 1
  uint64_t seed = 12345;      // the same episodes' seeds in every cell
  bool per_channel = true;    // also each channel alone (else only all channels)
  bool levels = true;         // the level sweeps below
};

// The levels of the sweeps (each on every channel at once, at least the
// channel's own level of that kind).
struct LevelSweep {
  std::string kind;  // noise | dropout | delay
  std::vector<double> levels;
};
const std::vector<LevelSweep>& RobustnessSweeps();

// Name of the row that corrupts every channel at once.
inline constexpr const char* kAllChannels = "(all channels)";

struct RobustnessCell {
  std::string channel;     // a channel's name, or kAllChannels
  std::string corruption;  // as given
  double mean = 0.0, std = 0.0;
};
struct LevelPoint {
  std::string kind;
  double level = 0.0;
  double mean = 0.0, std = 0.0;
};
struct Robustness {
  double clean_mean = 0.0, clean_std = 0.0;  // the policy on its own space
  std::vector<RobustnessCell> cells;          // channel-major (kAllChannels last), then corruption
  std::vector<LevelPoint> levels;             // sweep-major, then level
};

// Evaluates `lp` under every corruption of `opt` laid over its space's own
// (Corruption::Overlay). Throws std::invalid_argument for a bad corruption.
Robustness EvaluateRobustness(const LoadedPolicy& lp, const RobustnessOptions& opt);

}  // namespace obspace
