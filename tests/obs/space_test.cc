// Observation spaces inside an Env: the OAI space is Gym's formula element for
// element, the default Env space is OAI, Cartesian channels are refreshed
// after mj_step, and a user-supplied MJCF works with every channel.
#include "obspace/obs/space.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/sim/model.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

const char* const kTasks[] = {"hopper", "walker2d", "half_cheetah", "inverted_double_pendulum"};

float Clip(double v, double lim) { return static_cast<float>(std::clamp(v, -lim, lim)); }

// Gym's -v4 default observation, written from gym-tasks.md.
std::vector<float> GymObservation(const std::string& task, const mjModel& m, const mjData& d) {
  std::vector<float> o;
  if (task == "inverted_double_pendulum") {
    o.push_back(static_cast<float>(d.qpos[0]));
    for (int i = 1; i < 3; ++i) o.push_back(static_cast<float>(std::sin(d.qpos[i])));
    for (int i = 1; i < 3; ++i) o.push_back(static_cast<float>(std::cos(d.qpos[i])));
    for (int i = 0; i < m.nv; ++i) o.push_back(Clip(d.qvel[i], 10.0));
    for (int i = 0; i < m.nv; ++i) o.push_back(Clip(d.qfrc_constraint[i], 10.0));
    return o;
  }
  for (int i = 1; i < m.nq; ++i) o.push_back(static_cast<float>(d.qpos[i]));
  const bool clip = task != "half_cheetah";
  for (int i = 0; i < m.nv; ++i) o.push_back(clip ? Clip(d.qvel[i], 10.0) : static_cast<float>(d.qvel[i]));
  return o;
}

std::vector<float> RandomAction(Rng& rng, int n) {
  std::vector<float> a(n);
  for (float& v : a) v = static_cast<float>(rng.Uniform(-1.0, 1.0));
  return a;
}

std::vector<float> ToVec(std::span<const float> s) { return std::vector<float>(s.begin(), s.end()); }

class SpaceOnTask : public ::testing::TestWithParam<const char*> {};

TEST_P(SpaceOnTask, OaiSpaceIsGymsFormula) {
  const std::string name = GetParam();
  auto task = TaskModel::Load(name);
  Env env(task, ObservationSpace::Build(*task, ParseSpaceSpec("oai")));
  const int want_dim[] = {11, 17, 17, 11};
  const int idx = static_cast<int>(std::find(std::begin(kTasks), std::end(kTasks), name) - std::begin(kTasks));
  ASSERT_EQ(env.obs_dim(), want_dim[idx]);
  Rng rng(5);
  std::vector<float> obs = ToVec(env.Reset(1));
  EXPECT_EQ(obs, GymObservation(name, env.model(), env.data())) << "reset";
  for (int k = 0; k < 200; ++k) {
    const StepResult r = env.Step(RandomAction(rng, env.action_dim()));
    const std::vector<float> want = GymObservation(name, env.model(), env.data());
    ASSERT_EQ(ToVec(r.observation), want) << name << " step " << k;
    if (r.terminated || r.truncated) {
      const std::vector<float> first = ToVec(env.Reset());  // reset before reading data
      EXPECT_EQ(first, GymObservation(name, env.model(), env.data()));
    }
  }
  // A fast dof (30 /s): Hopper, Walker2d and IDP clip it to 10,
  // HalfCheetah does not; the formula above must still hold.
  env.Reset(2);
  EnvState st = env.SaveState();
  const bool idp = name == "inverted_double_pendulum";
  const int fast = idp ? 1 : 0;  // IDP: the free hinge (the cart would hit its limit)
  st.qvel[fast] = 30.0;
  env.RestoreState(st);
  const StepResult r = env.Step(std::vector<float>(env.action_dim(), 0.0f));
  ASSERT_EQ(ToVec(r.observation), GymObservation(name, env.model(), env.data()));
  const float v0 = r.observation[(idp ? 5 : env.model().nq - 1) + fast];
  if (name == "half_cheetah") {
    EXPECT_GT(v0, 10.0f);
  } else {
    EXPECT_EQ(std::abs(v0), 10.0f);
  }
}

TEST_P(SpaceOnTask, DefaultEnvSpaceIsOai) {
  auto task = TaskModel::Load(GetParam());
  Env plain(task);
  Env oai(task, ObservationSpace::Build(*task, ParseSpaceSpec("oai")));
  EXPECT_EQ(plain.space().spec().ToString(), "oai");
  Rng rng(9);
  ASSERT_EQ(ToVec(plain.Reset(2)), ToVec(oai.Reset(2)));
  for (int k = 0; k < 200; ++k) {
    const std::vector<float> a = RandomAction(rng, plain.action_dim());
    const StepResult r1 = plain.Step(a);
    const StepResult r2 = oai.Step(a);
    ASSERT_EQ(ToVec(r1.observation), ToVec(r2.observation)) << "step " << k;
    ASSERT_EQ(r1.terminated, r2.terminated);
    ASSERT_EQ(r1.truncated, r2.truncated);
    if (r1.terminated || r1.truncated) {
      ASSERT_EQ(ToVec(plain.Reset()), ToVec(oai.Reset()));
    }
  }
}

// c_i after an Env step equals a fresh mj_forward of the same state; the raw
// xipos left by mj_step (an env whose space needs no refresh) does not.
TEST_P(SpaceOnTask, CartesianChannelsAreRefreshedAfterStep) {
  auto task = TaskModel::Load(GetParam());
  const mjModel& m = task->model();
  auto space = ObservationSpace::Build(*task, ParseSpaceSpec("c_i"));
  Env fresh_env(task, space);
  Env raw_env(task, ObservationSpace::Build(*task, ParseSpaceSpec("q_jt")));
  fresh_env.Reset(3);
  raw_env.Reset(3);
  DataPtr copy = MakeData(&m);
  const int root = space->info().root_body;
  Rng rng(21);
  int stale_steps = 0;
  for (int k = 0; k < 200; ++k) {
    const std::vector<float> a = RandomAction(rng, m.nu);
    const StepResult r = fresh_env.Step(a);
    const StepResult r_raw = raw_env.Step(a);
    // Refresh changes no state: both envs follow the same trajectory.
    for (int i = 0; i < m.nq; ++i) ASSERT_EQ(fresh_env.data().qpos[i], raw_env.data().qpos[i]);

    mj_copyData(copy.get(), &m, &fresh_env.data());
    mj_forward(&m, copy.get());
    const double x0 = copy->xpos[3 * root];
    for (int b = 1, at = 0; b < m.nbody; ++b, ++at) {
      // bodies[] order: the root first, then the others in tree order.
      const int body = space->info().bodies[at];
      for (int c = 0; c < 3; ++c) {
        const double want = copy->xipos[3 * body + c] - (c == 0 ? x0 : 0.0);
        ASSERT_NEAR(r.observation[3 * at + c], want, 1e-5 * std::max(1.0, std::abs(want)))
            << "step " << k << " body " << body << " c " << c;
      }
    }
    double diff = 0.0;
    for (int i = 0; i < 3 * m.nbody; ++i) diff = std::max(diff, std::abs(raw_env.data().xipos[i] - copy->xipos[i]));
    if (diff > 1e-6) ++stale_steps;
    if (r.terminated || r.truncated || r_raw.terminated || r_raw.truncated) {
      fresh_env.Reset(100 + k);
      raw_env.Reset(100 + k);
    }
  }
  EXPECT_GT(stale_steps, 0) << "mj_step's xipos was never stale: the refresh test proves nothing";
}

INSTANTIATE_TEST_SUITE_P(Tasks, SpaceOnTask, ::testing::ValuesIn(kTasks),
                         [](const auto& info) { return std::string(info.param); });

// ---- a user-supplied MJCF --------------------------------------------------------

// A planar two-link "hopper": rootx/rootz/rooty, hip and knee hinges, a foot
// with a touch site, an IMU, two motors.
constexpr const char* kUserXml = R"(
<mujoco model="two_link">
  <compiler angle="degree"/>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="10 10 0.1"/>
    <body name="torso" pos="0.3 0 1.0">
      <joint name="rootx" type="slide" axis="1 0 0"/>
      <joint name="rootz" type="slide" axis="0 0 1"/>
      <joint name="rooty" type="hinge" axis="0 1 0"/>
      <geom type="capsule" fromto="0 0 0.15 0 0 -0.15" size="0.05"/>
      <site name="imu" pos="0 0 0"/>
      <body name="thigh" pos="0 0 -0.15">
        <joint name="hip" type="hinge" axis="0 -1 0" range="-90 90" limited="true"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.35" size="0.04"/>
        <body name="shin" pos="0 0 -0.35">
          <joint name="knee" type="hinge" axis="0 -1 0" range="-120 0" limited="true"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.035"/>
          <site name="foot" pos="0 0 -0.4" size="0.06"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="hip" joint="hip" gear="50" ctrllimited="true" ctrlrange="-1 1"/>
    <motor name="knee" joint="knee" gear="50" ctrllimited="true" ctrlrange="-1 1"/>
  </actuator>
  <sensor>
    <touch name="foot_touch" site="foot"/>
  </sensor>
</mujoco>)";

TEST(UserModel, EveryChannelBuildsAndStaysFinite) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("obs_user_model_" + std::to_string(::getpid()) + ".xml");
  {
    std::ofstream f(path);
    f << kUserXml;
  }
  ModelPtr model = LoadModelFromFile(path.string());
  std::filesystem::remove(path);
  const mjModel& m = *model;
  ASSERT_EQ(m.nq, 5);
  ASSERT_EQ(m.nu, 2);

  // Every channel but oai (a bare model has no task).
  SpaceSpec spec;
  for (const ChannelDef& c : Channels())
    if (std::string(c.name) != "oai" && c.group != ChannelGroup::kSensor) spec.channels.push_back({c.name, {}});
  spec.channels.back().options.dim = 3;  // noise is the last but oai
  ASSERT_EQ(spec.channels.back().name, "noise");
  spec.history = 2;
  auto space = ObservationSpace::Build(m, nullptr, spec);

  // Dimensions from the model: 2 joints, q without x (4), 5 dofs, 3 bodies, 1 touch, 2 motors.
  auto size = [&](const char* ch) { return space->Find(ch)[0]->size; };
  EXPECT_EQ(space->info().root_x_qpos, 0);
  EXPECT_EQ(size("q_jt"), 2);
  EXPECT_EQ(size("q"), 4);
  EXPECT_EQ(size("q_dot"), 5);
  EXPECT_EQ(size("c_i"), 9);
  EXPECT_EQ(size("rmat_i"), 27);
  EXPECT_EQ(size("contact"), 1);
  EXPECT_EQ(size("prev_action"), 2);
  EXPECT_EQ(size("noise"), 3);
  const int base = 2 + 2 + 4 + 5 + 3 + 3 + 3 + 2 + 1 + 3 + 9 + 9 + 9 + 9 + 27 + 1 + 1 + 2 + 1 + 1 + 1 + 3;
  EXPECT_EQ(space->base_dim(), base);
  EXPECT_EQ(space->dim(), 2 * base + 2);
  EXPECT_EQ(space->Labels().size(), static_cast<size_t>(space->dim()));
  for (const std::string& l : space->Find("q")[0]->labels) EXPECT_EQ(l.find("rootx"), std::string::npos) << l;

  DataPtr data = MakeData(&m);
  mjData& d = *data;
  ObsRuntime rt;
  space->InitRuntime(rt);
  std::vector<float> obs(space->dim());
  mj_forward(&m, &d);
  space->Refresh(m, d);
  space->Reset(m, d, rt, obs);
  // x channel = the root's world x: body pos 0.3 + rootx.
  EXPECT_NEAR(obs[space->Find("x")[0]->offset], 0.3, 1e-6);
  bool touched = false;
  for (int k = 0; k < 400; ++k) {
    const std::vector<float> a = {k % 50 < 25 ? 0.5f : -0.5f, -0.3f};
    d.ctrl[0] = a[0];
    d.ctrl[1] = a[1];
    mj_step(&m, &d);
    space->Refresh(m, d);
    space->Observe(m, d, rt, a, obs);
    for (int i = 0; i < space->dim(); ++i) ASSERT_TRUE(std::isfinite(obs[i])) << "step " << k << " " << space->Labels()[i];
    EXPECT_NEAR(obs[space->Find("x")[0]->offset], 0.3 + d.qpos[0], 1e-5);
    EXPECT_FLOAT_EQ(obs[space->Find("q_jt")[0]->offset + 1], static_cast<float>(d.qpos[4]));
    touched |= obs[space->Find("contact")[0]->offset] == 1.0f;
  }
  // Dropped from 1 m, the 0.9 m leg reaches the floor.
  EXPECT_TRUE(touched);

  // OAI needs a task; naming it on a bare model is an error.
  EXPECT_THROW(ObservationSpace::Build(m, nullptr, ParseSpaceSpec("oai")), std::invalid_argument);
}

}  // namespace
}  // namespace obspace
