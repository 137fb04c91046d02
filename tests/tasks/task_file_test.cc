// Task files: the four registered tasks, which are their shipped files, give
// the numbers of a C++ transcription of Gym's formulas bit for bit; Ant-v4's formulas; the extra robot's own-sensor presets and
// groups; a task file in a temporary folder with its own MJCF; one-line
// errors naming the file, the key and the bad value.
#include "obspace/tasks/task_file.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/gym_reference_tasks.h"
#include "common/task_test_util.h"
#include "obspace/env/env.h"
#include "obspace/search/search.h"
#include "obspace/tasks/registry.h"

namespace obspace {
namespace {

std::string Shipped(const std::string& name) { return std::string(OBSPACE_SOURCE_DIR) + "/models/tasks/" + name + ".yaml"; }

// A fresh folder under the test temp dir.
std::string TempFolder(const std::string& name) {
  const std::string dir = testing::TempDir() + "obspace_task_file_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

constexpr const char* kSliderXmlForCycle = R"(<mujoco><worldbody><body><joint name="x" type="slide"/>
<geom type="box" size="0.1 0.1 0.1"/></body></worldbody><actuator><motor joint="x"/></actuator></mujoco>)";

// ---------------------------------------------------------------------------
// Equivalence: the same seeds and actions give the same observations,
// rewards, reward terms, terminations and truncations, bit for bit.

struct Pair {
  const char* task;
  const char* space;
};

class BuiltinTaskFile : public testing::TestWithParam<Pair> {};

TEST_P(BuiltinTaskFile, SameNumbersBitForBitAsGymsFormulasInCpp) {
  const std::string name = GetParam().task;
  const TaskDefinition& def = reference::Definition(name);
  const auto cpp = TaskModel::FromModel(
      def, LoadModelFromFile(std::string(OBSPACE_SOURCE_DIR) + "/models/" + def.spec.model_file), "test:reference");
  for (const std::string& path : {std::string("registered"), Shipped(name), "builtin:tasks/" + name + ".yaml"}) {
    SCOPED_TRACE(path);
    const auto file = path == "registered" ? TaskModel::Load(name) : LoadTaskFile(path);
    EXPECT_EQ(file->spec().name, cpp->spec().name);
    EXPECT_EQ(file->spec().gym_id, cpp->spec().gym_id);
    EXPECT_EQ(file->spec().frame_skip, cpp->spec().frame_skip);
    EXPECT_EQ(file->spec().max_episode_steps, cpp->spec().max_episode_steps);
    EXPECT_EQ(file->spec().paper_hidden, cpp->spec().paper_hidden);
    EXPECT_EQ(file->dt(), cpp->dt());
    EXPECT_EQ(file->default_obs_dim(), cpp->default_obs_dim());
    EXPECT_EQ(file->rules().DefaultObservationLabels(file->model()), cpp->rules().DefaultObservationLabels(cpp->model()));

    const SpaceSpec spec = ParseSpaceSpec(GetParam().space);
    Env a(cpp, ObservationSpace::Build(*cpp, spec));
    Env b(file, ObservationSpace::Build(*file, spec));
    ASSERT_EQ(a.obs_dim(), b.obs_dim());
    Rng rng(7);
    int episodes = 0, terminated = 0, truncated = 0;
    for (uint64_t seed = 0; seed < 6; ++seed) {
      auto oa = a.Reset(seed);
      auto ob = b.Reset(seed);
      ASSERT_TRUE(std::equal(oa.begin(), oa.end(), ob.begin())) << "reset seed " << seed;
      for (int t = 0; t < 1000; ++t) {
        // Large actions as well, so that episodes end by termination too.
        const std::vector<float> act = RandomAction(rng, a.action_dim(), -1.5, 1.5);
        const StepResult ra = a.Step(act);
        const StepResult rb = b.Step(act);
        ASSERT_TRUE(std::equal(ra.observation.begin(), ra.observation.end(), rb.observation.begin()))
            << "seed " << seed << " step " << t;
        ASSERT_EQ(ra.reward, rb.reward) << "seed " << seed << " step " << t;
        ASSERT_EQ(ra.terminated, rb.terminated);
        ASSERT_EQ(ra.truncated, rb.truncated);
        ASSERT_EQ(ra.info.x_velocity, rb.info.x_velocity);
        ASSERT_EQ(ra.info.num_reward_terms, rb.info.num_reward_terms);
        for (int k = 0; k < ra.info.num_reward_terms; ++k) {
          ASSERT_STREQ(ra.info.reward_terms[k].name, rb.info.reward_terms[k].name);
          ASSERT_EQ(ra.info.reward_terms[k].value, rb.info.reward_terms[k].value);
        }
        if (ra.terminated || ra.truncated) {
          ++episodes;
          terminated += ra.terminated;
          truncated += ra.truncated;
          break;
        }
      }
    }
    EXPECT_EQ(episodes, 6);
    if (name != "half_cheetah") {
      EXPECT_GT(terminated, 0) << "the comparison must cover terminations";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FourTasks, BuiltinTaskFile,
                         testing::Values(Pair{"hopper", "oai"}, Pair{"walker2d", "oai"}, Pair{"half_cheetah", "oai"},
                                         Pair{"inverted_double_pendulum", "oai"}, Pair{"hopper", "ours+x"},
                                         Pair{"walker2d", "mc"}, Pair{"half_cheetah", "rs+c"},
                                         Pair{"inverted_double_pendulum", "gc"}),
                         [](const auto& info) {
                           std::string s = std::string(info.param.task) + "_" + info.param.space;
                           for (char& c : s)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

TEST(BuiltinTaskFile, HalfCheetahTruncatesAtTheTimeLimit) {
  const TaskDefinition& def = reference::Definition("half_cheetah");
  const auto cpp = TaskModel::FromModel(
      def, LoadModelFromFile(std::string(OBSPACE_SOURCE_DIR) + "/models/" + def.spec.model_file), "test:reference");
  const auto file = LoadTaskFile(Shipped("half_cheetah"));
  Env a(cpp), b(file);
  a.Reset(3);
  b.Reset(3);
  Rng rng(1);
  for (int t = 0; t < 1000; ++t) {
    const std::vector<float> act = RandomAction(rng, 6, -1, 1);
    const StepResult ra = a.Step(act), rb = b.Step(act);
    ASSERT_EQ(ra.reward, rb.reward);
    ASSERT_EQ(ra.truncated, rb.truncated);
    if (t == 999) {
      EXPECT_TRUE(rb.truncated);
    }
  }
}

// ---------------------------------------------------------------------------
// Ant-v4 from files.

TEST(AntTaskFile, ModelFactsAndSpec) {
  const auto ant = TaskModel::Load("ant");
  const mjModel& m = ant->model();
  EXPECT_EQ(ant->reference(), "ant");
  EXPECT_EQ(ant->spec().gym_id, "Ant-v4");
  EXPECT_EQ(m.nq, 15);
  EXPECT_EQ(m.nv, 14);
  EXPECT_EQ(m.nu, 8);
  EXPECT_EQ(m.opt.timestep, 0.01);
  EXPECT_EQ(m.opt.integrator, mjINT_RK4);
  EXPECT_EQ(ant->spec().frame_skip, 5);
  EXPECT_DOUBLE_EQ(ant->dt(), 0.05);
  EXPECT_EQ(ant->default_obs_dim(), 27);
  for (int a = 0; a < m.nu; ++a) {
    EXPECT_EQ(m.actuator_gear[6 * a], 150.0);
    EXPECT_EQ(m.actuator_ctrlrange[2 * a], -1.0);
    EXPECT_EQ(m.actuator_ctrlrange[2 * a + 1], 1.0);
  }
  EXPECT_EQ(m.jnt_type[0], mjJNT_FREE);
  EXPECT_DOUBLE_EQ(m.qpos0[2], 0.75);  // the torso starts at z 0.75
  // Four touch sensors at the feet for the contact channel.
  const ObsModelInfo info = ObsModelInfo::Resolve(m, &ant->rules());
  EXPECT_EQ(info.touch.size(), 4u);
  EXPECT_EQ(info.joints.size(), 8u);
}

TEST(AntTaskFile, ObservationRewardAndTerminationFollowGymFormulas) {
  const auto ant = TaskModel::Load("ant");
  const mjModel& m = ant->model();
  Env env(ant);
  const int torso = mj_name2id(&m, mjOBJ_BODY, "torso");
  Rng rng(11);
  int steps = 0, terminations = 0;
  for (uint64_t seed = 0; seed < 8 && steps < 3000; ++seed) {
    env.Reset(seed);
    for (int t = 0; t < 1000; ++t) {
      const mjData& d = env.data();
      // Gym: get_body_com("torso") before and after do_simulation (xpos as mjData holds it).
      const double x_before = d.xpos[3 * torso];
      const std::vector<float> act = RandomAction(rng, 8, -1, 1);
      const StepResult r = env.Step(act);
      ++steps;
      const double x_after = d.xpos[3 * torso];
      const double vx = (x_after - x_before) / 0.05;
      EXPECT_EQ(r.info.Term("forward"), vx);
      EXPECT_EQ(r.info.Term("healthy"), 1.0);  // paid on every step with terminate_when_unhealthy
      EXPECT_EQ(r.info.Term("ctrl_cost"), -(0.5 * SumSquares(act)));
      EXPECT_EQ(r.reward, vx + 1.0 - 0.5 * SumSquares(act));
      // 27 = qpos[2:] (13), qvel (14), unclipped.
      for (int i = 0; i < 13; ++i) ASSERT_EQ(r.observation[i], static_cast<float>(d.qpos[2 + i]));
      for (int i = 0; i < 14; ++i) ASSERT_EQ(r.observation[13 + i], static_cast<float>(d.qvel[i]));
      const double z = d.qpos[2];
      EXPECT_EQ(r.terminated, !(0.2 <= z && z <= 1.0)) << "z " << z;
      if (r.terminated || r.truncated) {
        terminations += r.terminated;
        break;
      }
    }
  }
  EXPECT_GT(terminations, 0);
}

TEST(AntTaskFile, ResetNoiseIsUniformOnQposAndGaussianOnQvel) {
  const auto ant = TaskModel::Load("ant");
  const mjModel& m = ant->model();
  Env env(ant);
  double sum2 = 0;
  int n = 0;
  for (uint64_t seed = 0; seed < 200; ++seed) {
    env.Reset(seed);
    const mjData& d = env.data();
    for (int i = 0; i < m.nq; ++i) {
      if (i >= 3 && i < 7) continue;  // the root quaternion: mj_forward normalizes it after the noise, as in Gym
      ASSERT_LE(std::abs(d.qpos[i] - m.qpos0[i]), 0.1);
    }
    for (int i = 0; i < m.nv; ++i, ++n) sum2 += d.qvel[i] * d.qvel[i];
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.1, 0.01);  // 0.1 * N(0, 1)
}

TEST(AntTaskFile, ContactCostTermIsGymsFormula) {
  // Gym's use_contact_forces=True reward: the contact cost of the clipped cfrc_ext.
  const std::string dir = TempFolder("ant_contact");
  std::filesystem::copy_file(std::string(OBSPACE_SOURCE_DIR) + "/models/ant.xml", dir + "/ant.xml");
  Write(dir + "/ant_contact.yaml", R"(model: ant.xml
frame_skip: 5
forward: {body: torso, axis: x}
reward:
  - {term: forward_velocity, name: forward}
  - {term: healthy}
  - {term: ctrl_cost, weight: 0.5}
  - {term: contact_cost, weight: 5.0e-4, range: [-1, 1]}
healthy:
  - {qpos: 2, range: [0.2, 1.0], closed: true}
reset: {qpos_noise: {uniform: 0.1}, qvel_noise: {normal: 0.1}}
observation:
  - {qpos: "2:"}
  - {qvel: ":"}
  - {cfrc_ext: "1:", clip: 1}
)");
  const auto task = LoadTaskFile(dir + "/ant_contact.yaml");
  EXPECT_EQ(task->spec().name, "ant_contact");
  EXPECT_EQ(task->default_obs_dim(), 27 + 6 * 13);
  const mjModel& m = task->model();
  Env env(task);
  env.Reset(0);
  Rng rng(3);
  double max_cost = 0.0;
  for (int t = 0; t < 60; ++t) {
    const std::vector<float> act = RandomAction(rng, 8, -1, 1);
    const StepResult r = env.Step(act);
    const mjData& d = env.data();
    double s = 0.0;
    for (int i = 0; i < 6 * m.nbody; ++i) {
      const double f = std::clamp(static_cast<double>(d.cfrc_ext[i]), -1.0, 1.0);
      s += f * f;
    }
    EXPECT_DOUBLE_EQ(r.info.Term("contact_cost"), -5e-4 * s);
    for (int i = 0; i < 6 * (m.nbody - 1); ++i)
      ASSERT_EQ(r.observation[27 + i], static_cast<float>(std::clamp(static_cast<double>(d.cfrc_ext[6 + i]), -1.0, 1.0)));
    max_cost = std::max(max_cost, 5e-4 * s);
    if (r.terminated) break;
  }
  EXPECT_GT(max_cost, 0.0) << "the feet touch the floor: contact forces are not all zero";
}

// ---------------------------------------------------------------------------
// The extra robot: its RS is its own sensors; its groups drive the search.

TEST(StriderTaskFile, RsIsItsSensorsAndOursBuildsOnIt) {
  const auto task = TaskModel::Load("strider");
  const auto rs = ObservationSpace::Build(*task, ParseSpaceSpec("rs"));
  std::vector<std::string> names;
  for (const ChannelRequest& r : rs->spec().channels) names.push_back(r.name);
  EXPECT_EQ(names.front(), "sensor:enc_hip_f");
  EXPECT_EQ(names.back(), "sensor:imu_quat");
  EXPECT_EQ(rs->dim(), 8 + 3 + 3 + 4);
  const auto ours = ObservationSpace::Build(*task, ParseSpaceSpec("ours@h2"));
  EXPECT_EQ(ours->base_dim(), rs->dim() + 1 + 3);
  EXPECT_EQ(ours->spec().channels.back().name, "c1_dot");
  EXPECT_EQ(ours->history(), 2);
  // The spec's own text stays "rs" (ids and records name the preset).
  EXPECT_EQ(ParseSpaceSpec("rs").ToString(), "rs");
  const std::vector<ChannelGroupSpec> groups = SemanticGroups(task->model(), &task->rules());
  ASSERT_EQ(groups.size(), 4u);
  EXPECT_EQ(groups[0].name, "feet");
  EXPECT_EQ(groups[0].channels, (std::vector<std::string>{"sensor:touch_f", "sensor:touch_b"}));
}

TEST(StriderTaskFile, RandomGroupingDealsTheRobotsSensorsToo) {
  // On a task file with its own presets the sensors are candidates; on the
  // paper's tasks the pool stays the paper's (their touch sensors are the
  // contact channel), so the random-grouping ablation keeps its numbers.
  auto pool = [](const TaskModel& t) {
    std::vector<std::string> all;
    const SpaceSpec start = ObservationSpace::Build(t, ParseSpaceSpec("rs"))->spec();
    for (const ChannelGroupSpec& g : RandomGroups(t.model(), &t.rules(), start, 1))
      all.insert(all.end(), g.channels.begin(), g.channels.end());
    return all;
  };
  const auto strider = TaskModel::Load("strider");
  const std::vector<std::string> s = pool(*strider);
  EXPECT_NE(std::find(s.begin(), s.end(), "sensor:touch_f"), s.end());
  EXPECT_EQ(std::find(s.begin(), s.end(), "sensor:imu_gyro"), s.end()) << "already in the start (RS)";
  const auto hopper = TaskModel::Load("hopper");
  for (const std::string& c : pool(*hopper)) EXPECT_FALSE(c.starts_with("sensor:")) << c;
}

TEST(StriderTaskFile, SensorChannelsReadTheModelsSensorsAtTheCurrentState) {
  const auto task = TaskModel::Load("strider");
  const mjModel& m = task->model();
  const auto space = ObservationSpace::Build(*task, ParseSpaceSpec("sensor:enc_knee_f,sensor:imu_acc,q_jt"));
  Env env(task, space);
  Env plain(task);  // OAI: no forward pass after the step
  env.Reset(5);
  plain.Reset(5);
  Rng rng(2);
  for (int t = 0; t < 100; ++t) {
    const std::vector<float> act = RandomAction(rng, 4, -1, 1);
    const StepResult r = env.Step(act);
    const StepResult p = plain.Step(act);
    // The extra mj_forward changes no dynamics.
    ASSERT_EQ(r.reward, p.reward);
    for (int i = 0; i < m.nq; ++i) ASSERT_EQ(env.data().qpos[i], plain.data().qpos[i]);
    // The encoder reads the joint's qpos now (q_jt[knee_f] is the same number).
    ASSERT_EQ(r.observation[0], r.observation[4 + 1]);
    if (r.terminated || r.truncated) break;
  }
  // In free fall (high above the floor, at rest) the accelerometer reads 0.
  EnvState s = env.SaveState();
  std::fill(s.qvel.begin(), s.qvel.end(), 0.0);
  s.qpos = std::vector<double>(m.qpos0, m.qpos0 + m.nq);
  s.qpos[1] = 5.0;  // high in the air: free fall reads 0
  s.needs_reset = false;
  s.elapsed_steps = 0;
  env.RestoreState(s);
  const std::vector<float> zero(4, 0.0f);
  const StepResult fall = env.Step(zero);
  EXPECT_NEAR(fall.observation[3], 0.0, 1e-4);
  EXPECT_NEAR(fall.observation[1], 0.0, 1e-4);
}

TEST(UserTaskFile, PresetsInACycleAreAnErrorNotACrash) {
  const std::string dir = TempFolder("cycle");
  Write(dir + "/slider.xml", kSliderXmlForCycle);
  Write(dir + "/cycle.yaml", "model: slider.xml\nreward: [{term: alive}]\npresets: {rs: [ours], imu: [rs]}\n");
  const auto task = TaskModel::Load(dir + "/cycle.yaml");
  const std::string msg = ErrorOf([&] { ObservationSpace::Build(*task, ParseSpaceSpec("rs")); });
  EXPECT_NE(msg.find("cycle"), std::string::npos) << msg;
}

TEST(StriderTaskFile, AnUnknownSensorChannelListsTheModelsSensors) {
  const auto task = TaskModel::Load("strider");
  const std::string msg = ErrorOf([&] { ObservationSpace::Build(*task, ParseSpaceSpec("sensor:imu_gyr")); });
  EXPECT_NE(msg.find("no sensor 'imu_gyr'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("sensor:imu_gyro"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------
// A user's robot in a temporary folder.

constexpr const char* kSliderXml = R"(<mujoco model="slider">
  <option timestep="0.01"/>
  <worldbody>
    <body name="cart">
      <joint name="x" type="slide" axis="1 0 0"/>
      <geom type="box" size="0.1 0.1 0.1" mass="1"/>
      <site name="imu"/>
    </body>
  </worldbody>
  <actuator><motor joint="x" gear="1"/></actuator>
  <sensor>
    <velocimeter name="vel" site="imu"/>
    <jointpos name="enc" joint="x"/>
  </sensor>
</mujoco>
)";

TEST(UserTaskFile, AModelNextToTheFileLoadsAndSteps) {
  const std::string dir = TempFolder("user");
  std::filesystem::create_directories(dir + "/robot");
  Write(dir + "/robot/slider.xml", kSliderXml);
  Write(dir + "/task.yaml", R"(name: slider
model: robot/slider.xml
frame_skip: 2
max_episode_steps: 5
reward:
  - {term: forward_velocity, weight: 2}
  - {term: state_cost, qpos: x, target: 1, weight: 0.5}
observation: [{qpos: ":"}, {qvel: ":"}]
presets:
  rs: [sensor:enc, sensor:vel]
)");
  const auto task = TaskModel::Load(dir + "/task.yaml");
  EXPECT_EQ(task->spec().name, "slider");
  EXPECT_EQ(task->reference(), dir + "/task.yaml");
  EXPECT_EQ(CanonicalTaskReference(dir + "/task.yaml"), dir + "/task.yaml");
  EXPECT_EQ(TaskSpecOf(dir + "/task.yaml").frame_skip, 2);
  Env env(task, ObservationSpace::Build(*task, ParseSpaceSpec("rs")));
  EXPECT_EQ(env.obs_dim(), 1 + 3);
  env.Reset(0);
  const std::vector<float> push{1.0f};
  StepResult r;
  for (int t = 0; t < 5; ++t) {
    const double x0 = env.data().qpos[0];
    r = env.Step(push);
    const double x1 = env.data().qpos[0];
    EXPECT_DOUBLE_EQ(r.reward, 2 * (x1 - x0) / 0.02 - 0.5 * (x1 - 1) * (x1 - 1));
    EXPECT_EQ(r.observation[0], static_cast<float>(x1));  // the encoder
    EXPECT_FALSE(r.terminated);
  }
  EXPECT_TRUE(r.truncated);
}

// ---------------------------------------------------------------------------
// Errors: one line naming the file, the key and the bad value.

struct BadFile {
  const char* name;
  const char* yaml;
  std::vector<const char*> expect;  // parts of the message
};

class TaskFileErrors : public testing::TestWithParam<BadFile> {};

TEST_P(TaskFileErrors, NameTheFileTheKeyAndTheValue) {
  const std::string dir = TempFolder(std::string("err_") + GetParam().name);
  Write(dir + "/slider.xml", kSliderXml);
  const std::string path = dir + "/bad.yaml";
  Write(path, GetParam().yaml);
  const std::string msg = ErrorOf([&] { TaskModel::Load(path); });
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  EXPECT_NE(msg.find("task file '" + path + "'"), std::string::npos) << msg;
  for (const char* part : GetParam().expect) EXPECT_NE(msg.find(part), std::string::npos) << msg << "\n  lacks: " << part;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TaskFileErrors,
    testing::Values(
        BadFile{"unknown_term", "model: slider.xml\nreward: [{term: speed}]\n",
                {"reward[0].term", "unknown term 'speed'", "forward_velocity"}},
        BadFile{"unknown_body", "model: slider.xml\nreward: [{term: upright, body: torso}]\n",
                {"reward[0].body", "no body 'torso'", "cart"}},
        BadFile{"unknown_sensor", "model: slider.xml\nreward: [{term: alive}]\npresets: {rs: [sensor:gyro]}\n",
                {"presets.rs[0]", "no sensor 'gyro'", "vel, enc"}},
        BadFile{"missing_model", "model: robot.xml\nreward: [{term: alive}]\n", {"model", "'robot.xml' does not exist"}},
        BadFile{"no_model_key", "reward: [{term: alive}]\n", {"model", "missing"}},
        BadFile{"unknown_key", "model: slider.xml\nreward: [{term: alive}]\nframeskip: 4\n",
                {"frameskip", "unknown key", "frame_skip"}},
        BadFile{"bad_joint", "model: slider.xml\nreward: [{term: alive}]\nhealthy: [{qpos: y, range: [0, 1]}]\n",
                {"healthy[0]", "no joint 'y'", "x"}},
        BadFile{"bad_range", "model: slider.xml\nreward: [{term: alive}]\nhealthy: [{qpos: x, range: [1, 0]}]\n",
                {"healthy[0].range", "lo must be below hi"}},
        BadFile{"bad_slice", "model: slider.xml\nreward: [{term: alive}]\nobservation: [{qvel: \"3:\"}]\n",
                {"observation[0].qvel", "selects nothing"}},
        BadFile{"bad_number", "model: slider.xml\nreward: [{term: alive, weight: much}]\n",
                {"reward[0].weight", "'much' is not a number"}},
        BadFile{"bad_noise", "model: slider.xml\nreward: [{term: alive}]\nreset: {qpos_noise: {gauss: 1}}\n",
                {"reset.qpos_noise.gauss", "unknown key", "uniform, normal"}},
        BadFile{"bad_frame_skip", "model: slider.xml\nframe_skip: 0\nreward: [{term: alive}]\n", {"frame_skip", "0 is outside [1, 1000]"}},
        BadFile{"no_reward", "model: slider.xml\n", {"reward", "missing"}},
        BadFile{"requires_unknown_key", "model: slider.xml\nreward: [{term: alive}]\nrequires: {bodies: [cart]}\n",
                {"requires.bodies", "unknown key", "joints_at"}},
        BadFile{"requires_joint", "model: slider.xml\nreward: [{term: alive}]\nrequires: {joints: [hip]}\n",
                {"task 'bad' needs joint 'hip' in its model", "its joints: x"}},
        BadFile{"requires_joint_at", "model: slider.xml\nreward: [{term: alive}]\nrequires: {joints_at: {x: 1}}\n",
                {"needs joint 'x' at qpos[1], found it at qpos[0]"}},
        BadFile{"requires_actuators", "model: slider.xml\nreward: [{term: alive}]\nrequires: {sites: [imu], actuators: 2}\n",
                {"needs 2 actuators in its model, which has 1"}},
        BadFile{"requires_fraction", "model: slider.xml\nreward: [{term: alive}]\nrequires: {actuators: 1.5}\n",
                {"requires.actuators", "1.5 is not an integer"}},
        BadFile{"duplicate_term_name", "model: slider.xml\nreward: [{term: alive}, {term: alive, weight: 2}]\n",
                {"reward[1].name", "'alive' is the name of another term"}},
        BadFile{"bool_not_a_bool", "model: slider.xml\nreward: [{term: alive}]\nterminate_when_unhealthy: maybe\n",
                {"terminate_when_unhealthy", "'maybe' must be true or false"}}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(TaskFileErrors, AMissingFileAndAnUnknownNameSayWhatIsValid) {
  EXPECT_NE(ErrorOf([] { TaskModel::Load("no/such/robot.yaml"); }).find("task file 'no/such/robot.yaml' does not exist"),
            std::string::npos);
  const std::string msg = ErrorOf([] { TaskModel::Load("antt"); });
  EXPECT_NE(msg.find("unknown task 'antt'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ant"), std::string::npos) << msg;
  EXPECT_NE(msg.find(".yaml"), std::string::npos) << msg;
}

}  // namespace
}  // namespace obspace
