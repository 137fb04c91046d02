// Walker2d (Gymnasium Walker2d-v4).
//
// Observation (17): qpos[1:9] = rootz, rooty, 6 joint angles; then
//                   clip(qvel[0:9], -10, 10).
// Reward: dx/dt + 1 (healthy, paid on every step incl. the terminal one)
//         - 1e-3 * |a|^2 (unclipped action).
// Terminated when unhealthy: healthy iff rootz in (0.8, 2.0) and rooty in (-1, 1).
// Reset: qpos0 + U(-5e-3, 5e-3), qvel U(-5e-3, 5e-3).
#include "obspace/tasks/walker2d.h"

#include "obspace/tasks/locomotion.h"

namespace obspace {
namespace {

constexpr double kForwardWeight = 1.0;
constexpr double kCtrlWeight = 1e-3;
constexpr double kHealthyReward = 1.0;
constexpr double kMinZ = 0.8;
constexpr double kMaxZ = 2.0;
constexpr double kMaxAngle = 1.0;
constexpr double kVelClip = 10.0;
constexpr double kResetNoise = 5e-3;

class Walker2d final : public Task {
 public:
  explicit Walker2d(const mjModel& m) {
    RequirePlanarRoot(m, "walker2d");
    RequireJoints(m, "walker2d", {"thigh_joint", "leg_joint", "foot_joint", "thigh_left_joint", "leg_left_joint", "foot_left_joint"});
    RequireActuators(m, "walker2d", 6);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNoise(m, d, rng, kResetNoise);
  }

  StepOutcome Evaluate(const mjModel&, const mjData& d, const StepContext& ctx,
                       StepInfo& info) const override {
    StepOutcome out;
    out.reward = ForwardCtrlReward(ctx, kForwardWeight, kCtrlWeight, kHealthyReward, info);
    out.terminated = !Walker2dIsHealthy(d);
    return out;
  }

  std::vector<std::string> DefaultObservationLabels(const mjModel& m) const override {
    return PlanarObservationLabels(m);
  }

  int DefaultObservationDim(const mjModel& m) const override { return m.nq - 1 + m.nv; }

  void DefaultObservation(const mjModel& m, const mjData& d, float* out) const override {
    PlanarObservation(m, d, kVelClip, out);
  }
};

}  // namespace

bool Walker2dIsHealthy(const mjData& d) {
  const double z = d.qpos[1];
  const double angle = d.qpos[2];
  return kMinZ < z && z < kMaxZ && -kMaxAngle < angle && angle < kMaxAngle;
}

const TaskDefinition& Walker2dDefinition() {
  static const TaskDefinition def{
      TaskSpec{"walker2d", "Walker2d-v4", "walker2d.xml", /*frame_skip=*/4,
               /*max_episode_steps=*/1000},
      [](const mjModel& m) -> std::unique_ptr<Task> { return std::make_unique<Walker2d>(m); }};
  return def;
}

}  // namespace obspace
