// Running one trial, and the text form of its outcome that crosses process
// and MPI boundaries (the store has one writer; workers only send outcomes).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "obspace/rl/learner.h"
#include "obspace/study/experiment.h"

namespace obspace {

struct TrialOutcome {
  std::string id;
  bool ok = false;
  std::string message;  // error text when !ok
  std::vector<EpisodeRecord> episodes;
  std::vector<EvalResult> evals;
  Scores scores;
  double wall_seconds = 0.0;
  std::string provenance;  // ProvenanceRecord of the programs that trained it (empty: not recorded)
};

// Text serialization (exact: doubles printed with 17 significant digits).
std::string SerializeOutcome(const TrialOutcome& o);
TrialOutcome DeserializeOutcome(const std::string& text);

// Trains `config` in this process with run folder `run_dir`, the run
// lifecycle of rl/run.h (checkpoints there; resumes from
// run_dir/checkpoint.ckpt when present; scores.yaml and policy.ckpt at the
// end, as `obspace train` leaves them). Every ~second,
// writes run_dir/progress ("<step> <total>") for the live overview.
// Exceptions become a failed outcome.
TrialOutcome RunTrial(const std::string& id, const TrainConfig& config, const std::string& run_dir);

// Trains several trials in this process in lockstep (rl/lockstep.h): the
// same outcomes, checkpoints and files as RunTrial on each, one start-up for
// all. A member whose setup fails (bad config, unreadable checkpoint) gets a
// failed outcome and the others go on; an error while training fails the
// members not finished by then.
std::vector<TrialOutcome> RunTrialGroup(const std::vector<std::string>& ids, const std::vector<TrainConfig>& configs,
                                        const std::vector<std::string>& run_dirs);

// Progress of a running trial read from its run folder: steps done (0 if unknown).
int64_t ReadTrialProgress(const std::string& run_dir);

}  // namespace obspace
