// Task rules: what turns a MuJoCo model into a Gymnasium-like RL task.
//
// A task is a small room (one file per task): its static facts (TaskSpec),
// its reset noise, reward, termination and default observation (Task).
// Everything here is const after construction and shared between envs.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "obspace/sim/default_observation.h"
#include "obspace/util/rng.h"

namespace obspace {

// Static facts of a task (the table of ../shared/docs/gym-tasks.md).
struct TaskSpec {
  std::string name;            // registry name, e.g. "hopper"
  std::string gym_id;          // Gymnasium id, e.g. "Hopper-v4" (accepted as alias)
  std::string model_file;      // built-in MJCF file under models/
  int frame_skip = 1;          // mj_step calls per env step
  int max_episode_steps = 1000;  // truncation (TimeLimit) horizon
  // SAC network of the `paper` preset on this task (the paper: [64, 64] for
  // InvertedDoublePendulum, [256, 256] for the locomotion tasks).
  std::vector<int> paper_hidden = {256, 256};
};

// One named reward term, e.g. {"ctrl_cost", 0.0012}. Names are static strings.
struct RewardTerm {
  const char* name = "";
  double value = 0.0;
};

inline constexpr int kMaxRewardTerms = 8;

// The info record of one env step (Gymnasium's info dict, without allocation).
struct StepInfo {
  double x_position = 0.0;  // the task's forward coordinate after the step (Task::ForwardPosition)
  double x_velocity = 0.0;  // (x_position after - before) / dt
  std::array<RewardTerm, kMaxRewardTerms> reward_terms{};  // signed contributions to reward
  int num_reward_terms = 0;
  bool unstable = false;    // MuJoCo warned or the state became non-finite; episode ended
  int mujoco_warning = -1;  // first mjtWarning raised during the step, -1 if none

  void AddTerm(const char* name, double value) {
    reward_terms[num_reward_terms++] = RewardTerm{name, value};
  }
  // Returns the term's value, or 0 if the task has no such term.
  double Term(std::string_view name) const {
    for (int i = 0; i < num_reward_terms; ++i)
      if (name == reward_terms[i].name) return reward_terms[i].value;
    return 0.0;
  }
};

// What the task needs to know about the step just simulated.
struct StepContext {
  std::span<const float> action;  // the action as given (unclipped)
  double dt = 0.0;                // timestep * frame_skip
};

// Reward and termination of one step.
struct StepOutcome {
  double reward = 0.0;
  bool terminated = false;
};

// Task rules. Implementations resolve model ids in their constructor (throwing
// a clear error when the model lacks something they need) and are const after.
class Task : public DefaultObservationSource {
 public:
  virtual ~Task() = default;

  // Adds the task's reset noise. `d` holds mj_resetData's state (qpos0, qvel 0).
  virtual void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const = 0;

  // Computes reward and termination after the frame skip. `info` already has
  // x_position and x_velocity; the task appends its reward terms.
  virtual StepOutcome Evaluate(const mjModel& m, const mjData& d, const StepContext& ctx,
                               StepInfo& info) const = 0;

  // The coordinate whose change over a step is info.x_velocity: qpos[0] for
  // the built-in tasks (Gym's planar root x and IDP's cart); task files may
  // name a body's position along an axis (Gym's Ant: the torso's x).
  virtual double ForwardPosition(const mjModel&, const mjData& d) const { return d.qpos[0]; }
  // True when ForwardPosition reads the state (qpos), false when it reads a
  // Cartesian quantity that only the last substep's forward pass holds
  // (Env::RestoreState then takes the saved value instead of recomputing).
  virtual bool ForwardPositionIsState() const { return true; }

  // True when Evaluate or the default observation read cfrc_ext / cacc: the
  // env then runs mj_rnePostConstraint after the frame skip, as Gymnasium's
  // do_simulation does (it changes no state).
  virtual bool NeedsRnePostConstraint() const { return false; }

  // And Gym's default observation: DefaultObservationDim, DefaultObservation,
  // DefaultObservationLabels (sim/default_observation.h), with any presets
  // and search groups the task defines.
};

// A task definition: the static facts and a factory for the rules (the
// registered tasks' make their shipped file's rules; a C++ task of one's own
// makes its Task subclass, as tests/common/point_mass.h does).
struct TaskDefinition {
  TaskSpec spec;
  std::function<std::unique_ptr<Task>(const mjModel& m)> make;
};

// Sum of squares of an action, in double (control costs use the unclipped action).
inline double SquaredNorm(std::span<const float> a) {
  double s = 0.0;
  for (float v : a) s += static_cast<double>(v) * static_cast<double>(v);
  return s;
}

// Writes src[0..n) clipped to [-limit, limit] as float.
inline void WriteClipped(const mjtNum* src, int n, double limit, float* out) {
  for (int i = 0; i < n; ++i) {
    const double v = src[i];
    out[i] = static_cast<float>(v < -limit ? -limit : (v > limit ? limit : v));
  }
}

// Writes src[0..n) as float.
inline void WriteFloats(const mjtNum* src, int n, float* out) {
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>(src[i]);
}

// Throws unless joint `name` exists and starts at qpos address `qposadr`
// (e.g. the planar root joints rootx, rootz, rooty at 0, 1, 2).
void RequireJointAt(const mjModel& m, std::string_view task, const char* name, int qposadr);

// "prefix[name]" for every joint dof in [first_dof, m.nv), used by default-observation labels.
void AppendDofLabels(const mjModel& m, const char* prefix, int first_dof, std::vector<std::string>& out);

// Resolves a named object id, throwing "task 'x' needs site 'tip' in its model".
int RequireId(const mjModel& m, mjtObj type, std::string_view task, const char* name);

// Throws std::runtime_error naming the first of `names` the model has no
// joint of (a --model of another robot fails here, not in training).
void RequireJoints(const mjModel& m, std::string_view task, std::initializer_list<const char*> names);

// Throws std::runtime_error unless the model has exactly `nu` actuators.
void RequireActuators(const mjModel& m, std::string_view task, int nu);

}  // namespace obspace
