// Walker2d-v4: the model facts of gym-tasks.md (incl. the left-foot friction
// asymmetry), reward, termination, observation, free fall and action clamping.
#include "obspace/tasks/registry.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/util/rng.h"
#include "common/gym_reference_tasks.h"
#include "common/task_test_util.h"

namespace obspace {
namespace {

using reference::Walker2dIsHealthy;  // Gym's health test, transcribed

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kTimestep = 0.002;
constexpr int kFrameSkip = 4;
constexpr double kDt = kTimestep * kFrameSkip;
constexpr double kGravity = 9.81;
constexpr double kCtrlWeight = 1e-3;

std::shared_ptr<const TaskModel> Walker() {
  static const std::shared_ptr<const TaskModel> task = TaskModel::Load("walker2d");
  return task;
}

void SetState(Env& env, const std::vector<double>& qpos, const std::vector<double>& qvel) {
  EnvState s = env.SaveState();
  s.qpos = qpos;
  s.qvel = qvel;
  env.RestoreState(s);
}

TEST(Walker2dModel, SizesOptionsAndSpec) {
  const auto task = Walker();
  const mjModel& m = task->model();
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 9);
  EXPECT_EQ(m.nu, 6);
  EXPECT_EQ(m.opt.timestep, kTimestep);
  EXPECT_EQ(m.opt.integrator, mjINT_RK4);
  EXPECT_EQ(m.opt.gravity[0], 0.0);
  EXPECT_EQ(m.opt.gravity[1], 0.0);
  EXPECT_EQ(m.opt.gravity[2], -kGravity);
  EXPECT_EQ(task->spec().frame_skip, kFrameSkip);
  EXPECT_EQ(task->spec().max_episode_steps, 1000);
  EXPECT_DOUBLE_EQ(task->dt(), kDt);
  EXPECT_EQ(task->default_obs_dim(), 17);
  Env env(task);
  EXPECT_EQ(env.obs_dim(), 17);
}

TEST(Walker2dModel, Joints) {
  const mjModel& m = Walker()->model();
  ASSERT_EQ(m.njnt, 9);
  struct Root {
    const char* name;
    int type;
  };
  const Root roots[] = {{"rootx", mjJNT_SLIDE}, {"rootz", mjJNT_SLIDE}, {"rooty", mjJNT_HINGE}};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(roots[i].name);
    const int j = mj_name2id(&m, mjOBJ_JOINT, roots[i].name);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m.jnt_type[j], roots[i].type);
    EXPECT_EQ(m.jnt_qposadr[j], i);
    EXPECT_FALSE(m.jnt_limited[j]);
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.0);
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 0.0);
    EXPECT_EQ(m.jnt_stiffness[j], 0.0);
  }
  EXPECT_EQ(m.qpos0[1], 1.25);  // rootz ref: qpos[1] is the absolute height

  struct Leg {
    const char* name;
    double lo_deg, hi_deg;
  };
  const Leg legs[] = {{"thigh_joint", -150, 0},     {"leg_joint", -150, 0},
                      {"foot_joint", -45, 45},      {"thigh_left_joint", -150, 0},
                      {"leg_left_joint", -150, 0},  {"foot_left_joint", -45, 45}};
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(legs[i].name);
    const int j = mj_name2id(&m, mjOBJ_JOINT, legs[i].name);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m.jnt_qposadr[j], 3 + i);
    EXPECT_TRUE(m.jnt_limited[j]);
    EXPECT_NEAR(m.jnt_range[2 * j], legs[i].lo_deg * kDeg, 1e-12);
    EXPECT_NEAR(m.jnt_range[2 * j + 1], legs[i].hi_deg * kDeg, 1e-12);
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.01);
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 0.1);
    EXPECT_EQ(m.jnt_stiffness[j], 0.0);
    EXPECT_EQ(m.jnt_axis[3 * j + 1], -1.0);
    // Actuator i drives this joint, in the doc's order.
    EXPECT_EQ(m.actuator_trnid[2 * i], j);
    EXPECT_EQ(m.actuator_gear[6 * i], 100.0);
    EXPECT_TRUE(m.actuator_ctrllimited[i]);
    EXPECT_EQ(m.actuator_ctrlrange[2 * i], -1.0);
    EXPECT_EQ(m.actuator_ctrlrange[2 * i + 1], 1.0);
  }
}

TEST(Walker2dModel, GeomsFrictionsAndMasses) {
  const mjModel& m = Walker()->model();
  ASSERT_EQ(m.ngeom, 8);  // floor + 7 capsules; sites add none
  const int floor = mj_name2id(&m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m.geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m.geom_conaffinity[floor], 1);
  EXPECT_EQ(m.geom_friction[3 * floor], 0.7);

  struct CapsuleFact {
    const char* geom;
    const char* body;
    double radius, length, friction;
  };
  const CapsuleFact caps[] = {
      {"torso_geom", "torso", 0.05, 0.4, 0.9},
      {"thigh_geom", "thigh", 0.05, 0.45, 0.9},
      {"leg_geom", "leg", 0.04, 0.5, 0.9},
      {"foot_geom", "foot", 0.06, 0.2, 0.9},
      {"thigh_left_geom", "thigh_left", 0.05, 0.45, 0.9},
      {"leg_left_geom", "leg_left", 0.04, 0.5, 0.9},
      {"foot_left_geom", "foot_left", 0.06, 0.2, 1.9},  // the -v4 asymmetry
  };
  for (const CapsuleFact& c : caps) {
    SCOPED_TRACE(c.geom);
    const int g = mj_name2id(&m, mjOBJ_GEOM, c.geom);
    const int b = mj_name2id(&m, mjOBJ_BODY, c.body);
    ASSERT_GE(g, 0);
    ASSERT_GE(b, 0);
    EXPECT_EQ(m.geom_bodyid[g], b);
    EXPECT_EQ(m.geom_type[g], mjGEOM_CAPSULE);
    EXPECT_NEAR(m.geom_size[3 * g], c.radius, 1e-12);
    EXPECT_NEAR(m.geom_size[3 * g + 1], c.length / 2, 1e-12);
    EXPECT_EQ(m.geom_friction[3 * g], c.friction);
    EXPECT_EQ(m.geom_friction[3 * g + 1], 0.1);
    EXPECT_EQ(m.geom_friction[3 * g + 2], 0.1);
    // Bodies collide with the floor only.
    EXPECT_EQ(m.geom_contype[g], 1);
    EXPECT_EQ(m.geom_conaffinity[g], 0);
    EXPECT_EQ(m.geom_condim[g], 3);
    EXPECT_NEAR(m.body_mass[b], 1000.0 * CapsuleVolume(c.radius, c.length),
                1e-9 * m.body_mass[b]);
  }
}

TEST(Walker2dModel, ToeAndHeelSitesAtFootEnds) {
  const mjModel& m = Walker()->model();
  ASSERT_EQ(m.nsite, 5);  // imu + toe/heel on each foot
  DataPtr d = MakeData(&m);
  mj_forward(&m, d.get());
  struct Foot {
    const char* geom;
    const char* body;
    const char* toe;
    const char* heel;
  };
  const Foot feet[] = {{"foot_geom", "foot", "foot_toe", "foot_heel"},
                       {"foot_left_geom", "foot_left", "foot_left_toe", "foot_left_heel"}};
  for (const Foot& f : feet) {
    SCOPED_TRACE(f.geom);
    const int g = mj_name2id(&m, mjOBJ_GEOM, f.geom);
    const int b = mj_name2id(&m, mjOBJ_BODY, f.body);
    const int toe = mj_name2id(&m, mjOBJ_SITE, f.toe);
    const int heel = mj_name2id(&m, mjOBJ_SITE, f.heel);
    ASSERT_GE(toe, 0);
    ASSERT_GE(heel, 0);
    EXPECT_EQ(m.site_bodyid[toe], b);
    EXPECT_EQ(m.site_bodyid[heel], b);
    const double h = m.geom_size[3 * g + 1];
    double a[3], c[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = d->geom_xpos[3 * g + k] + h * d->geom_xmat[9 * g + 3 * k + 2];
      c[k] = d->geom_xpos[3 * g + k] - h * d->geom_xmat[9 * g + 3 * k + 2];
    }
    // Facing +x: the toe is the front (+x) end, the heel the back end.
    const double* front = a[0] > c[0] ? a : c;
    const double* back = a[0] > c[0] ? c : a;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(d->site_xpos[3 * toe + k], front[k], 1e-12);
      EXPECT_NEAR(d->site_xpos[3 * heel + k], back[k], 1e-12);
    }
    // Gym's global coordinates: the foot spans x in [0, .2] at z = .1.
    EXPECT_NEAR(front[0], 0.2, 1e-12);
    EXPECT_NEAR(back[0], 0.0, 1e-12);
    EXPECT_NEAR(front[2], 0.1, 1e-12);
  }
}

TEST(Walker2dTask, ObservationIsQposTailAndClippedQvel) {
  Env env(Walker());
  env.Reset(7);
  const mjModel& m = env.model();
  std::vector<double> qpos(env.data().qpos, env.data().qpos + m.nq);
  SetState(env, qpos, {-14.0, 11.0, 0.3, 30.0, -30.0, 2.0, -25.0, 25.0, -1.0});
  const StepResult r = env.Step(std::vector<float>{0.1f, -0.2f, 0.3f, -0.4f, 0.5f, -0.6f});
  const mjData& d = env.data();
  ASSERT_EQ(r.observation.size(), 17u);
  int clipped = 0;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r.observation[i], static_cast<float>(d.qpos[i + 1])) << i;
  for (int i = 0; i < 9; ++i) {
    EXPECT_EQ(r.observation[8 + i], static_cast<float>(std::clamp(d.qvel[i], -10.0, 10.0))) << i;
    if (std::abs(d.qvel[i]) > 10.0) ++clipped;
  }
  EXPECT_GT(clipped, 0) << "the state should exercise the velocity clip";
}

TEST(Walker2dTask, RewardAndTerminationFormulas) {
  Env env(Walker());
  env.Reset(4);
  Rng rng(77);
  int terminal_steps = 0;
  for (int step = 0; step < 400; ++step) {
    const std::vector<float> a = RandomAction(rng, 6, -1.5, 1.5);
    const double x_before = env.data().qpos[0];
    const StepResult r = env.Step(a);
    const double x_after = env.data().qpos[0];
    const double vx = (x_after - x_before) / kDt;
    EXPECT_NEAR(r.info.x_velocity, vx, 1e-9);
    EXPECT_NEAR(r.reward, vx + 1.0 - kCtrlWeight * SumSquares(a), 1e-9);
    EXPECT_EQ(r.info.Term("healthy"), 1.0);
    EXPECT_NEAR(r.info.Term("ctrl_cost"), -kCtrlWeight * SumSquares(a), 1e-12);
    double sum = 0.0;
    for (int i = 0; i < r.info.num_reward_terms; ++i) sum += r.info.reward_terms[i].value;
    EXPECT_NEAR(sum, r.reward, 1e-12);
    const double z = env.data().qpos[1], angle = env.data().qpos[2];
    EXPECT_EQ(r.terminated, !(0.8 < z && z < 2.0 && -1.0 < angle && angle < 1.0));
    if (r.terminated || r.truncated) {
      terminal_steps += r.terminated;
      env.Reset();
    }
  }
  EXPECT_GT(terminal_steps, 0);
}

TEST(Walker2dTask, HealthBoundariesAreStrict) {
  const mjModel& m = Walker()->model();
  DataPtr d = MakeData(&m);
  auto healthy = [&](auto set) {
    mj_resetData(&m, d.get());
    set(*d);
    return Walker2dIsHealthy(*d);
  };
  EXPECT_TRUE(healthy([](mjData&) {}));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[1] = 0.8; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[1] = 0.8 + 1e-9; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[1] = 2.0; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[1] = 2.0 - 1e-9; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[2] = 1.0; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[2] = -1.0; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[2] = 1.0 - 1e-9; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[2] = -1.0 + 1e-9; }));
  // Walker2d has no state-range test (unlike Hopper).
  EXPECT_TRUE(healthy([](mjData& x) { x.qvel[0] = 500.0; }));
}

// Free fall from rest without contact: qvel[1] = -g t, drop = g t^2 / 2.
TEST(Walker2dTask, FreeFallMatchesKinematics) {
  Env env(Walker());
  env.Reset(1);
  const mjModel& m = env.model();
  const std::vector<double> q0 = {0.0, 1.25 + 0.5, -0.05, -0.3, -0.3, 0.1, -0.2, -0.4, -0.1};
  SetState(env, q0, std::vector<double>(m.nv, 0.0));
  const std::vector<float> zero(6, 0.0f);
  for (int k = 1; k <= 20; ++k) {
    env.Step(zero);
    const mjData& d = env.data();
    ASSERT_EQ(d.ncon, 0) << "step " << k << " touched the floor";
    const double t = k * kDt;
    EXPECT_NEAR(d.qvel[1], -kGravity * t, 1e-6 * kGravity * t) << k;
    const double drop = 0.5 * kGravity * t * t;
    EXPECT_NEAR(q0[1] - d.qpos[1], drop, 1e-6 * drop) << k;
    for (int i = 0; i < m.nv; ++i) {
      if (i == 1) continue;
      EXPECT_NEAR(d.qvel[i], 0.0, 1e-9) << "dof " << i << " step " << k;
      EXPECT_NEAR(d.qpos[i], q0[i], 1e-9) << "dof " << i << " step " << k;
    }
  }
}

TEST(Walker2dTask, ActionIsClampedByMujocoButCostIsNot) {
  Env env(Walker());
  env.Reset(8);
  const EnvState start = env.SaveState();
  const std::vector<float> big(6, 5.0f), clamped(6, 1.0f);
  const StepResult rb = env.Step(big);
  const double reward_big = rb.reward;
  const std::vector<double> qpos_big(env.data().qpos, env.data().qpos + env.model().nq);
  env.RestoreState(start);
  const StepResult rc = env.Step(clamped);
  for (int i = 0; i < env.model().nq; ++i) EXPECT_EQ(env.data().qpos[i], qpos_big[i]) << i;
  // Each of the 6 terms differs by 1e-3 * (25 - 1).
  EXPECT_NEAR(reward_big - rc.reward, -kCtrlWeight * (25.0 - 1.0) * 6, 1e-12);
}

TEST(Walker2dTask, ResetNoiseIsUniformFiveMillis) {
  Env env(Walker());
  const mjModel& m = env.model();
  constexpr double kScale = 5e-3;
  constexpr int kResets = 1000;
  env.Reset(99);
  std::vector<double> lo(m.nq + m.nv, 1.0), hi(m.nq + m.nv, -1.0);
  for (int n = 0; n < kResets; ++n) {
    if (n > 0) env.Reset();
    const mjData& d = env.data();
    for (int i = 0; i < m.nq + m.nv; ++i) {
      const double dev = i < m.nq ? d.qpos[i] - m.qpos0[i] : d.qvel[i - m.nq];
      EXPECT_GT(dev, -kScale);
      EXPECT_LT(dev, kScale);
      lo[i] = std::min(lo[i], dev);
      hi[i] = std::max(hi[i], dev);
    }
  }
  for (int i = 0; i < m.nq + m.nv; ++i) {
    EXPECT_LT(lo[i], -0.95 * kScale) << i;
    EXPECT_GT(hi[i], 0.95 * kScale) << i;
  }
}

}  // namespace
}  // namespace obspace
