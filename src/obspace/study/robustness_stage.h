// An experiment's robustness stage (`robustness:` in the file): after the
// grid, each finished trial's trained policy is evaluated under failing
// sensors (rl/robustness.h) and the result written to
// <exp_dir>/robustness/<trial id>.yaml, one file per trial (committable:
// trials/ holds checkpoints and is not). Trials with a file are skipped, so
// a rerun continues (a file made with other options is evaluated again); the
// report reads the files (report/experiment_report.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "obspace/rl/robustness.h"
#include "obspace/study/experiment.h"

namespace obspace {

// One trial's robustness as stored.
struct TrialRobustness {
  std::string id, task, space;  // space: the trial's label in the store
  uint64_t seed = 0;
  int episodes = 0;
  std::string options;  // RobustnessOptionsText of what was evaluated: a rerun with others evaluates again
  Robustness result;
};

// The options as one line (corruptions, episodes, seed, per_channel, levels).
std::string RobustnessOptionsText(const RobustnessOptions& opt);

struct RobustnessStageSummary {
  int evaluated = 0;  // trials evaluated now
  int skipped = 0;    // trials with a file already
  int missing = 0;    // finished trials without a policy file (nothing to evaluate)
  int kept_old = 0;   // files of other (or unrecorded) options whose policy is gone: kept as they are
  int failed = 0;     // trials whose evaluation threw (named on stderr; the others go on)
};

// Runs the stage for every finished grid trial of `exp` in the folder's
// store; nothing when exp.robustness is unset.
RobustnessStageSummary RunRobustnessStage(const Experiment& exp, const std::string& exp_dir);

// The stored results of a folder, sorted by task, space, seed (none: empty).
// Throws std::invalid_argument naming a file that cannot be read.
std::vector<TrialRobustness> ReadRobustness(const std::string& exp_dir);

// One result as YAML and back (the files' format).
std::string RobustnessYaml(const TrialRobustness& r);
TrialRobustness RobustnessFromYaml(const std::string& text, const std::string& where);

}  // namespace obspace
