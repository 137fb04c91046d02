// Hopper (Gymnasium Hopper-v4).
//
// Observation (11): qpos[1:6] = rootz, rooty, thigh, leg, foot; then
//                   clip(qvel[0:6], -10, 10).
// Reward: dx/dt + 1 (healthy, paid on every step incl. the terminal one)
//         - 1e-3 * |a|^2 (unclipped action).
// Terminated when unhealthy: healthy iff every entry of (qpos[2:], qvel) is in
//   (-100, 100), rootz > 0.7 and rooty in (-0.2, 0.2).
// Reset: qpos0 + U(-5e-3, 5e-3), qvel U(-5e-3, 5e-3).
#include "obspace/tasks/hopper.h"

#include "obspace/tasks/locomotion.h"

namespace obspace {
namespace {

constexpr double kForwardWeight = 1.0;
constexpr double kCtrlWeight = 1e-3;
constexpr double kHealthyReward = 1.0;
constexpr double kStateBound = 100.0;
constexpr double kMinZ = 0.7;
constexpr double kMaxAngle = 0.2;
constexpr double kVelClip = 10.0;
constexpr double kResetNoise = 5e-3;

class Hopper final : public Task {
 public:
  explicit Hopper(const mjModel& m) {
    RequirePlanarRoot(m, "hopper");
    RequireJoints(m, "hopper", {"thigh_joint", "leg_joint", "foot_joint"});
    RequireActuators(m, "hopper", 3);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNoise(m, d, rng, kResetNoise);
  }

  StepOutcome Evaluate(const mjModel& m, const mjData& d, const StepContext& ctx,
                       StepInfo& info) const override {
    StepOutcome out;
    out.reward = ForwardCtrlReward(ctx, kForwardWeight, kCtrlWeight, kHealthyReward, info);
    out.terminated = !HopperIsHealthy(m, d);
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

bool HopperIsHealthy(const mjModel& m, const mjData& d) {
  const double z = d.qpos[1];
  const double angle = d.qpos[2];
  for (int i = 2; i < m.nq; ++i)
    if (!(-kStateBound < d.qpos[i] && d.qpos[i] < kStateBound)) return false;
  for (int i = 0; i < m.nv; ++i)
    if (!(-kStateBound < d.qvel[i] && d.qvel[i] < kStateBound)) return false;
  return kMinZ < z && -kMaxAngle < angle && angle < kMaxAngle;
}

const TaskDefinition& HopperDefinition() {
  static const TaskDefinition def{
      TaskSpec{"hopper", "Hopper-v4", "hopper.xml", /*frame_skip=*/4,
               /*max_episode_steps=*/1000},
      [](const mjModel& m) -> std::unique_ptr<Task> { return std::make_unique<Hopper>(m); }};
  return def;
}

}  // namespace obspace
