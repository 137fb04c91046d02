// InvertedDoublePendulum-v4: model facts, tip kinematics, the 11-dim
// observation, the reward and the z_tip <= 1 termination (exactly at the
// boundary, in a gravity-free copy of the model where nothing moves).
#include "obspace/tasks/registry.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/util/rng.h"
#include "common/task_test_util.h"

namespace obspace {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kPole = 0.6;  // length of each pole

std::shared_ptr<const TaskModel> Idp() {
  static const std::shared_ptr<const TaskModel> task = TaskModel::Load("inverted_double_pendulum");
  return task;
}

double Clip(double v) { return std::clamp(v, -10.0, 10.0); }

// The reward of gym-tasks.md from the tip position and the pole velocities.
double ExpectedReward(double x_tip, double z_tip, double v1, double v2) {
  return 10.0 - (0.01 * x_tip * x_tip + (z_tip - 2.0) * (z_tip - 2.0)) -
         (1e-3 * v1 * v1 + 5e-3 * v2 * v2);
}

void ExpectObservation(std::span<const float> obs, const mjData& d) {
  ASSERT_EQ(obs.size(), 11u);
  EXPECT_EQ(obs[0], static_cast<float>(d.qpos[0]));
  EXPECT_EQ(obs[1], static_cast<float>(std::sin(d.qpos[1])));
  EXPECT_EQ(obs[2], static_cast<float>(std::sin(d.qpos[2])));
  EXPECT_EQ(obs[3], static_cast<float>(std::cos(d.qpos[1])));
  EXPECT_EQ(obs[4], static_cast<float>(std::cos(d.qpos[2])));
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(obs[5 + i], static_cast<float>(Clip(d.qvel[i]))) << i;
    EXPECT_EQ(obs[8 + i], static_cast<float>(Clip(d.qfrc_constraint[i]))) << i;
  }
}

TEST(InvertedDoublePendulumModel, SizesOptionsAndSpec) {
  const auto task = Idp();
  const mjModel& m = task->model();
  EXPECT_EQ(m.nq, 3);
  EXPECT_EQ(m.nv, 3);
  EXPECT_EQ(m.nu, 1);
  EXPECT_EQ(m.opt.timestep, 0.01);
  EXPECT_EQ(m.opt.integrator, mjINT_RK4);
  EXPECT_EQ(m.opt.gravity[0], 1e-5);  // breaks the symmetry
  EXPECT_EQ(m.opt.gravity[1], 0.0);
  EXPECT_EQ(m.opt.gravity[2], -9.81);
  EXPECT_EQ(task->spec().frame_skip, 5);
  EXPECT_EQ(task->spec().max_episode_steps, 1000);
  EXPECT_DOUBLE_EQ(task->dt(), 0.01 * 5);
  EXPECT_EQ(task->default_obs_dim(), 11);
}

TEST(InvertedDoublePendulumModel, JointsActuatorGeomsSite) {
  const mjModel& m = Idp()->model();
  ASSERT_EQ(m.njnt, 3);
  const int slider = mj_name2id(&m, mjOBJ_JOINT, "slider");
  const int hinge = mj_name2id(&m, mjOBJ_JOINT, "hinge");
  const int hinge2 = mj_name2id(&m, mjOBJ_JOINT, "hinge2");
  ASSERT_GE(slider, 0);
  ASSERT_GE(hinge, 0);
  ASSERT_GE(hinge2, 0);
  EXPECT_EQ(m.jnt_type[slider], mjJNT_SLIDE);
  EXPECT_EQ(m.jnt_axis[3 * slider], 1.0);
  EXPECT_TRUE(m.jnt_limited[slider]);
  EXPECT_EQ(m.jnt_range[2 * slider], -1.0);
  EXPECT_EQ(m.jnt_range[2 * slider + 1], 1.0);
  EXPECT_EQ(m.jnt_margin[slider], 0.01);
  for (int j : {hinge, hinge2}) {
    EXPECT_EQ(m.jnt_type[j], mjJNT_HINGE);
    EXPECT_EQ(m.jnt_axis[3 * j + 1], 1.0);
    EXPECT_FALSE(m.jnt_limited[j]);
  }
  for (int j : {slider, hinge, hinge2}) {
    EXPECT_EQ(m.jnt_qposadr[j], j == slider ? 0 : j == hinge ? 1 : 2);
    EXPECT_EQ(m.dof_damping[m.jnt_dofadr[j]], 0.05);
  }
  // hinge2 sits on pole 2, a child of pole 1: relative angle.
  const int pole = mj_name2id(&m, mjOBJ_BODY, "pole");
  const int pole2 = mj_name2id(&m, mjOBJ_BODY, "pole2");
  EXPECT_EQ(m.jnt_bodyid[hinge2], pole2);
  EXPECT_EQ(m.body_parentid[pole2], pole);

  EXPECT_EQ(m.actuator_trnid[0], slider);
  EXPECT_EQ(m.actuator_gear[0], 500.0);
  EXPECT_TRUE(m.actuator_ctrllimited[0]);
  EXPECT_EQ(m.actuator_ctrlrange[0], -1.0);
  EXPECT_EQ(m.actuator_ctrlrange[1], 1.0);

  ASSERT_EQ(m.ngeom, 5);  // floor, rail, cart, two poles
  for (int g = 0; g < m.ngeom; ++g) {
    EXPECT_EQ(m.geom_contype[g], 0) << g;  // nothing collides
    EXPECT_EQ(m.geom_friction[3 * g], 1.0) << g;
  }
  const int floor = mj_name2id(&m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m.geom_pos[3 * floor + 2], -3.0);
  struct CapsuleFact {
    const char* name;
    double radius, half;
  };
  for (const CapsuleFact& c : {CapsuleFact{"rail", 0.02, 1.0}, CapsuleFact{"cart", 0.1, 0.1},
                               CapsuleFact{"cpole", 0.045, 0.3}, CapsuleFact{"cpole2", 0.045, 0.3}}) {
    const int g = mj_name2id(&m, mjOBJ_GEOM, c.name);
    ASSERT_GE(g, 0) << c.name;
    EXPECT_NEAR(m.geom_size[3 * g], c.radius, 1e-12) << c.name;
    EXPECT_NEAR(m.geom_size[3 * g + 1], c.half, 1e-12) << c.name;
  }
  const int cart = mj_name2id(&m, mjOBJ_BODY, "cart");
  EXPECT_NEAR(m.body_mass[cart], 1000 * CapsuleVolume(0.1, 0.2), 1e-9);
  EXPECT_NEAR(m.body_mass[pole], 1000 * CapsuleVolume(0.045, 0.6), 1e-9);
  EXPECT_NEAR(m.body_mass[pole2], 1000 * CapsuleVolume(0.045, 0.6), 1e-9);

  ASSERT_EQ(m.nsite, 1);  // the tip only: no contact sensors for this task
  const int tip = mj_name2id(&m, mjOBJ_SITE, "tip");
  ASSERT_GE(tip, 0);
  EXPECT_EQ(m.site_bodyid[tip], pole2);
}

TEST(InvertedDoublePendulumTask, TipKinematics) {
  Env env(Idp());
  const int tip = mj_name2id(&env.model(), mjOBJ_SITE, "tip");
  env.Reset(0);
  for (int n = 0; n < 20; ++n) {
    env.Reset();
    const mjData& d = env.data();
    const double q1 = d.qpos[1], q12 = d.qpos[1] + d.qpos[2];
    EXPECT_NEAR(d.site_xpos[3 * tip], d.qpos[0] + kPole * std::sin(q1) + kPole * std::sin(q12),
                1e-12);
    EXPECT_NEAR(d.site_xpos[3 * tip + 1], 0.0, 1e-12);
    EXPECT_NEAR(d.site_xpos[3 * tip + 2], kPole * std::cos(q1) + kPole * std::cos(q12), 1e-12);
  }
}

TEST(InvertedDoublePendulumTask, Observation) {
  Env env(Idp());
  ExpectObservation(env.Reset(4), env.data());
  // Cart driven into its limit, fast poles: exercises both clips.
  EnvState s = env.SaveState();
  s.qpos = {0.98, 0.1, -0.1};
  s.qvel = {4.0, 15.0, -14.0};
  env.RestoreState(s);
  const StepResult r = env.Step(std::vector<float>{1.0f});
  ExpectObservation(r.observation, env.data());
  const mjData& d = env.data();
  EXPECT_GT(std::max({std::abs(d.qvel[0]), std::abs(d.qvel[1]), std::abs(d.qvel[2])}), 10.0);
  EXPECT_GT(std::max({std::abs(d.qfrc_constraint[0]), std::abs(d.qfrc_constraint[1]),
                      std::abs(d.qfrc_constraint[2])}),
            10.0);
}

TEST(InvertedDoublePendulumTask, RewardAndTermination) {
  Env env(Idp());
  const int tip = mj_name2id(&env.model(), mjOBJ_SITE, "tip");
  env.Reset(6);
  Rng rng(1);
  int terminal = 0;
  for (int step = 0; step < 300; ++step) {
    const std::vector<float> a = {static_cast<float>(rng.Uniform(-1.0, 1.0))};
    const StepResult r = env.Step(a);
    const mjData& d = env.data();
    const double x = d.site_xpos[3 * tip], z = d.site_xpos[3 * tip + 2];
    EXPECT_NEAR(r.reward, ExpectedReward(x, z, d.qvel[1], d.qvel[2]), 1e-12);
    double sum = 0.0;
    for (int i = 0; i < r.info.num_reward_terms; ++i) sum += r.info.reward_terms[i].value;
    EXPECT_NEAR(sum, r.reward, 1e-12);
    EXPECT_EQ(r.info.Term("alive_bonus"), 10.0);
    EXPECT_EQ(r.terminated, z <= 1.0);
    ExpectObservation(r.observation, d);
    if (r.terminated || r.truncated) {
      terminal += r.terminated;
      env.Reset();
    }
  }
  EXPECT_GT(terminal, 0);  // random pushes topple it
}

// A copy of the model without gravity: at rest with zero control nothing moves,
// so the tip sits exactly where the site offset puts it.
std::shared_ptr<const TaskModel> StillModelWithTipOffset(double tip_z) {
  mjModel* m = mj_copyModel(nullptr, &Idp()->model());
  for (int k = 0; k < 3; ++k) m->opt.gravity[k] = 0.0;
  m->site_pos[3 * mj_name2id(m, mjOBJ_SITE, "tip") + 2] = tip_z;
  return TaskModel::FromModel(FindTask("inverted_double_pendulum"), ModelPtr(m, MjModelDeleter{}),
                              "test:still");
}

TEST(InvertedDoublePendulumTask, TerminatesExactlyAtTipHeightOne) {
  struct Case {
    double tip_offset;
    bool terminated;
  };
  // Upright: z_tip = 0.6 (pole 1) + offset.
  for (const Case& c : {Case{0.4, true}, Case{0.4 + 1e-9, false}, Case{0.4 - 1e-9, true}}) {
    SCOPED_TRACE(c.tip_offset);
    Env env(StillModelWithTipOffset(c.tip_offset));
    env.Reset(0);
    EnvState s = env.SaveState();
    s.qpos = {0.0, 0.0, 0.0};
    s.qvel = {0.0, 0.0, 0.0};
    env.RestoreState(s);
    const StepResult r = env.Step(std::vector<float>{0.0f});
    const int tip = mj_name2id(&env.model(), mjOBJ_SITE, "tip");
    const double z = env.data().site_xpos[3 * tip + 2];
    EXPECT_EQ(z, kPole + c.tip_offset);
    EXPECT_EQ(r.terminated, c.terminated);
    EXPECT_NEAR(r.reward, ExpectedReward(0.0, z, 0.0, 0.0), 1e-12);
  }
}

TEST(InvertedDoublePendulumTask, ActionClampedAndNoControlCost) {
  Env env(Idp());
  env.Reset(2);
  const EnvState start = env.SaveState();
  const StepResult rb = env.Step(std::vector<float>{5.0f});
  const double reward_big = rb.reward;
  const std::vector<double> qpos_big(env.data().qpos, env.data().qpos + 3);
  env.RestoreState(start);
  const StepResult rc = env.Step(std::vector<float>{1.0f});
  for (int i = 0; i < 3; ++i) EXPECT_EQ(env.data().qpos[i], qpos_big[i]) << i;
  EXPECT_EQ(reward_big, rc.reward);
}

TEST(InvertedDoublePendulumTask, ResetNoise) {
  Env env(Idp());
  const mjModel& m = env.model();
  env.Reset(77);
  double vsq = 0.0;
  std::vector<double> lo(m.nq, 1.0), hi(m.nq, -1.0);
  constexpr int kResets = 3000;
  for (int n = 0; n < kResets; ++n) {
    if (n > 0) env.Reset();
    for (int i = 0; i < m.nq; ++i) {
      const double dev = env.data().qpos[i] - m.qpos0[i];
      EXPECT_GT(dev, -0.1);
      EXPECT_LT(dev, 0.1);
      lo[i] = std::min(lo[i], dev);
      hi[i] = std::max(hi[i], dev);
    }
    for (int i = 0; i < m.nv; ++i) vsq += env.data().qvel[i] * env.data().qvel[i];
  }
  for (int i = 0; i < m.nq; ++i) {
    EXPECT_LT(lo[i], -0.095) << i;
    EXPECT_GT(hi[i], 0.095) << i;
  }
  EXPECT_NEAR(std::sqrt(vsq / (kResets * m.nv)), 0.1, 0.005);
}

}  // namespace
}  // namespace obspace
