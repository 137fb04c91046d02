// Executors: run an experiment's unfinished trials and record their outcomes
// in the experiment folder's store (the only writer is this process / rank 0).
#pragma once

#include <sys/types.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "obspace/study/experiment.h"

namespace obspace {

struct RunOptions {
  std::string exp_dir;      // experiment folder: store.sqlite, trials/<id>/
  int jobs = 0;             // local pool size; 0 = one per core
  std::string self_exe;     // the obspace binary the pool re-executes for each trial
  bool quiet = false;       // no live overview
  int lockstep = 1;         // up to this many compatible trials per pool slot, trained in lockstep (1 = off)
};

// Summary of one `obspace run`.
struct RunSummary {
  int total = 0, already_done = 0, completed = 0, failed = 0;
  int same_run = 0;  // of `completed`: records taken from the same run under another id (same_runs.h)
  bool is_root = true;  // false on MPI worker ranks (they report nothing)
};

// Path of the store of an experiment folder.
std::string StorePath(const std::string& exp_dir);
// Run folder of one trial.
std::string TrialDir(const std::string& exp_dir, const std::string& id);

class ResultStore;

// Starts the child process that trains trial `t` in TrialDir(opt.exp_dir,
// t.id) (writes its trial.yaml; the child writes outcome.txt). Returns its pid.
pid_t SpawnTrial(const RunOptions& opt, const Trial& t);

// The same for a lockstep group: one child trains all of `group` (each in
// its own TrialDir, each writing its own outcome.txt; the log is the first
// member's trial.log).
pid_t SpawnTrialGroup(const RunOptions& opt, const std::vector<const Trial*>& group);

// Splits the queue into lockstep groups of up to opt.lockstep compatible
// trials (rl/lockstep.h: same task, steps and backend), in queue order, with
// the group size balanced over the pool's `jobs` slots (so no slot idles
// while another works through an extra group).
std::vector<std::vector<const Trial*>> LockstepGroups(const std::vector<const Trial*>& queue, int lockstep, int jobs);

// One warning line when finished trials of `experiment` in the store were
// trained with other BLAS kernels than this process's (their provenance):
// new trials will not repeat their numbers bit for bit.
void WarnIfOtherBlas(const ResultStore& store, const std::string& experiment);

// Trials of a run waiting for another trial of it that trains the same run
// (RunKey): the id it waits for -> those that take its record.
using SameRunFollowers = std::map<std::string, std::vector<const Trial*>>;

// Registers the experiment and its trials in `store`, puts trials left
// 'running' by a killed run back in the queue, counts the finished ones in
// `sum`, and returns the trials still to run (in experiment order). A trial
// whose run the store already holds under another id takes that record
// (same_runs.h; counted completed; its run files linked from exp_dir's
// trial folders). With `followers`, of the trials left that train the same
// run only the first is returned; the others wait for it in `followers`.
std::vector<const Trial*> PrepareRun(const Experiment& exp, ResultStore& store, RunSummary& sum,
                                     const std::string& exp_dir, SameRunFollowers* followers = nullptr);

// After trial `id` completed or failed: its followers take its record when
// they can (counted completed in `sum`, a line each through `print`). When
// they cannot (it failed), returns the first of them to train, the others
// now waiting for that one.
std::vector<const Trial*> SettleFollowers(ResultStore& store, const std::string& exp_dir, const std::string& id,
                                          SameRunFollowers& followers,
                                          RunSummary& sum, const std::function<void(const std::string&)>& print);

// Marks failed the followers still waiting when a run ends (their trial's
// outcome was lost); returns how many (added to sum.failed).
int FailFollowers(ResultStore& store, SameRunFollowers& followers, RunSummary& sum);

// Registers the experiment and its trials in the store, then runs every trial
// that is not done, one child process per trial (each trains with one thread;
// a crash or kill of one does not affect the others; children die with the
// parent; with opt.lockstep > 1, one child per lockstep group). Finished
// trials are never rerun; unfinished ones resume from their
// checkpoint. Prints a live overview unless quiet.
RunSummary RunLocal(const Experiment& exp, const RunOptions& opt);

// The child side of RunLocal: trains the trials `ids` of `exp_dir` (their
// configs are in trials/<id>/trial.yaml; more than one: in lockstep) and
// writes each trials/<id>/outcome.txt. Returns the process exit code (0 when
// every trial succeeded).
int RunTrialChild(const std::string& exp_dir, const std::vector<std::string>& ids);

// True when this process was started by mpirun/srun with more than one rank.
bool LaunchedUnderMpi();

// This process's rank as the launcher set it in the environment (Open MPI,
// MPICH/PMI, PMIx, Slurm), before MPI_Init; 0 when none is set.
int MpiRankFromEnvironment();

// MPI execution: rank 0 schedules trials dynamically to ranks 1..N-1 and is
// the only store writer; workers train in-process and send outcomes back.
// Call from every rank; returns the summary on rank 0 (empty elsewhere).
RunSummary RunMpi(const Experiment& exp, const RunOptions& opt);

class StageExecutor;

// The search and probe stages under MPI: `stages` runs on rank 0 with an
// executor that sends each candidate training and probe to an idle worker
// rank (workers train in-process, rank 0 stays the only store writer); the
// other ranks serve until the stages end. With one rank, `stages` gets
// nullptr (the local pool). Call from every rank before RunMpi. Returns true
// on rank 0.
bool RunStagesMpi(const RunOptions& opt, const std::function<void(StageExecutor*)>& stages);

}  // namespace obspace
