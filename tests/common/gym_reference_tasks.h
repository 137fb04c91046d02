// Gymnasium's -v4 rules of the paper's four tasks, transcribed in C++ from
// Gymnasium's source formulas: a test oracle, not part of obspace. The
// registered tasks are their shipped task files (models/tasks/<name>.yaml);
// tests/tasks/task_file_test.cc checks that each gives the numbers of this
// transcription bit for bit, and the task tests read its health tests.
// (Until 2026-12-25 this code was the built-in C++ tasks; it moved here
// unchanged when they were retired for the files, docs/tasks.md.)
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "obspace/tasks/task.h"

namespace obspace::reference {

// Shared pieces of the planar locomotion tasks.
inline void RequirePlanarRoot(const mjModel& m, std::string_view task) {
  RequireJointAt(m, task, "rootx", 0);
  RequireJointAt(m, task, "rootz", 1);
  RequireJointAt(m, task, "rooty", 2);
}

inline double ForwardCtrlReward(const StepContext& ctx, double forward_weight, double ctrl_weight,
                         double healthy_reward, StepInfo& info) {
  const double forward = forward_weight * info.x_velocity;
  const double ctrl_cost = ctrl_weight * SquaredNorm(ctx.action);
  info.AddTerm("forward", forward);
  if (healthy_reward > 0.0) info.AddTerm("healthy", healthy_reward);
  info.AddTerm("ctrl_cost", -ctrl_cost);
  return forward + healthy_reward - ctrl_cost;
}

inline void PlanarObservation(const mjModel& m, const mjData& d, double vel_clip, float* out) {
  WriteFloats(d.qpos + 1, m.nq - 1, out);
  if (vel_clip > 0.0) {
    WriteClipped(d.qvel, m.nv, vel_clip, out + m.nq - 1);
  } else {
    WriteFloats(d.qvel, m.nv, out + m.nq - 1);
  }
}

inline std::vector<std::string> PlanarObservationLabels(const mjModel& m) {
  std::vector<std::string> out;
  // Planar models have one qpos per dof, so qpos labels follow the dof order.
  AppendDofLabels(m, "qpos", 1, out);
  AppendDofLabels(m, "qvel", 0, out);
  return out;
}

inline void AddUniformNoise(const mjModel& m, mjData& d, Rng& rng, double scale) {
  for (int i = 0; i < m.nq; ++i) d.qpos[i] += rng.Uniform(-scale, scale);
  for (int i = 0; i < m.nv; ++i) d.qvel[i] += rng.Uniform(-scale, scale);
}

inline void AddUniformNormalNoise(const mjModel& m, mjData& d, Rng& rng, double qpos_scale,
                           double qvel_scale) {
  for (int i = 0; i < m.nq; ++i) d.qpos[i] += rng.Uniform(-qpos_scale, qpos_scale);
  for (int i = 0; i < m.nv; ++i) d.qvel[i] += qvel_scale * rng.Normal();
}

// Hopper (Gymnasium Hopper-v4).
//
// Observation (11): qpos[1:6] = rootz, rooty, thigh, leg, foot; then
//                   clip(qvel[0:6], -10, 10).
// Reward: dx/dt + 1 (healthy, paid on every step incl. the terminal one)
//         - 1e-3 * |a|^2 (unclipped action).
// Terminated when unhealthy: healthy iff every entry of (qpos[2:], qvel) is in
//   (-100, 100), rootz > 0.7 and rooty in (-0.2, 0.2).
// Reset: qpos0 + U(-5e-3, 5e-3), qvel U(-5e-3, 5e-3).

inline constexpr double kHopperForwardWeight = 1.0;
inline constexpr double kHopperCtrlWeight = 1e-3;
inline constexpr double kHopperHealthyReward = 1.0;
inline constexpr double kHopperStateBound = 100.0;
inline constexpr double kHopperMinZ = 0.7;
inline constexpr double kHopperMaxAngle = 0.2;
inline constexpr double kHopperVelClip = 10.0;
inline constexpr double kHopperResetNoise = 5e-3;

inline bool HopperIsHealthy(const mjModel& m, const mjData& d);

class Hopper final : public Task {
 public:
  explicit Hopper(const mjModel& m) {
    RequirePlanarRoot(m, "hopper");
    RequireJoints(m, "hopper", {"thigh_joint", "leg_joint", "foot_joint"});
    RequireActuators(m, "hopper", 3);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNoise(m, d, rng, kHopperResetNoise);
  }

  StepOutcome Evaluate(const mjModel& m, const mjData& d, const StepContext& ctx,
                       StepInfo& info) const override {
    StepOutcome out;
    out.reward = ForwardCtrlReward(ctx, kHopperForwardWeight, kHopperCtrlWeight, kHopperHealthyReward, info);
    out.terminated = !HopperIsHealthy(m, d);
    return out;
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel& m) const override {
    return PlanarObservationLabels(m);
  }

  int DefaultObservationDim(const mjModel& m) const override { return m.nq - 1 + m.nv; }

  void DefaultObservation(const mjModel& m, const mjData& d, float* out) const override {
    PlanarObservation(m, d, kHopperVelClip, out);
  }
};

inline bool HopperIsHealthy(const mjModel& m, const mjData& d) {
  const double z = d.qpos[1];
  const double angle = d.qpos[2];
  for (int i = 2; i < m.nq; ++i)
    if (!(-kHopperStateBound < d.qpos[i] && d.qpos[i] < kHopperStateBound)) return false;
  for (int i = 0; i < m.nv; ++i)
    if (!(-kHopperStateBound < d.qvel[i] && d.qvel[i] < kHopperStateBound)) return false;
  return kHopperMinZ < z && -kHopperMaxAngle < angle && angle < kHopperMaxAngle;
}

inline const TaskDefinition& HopperDefinition() {
  static const TaskDefinition def{
      TaskSpec{"hopper", "Hopper-v4", "hopper.xml", /*frame_skip=*/4,
               /*max_episode_steps=*/1000},
      [](const mjModel& m) -> std::unique_ptr<Task> { return std::make_unique<Hopper>(m); }};
  return def;
}

// Walker2d (Gymnasium Walker2d-v4).
//
// Observation (17): qpos[1:9] = rootz, rooty, 6 joint angles; then
//                   clip(qvel[0:9], -10, 10).
// Reward: dx/dt + 1 (healthy, paid on every step incl. the terminal one)
//         - 1e-3 * |a|^2 (unclipped action).
// Terminated when unhealthy: healthy iff rootz in (0.8, 2.0) and rooty in (-1, 1).
// Reset: qpos0 + U(-5e-3, 5e-3), qvel U(-5e-3, 5e-3).

inline constexpr double kWalker2dForwardWeight = 1.0;
inline constexpr double kWalker2dCtrlWeight = 1e-3;
inline constexpr double kWalker2dHealthyReward = 1.0;
inline constexpr double kWalker2dMinZ = 0.8;
inline constexpr double kWalker2dMaxZ = 2.0;
inline constexpr double kWalker2dMaxAngle = 1.0;
inline constexpr double kWalker2dVelClip = 10.0;
inline constexpr double kWalker2dResetNoise = 5e-3;

inline bool Walker2dIsHealthy(const mjData& d);

class Walker2d final : public Task {
 public:
  explicit Walker2d(const mjModel& m) {
    RequirePlanarRoot(m, "walker2d");
    RequireJoints(m, "walker2d", {"thigh_joint", "leg_joint", "foot_joint", "thigh_left_joint", "leg_left_joint", "foot_left_joint"});
    RequireActuators(m, "walker2d", 6);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNoise(m, d, rng, kWalker2dResetNoise);
  }

  StepOutcome Evaluate(const mjModel&, const mjData& d, const StepContext& ctx,
                       StepInfo& info) const override {
    StepOutcome out;
    out.reward = ForwardCtrlReward(ctx, kWalker2dForwardWeight, kWalker2dCtrlWeight, kWalker2dHealthyReward, info);
    out.terminated = !Walker2dIsHealthy(d);
    return out;
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel& m) const override {
    return PlanarObservationLabels(m);
  }

  int DefaultObservationDim(const mjModel& m) const override { return m.nq - 1 + m.nv; }

  void DefaultObservation(const mjModel& m, const mjData& d, float* out) const override {
    PlanarObservation(m, d, kWalker2dVelClip, out);
  }
};

inline bool Walker2dIsHealthy(const mjData& d) {
  const double z = d.qpos[1];
  const double angle = d.qpos[2];
  return kWalker2dMinZ < z && z < kWalker2dMaxZ && -kWalker2dMaxAngle < angle && angle < kWalker2dMaxAngle;
}

inline const TaskDefinition& Walker2dDefinition() {
  static const TaskDefinition def{
      TaskSpec{"walker2d", "Walker2d-v4", "walker2d.xml", /*frame_skip=*/4,
               /*max_episode_steps=*/1000},
      [](const mjModel& m) -> std::unique_ptr<Task> { return std::make_unique<Walker2d>(m); }};
  return def;
}

// HalfCheetah (Gymnasium HalfCheetah-v4).
//
// Observation (17): qpos[1:9] = rootz (relative: torso at z = 0.7 with qpos0 = 0),
//                   rooty, 6 joint angles; then qvel[0:9], not clipped.
// Reward: dx/dt - 0.1 * |a|^2 (unclipped action). Never terminates.
// Reset: qpos0 + U(-0.1, 0.1), qvel 0.1 * N(0, 1).

inline constexpr double kHalfCheetahForwardWeight = 1.0;
inline constexpr double kHalfCheetahCtrlWeight = 0.1;
inline constexpr double kHalfCheetahResetNoise = 0.1;

class HalfCheetah final : public Task {
 public:
  explicit HalfCheetah(const mjModel& m) {
    RequirePlanarRoot(m, "half_cheetah");
    RequireJoints(m, "half_cheetah", {"bthigh", "bshin", "bfoot", "fthigh", "fshin", "ffoot"});
    RequireActuators(m, "half_cheetah", 6);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNormalNoise(m, d, rng, kHalfCheetahResetNoise, kHalfCheetahResetNoise);
  }

  StepOutcome Evaluate(const mjModel&, const mjData&, const StepContext& ctx,
                       StepInfo& info) const override {
    StepOutcome out;
    out.reward = ForwardCtrlReward(ctx, kHalfCheetahForwardWeight, kHalfCheetahCtrlWeight, /*healthy_reward=*/0.0, info);
    out.terminated = false;
    return out;
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel& m) const override {
    return PlanarObservationLabels(m);
  }

  int DefaultObservationDim(const mjModel& m) const override { return m.nq - 1 + m.nv; }

  void DefaultObservation(const mjModel& m, const mjData& d, float* out) const override {
    PlanarObservation(m, d, /*vel_clip=*/0.0, out);
  }
};

inline const TaskDefinition& HalfCheetahDefinition() {
  static const TaskDefinition def{
      TaskSpec{"half_cheetah", "HalfCheetah-v4", "half_cheetah.xml", /*frame_skip=*/5,
               /*max_episode_steps=*/1000},
      [](const mjModel& m) -> std::unique_ptr<Task> { return std::make_unique<HalfCheetah>(m); }};
  return def;
}

// InvertedDoublePendulum (Gymnasium InvertedDoublePendulum-v4).
//
// Observation (11): qpos[0] (cart x), sin(qpos[1:3]), cos(qpos[1:3]),
//                   clip(qvel, -10, 10), clip(qfrc_constraint, -10, 10).
// Reward: 10 - (0.01 * x_tip^2 + (z_tip - 2)^2) - (1e-3 * qvel[1]^2 + 5e-3 * qvel[2]^2),
//         with the tip = site "tip" as mjData holds it after the step.
// Terminated when z_tip <= 1.
// Reset: qpos0 + U(-0.1, 0.1), qvel 0.1 * N(0, 1).

inline constexpr double kInvertedDoublePendulumAliveBonus = 10.0;
inline constexpr double kInvertedDoublePendulumClip = 10.0;
inline constexpr double kInvertedDoublePendulumResetNoise = 0.1;

inline std::string JointName(const mjModel& m, int dof) {
  const char* n = mj_id2name(&m, mjOBJ_JOINT, m.dof_jntid[dof]);
  return n ? n : std::to_string(dof);
}

class InvertedDoublePendulum final : public Task {
 public:
  explicit InvertedDoublePendulum(const mjModel& m)
      : tip_(RequireId(m, mjOBJ_SITE, "inverted_double_pendulum", "tip")) {
    RequireJointAt(m, "inverted_double_pendulum", "slider", 0);
    RequireJointAt(m, "inverted_double_pendulum", "hinge", 1);
    RequireJointAt(m, "inverted_double_pendulum", "hinge2", 2);
    RequireActuators(m, "inverted_double_pendulum", 1);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNormalNoise(m, d, rng, kInvertedDoublePendulumResetNoise, kInvertedDoublePendulumResetNoise);
  }

  StepOutcome Evaluate(const mjModel&, const mjData& d, const StepContext&,
                       StepInfo& info) const override {
    const double x = d.site_xpos[3 * tip_ + 0];
    const double y = d.site_xpos[3 * tip_ + 2];
    const double dist_penalty = 0.01 * x * x + (y - 2) * (y - 2);
    const double v1 = d.qvel[1];
    const double v2 = d.qvel[2];
    const double vel_penalty = 1e-3 * v1 * v1 + 5e-3 * v2 * v2;
    info.AddTerm("alive_bonus", kInvertedDoublePendulumAliveBonus);
    info.AddTerm("distance_penalty", -dist_penalty);
    info.AddTerm("velocity_penalty", -vel_penalty);
    StepOutcome out;
    out.reward = kInvertedDoublePendulumAliveBonus - dist_penalty - vel_penalty;
    out.terminated = y <= 1.0;
    return out;
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel& m) const override {
    std::vector<std::string> out = {"qpos[slider]"};
    for (int i = 1; i < m.nq; ++i) out.push_back("sin(qpos[" + JointName(m, i) + "])");
    for (int i = 1; i < m.nq; ++i) out.push_back("cos(qpos[" + JointName(m, i) + "])");
    AppendDofLabels(m, "qvel", 0, out);
    AppendDofLabels(m, "qfrc_constraint", 0, out);
    return out;
  }

  int DefaultObservationDim(const mjModel& m) const override { return 1 + 2 * (m.nq - 1) + 2 * m.nv; }

  void DefaultObservation(const mjModel& m, const mjData& d, float* out) const override {
    int k = 0;
    out[k++] = static_cast<float>(d.qpos[0]);
    for (int i = 1; i < m.nq; ++i) out[k++] = static_cast<float>(std::sin(d.qpos[i]));
    for (int i = 1; i < m.nq; ++i) out[k++] = static_cast<float>(std::cos(d.qpos[i]));
    WriteClipped(d.qvel, m.nv, kInvertedDoublePendulumClip, out + k);
    WriteClipped(d.qfrc_constraint, m.nv, kInvertedDoublePendulumClip, out + k + m.nv);
  }

 private:
  int tip_;  // site id of the pole tip
};

inline const TaskDefinition& InvertedDoublePendulumDefinition() {
  static const TaskDefinition def{
      TaskSpec{"inverted_double_pendulum", "InvertedDoublePendulum-v4",
               "inverted_double_pendulum.xml", /*frame_skip=*/5, /*max_episode_steps=*/1000,
               /*paper_hidden=*/{64, 64}},
      [](const mjModel& m) -> std::unique_ptr<Task> {
        return std::make_unique<InvertedDoublePendulum>(m);
      }};
  return def;
}

// The transcription of a registered task by its name.
inline const TaskDefinition& Definition(std::string_view name) {
  for (const TaskDefinition* d : {&HopperDefinition(), &Walker2dDefinition(), &HalfCheetahDefinition(),
                                  &InvertedDoublePendulumDefinition()}) {
    if (d->spec.name == name) return *d;
  }
  throw std::invalid_argument("no Gym reference transcription of task '" + std::string(name) + "'");
}

}  // namespace obspace::reference
