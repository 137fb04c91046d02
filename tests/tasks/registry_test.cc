// The task registry and TaskModel::Load: name lookup, error messages for bad
// names, missing/broken model files and user models lacking required parts.
#include "obspace/tasks/registry.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "obspace/env/env.h"
#include "obspace/util/files.h"

namespace obspace {
namespace {

// Writes `text` to a fresh file under the test temp dir and returns its path.
std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "obspace_registry_" + name;
  std::ofstream(path) << text;
  return path;
}

// The message of the exception `f` throws as type E ("" if it throws nothing).
template <typename E, typename F>
std::string ThrownMessage(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an exception";
  return "";
}

// True if every non-empty line of MuJoCo's (multi-line) error text appears in
// `msg`, however the library joins the lines.
bool ContainsMujocoText(const std::string& msg, const std::string& mujoco_error) {
  std::istringstream lines(mujoco_error);
  std::string line;
  int found = 0;
  while (std::getline(lines, line)) {
    if (line.empty()) continue;
    if (msg.find(line) == std::string::npos) return false;
    ++found;
  }
  return found > 0;
}

TEST(Registry, RegisteredTasksInOrder) {
  const auto tasks = RegisteredTasks();
  ASSERT_EQ(tasks.size(), 4u);
  EXPECT_EQ(tasks[0]->spec.name, "hopper");
  EXPECT_EQ(tasks[1]->spec.name, "walker2d");
  EXPECT_EQ(tasks[2]->spec.name, "half_cheetah");
  EXPECT_EQ(tasks[3]->spec.name, "inverted_double_pendulum");
  EXPECT_EQ(tasks[0]->spec.gym_id, "Hopper-v4");
  EXPECT_EQ(tasks[1]->spec.gym_id, "Walker2d-v4");
  EXPECT_EQ(tasks[2]->spec.gym_id, "HalfCheetah-v4");
  EXPECT_EQ(tasks[3]->spec.gym_id, "InvertedDoublePendulum-v4");
}

TEST(Registry, FindTaskByNameGymIdAndUnversionedId) {
  const auto tasks = RegisteredTasks();
  EXPECT_EQ(&FindTask("hopper"), tasks[0]);
  EXPECT_EQ(&FindTask("Hopper-v4"), tasks[0]);
  EXPECT_EQ(&FindTask("hopper-v4"), tasks[0]);
  EXPECT_EQ(&FindTask("HOPPER"), tasks[0]);
  EXPECT_EQ(&FindTask("Walker2d"), tasks[1]);
  EXPECT_EQ(&FindTask("walker2d-v4"), tasks[1]);
  EXPECT_EQ(&FindTask("HalfCheetah"), tasks[2]);
  EXPECT_EQ(&FindTask("half_cheetah"), tasks[2]);
  EXPECT_EQ(&FindTask("InvertedDoublePendulum-v4"), tasks[3]);
  EXPECT_EQ(&FindTask("inverted_double_pendulum"), tasks[3]);
}

TEST(Registry, UnknownNameListsValidNames) {
  for (const char* bad : {"hoper", "Hopper-v5", "", "cheetah"}) {
    SCOPED_TRACE(bad);
    const std::string msg = ThrownMessage<std::invalid_argument>([&] { FindTask(bad); });
    std::string quoted = "'";
    quoted.append(bad).append("'");
    EXPECT_NE(msg.find(quoted), std::string::npos) << msg;
    for (const TaskDefinition* t : RegisteredTasks())
      EXPECT_NE(msg.find(t->spec.name), std::string::npos) << msg;
  }
  EXPECT_THROW(TaskModel::Load("no_such_task"), std::invalid_argument);
}

TEST(Registry, BuiltinModelsLoad) {
  for (const TaskDefinition* t : RegisteredTasks()) {
    const auto tm = TaskModel::Load(t->spec.name);
    EXPECT_EQ(tm->source(), "builtin:" + t->spec.model_file);
    EXPECT_EQ(tm->spec().name, t->spec.name);
    EXPECT_EQ(tm->spec().frame_skip, t->spec.frame_skip);
    EXPECT_EQ(tm->reference(), t->spec.name);
  }
}

TEST(Registry, LoadFromFileMatchesBuiltin) {
  const std::string path = std::string(OBSPACE_SOURCE_DIR) + "/models/hopper.xml";
  const auto from_file = TaskModel::Load("hopper", path);
  const auto builtin = TaskModel::Load("hopper");
  EXPECT_EQ(from_file->source(), path);
  const mjModel& a = from_file->model();
  const mjModel& b = builtin->model();
  ASSERT_EQ(a.nbody, b.nbody);
  ASSERT_EQ(a.ngeom, b.ngeom);
  for (int i = 0; i < a.nbody; ++i) EXPECT_EQ(a.body_mass[i], b.body_mass[i]);
}

TEST(Registry, ATaskCompilesOncePerProcessAndAgainWhenItsFilesChange) {
  EXPECT_EQ(TaskModel::Load("hopper").get(), TaskModel::Load("Hopper-v4").get());
  EXPECT_EQ(TaskModel::Load("ant").get(), TaskModel::Load("ant").get());
  EXPECT_NE(TaskModel::Load("hopper").get(), TaskModel::Load("walker2d").get());
  // A model given by path: the same text, the same TaskModel; edited, a new one.
  const std::string xml = ReadTextFile(std::string(OBSPACE_SOURCE_DIR) + "/models/hopper.xml");
  const std::string path = WriteTemp("cache_hopper.xml", xml);
  const auto first = TaskModel::Load("hopper", path);
  EXPECT_NE(first.get(), TaskModel::Load("hopper").get());
  EXPECT_EQ(first.get(), TaskModel::Load("hopper", path).get());
  WriteTemp("cache_hopper.xml", xml + "\n<!-- edited -->\n");
  const auto edited = TaskModel::Load("hopper", path);
  EXPECT_NE(first.get(), edited.get());
  EXPECT_EQ(edited->model().nbody, first->model().nbody);
}

TEST(Registry, MissingModelFileNamesPath) {
  const std::string path = testing::TempDir() + "obspace_registry_does_not_exist.xml";
  const std::string msg = ThrownMessage<std::runtime_error>([&] { TaskModel::Load("hopper", path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(Registry, BrokenModelFileCarriesMujocoError) {
  const std::string path = WriteTemp("broken.xml", "<mujoco><worldbody><body></mujoco>");
  // MuJoCo's own text for this file.
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  ASSERT_EQ(m, nullptr);
  ASSERT_NE(error[0], '\0');
  const std::string msg = ThrownMessage<std::runtime_error>([&] { TaskModel::Load("hopper", path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_TRUE(ContainsMujocoText(msg, error)) << msg << "\nvs MuJoCo: " << error;
}

TEST(Registry, UserModelLackingRootxIsRejected) {
  const std::string path = WriteTemp("no_rootx.xml", R"(<mujoco>
  <worldbody>
    <body name="torso" pos="0 0 1">
      <joint name="rootz" type="slide" axis="0 0 1"/>
      <joint name="rooty" type="hinge" axis="0 1 0"/>
      <geom type="capsule" size="0.05 0.2"/>
    </body>
  </worldbody>
</mujoco>)");
  const std::string msg = ThrownMessage<std::runtime_error>([&] { TaskModel::Load("hopper", path); });
  EXPECT_NE(msg.find("'rootx'"), std::string::npos) << msg;
}

TEST(Registry, UserModelWithRootxOutOfPlaceIsRejected) {
  // rootz first: rootx exists but not at qpos[0].
  const std::string path = WriteTemp("rootx_second.xml", R"(<mujoco>
  <worldbody>
    <body name="torso" pos="0 0 1">
      <joint name="rootz" type="slide" axis="0 0 1"/>
      <joint name="rootx" type="slide" axis="1 0 0"/>
      <joint name="rooty" type="hinge" axis="0 1 0"/>
      <geom type="capsule" size="0.05 0.2"/>
    </body>
  </worldbody>
</mujoco>)");
  const std::string msg = ThrownMessage<std::runtime_error>([&] { TaskModel::Load("walker2d", path); });
  EXPECT_NE(msg.find("'rootx'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("qpos[0]"), std::string::npos) << msg;
}

TEST(Registry, PendulumModelLackingTipSiteIsRejected) {
  const std::string path = WriteTemp("no_tip.xml", R"(<mujoco>
  <worldbody>
    <body name="cart">
      <joint name="slider" type="slide" axis="1 0 0"/>
      <geom type="sphere" size="0.1"/>
      <body name="pole">
        <joint name="hinge" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.6" size="0.045"/>
        <body name="pole2" pos="0 0 0.6">
          <joint name="hinge2" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0 0 0 0 0 0.6" size="0.045"/>
        </body>
      </body>
    </body>
  </worldbody>
</mujoco>)");
  const std::string msg = ThrownMessage<std::runtime_error>(
      [&] { TaskModel::Load("inverted_double_pendulum", path); });
  EXPECT_NE(msg.find("'tip'"), std::string::npos) << msg;
}

}  // namespace
}  // namespace obspace
