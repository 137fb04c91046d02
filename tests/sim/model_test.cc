// Model loading: inline scenes, MuJoCo's error text in exceptions, and the
// error handler that turns mju_error into an exception.
#include "obspace/sim/model.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <numbers>
#include <stdexcept>
#include <string>

namespace obspace {
namespace {

constexpr char kBall[] = R"(<mujoco>
  <option timestep="0.001"/>
  <worldbody>
    <body name="ball" pos="0 0 2">
      <freejoint/>
      <geom type="sphere" size="0.1" density="1000"/>
    </body>
  </worldbody>
</mujoco>)";

template <typename F>
std::string RuntimeErrorMessage(F f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected std::runtime_error";
  return "";
}

// MuJoCo's own error text for `xml`, obtained through a temporary file.
std::string MujocoErrorFor(const std::string& xml) {
  const std::string path = testing::TempDir() + "obspace_model_test_broken.xml";
  std::ofstream(path) << xml;
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (m) mj_deleteModel(m);
  return m ? "" : error;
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

TEST(LoadModelFromString, TinyScene) {
  ModelPtr m = LoadModelFromString(kBall, "ball.xml");
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->nbody, 2);
  EXPECT_EQ(m->nq, 7);  // free joint: position + quaternion
  EXPECT_EQ(m->nv, 6);
  EXPECT_EQ(m->opt.timestep, 0.001);
  const double r = 0.1;
  EXPECT_NEAR(m->body_mass[1], 1000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r, 1e-9);

  // A few Euler steps of free fall: v = -g t exactly for constant acceleration.
  DataPtr d = MakeData(m.get());
  for (int i = 0; i < 10; ++i) mj_step(m.get(), d.get());
  EXPECT_NEAR(d->qvel[2], m->opt.gravity[2] * 10 * 0.001, 1e-12);
}

TEST(LoadModelFromString, BrokenXmlCarriesMujocoMessage) {
  for (const std::string xml : {"<mujoco><worldbody><body></mujoco>",
                                "<mujoco><worldbody><geom bogus_attribute=\"1\"/></worldbody></mujoco>"}) {
    SCOPED_TRACE(xml);
    const std::string mujoco_error = MujocoErrorFor(xml);
    ASSERT_FALSE(mujoco_error.empty());
    const std::string msg = RuntimeErrorMessage([&] { LoadModelFromString(xml, "scene_42.xml"); });
    EXPECT_NE(msg.find("scene_42.xml"), std::string::npos) << msg;
    EXPECT_TRUE(ContainsMujocoText(msg, mujoco_error)) << msg << "\nvs MuJoCo: " << mujoco_error;
  }
}

TEST(LoadModelFromFile, MissingFileNamesPath) {
  const std::string path = testing::TempDir() + "obspace_no_such_model.xml";
  const std::string msg = RuntimeErrorMessage([&] { LoadModelFromFile(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

TEST(LoadModelFromFile, LoadsSceneFromDisk) {
  const std::string path = testing::TempDir() + "obspace_ball.xml";
  std::ofstream(path) << kBall;
  ModelPtr m = LoadModelFromFile(path);
  EXPECT_EQ(m->nq, 7);
}

TEST(MujocoHandlers, MjuErrorThrowsInsteadOfExiting) {
  InstallMujocoHandlers();
  const std::string msg = RuntimeErrorMessage([] { mju_error("deliberate test error"); });
  EXPECT_NE(msg.find("deliberate test error"), std::string::npos) << msg;
}

TEST(MujocoVersion, MatchesLinkedLibrary) {
  EXPECT_EQ(MujocoVersion(), std::string(mj_versionString()));
  EXPECT_FALSE(MujocoVersion().empty());
}

}  // namespace
}  // namespace obspace
