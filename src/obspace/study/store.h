// The results store: one SQLite file per study holding experiments, trials,
// their learning curves and scores. One process writes (rank 0 / the pool
// parent); readers (report, status) may open the same file concurrently
// thanks to WAL mode.
//
// Doubles are stored as SQLite REAL (8-byte IEEE) and read back bit-exact,
// with two SQLite-imposed exceptions: NaN is stored as NULL and read back as
// NaN, and -0.0 reads back as +0.0.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "obspace/rl/evaluation.h"

struct sqlite3;

namespace obspace {

// Closes an SQLite connection (sqlite3_close_v2).
struct SqliteCloser {
  void operator()(sqlite3* db) const;
};

// Where a trial is in its life: queued -> running -> done | failed.
enum class TrialStatus { kQueued, kRunning, kDone, kFailed };

// Returns the lower-case name stored in the database ("queued", "running",
// "done", "failed").
const char* TrialStatusName(TrialStatus status);

// What a trial is: one training run of one observation space on one task.
struct TrialSpec {
  std::string id;           // stable content hash, computed by the caller
  std::string experiment;   // name of the experiment it belongs to
  std::string task;         // task registry name
  std::string space;        // observation space name (preset or search candidate)
  uint64_t seed = 0;        // training seed
  int64_t steps = 0;        // total env steps to train
  std::string config_yaml;  // resolved TrainConfig as YAML
  std::string run_key;      // hash of its RunKey as registered (a task file's content included); "" = not given
};

// A trial as stored, with its progress.
struct TrialRow {
  TrialSpec spec;
  TrialStatus status = TrialStatus::kQueued;
  std::string message;        // failure reason when failed, else empty
  int attempts = 0;           // how many times it was started
  double wall_seconds = 0.0;  // training wall time of the completed run
  std::string provenance;     // the program that trained it ("" = not recorded: trained before 2026-12-17)
};

// One point of a learning curve: the evaluation at `step`.
struct EvalPoint {
  int64_t step = 0;
  double mean = 0.0, std = 0.0;
};

// The SQLite results store. Not thread-safe: use one instance per thread.
class ResultStore {
 public:
  // What Open may do when there is no store yet.
  enum class Mode {
    kCreate,    // create a new store (written whole, then renamed into place)
    kExisting,  // the store must exist (report, export): nothing is created
  };

  // Opens (or with kCreate creates) the store at `path` (SQLite, WAL mode,
  // foreign keys on, busy timeout). Throws std::invalid_argument with the
  // path and a reason when the file is missing (kExisting), cannot be opened,
  // is empty (0 bytes: a copy or disk gone wrong, never made by obspace, which
  // creates stores by rename), is not SQLite, is corrupt, or is an SQLite
  // database that is not an obspace store (a foreign database is rejected and
  // left untouched).
  static std::unique_ptr<ResultStore> Open(const std::string& path, Mode mode = Mode::kCreate);
  ~ResultStore();

  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  // Returns the path the store was opened with.
  const std::string& path() const { return path_; }

  // Inserts the experiment or replaces its YAML (its creation time is kept).
  void PutExperiment(const std::string& name, const std::string& yaml);

  // Inserts, as queued, the trials that are not yet in the store and never
  // changes an existing trial's status; records a given run_key for new and
  // existing trials that have none yet. Returns how many were new. Throws
  // std::invalid_argument when a trial names an experiment not in the store,
  // or when an id already exists with a different experiment, task, space,
  // seed or steps (a hash collision or a caller bug). All or nothing.
  int AddTrials(const std::vector<TrialSpec>& trials);

  // Sets the trial running, clears its message and adds one to its attempts.
  // Throws std::invalid_argument for an unknown id.
  void MarkRunning(const std::string& id);

  // Sets the trial failed with `message`. Throws std::invalid_argument for an
  // unknown id.
  void MarkFailed(const std::string& id, const std::string& message);

  // In one transaction: replaces the trial's episodes and evaluations, stores
  // its scores and wall time and sets it done. A crash midway leaves the trial
  // as it was. Throws std::invalid_argument for an unknown id. `provenance`
  // (the program that trained it: ProvenanceLine) goes to trial_provenance,
  // a table stores of schema 1 gain on their first completion with one.
  void CompleteTrial(const std::string& id, const std::vector<EpisodeRecord>& episodes,
                     const std::vector<EvalResult>& evals, const Scores& scores,
                     double wall_seconds, const std::string& provenance = "");

  // In one transaction: gives trial `to` the record of the done trial `from`
  // (its episodes, evaluations, scores and wall time) and sets it done with
  // `provenance`. Throws std::invalid_argument when either id is unknown or
  // `from` is not done.
  void CopyTrialRecord(const std::string& from, const std::string& to, const std::string& provenance);

  // The done trials of every experiment of the store with this task, seed
  // and steps (what may hold the same run as a new trial: study/same_runs.h).
  std::vector<TrialRow> DoneTrials(const std::string& task, uint64_t seed, int64_t steps) const;

  // The run key hash the trial was registered with (AddTrials: TrialSpec::
  // run_key, kept in the table trial_run_keys); "" when none was given.
  std::string StoredRunKey(const std::string& id) const;

  // On startup after a crash: every running trial goes back to queued (its
  // attempts are kept). Returns how many.
  int RequeueRunning();

  // Removes the experiment's trials that are queued and were never started
  // (0 attempts) and whose ids are not in `keep`: what an earlier version of
  // an edited experiment file queued and the file no longer lists. They hold
  // no record, so nothing computed is lost; a trial that ever started (done,
  // failed, or requeued after a kill) is never removed. Returns how many.
  int DropUnstartedNotIn(const std::string& experiment, const std::set<std::string>& keep);

  // Returns the experiment's trials ordered by task, space, seed (then steps
  // and id); empty for an unknown experiment.
  std::vector<TrialRow> Trials(const std::string& experiment) const;

  // Returns the trial, or nullopt for an unknown id.
  std::optional<TrialRow> Trial(const std::string& id) const;

  // Returns the trial's learning curve ordered by step.
  std::vector<EvalPoint> Evaluations(const std::string& id) const;

  // Returns the trial's training episodes in the order they were stored.
  std::vector<EpisodeRecord> Episodes(const std::string& id) const;

  // Returns the trial's scores, or nullopt when it has not completed.
  std::optional<Scores> TrialScores(const std::string& id) const;

  // Writes trials.csv, evaluations.csv (trial_id, task, space, seed, step,
  // mean, std, returns) and episodes.csv (trial_id, task, space, seed, step,
  // return, length, terminated) for the experiment into `dir` (created if
  // missing): flat, pandas-friendly, one header row, doubles in shortest
  // round-trip form, evaluation returns space-separated. Reads one consistent
  // snapshot. Throws std::invalid_argument for an unknown experiment (listing
  // the known ones) and std::runtime_error when a file cannot be written.
  void ExportCsv(const std::string& experiment, const std::string& dir) const;

 private:
  ResultStore(std::string path, std::unique_ptr<sqlite3, SqliteCloser> db);

  std::string path_;
  std::unique_ptr<sqlite3, SqliteCloser> db_;
};

}  // namespace obspace
