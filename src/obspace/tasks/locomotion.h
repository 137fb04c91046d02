// Shared pieces of the planar locomotion tasks (Hopper, Walker2d, HalfCheetah):
// the Gymnasium -v4 forward/control reward and the qpos[1:], qvel observation.
#pragma once

#include "obspace/tasks/task.h"

namespace obspace {

// Checks the planar root: rootx, rootz, rooty at qpos 0, 1, 2.
void RequirePlanarRoot(const mjModel& m, std::string_view task);

// forward_weight * x_velocity - ctrl_weight * |a|^2 (+ healthy_reward when > 0),
// recorded as the terms "forward", "healthy", "ctrl_cost".
double ForwardCtrlReward(const StepContext& ctx, double forward_weight, double ctrl_weight,
                         double healthy_reward, StepInfo& info);

// Gym's observation with x excluded: qpos[1:nq], then qvel (clipped to
// [-vel_clip, vel_clip] when vel_clip > 0).
void PlanarObservation(const mjModel& m, const mjData& d, double vel_clip, float* out);

// Labels of PlanarObservation: qpos[<joint>] for qpos[1:], then qvel[<joint>].
std::vector<std::string> PlanarObservationLabels(const mjModel& m);

// Adds U(-scale, scale) to every qpos and qvel entry (qpos draws first, as Gym).
void AddUniformNoise(const mjModel& m, mjData& d, Rng& rng, double scale);

// Adds U(-qpos_scale, qpos_scale) to qpos and qvel_scale * N(0, 1) to qvel.
void AddUniformNormalNoise(const mjModel& m, mjData& d, Rng& rng, double qpos_scale,
                           double qvel_scale);

}  // namespace obspace
