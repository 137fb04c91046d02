#include "obspace/report/plots.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace obspace {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system temp dir, removed with the fixture.
class PlotsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "obspace-plots-test-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string dir_;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// gnuplot's SVG terminal writes "#1f77b4" as "rgb( 31, 119, 180)".
std::string SvgColor(const std::string& hex) {
  const auto c = [&](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16); };
  return fmt::format("rgb({:3d}, {:3d}, {:3d})", c(0), c(1), c(2));
}

// Rising curves whose level depends on the space, noise on the seed.
std::vector<RunCurve> SyntheticRuns(const std::vector<std::string>& tasks,
                                    const std::vector<std::string>& spaces, int seeds) {
  std::vector<RunCurve> runs;
  for (size_t t = 0; t < tasks.size(); ++t) {
    for (size_t s = 0; s < spaces.size(); ++s) {
      for (int seed = 0; seed < seeds; ++seed) {
        RunCurve r{tasks[t], spaces[s], static_cast<uint64_t>(seed), {}};
        for (int i = 0; i <= 20; ++i) {
          const double level = 100.0 * static_cast<double>(s + 1) * static_cast<double>(t + 1);
          r.points.push_back({i * 5000, level * (1.0 - std::exp(-i / 5.0)) + 10.0 * seed});
        }
        runs.push_back(std::move(r));
      }
    }
  }
  return runs;
}

TEST(PaletteTest, StableAndDistinct) {
  EXPECT_EQ(SpaceColor(0), "#1f77b4");
  EXPECT_NE(SpaceColor(0), SpaceColor(1));
  EXPECT_EQ(SpaceColor(10), SpaceColor(0));
  EXPECT_EQ(SpaceDashType(0), 1);
  EXPECT_EQ(SpaceDashType(10), 2);
}

TEST(AggregateSeedsTest, SameGridIsPlainMeanAndStd) {
  const SeedAggregate a = AggregateSeeds({{{0, 1.0}, {10, 3.0}}, {{0, 3.0}, {10, 5.0}}});
  ASSERT_EQ(a.steps, (std::vector<int64_t>{0, 10}));
  EXPECT_DOUBLE_EQ(a.mean[0], 2.0);
  EXPECT_DOUBLE_EQ(a.mean[1], 4.0);
  EXPECT_DOUBLE_EQ(a.std[0], std::sqrt(2.0));
  EXPECT_EQ(a.count[1], 2);
}

TEST(AggregateSeedsTest, DifferentGridsInterpolateOntoUnion) {
  // Seed 2 has a coarser grid and stops at 20; seed 1 goes to 30.
  const SeedAggregate a =
      AggregateSeeds({{{0, 0.0}, {10, 10.0}, {20, 20.0}, {30, 30.0}}, {{20, 0.0}, {0, 40.0}}});
  ASSERT_EQ(a.steps, (std::vector<int64_t>{0, 10, 20, 30}));
  EXPECT_DOUBLE_EQ(a.mean[1], (10.0 + 20.0) / 2.0);  // seed 2 interpolated to 20 at step 10
  EXPECT_EQ(a.count[3], 1);                          // no extrapolation past seed 2's end
  EXPECT_DOUBLE_EQ(a.mean[3], 30.0);
  EXPECT_DOUBLE_EQ(a.std[3], 0.0);
}

TEST(SanitizeTest, KeepsSafeCharacters) {
  EXPECT_EQ(SanitizeFileName("Hopper-v4.x_y"), "Hopper-v4.x_y");
  EXPECT_EQ(SanitizeFileName("a/b c"), "a_b_c");
}

TEST(FindProgramTest, FindsShAndNotNonsense) {
  EXPECT_FALSE(FindProgram("sh").empty());
  EXPECT_TRUE(FindProgram("obspace-no-such-program-xyz").empty());
}

TEST_F(PlotsTest, WritesPngAndSvgWithConsistentColours) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  const std::vector<std::string> spaces = {"base", "base+contacts", "full_state"};
  const std::vector<RunCurve> runs = SyntheticRuns({"hopper", "walker2d"}, spaces, 3);
  std::vector<std::string> svgs;
  for (const std::string task : {"hopper", "walker2d"}) {
    const FigureFiles f = PlotTaskCurves(task, runs, spaces, dir_);
    EXPECT_EQ(f.png, dir_ + "/curves_" + task + ".png");
    EXPECT_EQ(f.svg, dir_ + "/curves_" + task + ".svg");
    ASSERT_TRUE(fs::exists(f.png));
    ASSERT_TRUE(fs::exists(f.svg));
    const std::string png = ReadAll(f.png);
    ASSERT_GE(png.size(), 8u);
    EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    const std::string svg = ReadAll(f.svg);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("</svg>"), std::string::npos);
    for (const std::string& s : spaces) EXPECT_NE(svg.find(s + " (n=3)"), std::string::npos) << s;
    svgs.push_back(svg);
  }
  for (size_t i = 0; i < spaces.size(); ++i) {
    const std::string color = SvgColor(SpaceColor(i));
    EXPECT_NE(svgs[0].find(color), std::string::npos) << spaces[i] << " " << color;
    EXPECT_NE(svgs[1].find(color), std::string::npos) << spaces[i] << " " << color;
  }
}

TEST_F(PlotsTest, LongSpaceNamesGetKeyLabelsThatFitTheCanvas) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  // A task-file search's candidates: lists of sensor: names 150 characters long.
  std::string base;
  for (const char* s : {"enc_hip_f", "enc_knee_f", "enc_hip_b", "enc_knee_b", "vel_hip_f", "vel_knee_f",
                        "vel_hip_b", "vel_knee_b", "imu_gyro", "imu_acc"}) {
    base += std::string(base.empty() ? "" : ",") + "sensor:" + s;
  }
  const std::vector<std::string> spaces = {"rs", base + ",c1_dot", base + ",z"};  // sorted, as a report's
  ASSERT_GT(spaces[1].size(), 150u);
  EXPECT_EQ(SpaceLabel(1, spaces[1]).rfind("S2: sensor:enc_hip_f", 0), 0u);
  EXPECT_LE(SpaceLabel(1, spaces[1]).size(), kSpaceLabelMax);
  EXPECT_EQ(SpaceLabel(0, "rs"), "rs");
  EXPECT_EQ(SpaceKeyPrefix(2, spaces[2]), "S3: ");
  EXPECT_EQ(SpaceKeyPrefix(0, "rs"), "");
  const std::string svg = ReadAll(PlotTaskCurves("strider", SyntheticRuns({"strider"}, spaces, 1), spaces, dir_).svg);
  // Every legend entry is there, and it ends inside the 1000-px canvas (an
  // 11-pt sans character is at most about 7 px wide).
  int entries = 0;
  size_t at = 0;
  while ((at = svg.find("<text>", at)) != std::string::npos) {
    const size_t end = svg.find("</text>", at);
    const std::string text = svg.substr(at + 6, end - at - 6);
    const size_t g = svg.rfind("translate(", at);
    const double x = std::stod(svg.substr(g + 10));
    if (text.find("(n=1)") != std::string::npos) {
      ++entries;
      EXPECT_LE(x + 7.0 * static_cast<double>(text.size()), 1000.0) << text;
      EXPECT_EQ(text.find(base), std::string::npos) << "a full 150-character name in the key";
    }
    at = end;
  }
  EXPECT_EQ(entries, 3);
  EXPECT_NE(svg.find("S2: sensor:enc_hip_f"), std::string::npos);
  EXPECT_NE(svg.find("S3: sensor:enc_hip_f"), std::string::npos);
  EXPECT_NE(svg.find("rs (n=1)"), std::string::npos);
}

TEST_F(PlotsTest, ColourFollowsGlobalSpaceListNotTheTask) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  // walker2d lacks "a": "b" must still get colour 1, not the task-local colour 0.
  const std::vector<std::string> spaces = {"a", "b"};
  std::vector<RunCurve> runs = SyntheticRuns({"hopper"}, spaces, 2);
  for (const RunCurve& r : SyntheticRuns({"walker2d"}, {"b"}, 2)) runs.push_back(r);
  const std::string svg = ReadAll(PlotTaskCurves("walker2d", runs, spaces, dir_).svg);
  EXPECT_NE(svg.find(SvgColor(SpaceColor(1))), std::string::npos);
  EXPECT_EQ(svg.find(SvgColor(SpaceColor(0))), std::string::npos);
}

TEST(AggregateSeedsTest, KeepsTheSeedsRangeForTheBand) {
  // Three seeds at 0, 0 and 90: mean 30, sd 51.96; the band's top (81.96)
  // stays under the best seed, its bottom (-21.96) would pass the worst: it
  // is cut at 0, the seeds' minimum.
  const SeedAggregate a = AggregateSeeds({{{0, 0.0}}, {{0, 0.0}}, {{0, 90.0}}});
  EXPECT_DOUBLE_EQ(a.lo[0], 0.0);
  EXPECT_DOUBLE_EQ(a.hi[0], 90.0);
  EXPECT_LT(a.mean[0] - a.std[0], a.lo[0]);
}

TEST_F(PlotsTest, NamesTheBandIdenticalRunsAndTheReference) {
  if (FindProgram("gnuplot").empty()) GTEST_SKIP() << "gnuplot not installed";
  // "b" gets exactly the curves of "a"; "c" differs.
  std::vector<RunCurve> runs = SyntheticRuns({"hopper"}, {"a", "c"}, 2);
  for (const RunCurve& r : SyntheticRuns({"hopper"}, {"a"}, 2)) {
    RunCurve copy = r;
    copy.space = "b";
    runs.push_back(copy);
  }
  ReferenceCurve ref{"hopper", "Published SAC (10 seeds)", {0, 50000, 100000}, {10.0, 500.0, 900.0}, {5.0, 50.0, 80.0}};
  const std::string svg = ReadAll(PlotTaskCurves("hopper", runs, {"a", "b", "c"}, dir_, "", "evaluation return", &ref).svg);
  EXPECT_NE(svg.find("b (n=2) = a: same runs"), std::string::npos);
  EXPECT_EQ(svg.find("c (n=2) ="), std::string::npos);
  EXPECT_NE(svg.find("band: mean +- 1 SD, in seeds' range"), std::string::npos);
  EXPECT_NE(svg.find("Published SAC (10 seeds)"), std::string::npos);
  // A reference of another task is not drawn.
  ref.task = "walker2d";
  const std::string other = ReadAll(PlotTaskCurves("hopper", runs, {"a", "b", "c"}, dir_, "", "evaluation return", &ref).svg);
  EXPECT_EQ(other.find("Published SAC"), std::string::npos);
}

TEST_F(PlotsTest, RejectsUnknownTaskAndSpace) {
  const std::vector<RunCurve> runs = SyntheticRuns({"hopper"}, {"a"}, 1);
  EXPECT_THROW(PlotTaskCurves("walker2d", runs, {"a"}, dir_), std::invalid_argument);
  EXPECT_THROW(PlotTaskCurves("hopper", runs, {"b"}, dir_), std::invalid_argument);
}

TEST_F(PlotsTest, MissingGnuplotIsNamed) {
  const char* old = std::getenv("PATH");
  const std::string saved = old != nullptr ? old : "";
  setenv("PATH", dir_.c_str(), 1);  // an empty directory: nothing to find
  const std::vector<RunCurve> runs = SyntheticRuns({"hopper"}, {"a"}, 1);
  try {
    PlotTaskCurves("hopper", runs, {"a"}, dir_);
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot"), std::string::npos) << e.what();
  }
  setenv("PATH", saved.c_str(), 1);
}

}  // namespace
}  // namespace obspace
