// Offscreen rendering: frames are not blank, a moving robot's frames differ,
// rendering changes no simulation number, a model camera is found by name,
// bad sizes and cameras fail with one line, and videos decode with the
// frames written (ffprobe).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/render/render.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

double PixelStd(const Frame& f) {
  double sum = 0, sq = 0;
  for (uint8_t v : f.rgb) {
    sum += v;
    sq += static_cast<double>(v) * v;
  }
  const double n = static_cast<double>(f.rgb.size());
  return std::sqrt(std::max(0.0, sq / n - (sum / n) * (sum / n)));
}

double MeanAbsDiff(const Frame& a, const Frame& b) {
  double d = 0;
  for (size_t i = 0; i < a.rgb.size(); ++i) d += std::abs(static_cast<int>(a.rgb[i]) - static_cast<int>(b.rgb[i]));
  return d / static_cast<double>(a.rgb.size());
}

TEST(Render, FramesAreNotBlankAndFollowTheRobot) {
  const auto task = TaskModel::Load("hopper");
  Env env(task);
  env.Reset(0);
  Renderer r(task->model(), {160, 120, ""});
  const Frame first = r.Render(env.data());
  ASSERT_EQ(first.rgb.size(), 160u * 120u * 3u);
  EXPECT_GT(PixelStd(first), 10.0);
  Rng rng(1);
  std::vector<float> a(3);
  for (int t = 0; t < 15; ++t) {
    for (float& v : a) v = static_cast<float>(rng.Uniform(-1, 1));
    if (env.Step(a).terminated) break;
  }
  const Frame later = r.Render(env.data());
  EXPECT_GT(MeanAbsDiff(first, later), 0.05);
  // The same state draws the same picture (from a fresh renderer: the
  // tracking camera follows the robot smoothly, so it depends on the frames before).
  Renderer a1(task->model(), {160, 120, ""}), a2(task->model(), {160, 120, ""});
  EXPECT_EQ(a1.Render(env.data()).rgb, a2.Render(env.data()).rgb);
}

TEST(Render, ChangesNoSimulationNumber) {
  const auto task = TaskModel::Load("walker2d");
  Env plain(task), drawn(task);
  Renderer r(task->model(), {64, 48, ""});
  std::span<const float> o1 = plain.Reset(5), o2 = drawn.Reset(5);
  Rng rng(3);
  std::vector<float> a(6);
  for (int t = 0; t < 40; ++t) {
    ASSERT_EQ(std::vector<float>(o1.begin(), o1.end()), std::vector<float>(o2.begin(), o2.end())) << "step " << t;
    r.Render(drawn.data(), "caption");
    for (float& v : a) v = static_cast<float>(rng.Uniform(-1, 1));
    const StepResult s1 = plain.Step(a);
    const double r1 = s1.reward;
    const bool end1 = s1.terminated || s1.truncated;
    o1 = s1.observation;
    const StepResult s2 = drawn.Step(a);
    EXPECT_EQ(r1, s2.reward);
    o2 = s2.observation;
    if (end1) break;
  }
}

TEST(Render, CamerasAndSizes) {
  const auto task = TaskModel::Load("hopper");
  try {
    Renderer r(task->model(), {64, 48, "nope"});
    FAIL() << "an unknown camera rendered";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("camera 'nope' is not in the model"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Renderer(task->model(), {8, 48, ""}), std::invalid_argument);
  EXPECT_THROW(Renderer(task->model(), {64, 100000, ""}), std::invalid_argument);
  // A model's own camera, by name.
  const char* xml = R"(<mujoco><worldbody><light pos="0 0 3"/><geom type="plane" size="2 2 .1"/>
    <camera name="top" pos="0 0 3"/><body pos="0 0 .5"><freejoint/><geom type="box" size=".2 .2 .2" rgba="1 0 0 1"/>
    </body></worldbody></mujoco>)";
  char err[500] = "";
  const fs::path f = fs::temp_directory_path() / "obspace-render-camera.xml";
  WriteFileAtomic(f.string(), xml);
  mjModel* model = mj_loadXML(f.string().c_str(), nullptr, err, sizeof err);
  ASSERT_NE(model, nullptr) << err;
  mjData* d = mj_makeData(model);
  mj_forward(model, d);
  {
    Renderer r(*model, {64, 64, "top"});
    const Frame top = r.Render(*d);
    // Looking down on a red box: the centre pixel is red.
    const size_t c = (32 * 64 + 32) * 3;
    EXPECT_GT(top.rgb[c], 100);
    EXPECT_GT(top.rgb[c], top.rgb[c + 1] + 40);
    EXPECT_GT(top.rgb[c], top.rgb[c + 2] + 40);
  }
  mj_deleteData(d);
  mj_deleteModel(model);
}

TEST(Render, VideosDecodeWithTheirFrames) {
  if (RunToEnd({"ffprobe", "-version"}, "/dev/null") != 0) GTEST_SKIP() << "no ffprobe (Debian's ffmpeg)";
  const auto task = TaskModel::Load("inverted_double_pendulum");
  Env env(task);
  env.Reset(0);
  Renderer r(task->model(), {96, 64, ""});
  const fs::path dir = fs::temp_directory_path() / "obspace-render-video";
  fs::remove_all(dir);
  for (const char* ext : {".mp4", ".webm", ".gif"}) {
    const std::string path = (dir / (std::string("clip") + ext)).string();
    VideoWriter w(path, 96, 64, 20.0);
    for (int t = 0; t < 12; ++t) w.Add(r.Render(env.data()));
    w.Close();
    ASSERT_TRUE(fs::exists(path)) << path;
    const std::string log = (dir / "probe.txt").string();
    ASSERT_EQ(RunToEnd({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=nb_read_frames,width,height", "-of", "csv=p=0", path},
                       log),
              0);
    std::string out = ReadTextFile(log);
    while (!out.empty() && (out.back() == '\n' || out.back() == ',')) out.pop_back();
    EXPECT_EQ(out, "96,64,12") << ext;
  }
  EXPECT_THROW(VideoWriter((dir / "clip.avi").string(), 96, 64, 20.0), std::invalid_argument);
  EXPECT_THROW(VideoWriter((dir / "odd.mp4").string(), 95, 64, 20.0), std::invalid_argument);
  // Nothing but the finished files: no temporary video or log left.
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    EXPECT_TRUE(n == "clip.mp4" || n == "clip.webm" || n == "clip.gif" || n == "probe.txt") << n;
  }
}

}  // namespace
}  // namespace obspace
