// One run's lifecycle, the same for `obspace train` (and so for Python's
// obspace.train, which calls it), the experiment runner's trials
// (study/trial_runner.cc) and lockstep groups: open the run folder
// (continue from its checkpoint, or start over when the checkpoint is torn,
// keeping it aside), train with the learner and the user's callbacks, and
// finish (the test rollouts, scores.yaml and policy.ckpt).
#pragma once

#include <memory>
#include <string>

#include "obspace/rl/learner.h"

namespace obspace {

// A learner for the run in `run_dir` (made if missing), resumed from its
// checkpoint.ckpt when there is one. A checkpoint that cannot be read (torn
// by a crash, truncated) is moved aside to checkpoint.ckpt.unreadable-<UTC
// time> and the run starts from step 0; an older LibTorch checkpoint.pt is
// kept and said. Each such line goes to stderr, starting with `label`.
// Throws std::invalid_argument for a checkpoint of another run (another
// task, space or network). `task` overrides the registry lookup of
// config.task, as in SacLearner.
std::unique_ptr<SacLearner> OpenRun(const std::string& label, const TrainConfig& config, const std::string& run_dir,
                                    std::shared_ptr<const TaskModel> task = nullptr);

// Ends a trained run: its scores (the config's test rollouts run here) and,
// in its folder, scores.yaml (steps, episodes, all, half, test) and
// policy.ckpt (the networks, the config and who trained it; no replay
// buffer), both written whole by rename. Nothing is written without a folder.
Scores FinishRun(SacLearner& learner);

}  // namespace obspace
