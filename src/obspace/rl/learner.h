// The SAC learn loop (Stable-Baselines3's learn(total_timesteps) semantics),
// evaluation, the paper's scores, metrics files and checkpoints.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/config.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/sim/env.h"

namespace obspace {

class TensorArchive;

// One finished training episode.
struct EpisodeRecord {
  int64_t step = 0;  // env steps when it ended
  double ret = 0.0;
  int64_t length = 0;
  bool terminated = false;
};

// One evaluation: deterministic episodes on fixed seeds.
struct EvalResult {
  int64_t step = 0;
  std::vector<double> returns;
  std::vector<int64_t> lengths;
  double mean = 0.0, std = 0.0;
  double mean_length = 0.0;
};

// A progress.csv row (SB3 logger keys).
struct LogRow {
  int64_t step = 0;
  double time_s = 0.0, fps = 0.0;
  int64_t episodes = 0;
  double ep_rew_mean = 0.0, ep_len_mean = 0.0;  // last 100 episodes (SB3)
  int64_t n_updates = 0;
  UpdateStats train;                             // the latest update
};

// The paper's three scores of a run.
struct Scores {
  double all = 0.0;   // mean return of all training episodes
  double half = 0.0;  // mean return of the training episodes ending in the second half
  double test = 0.0;  // mean return of test_episodes deterministic rollouts at the end
  int64_t episodes = 0;
};

// Hooks into training. OnStep returning false stops training (like SB3's
// callbacks); the others observe.
class TrainCallback {
 public:
  virtual ~TrainCallback() = default;
  virtual bool OnStep(int64_t /*step*/) { return true; }
  virtual void OnEpisode(const EpisodeRecord&) {}
  virtual void OnEvaluation(const EvalResult&) {}
  virtual void OnLog(const LogRow&) {}
};

// A policy: observation -> action in the env's action box.
using Policy = std::function<void(std::span<const float> obs, std::span<float> action)>;
// Optional change to each observation before the policy sees it (Algorithm 2
// substitutes channels); gets the episode's own RNG.
using ObsOverride = std::function<void(std::span<float> obs, Rng& rng)>;

// Rolls out `episodes` episodes of `policy` on `env`, episode i reset with
// seed + i (common random numbers across calls with the same seed).
EvalResult EvaluatePolicy(const Policy& policy, Env& env, int episodes, uint64_t seed,
                          const ObsOverride& override_obs = nullptr);

// A checkpoint file that cannot be read as one: torn by a crash or a full
// disk, truncated, or not an obspace checkpoint at all.
class UnreadableCheckpoint : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The resolved config stored in a checkpoint; throws UnreadableCheckpoint.
TrainConfig ReadCheckpointConfig(const std::string& path);

// Moves an unreadable checkpoint aside to <path>.unreadable-<UTC time>
// (kept for inspection) and returns the new path.
std::string SetAsideCheckpoint(const std::string& path);

class SacLearner {
 public:
  // `run_dir` empty: nothing is written (tests, search candidates in memory).
  // `task` overrides the registry lookup of cfg.task (custom or test tasks).
  SacLearner(const TrainConfig& cfg, std::string run_dir = "",
             std::shared_ptr<const TaskModel> task = nullptr);
  ~SacLearner();

  // Trains until total_steps (or a callback stops it). Resumes where a loaded
  // checkpoint left off. Returns the env steps done so far.
  int64_t Learn(TrainCallback* cb = nullptr);
  // Learn in pieces, for drivers that interleave several learners (rl/lockstep.h):
  // BeginLearn(); while (Step(cb)) {} EndLearn(); is exactly Learn(cb). Step
  // takes one env step (and its updates, log row, evaluation, checkpoint) and
  // returns false once training is over (total_steps or a callback's stop);
  // EndLearn writes the final checkpoint and files.
  void BeginLearn();
  bool Step(TrainCallback* cb = nullptr);
  void EndLearn();
  // The live console progress line on a terminal (on by default; lockstep
  // groups turn it off). Log lines to a file or pipe are written either way.
  void set_progress(bool on) { progress_ = on; }

  // Deterministic policy of the current actor.
  Policy DeterministicPolicy();
  // Runs the final test rollouts and computes All / Half / Test.
  Scores ComputeScores();

  // Throws std::runtime_error naming the file and the cause when it cannot
  // be written (the previous checkpoint is kept).
  void SaveCheckpoint(const std::string& path) const;
  // Throws UnreadableCheckpoint for a file that is not a readable checkpoint,
  // std::invalid_argument for one made for another task, space or network.
  // The format: an obspace archive (util/tensor_archive.h, docs/checkpoint.md).
  void LoadCheckpoint(const std::string& path);

  const TrainConfig& config() const { return cfg_; }
  const std::vector<EpisodeRecord>& episodes() const { return episodes_; }
  const std::vector<EvalResult>& evaluations() const { return evals_; }
  const std::vector<LogRow>& log_rows() const { return log_rows_; }
  int64_t steps_done() const { return t_; }
  SacBackend& backend() { return *backend_; }
  const ReplayBuffer& buffer() const { return *buffer_; }
  const std::shared_ptr<const TaskModel>& task() const { return task_; }
  const std::shared_ptr<const ObservationSpace>& space() const { return space_; }

 private:
  void RestoreFrom(const TensorArchive& ar, const std::string& path);
  void ToEnvAction(std::span<const float> squashed, std::span<float> env_action) const;
  EvalResult RunEvaluation(int episodes, uint64_t seed);
  void WriteFiles() const;  // rewrites the CSV files from the in-memory records
  void PrintProgress(bool force);

  TrainConfig cfg_;
  std::string run_dir_;
  std::shared_ptr<const TaskModel> task_;
  std::shared_ptr<const ObservationSpace> space_;
  std::unique_ptr<Env> env_, eval_env_;
  std::unique_ptr<SacBackend> backend_;
  std::unique_ptr<ReplayBuffer> buffer_;
  Batch batch_;
  Rng action_rng_, sample_rng_;
  // Loop state (all in the checkpoint).
  int64_t t_ = 0;
  double ep_return_ = 0.0;
  int64_t ep_length_ = 0;
  std::vector<float> obs_, next_obs_, squashed_, env_action_;
  std::vector<EpisodeRecord> episodes_;
  std::vector<EvalResult> evals_;
  std::vector<LogRow> log_rows_;
  UpdateStats last_update_;
  // Progress display.
  double wall_start_ = 0.0, last_print_ = 0.0;
  int64_t steps_at_start_ = 0;
  bool tty_ = false;
  bool progress_ = true;
};

}  // namespace obspace
