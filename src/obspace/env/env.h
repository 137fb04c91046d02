// Env: one instance of a task (Gymnasium's MujocoEnv + TimeLimit semantics).
//
// The static TaskModel is shared const; the Env owns the dynamic state: mjData,
// the RNG, the step counter and the observation buffer. Step() does no
// allocation, name lookup or exception on its normal path.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "obspace/obs/space.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"

namespace obspace {

class TensorArchive;


// Result of one Env::Step.
struct StepResult {
  std::span<const float> observation;  // view of the env's buffer, valid until the next call
  double reward = 0.0;
  bool terminated = false;  // the task's own end (unhealthy): do not bootstrap
  bool truncated = false;   // time limit or instability: bootstrap (or drop, if unstable)
  StepInfo info;
};

// Everything that determines the next step, plus the current observation
// (Cartesian quantities in mjData are from the start of the last substep and
// cannot be recomputed from qpos/qvel, so the observation is saved as it was).
struct EnvState {
  std::vector<double> qpos, qvel, act, qacc_warmstart;
  double time = 0.0;
  Rng::State rng{};
  int64_t elapsed_steps = 0;
  bool needs_reset = true;
  std::vector<float> observation;  // includes the history frames
  // Observation runtime: previous action, contact counts, frame, noise stream.
  std::vector<float> prev_action, contact_count;
  int64_t frame = 0;
  Rng::State noise_rng{};
  // The task's forward coordinate as read after the last step (or reset):
  // the next step's "before" (Task::ForwardPosition may read Cartesian
  // quantities that the observation's refresh recomputes).
  double forward_position = 0.0;
  // Corrupted channels' state (biases, delay rings, held values) and stream.
  std::vector<float> corruption;
  Rng::State corruption_rng{};
  // The critic's view (an env with a critic space; empty otherwise): its
  // observation and runtime, as the actor's above.
  std::vector<float> critic_observation;
  ObsRuntime critic_runtime;
};

class Env {
 public:
  // An env observing `space` (built on the same task); null = Gym's default (OAI).
  // With `critic_space`, every step also computes a second observation, the
  // critic's (an asymmetric actor-critic: e.g. the clean full state beside a
  // policy's corrupted sensors), on the same mjData after the actor's.
  explicit Env(std::shared_ptr<const TaskModel> task,
               std::shared_ptr<const ObservationSpace> space = nullptr,
               std::shared_ptr<const ObservationSpace> critic_space = nullptr);

  // Starts an episode: mj_resetData, the task's reset noise, mj_forward.
  // With a seed the RNG is re-seeded (Gymnasium's reset(seed=...)); without,
  // the stream continues. Returns the first observation.
  std::span<const float> Reset(std::optional<uint64_t> seed = std::nullopt);

  // Applies `action` (action_dim floats, unclipped; MuJoCo clamps to ctrlrange),
  // simulates frame_skip substeps, then evaluates reward and termination.
  // Instability (a MuJoCo warning or a non-finite state) ends the episode with
  // truncated = true, info.unstable = true and reward 0; it is counted and logged.
  StepResult Step(std::span<const float> action);

  // Gymnasium's MujocoEnv.set_state: puts qpos and qvel (nq and nv values)
  // into the simulation, runs mj_forward and observes that state as an
  // episode's first (history and delay buffers filled from it); the step
  // count and the RNG streams continue. Needs a Reset() first.
  std::span<const float> SetState(std::span<const double> qpos, std::span<const double> qvel);

  EnvState SaveState() const;
  // Restores a state saved from an env of the same task and spaces; the next Step is
  // bit-identical to the one the saved env would have taken.
  void RestoreState(const EnvState& s);
  // The same state as checkpoint entries (env_qpos, env_qvel, ..., env_noise_rng).
  void Save(TensorArchive& ar) const;
  void Load(const TensorArchive& ar);

  const TaskModel& task() const { return *task_; }
  const mjModel& model() const { return task_->model(); }
  const mjData& data() const { return *data_; }
  const ObservationSpace& space() const { return *space_; }
  int obs_dim() const { return static_cast<int>(obs_.size()); }
  int action_dim() const { return task_->action_dim(); }
  std::span<const float> observation() const { return obs_; }
  // The critic's observation of the current state: the critic space's, or
  // the actor's observation when the env has no critic space.
  std::span<const float> critic_observation() const { return critic_space_ ? critic_obs_ : obs_; }
  bool has_critic_space() const { return critic_space_ != nullptr; }
  const ObservationSpace* critic_space() const { return critic_space_.get(); }
  int64_t elapsed_steps() const { return elapsed_steps_; }
  int64_t unstable_count() const { return unstable_count_; }

 private:
  // The first observation of the current mjData (after Reset or SetState):
  // the forward position, the spaces' history and delay buffers.
  std::span<const float> ObserveFirst();

  std::shared_ptr<const TaskModel> task_;
  std::shared_ptr<const ObservationSpace> space_;
  DataPtr data_;
  Rng rng_;
  ObsRuntime obs_rt_;
  std::vector<float> obs_;
  std::shared_ptr<const ObservationSpace> critic_space_;  // null: the critic sees obs_
  ObsRuntime critic_rt_;
  std::vector<float> critic_obs_;
  int64_t elapsed_steps_ = 0;
  int64_t unstable_count_ = 0;
  double forward_position_ = 0.0;  // EnvState::forward_position
  bool needs_reset_ = true;
};

// Name of a mjtWarning value, e.g. "mjWARN_BADQACC".
const char* MujocoWarningName(int warning);

}  // namespace obspace
