// HalfCheetah (Gymnasium HalfCheetah-v4).
//
// Observation (17): qpos[1:9] = rootz (relative: torso at z = 0.7 with qpos0 = 0),
//                   rooty, 6 joint angles; then qvel[0:9], not clipped.
// Reward: dx/dt - 0.1 * |a|^2 (unclipped action). Never terminates.
// Reset: qpos0 + U(-0.1, 0.1), qvel 0.1 * N(0, 1).
#include "obspace/tasks/half_cheetah.h"

#include "obspace/tasks/locomotion.h"

namespace obspace {
namespace {

constexpr double kForwardWeight = 1.0;
constexpr double kCtrlWeight = 0.1;
constexpr double kResetNoise = 0.1;

class HalfCheetah final : public Task {
 public:
  explicit HalfCheetah(const mjModel& m) {
    RequirePlanarRoot(m, "half_cheetah");
    RequireJoints(m, "half_cheetah", {"bthigh", "bshin", "bfoot", "fthigh", "fshin", "ffoot"});
    RequireActuators(m, "half_cheetah", 6);
  }

  void ApplyResetNoise(const mjModel& m, mjData& d, Rng& rng) const override {
    AddUniformNormalNoise(m, d, rng, kResetNoise, kResetNoise);
  }

  StepOutcome Evaluate(const mjModel&, const mjData&, const StepContext& ctx,
                       StepInfo& info) const override {
    StepOutcome out;
    out.reward = ForwardCtrlReward(ctx, kForwardWeight, kCtrlWeight, /*healthy_reward=*/0.0, info);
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

}  // namespace

const TaskDefinition& HalfCheetahDefinition() {
  static const TaskDefinition def{
      TaskSpec{"half_cheetah", "HalfCheetah-v4", "half_cheetah.xml", /*frame_skip=*/5,
               /*max_episode_steps=*/1000},
      [](const mjModel& m) -> std::unique_ptr<Task> { return std::make_unique<HalfCheetah>(m); }};
  return def;
}

}  // namespace obspace
