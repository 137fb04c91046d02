// HalfCheetah-v4: model facts (settotalmass 14, per-joint springs), the
// unclipped observation, reward, no termination, truncation and reset noise.
#include "obspace/tasks/registry.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/util/rng.h"
#include "common/task_test_util.h"

namespace obspace {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTimestep = 0.01;
constexpr int kFrameSkip = 5;
constexpr double kDt = kTimestep * kFrameSkip;
constexpr double kCtrlWeight = 0.1;
constexpr double kRadius = 0.046;

std::shared_ptr<const TaskModel> Cheetah() {
  static const std::shared_ptr<const TaskModel> task = TaskModel::Load("half_cheetah");
  return task;
}

TEST(HalfCheetahModel, SizesOptionsAndSpec) {
  const auto task = Cheetah();
  const mjModel& m = task->model();
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 9);
  EXPECT_EQ(m.nu, 6);
  EXPECT_EQ(m.opt.timestep, kTimestep);
  EXPECT_EQ(m.opt.integrator, mjINT_EULER);
  EXPECT_EQ(m.opt.gravity[0], 0.0);
  EXPECT_EQ(m.opt.gravity[1], 0.0);
  EXPECT_EQ(m.opt.gravity[2], -9.81);
  EXPECT_EQ(task->spec().frame_skip, kFrameSkip);
  EXPECT_EQ(task->spec().max_episode_steps, 1000);
  EXPECT_DOUBLE_EQ(task->dt(), kDt);
  EXPECT_EQ(task->default_obs_dim(), 17);
}

TEST(HalfCheetahModel, JointsSpringsAndActuators) {
  const mjModel& m = Cheetah()->model();
  ASSERT_EQ(m.njnt, 9);
  const char* roots[] = {"rootx", "rootz", "rooty"};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(roots[i]);
    const int j = mj_name2id(&m, mjOBJ_JOINT, roots[i]);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m.jnt_qposadr[j], i);
    EXPECT_EQ(m.jnt_type[j], i < 2 ? mjJNT_SLIDE : mjJNT_HINGE);
    EXPECT_FALSE(m.jnt_limited[j]);
    EXPECT_EQ(m.jnt_stiffness[j], 0.0);
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 0.0);
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.0);
  }
  // rootz is relative: qpos0 is all zero and the torso sits at z = 0.7.
  for (int i = 0; i < m.nq; ++i) EXPECT_EQ(m.qpos0[i], 0.0) << i;

  struct Leg {
    const char* name;
    double lo, hi, stiffness, damping, gear;
  };
  // Radians (compiler angle="radian"), actuators in the same order.
  const Leg legs[] = {
      {"bthigh", -0.52, 1.05, 240, 6, 120},   {"bshin", -0.785, 0.785, 180, 4.5, 90},
      {"bfoot", -0.4, 0.785, 120, 3, 60},     {"fthigh", -1.0, 0.7, 180, 4.5, 120},
      {"fshin", -1.2, 0.87, 120, 3, 60},      {"ffoot", -0.5, 0.5, 60, 1.5, 30},
  };
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(legs[i].name);
    const int j = mj_name2id(&m, mjOBJ_JOINT, legs[i].name);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m.jnt_qposadr[j], 3 + i);
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m.jnt_axis[3 * j + 1], 1.0);
    EXPECT_TRUE(m.jnt_limited[j]);
    EXPECT_EQ(m.jnt_range[2 * j], legs[i].lo);
    EXPECT_EQ(m.jnt_range[2 * j + 1], legs[i].hi);
    EXPECT_EQ(m.jnt_stiffness[j], legs[i].stiffness);
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], legs[i].damping);
    EXPECT_EQ(m.dof_armature[m.jnt_dofadr[j]], 0.1);
    EXPECT_EQ(m.jnt_solimp[mjNIMP * j + 0], 0.0);
    EXPECT_EQ(m.jnt_solimp[mjNIMP * j + 1], 0.8);
    EXPECT_EQ(m.jnt_solimp[mjNIMP * j + 2], 0.03);
    EXPECT_EQ(m.jnt_solref[mjNREF * j + 0], 0.02);
    EXPECT_EQ(m.jnt_solref[mjNREF * j + 1], 1.0);
    EXPECT_EQ(m.actuator_trnid[2 * i], j);
    EXPECT_EQ(m.actuator_gear[6 * i], legs[i].gear);
    EXPECT_TRUE(m.actuator_ctrllimited[i]);
    EXPECT_EQ(m.actuator_ctrlrange[2 * i], -1.0);
    EXPECT_EQ(m.actuator_ctrlrange[2 * i + 1], 1.0);
  }
}

TEST(HalfCheetahModel, GeomsAndTotalMass) {
  const mjModel& m = Cheetah()->model();
  ASSERT_EQ(m.ngeom, 9);  // floor, torso, head, 6 limb capsules
  struct CapsuleFact {
    const char* geom;
    const char* body;
    double half_length;
  };
  const CapsuleFact caps[] = {
      {"torso", "torso", 0.5},    {"head", "torso", 0.15},    {"bthigh", "bthigh", 0.145},
      {"bshin", "bshin", 0.15},   {"bfoot", "bfoot", 0.094},  {"fthigh", "fthigh", 0.133},
      {"fshin", "fshin", 0.106},  {"ffoot", "ffoot", 0.07},
  };
  std::vector<double> body_volume(m.nbody, 0.0);
  double total_volume = 0.0;
  for (const CapsuleFact& c : caps) {
    SCOPED_TRACE(c.geom);
    const int g = mj_name2id(&m, mjOBJ_GEOM, c.geom);
    const int b = mj_name2id(&m, mjOBJ_BODY, c.body);
    ASSERT_GE(g, 0);
    ASSERT_GE(b, 0);
    EXPECT_EQ(m.geom_bodyid[g], b);
    EXPECT_EQ(m.geom_type[g], mjGEOM_CAPSULE);
    EXPECT_NEAR(m.geom_size[3 * g], kRadius, 1e-12);
    EXPECT_NEAR(m.geom_size[3 * g + 1], c.half_length, 1e-12);
    const double v = CapsuleVolume(kRadius, 2 * c.half_length);
    body_volume[b] += v;
    total_volume += v;
  }
  for (int g = 0; g < m.ngeom; ++g) {
    SCOPED_TRACE(g);
    const bool is_floor = m.geom_type[g] == mjGEOM_PLANE;
    EXPECT_EQ(m.geom_friction[3 * g], 0.4);
    EXPECT_EQ(m.geom_condim[g], 3);
    EXPECT_EQ(m.geom_contype[g], 1);
    EXPECT_EQ(m.geom_conaffinity[g], is_floor ? 1 : 0);
    EXPECT_EQ(m.geom_solimp[mjNIMP * g + 0], 0.0);
    EXPECT_EQ(m.geom_solimp[mjNIMP * g + 1], 0.8);
    EXPECT_EQ(m.geom_solimp[mjNIMP * g + 2], 0.01);
    EXPECT_EQ(m.geom_solref[mjNREF * g], 0.02);
  }
  // settotalmass 14 rescales the density-1000 masses uniformly.
  double total = 0.0;
  for (int b = 0; b < m.nbody; ++b) total += m.body_mass[b];
  EXPECT_NEAR(total, 14.0, 1e-9);
  for (int b = 1; b < m.nbody; ++b)
    EXPECT_NEAR(m.body_mass[b], 14.0 * body_volume[b] / total_volume, 1e-9) << b;
}

TEST(HalfCheetahModel, TorsoHeightAndFootTipSites) {
  const mjModel& m = Cheetah()->model();
  DataPtr d = MakeData(&m);
  mj_forward(&m, d.get());
  EXPECT_NEAR(d->xpos[3 * mj_name2id(&m, mjOBJ_BODY, "torso") + 2], 0.7, 1e-12);
  struct Tip {
    const char* site;
    const char* geom;
  };
  for (const Tip& t : {Tip{"bfoot_tip", "bfoot"}, Tip{"ffoot_tip", "ffoot"}}) {
    SCOPED_TRACE(t.site);
    const int s = mj_name2id(&m, mjOBJ_SITE, t.site);
    const int g = mj_name2id(&m, mjOBJ_GEOM, t.geom);
    ASSERT_GE(s, 0);
    ASSERT_GE(g, 0);
    EXPECT_EQ(m.site_bodyid[s], m.geom_bodyid[g]);
    // The lower end of the foot capsule (the XML rounds it to 1e-4).
    const double h = m.geom_size[3 * g + 1];
    double a[3], c[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = d->geom_xpos[3 * g + k] + h * d->geom_xmat[9 * g + 3 * k + 2];
      c[k] = d->geom_xpos[3 * g + k] - h * d->geom_xmat[9 * g + 3 * k + 2];
    }
    const double* low = a[2] < c[2] ? a : c;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(d->site_xpos[3 * s + k], low[k], 1e-4) << k;
  }
}

TEST(HalfCheetahTask, ObservationIsUnclipped) {
  Env env(Cheetah());
  env.Reset(3);
  const mjModel& m = env.model();
  EnvState s = env.SaveState();
  s.qvel = {20.0, 0.0, -15.0, 12.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  env.RestoreState(s);
  const StepResult r = env.Step(std::vector<float>(6, 0.0f));
  const mjData& d = env.data();
  ASSERT_EQ(r.observation.size(), 17u);
  int beyond = 0;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(r.observation[i], static_cast<float>(d.qpos[i + 1])) << i;
  for (int i = 0; i < m.nv; ++i) {
    EXPECT_EQ(r.observation[8 + i], static_cast<float>(d.qvel[i])) << i;
    if (std::abs(d.qvel[i]) > 10.0) ++beyond;
  }
  EXPECT_GT(beyond, 0) << "a velocity beyond 10 should appear unclipped";
}

// One full episode: reward formula every step, never terminated, truncated
// exactly at step 1000, and no step after the end.
TEST(HalfCheetahTask, RewardNoTerminationTruncationAt1000) {
  Env env(Cheetah());
  env.Reset(17);
  Rng rng(5);
  for (int step = 1; step <= 1000; ++step) {
    const std::vector<float> a = RandomAction(rng, 6, -1.0, 1.0);
    const double x_before = env.data().qpos[0];
    const StepResult r = env.Step(a);
    const double vx = (env.data().qpos[0] - x_before) / kDt;
    ASSERT_NEAR(r.reward, vx - kCtrlWeight * SumSquares(a), 1e-9) << step;
    ASSERT_EQ(r.info.Term("healthy"), 0.0);
    ASSERT_NEAR(r.info.Term("forward") + r.info.Term("ctrl_cost"), r.reward, 1e-12);
    ASSERT_FALSE(r.terminated) << step;
    ASSERT_EQ(r.truncated, step == 1000) << step;
    ASSERT_FALSE(r.info.unstable);
  }
  EXPECT_EQ(env.elapsed_steps(), 1000);
  EXPECT_THROW(env.Step(std::vector<float>(6, 0.0f)), std::logic_error);
}

TEST(HalfCheetahTask, ActionIsClampedByMujocoButCostIsNot) {
  Env env(Cheetah());
  env.Reset(8);
  const EnvState start = env.SaveState();
  const double reward_big = env.Step(std::vector<float>(6, -5.0f)).reward;
  const std::vector<double> qpos_big(env.data().qpos, env.data().qpos + env.model().nq);
  env.RestoreState(start);
  const double reward_clamped = env.Step(std::vector<float>(6, -1.0f)).reward;
  for (int i = 0; i < env.model().nq; ++i) EXPECT_EQ(env.data().qpos[i], qpos_big[i]) << i;
  EXPECT_NEAR(reward_big - reward_clamped, -kCtrlWeight * (25.0 - 1.0) * 6, 1e-12);
}

TEST(HalfCheetahTask, ResetNoiseUniformQposNormalQvel) {
  Env env(Cheetah());
  const mjModel& m = env.model();
  constexpr double kScale = 0.1;
  constexpr int kResets = 2000;
  env.Reset(31);
  std::vector<double> lo(m.nq, 1.0), hi(m.nq, -1.0);
  double vsum = 0.0, vsq = 0.0;
  int beyond_two_sigma = 0;
  for (int n = 0; n < kResets; ++n) {
    if (n > 0) env.Reset();
    const mjData& d = env.data();
    for (int i = 0; i < m.nq; ++i) {
      const double dev = d.qpos[i] - m.qpos0[i];
      EXPECT_GT(dev, -kScale);
      EXPECT_LT(dev, kScale);
      lo[i] = std::min(lo[i], dev);
      hi[i] = std::max(hi[i], dev);
    }
    for (int i = 0; i < m.nv; ++i) {
      vsum += d.qvel[i];
      vsq += d.qvel[i] * d.qvel[i];
      beyond_two_sigma += std::abs(d.qvel[i]) > 2 * kScale;
    }
  }
  for (int i = 0; i < m.nq; ++i) {
    EXPECT_LT(lo[i], -0.95 * kScale) << i;
    EXPECT_GT(hi[i], 0.95 * kScale) << i;
  }
  const double n = static_cast<double>(kResets) * m.nv;
  const double mean = vsum / n;
  const double sd = std::sqrt(vsq / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.005);
  EXPECT_NEAR(sd, kScale, 0.05 * kScale);
  // Normal, not uniform: P(|v| > 2 sigma) = 4.55%.
  EXPECT_NEAR(beyond_two_sigma / n, 0.0455, 0.01);
}

}  // namespace
}  // namespace obspace
