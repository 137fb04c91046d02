// A 1-D point mass task for tests that need a task learnable in seconds:
// driven to the origin, reward -x^2 - 1e-3 u^2, 50 steps, never terminates.
// Shared by the rl and search test rooms.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/tasks/task.h"
#include "obspace/util/rng.h"

namespace obspace {

// The point mass: x in [-2, 2], damping 20 N s/m, motor force 40 * u with
// u in [-1, 1]. With mass 1 the velocity settles to 2 * u m/s within about
// 0.05 s, so one env step (5 x 0.01 s) moves it up to 0.1 m: the origin is
// at most ~10 steps away from any start in [-1, 1].
inline constexpr char kPointMassXml[] = R"(
<mujoco model="point_mass">
  <option timestep="0.01"/>
  <worldbody>
    <body name="mass">
      <joint name="x" type="slide" axis="1 0 0" limited="true" range="-2 2" damping="20"/>
      <geom type="sphere" size="0.05" mass="1" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <actuator>
    <motor joint="x" gear="40" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
</mujoco>
)";

inline constexpr int kPointMassSteps = 50;        // episode length (always truncated)
inline constexpr double kPointMassCtrlCost = 1e-3;

namespace point_mass_detail {

// reward = -x^2 - 1e-3 u^2, never terminates; start x ~ U(-1, 1) at rest;
// observation [x, xdot].
class PointMass final : public Task {
 public:
  explicit PointMass(const mjModel& m) { RequireJointAt(m, "point_mass", "x", 0); }

  void ApplyResetNoise(const mjModel&, mjData& d, Rng& rng) const override {
    d.qpos[0] = rng.Uniform(-1.0, 1.0);
  }

  StepOutcome Evaluate(const mjModel&, const mjData& d, const StepContext& ctx,
                       StepInfo& info) const override {
    const double x = d.qpos[0];
    const double ctrl = kPointMassCtrlCost * SquaredNorm(ctx.action);
    info.AddTerm("distance", -x * x);
    info.AddTerm("ctrl_cost", -ctrl);
    return StepOutcome{-x * x - ctrl, false};
  }

  int DefaultObservationDim(const mjModel&) const override { return 2; }

  void DefaultObservation(const mjModel&, const mjData& d, float* out) const override {
    out[0] = static_cast<float>(d.qpos[0]);
    out[1] = static_cast<float>(d.qvel[0]);
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel&) const override {
    return {"qpos[x]", "qvel[x]"};
  }
};

inline std::unique_ptr<Task> MakePointMass(const mjModel& m) { return std::make_unique<PointMass>(m); }

}  // namespace point_mass_detail

inline const TaskDefinition& PointMassDefinition() {
  static const TaskDefinition def{
      TaskSpec{"point_mass", "PointMass-v0", "", /*frame_skip=*/5, kPointMassSteps}, &point_mass_detail::MakePointMass};
  return def;
}

inline std::shared_ptr<const TaskModel> PointMassTask() {
  return TaskModel::FromModel(PointMassDefinition(), LoadModelFromString(kPointMassXml, "point_mass.xml"),
                              "test");
}

// A small, fast SAC config for the point mass.
inline TrainConfig PointMassConfig(int64_t steps, uint64_t seed) {
  TrainConfig cfg;
  cfg.space = ParseSpaceSpec("oai");
  cfg.total_steps = steps;
  cfg.seed = seed;
  cfg.eval_freq = 0;
  cfg.log_interval = 1000;
  cfg.checkpoint_freq = 0;
  cfg.test_episodes = 0;
  cfg.sac.hidden = {64, 64};
  cfg.sac.batch_size = 64;
  cfg.sac.learning_rate = 1e-3;
  cfg.sac.learning_starts = 500;
  // Per-step rewards are O(0.1-1); start with less entropy bonus than SB3's 1.0
  // so that a few thousand steps suffice.
  cfg.sac.init_temperature = 0.1;
  return cfg;
}

// A shorter run with small networks and an evaluation every 200 steps, for
// tests that compare whole runs (determinism, lockstep).
inline TrainConfig ShortPointMassConfig(int64_t steps, uint64_t seed, const std::string& backend) {
  TrainConfig cfg = PointMassConfig(steps, seed);
  cfg.sac.backend = backend;
  cfg.sac.hidden = {32, 32};
  cfg.sac.learning_starts = 100;
  cfg.eval_freq = 200;
  cfg.eval_episodes = 2;
  cfg.log_interval = 100;
  return cfg;
}

}  // namespace obspace
