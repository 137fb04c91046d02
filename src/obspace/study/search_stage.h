// The search stage of an experiment: every search job (Algorithm 1 for one
// variant, task and seed) runs with its candidate trainings as trials of the
// experiment's store ("<name>.search"), executed by a local pool of child
// processes shared by all jobs. Algorithm 2's dropout policy and test run as
// child processes too, so the pool size bounds the cores used.
//
// Within a job, the candidates of a round are independent until one is
// accepted, so they are trained speculatively in parallel (Trainer::Prefetch);
// the decisions are the same as a sequential search's. Finished candidates
// are never retrained: a killed stage resumes from the store and each job's
// journal.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "obspace/search/probe.h"
#include "obspace/search/search.h"
#include "obspace/study/executor.h"
#include "obspace/study/experiment.h"
#include "obspace/study/trial_runner.h"

namespace obspace {

// Where the stage's heavy work runs: one candidate training or one probe at
// a time per slot. The default runs child processes on this machine; under
// MPI, rank 0 sends them to the worker ranks (RunStagesMpi in executor.h).
// Implementations are called from several threads at once.
class StageExecutor {
 public:
  virtual ~StageExecutor() = default;
  // How many run at once.
  virtual int slots() const = 0;
  // Trains trial t (its folder is TrialDir(exp_dir, t.id)); a failure is an
  // outcome with ok = false and the reason.
  virtual TrialOutcome RunCandidate(const Trial& t) = 0;
  // Runs the probe request written in `dir` (probe.yaml -> probe_result.yaml);
  // returns "" or why it failed.
  virtual std::string RunProbe(const std::string& dir) = 0;
};

// Child processes of this machine, opt.jobs at a time (0 = one per core).
std::unique_ptr<StageExecutor> MakeLocalStageExecutor(const RunOptions& opt);

// Experiment name of the candidate trials in the store.
std::string SearchCandidatesName(const Experiment& exp);

// What one search job found (read back from its folder's result.yaml).
struct SearchJobResult {
  bool ok = false;
  std::string message;                  // why it failed
  SpaceSpec selected_space;             // read from result.yaml (valid when ok)
  double score = 0.0;
  std::vector<std::string> selected_groups;
  std::string race = "none";            // the fast mode's rule it ran with (RaceText)
  int64_t candidate_steps = 0;          // fast mode: env steps its candidates trained (0 = not recorded)
};

struct SearchStageSummary {
  int jobs = 0, already_done = 0, completed = 0, failed = 0;
  int candidates_trained = 0, candidates_reused = 0, probes = 0;
  std::vector<SearchJobResult> results;  // one per Experiment::search_jobs entry
};

// Runs every unfinished search job of `exp` in the folder opt.exp_dir
// (results in <exp_dir>/<job.dir>: search.journal, search.csv, result.yaml),
// `opt.jobs` child processes at a time. Prints one line per search step.
// `exec` = nullptr: the local pool.
SearchStageSummary RunSearchStage(const Experiment& exp, const RunOptions& opt, StageExecutor* exec = nullptr);

// Refuses (std::invalid_argument, one line naming the folder and the first
// setting that differs) a job folder that holds a search of other settings
// than `job` (its search_job.txt; for older folders, result.yaml's K,
// metric, grouping and task), so that a changed K or metric never reuses or
// replays another search's results. Nothing to check: returns.
void CheckSearchJobFolder(const Experiment& exp, const SearchJob& job, const std::string& exp_dir);

// The job's result from its folder, if it finished.
SearchJobResult ReadSearchJobResult(const std::string& job_dir);

// The job's decisions so far, in order (its search.journal).
std::vector<SearchStep> ReadSearchSteps(const std::string& job_dir);

// The candidate groups with a channel in the job's final space (accepted and
// not pruned away): what Table 3 counts.
std::vector<std::string> GroupsInFinalSpace(const Experiment& exp, const SearchJob& job, const SearchJobResult& r);

// Table 3 of the paper: for each (variant, task), how many seeds' final
// spaces contain each group, from the finished jobs' result.yaml files.
struct SelectionCount {
  std::string variant, task;
  int runs = 0;                                     // finished searches
  std::vector<std::pair<std::string, int>> groups;  // candidate group -> times selected
};
std::vector<SelectionCount> CountSelections(const Experiment& exp, const std::string& exp_dir);

// The candidate groups a variant searches over on `task` (seed for random grouping).
std::vector<ChannelGroupSpec> VariantGroups(const SearchVariant& v, const std::string& task, uint64_t seed);

// Runs every (probe, dropout rate) of exp.probes (per-dimension importances),
// `opt.jobs` at a time; finished ones are kept. Returns how many failed.
int RunProbeStage(const Experiment& exp, const RunOptions& opt, StageExecutor* exec = nullptr);

// Where the result of one (probe, dropout rate) lives (it may not exist yet),
// and the reader of such a file.
std::string ProbeResultPath(const std::string& exp_dir, const ProbeSpec& p, double dropout);
ProbeResult ReadProbeResult(const std::string& path);

// The child side of a probe: reads <dir>/probe.yaml (written by the stage),
// trains the dropout policy (checkpointing in <dir>/run every
// checkpoint_freq steps and resuming from there), runs the
// Dropout-Permutation test and writes <dir>/probe_result.yaml. Returns the
// process exit code.
int RunProbeChild(const std::string& dir);

}  // namespace obspace
