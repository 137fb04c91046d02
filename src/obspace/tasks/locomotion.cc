#include "obspace/tasks/locomotion.h"

namespace obspace {

void RequirePlanarRoot(const mjModel& m, std::string_view task) {
  RequireJointAt(m, task, "rootx", 0);
  RequireJointAt(m, task, "rootz", 1);
  RequireJointAt(m, task, "rooty", 2);
}

double ForwardCtrlReward(const StepContext& ctx, double forward_weight, double ctrl_weight,
                         double healthy_reward, StepInfo& info) {
  const double forward = forward_weight * info.x_velocity;
  const double ctrl_cost = ctrl_weight * SquaredNorm(ctx.action);
  info.AddTerm("forward", forward);
  if (healthy_reward > 0.0) info.AddTerm("healthy", healthy_reward);
  info.AddTerm("ctrl_cost", -ctrl_cost);
  return forward + healthy_reward - ctrl_cost;
}

void PlanarObservation(const mjModel& m, const mjData& d, double vel_clip, float* out) {
  WriteFloats(d.qpos + 1, m.nq - 1, out);
  if (vel_clip > 0.0) {
    WriteClipped(d.qvel, m.nv, vel_clip, out + m.nq - 1);
  } else {
    WriteFloats(d.qvel, m.nv, out + m.nq - 1);
  }
}

std::vector<std::string> PlanarObservationLabels(const mjModel& m) {
  std::vector<std::string> out;
  // Planar models have one qpos per dof, so qpos labels follow the dof order.
  AppendDofLabels(m, "qpos", 1, out);
  AppendDofLabels(m, "qvel", 0, out);
  return out;
}

void AddUniformNoise(const mjModel& m, mjData& d, Rng& rng, double scale) {
  for (int i = 0; i < m.nq; ++i) d.qpos[i] += rng.Uniform(-scale, scale);
  for (int i = 0; i < m.nv; ++i) d.qvel[i] += rng.Uniform(-scale, scale);
}

void AddUniformNormalNoise(const mjModel& m, mjData& d, Rng& rng, double qpos_scale,
                           double qvel_scale) {
  for (int i = 0; i < m.nq; ++i) d.qpos[i] += rng.Uniform(-qpos_scale, qpos_scale);
  for (int i = 0; i < m.nv; ++i) d.qvel[i] += qvel_scale * rng.Normal();
}

}  // namespace obspace
