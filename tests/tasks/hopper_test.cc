// Hopper-v4: the model facts of gym-tasks.md, the reward, termination and
// observation formulas, free fall and action clamping.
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

using reference::HopperIsHealthy;  // Gym's health test, transcribed

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kTimestep = 0.002;
constexpr int kFrameSkip = 4;
constexpr double kDt = kTimestep * kFrameSkip;
constexpr double kGravity = 9.81;
constexpr double kCtrlWeight = 1e-3;

std::shared_ptr<const TaskModel> Hopper() {
  static const std::shared_ptr<const TaskModel> task = TaskModel::Load("hopper");
  return task;
}

double Clip(double v, double lim) { return std::clamp(v, -lim, lim); }

// Puts `env` (already reset) into the given qpos/qvel.
void SetState(Env& env, const std::vector<double>& qpos, const std::vector<double>& qvel) {
  EnvState s = env.SaveState();
  s.qpos = qpos;
  s.qvel = qvel;
  env.RestoreState(s);
}

TEST(HopperModel, SizesOptionsAndSpec) {
  const auto task = Hopper();
  const mjModel& m = task->model();
  EXPECT_EQ(m.nq, 6);
  EXPECT_EQ(m.nv, 6);
  EXPECT_EQ(m.nu, 3);
  EXPECT_EQ(m.opt.timestep, kTimestep);
  EXPECT_EQ(m.opt.integrator, mjINT_RK4);
  EXPECT_EQ(m.opt.gravity[0], 0.0);
  EXPECT_EQ(m.opt.gravity[1], 0.0);
  EXPECT_EQ(m.opt.gravity[2], -kGravity);
  EXPECT_EQ(task->spec().frame_skip, kFrameSkip);
  EXPECT_EQ(task->spec().max_episode_steps, 1000);
  EXPECT_DOUBLE_EQ(task->dt(), kDt);
  EXPECT_EQ(task->default_obs_dim(), 11);
  EXPECT_EQ(task->action_dim(), 3);
  Env env(task);
  EXPECT_EQ(env.obs_dim(), 11);
}

struct JointFact {
  const char* name;
  int type;
  int qposadr;
  bool limited;
  double lo_deg, hi_deg;
  double armature, damping, stiffness;
};

TEST(HopperModel, Joints) {
  const mjModel& m = Hopper()->model();
  const JointFact facts[] = {
      {"rootx", mjJNT_SLIDE, 0, false, 0, 0, 0, 0, 0},
      {"rootz", mjJNT_SLIDE, 1, false, 0, 0, 0, 0, 0},
      {"rooty", mjJNT_HINGE, 2, false, 0, 0, 0, 0, 0},
      {"thigh_joint", mjJNT_HINGE, 3, true, -150, 0, 1, 1, 0},
      {"leg_joint", mjJNT_HINGE, 4, true, -150, 0, 1, 1, 0},
      {"foot_joint", mjJNT_HINGE, 5, true, -45, 45, 1, 1, 0},
  };
  ASSERT_EQ(m.njnt, 6);
  for (const JointFact& f : facts) {
    SCOPED_TRACE(f.name);
    const int j = mj_name2id(&m, mjOBJ_JOINT, f.name);
    ASSERT_GE(j, 0);
    EXPECT_EQ(m.jnt_type[j], f.type);
    EXPECT_EQ(m.jnt_qposadr[j], f.qposadr);
    EXPECT_EQ(m.jnt_limited[j] != 0, f.limited);
    if (f.limited) {
      // MJCF degrees are stored in radians.
      EXPECT_NEAR(m.jnt_range[2 * j], f.lo_deg * kDeg, 1e-12);
      EXPECT_NEAR(m.jnt_range[2 * j + 1], f.hi_deg * kDeg, 1e-12);
    }
    const int dof = m.jnt_dofadr[j];
    EXPECT_EQ(m.dof_armature[dof], f.armature);
    EXPECT_EQ(m.dof_damping[dof], f.damping);
    EXPECT_EQ(m.jnt_stiffness[j], f.stiffness);
  }
  // rootz has ref 1.25, so qpos[1] is the absolute torso height.
  EXPECT_EQ(m.qpos0[1], 1.25);
  for (int i = 0; i < m.nq; ++i) {
    if (i != 1) {
      EXPECT_EQ(m.qpos0[i], 0.0) << i;
    }
  }
  // The leg hinges turn about -y.
  for (const char* name : {"thigh_joint", "leg_joint", "foot_joint"}) {
    const int j = mj_name2id(&m, mjOBJ_JOINT, name);
    EXPECT_EQ(m.jnt_axis[3 * j + 1], -1.0) << name;
  }
}

TEST(HopperModel, Actuators) {
  const mjModel& m = Hopper()->model();
  const char* joints[] = {"thigh_joint", "leg_joint", "foot_joint"};
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(joints[i]);
    EXPECT_EQ(m.actuator_trntype[i], mjTRN_JOINT);
    EXPECT_EQ(m.actuator_trnid[2 * i], mj_name2id(&m, mjOBJ_JOINT, joints[i]));
    EXPECT_EQ(m.actuator_gear[6 * i], 200.0);
    EXPECT_TRUE(m.actuator_ctrllimited[i]);
    EXPECT_EQ(m.actuator_ctrlrange[2 * i], -1.0);
    EXPECT_EQ(m.actuator_ctrlrange[2 * i + 1], 1.0);
  }
}

TEST(HopperModel, GeomsAndMasses) {
  const mjModel& m = Hopper()->model();
  // Floor plus one capsule per body: the contact site adds no geom.
  ASSERT_EQ(m.ngeom, 5);
  const int floor = mj_name2id(&m, mjOBJ_GEOM, "floor");
  ASSERT_GE(floor, 0);
  EXPECT_EQ(m.geom_type[floor], mjGEOM_PLANE);
  EXPECT_EQ(m.geom_condim[floor], 3);
  EXPECT_EQ(m.geom_friction[3 * floor], 1.0);  // MuJoCo's default friction

  struct CapsuleFact {
    const char* geom;
    const char* body;
    double radius, length, friction;
  };
  const CapsuleFact caps[] = {
      {"torso_geom", "torso", 0.05, 0.4, 0.9},
      {"thigh_geom", "thigh", 0.05, 0.45, 0.9},
      {"leg_geom", "leg", 0.04, 0.5, 0.9},
      {"foot_geom", "foot", 0.06, 0.39, 2.0},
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
    EXPECT_EQ(m.geom_contype[g], 1);
    EXPECT_EQ(m.geom_conaffinity[g], 1);
    EXPECT_EQ(m.geom_condim[g], 1);
    EXPECT_EQ(m.geom_margin[g], 0.001);
    EXPECT_EQ(m.geom_solimp[mjNIMP * g + 0], 0.8);
    EXPECT_EQ(m.geom_solimp[mjNIMP * g + 1], 0.8);
    EXPECT_EQ(m.geom_solimp[mjNIMP * g + 2], 0.01);
    EXPECT_EQ(m.geom_solref[mjNREF * g + 0], 0.02);
    EXPECT_EQ(m.geom_solref[mjNREF * g + 1], 1.0);
    // inertiafromgeom, density 1000, one geom per body; sites add no mass.
    EXPECT_NEAR(m.body_mass[b], 1000.0 * CapsuleVolume(c.radius, c.length),
                1e-9 * m.body_mass[b]);
  }
  // The torso fact spelled out: 1000 * (pi r^2 L + 4/3 pi r^3), r = .05, L = .4.
  const int torso = mj_name2id(&m, mjOBJ_BODY, "torso");
  const double r = 0.05, len = 0.4;
  EXPECT_NEAR(m.body_mass[torso], 1000.0 * (kPi * r * r * len + 4.0 / 3.0 * kPi * r * r * r),
              1e-9);
}

TEST(HopperModel, FootTipSiteAtToeEnd) {
  const mjModel& m = Hopper()->model();
  const int site = mj_name2id(&m, mjOBJ_SITE, "foot_tip");
  ASSERT_GE(site, 0);
  const int foot = mj_name2id(&m, mjOBJ_BODY, "foot");
  EXPECT_EQ(m.site_bodyid[site], foot);
  // At qpos0 the foot capsule lies along x; the tip is its +x end.
  DataPtr d = MakeData(&m);
  mj_forward(&m, d.get());
  const int g = mj_name2id(&m, mjOBJ_GEOM, "foot_geom");
  const double h = m.geom_size[3 * g + 1];
  double end[3], end2[3];
  for (int k = 0; k < 3; ++k) {
    end[k] = d->geom_xpos[3 * g + k] + h * d->geom_xmat[9 * g + 3 * k + 2];
    end2[k] = d->geom_xpos[3 * g + k] - h * d->geom_xmat[9 * g + 3 * k + 2];
  }
  const double* toe = end[0] > end2[0] ? end : end2;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(d->site_xpos[3 * site + k], toe[k], 1e-12) << k;
  // Global Gym coordinates: toe at x = .26, z = .1.
  EXPECT_NEAR(toe[0], 0.26, 1e-12);
  EXPECT_NEAR(toe[2], 0.1, 1e-12);
}

TEST(HopperTask, ObservationIsQposTailAndClippedQvel) {
  Env env(Hopper());
  env.Reset(11);
  const mjModel& m = env.model();
  // Fast joints so that the clip at 10 is exercised.
  std::vector<double> qpos(env.data().qpos, env.data().qpos + m.nq);
  SetState(env, qpos, {12.0, -15.0, 0.5, 40.0, -40.0, 3.0});
  const std::vector<float> action = {0.2f, -0.4f, 0.6f};
  const StepResult r = env.Step(action);
  const mjData& d = env.data();
  ASSERT_EQ(r.observation.size(), 11u);
  int clipped = 0;
  for (int i = 0; i < 5; ++i) EXPECT_EQ(r.observation[i], static_cast<float>(d.qpos[i + 1])) << i;
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.observation[5 + i], static_cast<float>(Clip(d.qvel[i], 10.0))) << i;
    if (std::abs(d.qvel[i]) > 10.0) ++clipped;
  }
  EXPECT_GT(clipped, 0) << "the state should exercise the velocity clip";
  // The returned view and Env::observation() are the same data.
  for (int i = 0; i < 11; ++i) EXPECT_EQ(r.observation[i], env.observation()[i]);

  // The reset observation follows the same formula.
  const auto obs = env.Reset(12);
  const mjData& d0 = env.data();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(obs[i], static_cast<float>(d0.qpos[i + 1]));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(obs[5 + i], static_cast<float>(d0.qvel[i]));
}

TEST(HopperTask, RewardAndTerminationFormulas) {
  Env env(Hopper());
  env.Reset(3);
  Rng rng(99);
  int terminal_steps = 0;
  for (int step = 0; step < 400; ++step) {
    // Actions beyond the box too: the control cost uses them unclipped.
    const std::vector<float> a = RandomAction(rng, 3, -1.5, 1.5);
    const double x_before = env.data().qpos[0];
    const StepResult r = env.Step(a);
    const double x_after = env.data().qpos[0];
    const double vx = (x_after - x_before) / kDt;
    const double expected = vx + 1.0 - kCtrlWeight * SumSquares(a);
    EXPECT_NEAR(r.info.x_velocity, vx, 1e-9);
    EXPECT_EQ(r.info.x_position, x_after);
    EXPECT_NEAR(r.reward, expected, 1e-9);
    EXPECT_NEAR(r.info.Term("forward"), vx, 1e-9);
    EXPECT_EQ(r.info.Term("healthy"), 1.0);  // paid on the terminal step too (-v4)
    EXPECT_NEAR(r.info.Term("ctrl_cost"), -kCtrlWeight * SumSquares(a), 1e-12);
    double sum = 0.0;
    for (int i = 0; i < r.info.num_reward_terms; ++i) sum += r.info.reward_terms[i].value;
    EXPECT_NEAR(sum, r.reward, 1e-12);
    EXPECT_EQ(r.terminated, !HopperIsHealthy(env.model(), env.data()));
    EXPECT_FALSE(r.info.unstable);
    if (r.terminated || r.truncated) {
      terminal_steps += r.terminated;
      env.Reset();
    }
  }
  // Random hopping falls over; the terminal steps were checked above.
  EXPECT_GT(terminal_steps, 0);
}

TEST(HopperTask, HealthBoundariesAreStrict) {
  const mjModel& m = Hopper()->model();
  DataPtr d = MakeData(&m);
  auto healthy = [&](auto set) {
    mj_resetData(&m, d.get());
    set(*d);
    return HopperIsHealthy(m, *d);
  };
  EXPECT_TRUE(healthy([](mjData&) {}));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[1] = 0.7; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[1] = 0.7 + 1e-9; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[1] = 1e6; }));  // no upper z bound
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[2] = 0.2; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[2] = -0.2; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[2] = 0.2 - 1e-9; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[2] = -0.2 + 1e-9; }));
  // (qpos[2:], qvel) must stay in (-100, 100); x is excluded.
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[0] = 1e6; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[3] = 100.0; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qpos[3] = 100.0 - 1e-9; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qpos[5] = -100.0; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qvel[0] = 100.0; }));
  EXPECT_TRUE(healthy([](mjData& x) { x.qvel[0] = 100.0 - 1e-9; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qvel[5] = -100.0; }));
  EXPECT_FALSE(healthy([](mjData& x) { x.qvel[2] = std::nan(""); }));
}

TEST(HopperTask, TerminalStepStillPaysHealthyRewardAndEndsEpisode) {
  Env env(Hopper());
  env.Reset(5);
  const mjModel& m = env.model();
  std::vector<double> qpos(env.data().qpos, env.data().qpos + m.nq);
  qpos[2] = 0.5;  // torso tilted far beyond 0.2 rad
  SetState(env, qpos, std::vector<double>(m.nv, 0.0));
  const std::vector<float> a = {0.5f, 0.5f, 0.5f};
  const StepResult r = env.Step(a);
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.truncated);
  EXPECT_NEAR(r.reward, r.info.x_velocity + 1.0 - kCtrlWeight * 0.75, 1e-12);
  EXPECT_THROW(env.Step(a), std::logic_error);
}

// With zero control, zero velocities and no contact the root falls freely:
// uniform gravity exerts no joint torques and damping sees no joint velocity,
// so qacc = (0, -g, 0, ...), which RK4 integrates exactly.
TEST(HopperTask, FreeFallMatchesKinematics) {
  Env env(Hopper());
  env.Reset(1);
  const mjModel& m = env.model();
  // Joints strictly inside their ranges (qpos0 sits on the thigh/leg limits).
  const std::vector<double> q0 = {0.0, 1.25 + 0.5, 0.05, -0.3, -0.3, 0.1};
  SetState(env, q0, std::vector<double>(m.nv, 0.0));
  const std::vector<float> zero(3, 0.0f);
  for (int k = 1; k <= 20; ++k) {
    const StepResult r = env.Step(zero);
    const mjData& d = env.data();
    ASSERT_EQ(d.ncon, 0) << "step " << k << " touched the floor";
    const double t = k * kDt;
    EXPECT_NEAR(d.time, t, 1e-12);
    EXPECT_NEAR(d.qvel[1], -kGravity * t, 1e-6 * kGravity * t) << k;
    const double drop = 0.5 * kGravity * t * t;
    EXPECT_NEAR(q0[1] - d.qpos[1], drop, 1e-6 * drop) << k;
    for (int i = 0; i < m.nv; ++i) {
      if (i == 1) continue;
      EXPECT_NEAR(d.qvel[i], 0.0, 1e-9) << "dof " << i << " step " << k;
      EXPECT_NEAR(d.qpos[i], q0[i], 1e-9) << "dof " << i << " step " << k;
    }
    EXPECT_FALSE(r.terminated);
    EXPECT_NEAR(r.reward, 1.0, 1e-9);  // no progress, no control cost
  }
}

TEST(HopperTask, ActionIsClampedByMujocoButCostIsNot) {
  Env env(Hopper());
  env.Reset(21);
  const EnvState start = env.SaveState();
  struct Pair {
    std::vector<float> big, clamped;
  };
  const Pair pairs[] = {
      {{5.0f, 5.0f, 5.0f}, {1.0f, 1.0f, 1.0f}},
      {{-5.0f, 0.3f, 7.0f}, {-1.0f, 0.3f, 1.0f}},
  };
  for (const Pair& p : pairs) {
    env.RestoreState(start);
    const StepResult rb = env.Step(p.big);
    const std::vector<double> qpos_big(env.data().qpos, env.data().qpos + env.model().nq);
    const std::vector<double> qvel_big(env.data().qvel, env.data().qvel + env.model().nv);
    const std::vector<float> obs_big(rb.observation.begin(), rb.observation.end());
    const double reward_big = rb.reward;

    env.RestoreState(start);
    const StepResult rc = env.Step(p.clamped);
    for (int i = 0; i < env.model().nq; ++i) EXPECT_EQ(env.data().qpos[i], qpos_big[i]) << i;
    for (int i = 0; i < env.model().nv; ++i) EXPECT_EQ(env.data().qvel[i], qvel_big[i]) << i;
    for (size_t i = 0; i < obs_big.size(); ++i) EXPECT_EQ(rc.observation[i], obs_big[i]) << i;
    EXPECT_NEAR(reward_big - rc.reward,
                -kCtrlWeight * (SumSquares(p.big) - SumSquares(p.clamped)), 1e-12);
  }
  // Control does act: half torque gives a different state.
  env.RestoreState(start);
  env.Step(std::vector<float>{1.0f, 1.0f, 1.0f});
  const double q3_full = env.data().qpos[3];
  env.RestoreState(start);
  env.Step(std::vector<float>{0.5f, 0.5f, 0.5f});
  EXPECT_NE(env.data().qpos[3], q3_full);
}

TEST(HopperTask, ResetNoiseIsUniformFiveMillis) {
  Env env(Hopper());
  const mjModel& m = env.model();
  constexpr double kScale = 5e-3;
  constexpr int kResets = 1000;
  env.Reset(2024);
  std::vector<double> lo(m.nq + m.nv, 1.0), hi(m.nq + m.nv, -1.0), sq(m.nq + m.nv, 0.0);
  for (int n = 0; n < kResets; ++n) {
    if (n > 0) env.Reset();
    const mjData& d = env.data();
    for (int i = 0; i < m.nq + m.nv; ++i) {
      const double dev = i < m.nq ? d.qpos[i] - m.qpos0[i] : d.qvel[i - m.nq];
      EXPECT_GT(dev, -kScale);
      EXPECT_LT(dev, kScale);
      lo[i] = std::min(lo[i], dev);
      hi[i] = std::max(hi[i], dev);
      sq[i] += dev * dev;
    }
  }
  // Uniform on (-s, s): fills the interval, std s / sqrt(3).
  for (int i = 0; i < m.nq + m.nv; ++i) {
    EXPECT_LT(lo[i], -0.95 * kScale) << i;
    EXPECT_GT(hi[i], 0.95 * kScale) << i;
    EXPECT_NEAR(std::sqrt(sq[i] / kResets), kScale / std::sqrt(3.0), 0.1 * kScale / std::sqrt(3.0))
        << i;
  }
}

}  // namespace
}  // namespace obspace
