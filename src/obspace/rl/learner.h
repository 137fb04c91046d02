// The SAC learn loop (Stable-Baselines3's learn(total_timesteps) semantics):
// env steps, replay, updates, and a list of parts (rl/callbacks.h) that log,
// evaluate and checkpoint; the paper's scores; the checkpoint as a whole.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/callbacks.h"
#include "obspace/rl/config.h"
#include "obspace/rl/replay_buffer.h"
#include "obspace/env/env.h"
#include "obspace/util/provenance.h"

namespace obspace {

class TensorArchive;

// Seeds of the evaluations: eval_freq's at seed + kEvalSeedOffset + i, the
// final test rollouts at seed + kTestSeedOffset + i.
inline constexpr uint64_t kEvalSeedOffset = 1'000'000;
inline constexpr uint64_t kTestSeedOffset = 2'000'000;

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
  // checkpoint left off, handing the callbacks with state (rl/callbacks.h)
  // what the checkpoint kept of theirs. Returns the env steps done so far.
  int64_t Learn(TrainCallback* cb = nullptr);
  // Learn in pieces, for drivers that interleave several learners (rl/lockstep.h):
  // BeginLearn(cb); while (Step(cb)) {} EndLearn(cb); is exactly Learn(cb). Step
  // takes one env step (and its updates, log row, evaluation, checkpoint) and
  // returns false once training is over (total_steps or a callback's stop);
  // EndLearn writes the final checkpoint and files.
  void BeginLearn(TrainCallback* cb = nullptr);
  bool Step(TrainCallback* cb = nullptr);
  void EndLearn(TrainCallback* cb = nullptr);
  // The live console progress line on a terminal (on by default; lockstep
  // groups turn it off). Log lines to a file or pipe are written either way.
  void set_progress(bool on) { progress_->set_console(on); }
  // Adds each step's time by phase to p (null: nothing timed; sac_bench
  // --profile). Changes no number.
  void set_profile(StepProfile* p) {
    profile_ = p;
    backend_->set_profile(p);
  }

  // Deterministic policy of the current actor.
  Policy DeterministicPolicy();
  // Deterministic episodes on the evaluation env (its own, never the
  // training env), episode i seeded seed + i; `step` is steps_done().
  EvalResult Evaluate(int episodes, uint64_t seed);
  // The same with config mask groups: group g hidden unless visible[g]
  // (Evaluate shows every group). Throws std::invalid_argument without mask
  // groups or for another number of flags.
  EvalResult EvaluateMasked(const std::vector<uint8_t>& visible, int episodes, uint64_t seed);
  // Runs the final test rollouts and computes All / Half / Test.
  Scores ComputeScores();

  // Throws std::runtime_error naming the file and the cause when it cannot
  // be written (the previous checkpoint is kept). The state of `cb`'s
  // stateful callbacks goes in with the run's (entries callback:<name>),
  // beside any the loaded checkpoint kept for callbacks not given now.
  void SaveCheckpoint(const std::string& path, TrainCallback* cb = nullptr) const;
  // Throws UnreadableCheckpoint for a file that is not a readable checkpoint,
  // std::invalid_argument for one made for another task, space or network.
  // The format: an obspace archive (util/tensor_archive.h, docs/checkpoint.md).
  void LoadCheckpoint(const std::string& path);

  // Who trained this run: the record's provenance (util/provenance.h,
  // ProvenanceRecord) of the programs that trained its steps so far, this
  // one's last; a run resumed from a checkpoint of another build names each.
  std::string ProvenanceRecordLine() const;
  // Seconds the earlier programs of this run trained it, up to the
  // checkpoint it resumed from (0 for a fresh run, and for a checkpoint
  // written before 2026-12-18, which does not say).
  double earlier_seconds() const { return earlier_seconds_; }

  // Rewrites every part's file in the run folder (nothing without one).
  void WriteFiles() const;

  const TrainConfig& config() const { return cfg_; }
  const std::string& run_dir() const { return run_dir_; }
  const std::vector<EpisodeRecord>& episodes() const { return episodes_->episodes(); }
  const std::vector<EvalResult>& evaluations() const { return evals_->evaluations(); }
  const std::vector<LogRow>& log_rows() const { return progress_->rows(); }
  const UpdateStats& last_update() const { return last_update_; }
  int64_t steps_done() const { return t_; }
  // Whether config stop_below ended training before total_steps.
  bool stopped_early() const { return stopped_early_; }
  SacBackend& backend() { return *backend_; }
  const ReplayBuffer& buffer() const { return *buffer_; }
  const std::shared_ptr<const TaskModel>& task() const { return task_; }
  const std::shared_ptr<const ObservationSpace>& space() const { return space_; }
  // The critics' space (config critic_space); null when they see the actor's.
  const std::shared_ptr<const ObservationSpace>& critic_space() const { return critic_space_; }

 private:
  void RestoreFrom(const TensorArchive& ar);
  // The programs that trained this run so far, this one's stretch last.
  std::vector<ProvenanceSegment> Segments() const;
  void ToEnvAction(std::span<const float> squashed, std::span<float> env_action) const;
  // Mask groups (config mask): draws the episode's visible groups; writes
  // `visible` into obs (zeroing hidden groups' inputs, then one 0/1 input per
  // group after the space's); a policy over env observations seeing `visible`.
  void DrawMask();
  void ApplyMask(std::span<float> obs, const std::vector<uint8_t>& visible) const;
  Policy MaskedPolicy(std::vector<uint8_t> visible);
  // The training env's critic observation into `dst` (nothing without a critic space).
  void CopyCriticObservation(std::vector<float>& dst) const;

  TrainConfig cfg_;
  std::string run_dir_;
  std::shared_ptr<const TaskModel> task_;
  std::shared_ptr<const ObservationSpace> space_, critic_space_;
  std::unique_ptr<Env> env_, eval_env_;
  // The callbacks' states (name -> archive bytes): the loaded checkpoint's,
  // refreshed by every save; those already handed back to a live callback.
  mutable std::map<std::string, std::string> callback_states_;
  mutable std::set<std::string> handed_back_;
  std::unique_ptr<SacBackend> backend_;
  StepProfile* profile_ = nullptr;
  std::unique_ptr<ReplayBuffer> buffer_;
  Batch batch_;
  Rng action_rng_, sample_rng_;
  // Loop state (in the checkpoint with the parts' records).
  int64_t t_ = 0;
  bool stopped_early_ = false;  // derived from the episodes and stop_below (not saved)
  double ep_return_ = 0.0;
  int64_t ep_length_ = 0;
  std::vector<float> obs_, next_obs_, squashed_, env_action_;
  std::vector<float> critic_obs_, critic_next_obs_;  // the critic's view of obs_, next_obs_ (empty if symmetric)
  // Mask groups: each group's input offsets (every lag), the episode's
  // visible groups and their stream; obs_ and next_obs_ then hold the
  // space's dim() inputs and one visibility input per group.
  std::vector<std::vector<int>> mask_dims_;
  std::vector<uint8_t> visible_;
  Rng mask_rng_;
  // Lasso groups: each group's input offsets and its shrink per update.
  std::vector<std::vector<int>> lasso_dims_;
  std::vector<double> lasso_tau_;
  UpdateStats last_update_;
  // The programs that trained the steps before this one resumed (from the
  // checkpoint), and the step it resumed at.
  std::vector<ProvenanceSegment> earlier_;
  int64_t resumed_at_ = 0;
  double earlier_seconds_ = 0.0;
  std::chrono::steady_clock::time_point segment_start_ = std::chrono::steady_clock::now();
  // The parts, called in this order: episodes, progress, evaluation, checkpoint.
  std::vector<std::unique_ptr<LearnerPart>> parts_;
  EpisodeLog* episodes_ = nullptr;
  ProgressLog* progress_ = nullptr;
  EvaluationLog* evals_ = nullptr;
};

}  // namespace obspace
