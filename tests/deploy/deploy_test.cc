// Deploying a policy: the plain actor equals the backend's, the ONNX model
// read back equals the actor (with a space's clip and scale inside it), the
// layout covers every dimension with units and sources, the C history helper
// stacks frames exactly as the env does, and a deployment is written whole
// or not at all.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "obspace/deploy/deploy.h"
#include "obspace/env/env.h"
#include "obspace/rl/backend.h"
#include "obspace/rl/robustness.h"
#include "obspace/rl/sac_archive.h"
#include "obspace/util/files.h"
#include "obspace/util/process.h"
#include "obspace/util/tensor_archive.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

// A fresh (untrained) policy of `task` on `space`, written as a run folder's
// policy.ckpt under a new temporary folder; returns the folder.
std::string WritePolicy(const std::string& name, const std::string& task, const std::string& space) {
  const fs::path dir = fs::temp_directory_path() / ("obspace-deploy-test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  TrainConfig cfg;
  cfg.task = task;
  cfg.space = ParseSpaceSpec(space);
  cfg.sac.hidden = {24, 16};
  const auto t = TaskModel::Load(task);
  const auto sp = ObservationSpace::Build(*t, cfg.space.Canonical());
  const std::unique_ptr<SacBackend> b = MakeSacBackend(cfg.sac, sp->dim(), t->action_dim(), 11);
  TensorArchive ar("policy");
  PutBackend(ar, *b);
  ar.PutText("config", ToYaml(cfg));
  WriteFileAtomic((dir / "policy.ckpt").string(), ar.Serialize());
  return dir.string();
}

double MaxDiff(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) d = std::max(d, std::abs(static_cast<double>(a[i]) - b[i]));
  return d;
}

// The actions of the deployed policy for recorded inputs, row by row.
std::vector<float> ActAll(const DeployedPolicy& p, const std::vector<float>& inputs) {
  std::vector<float> out;
  std::vector<float> a(static_cast<size_t>(p.act_dim()));
  for (size_t r = 0; r < inputs.size() / static_cast<size_t>(p.obs_dim()); ++r) {
    p.Act(std::span<const float>(inputs.data() + r * p.obs_dim(), static_cast<size_t>(p.obs_dim())), a);
    out.insert(out.end(), a.begin(), a.end());
  }
  return out;
}

TEST(DeployedPolicy, PlainActorEqualsTheBackendsPolicy) {
  const std::string dir = WritePolicy("plain", "hopper", "ours@h2");
  const DeployedPolicy p = DeployedPolicy::Load(dir);
  const std::unique_ptr<LoadedPolicy> lp = LoadPolicy(dir);
  EXPECT_EQ(p.obs_dim(), 41);
  EXPECT_EQ(p.act_dim(), 3);
  EXPECT_FALSE(p.has_preprocessing());
  Env env(p.task(), p.space());
  std::span<const float> obs = env.Reset(3);
  std::vector<float> mine(3), theirs(3);
  double worst = 0.0;
  for (int t = 0; t < 50; ++t) {
    p.Predict(obs, mine);
    lp->policy(obs, theirs);
    worst = std::max(worst, MaxDiff(mine, theirs));
    const StepResult r = env.Step(theirs);
    if (r.terminated || r.truncated) break;
    obs = r.observation;
  }
  EXPECT_LE(worst, 1e-6);
  // Stochastic actions stay inside ctrlrange and differ from the mean's.
  Rng rng(5);
  std::vector<float> noisy(3);
  p.Predict(obs, noisy, /*deterministic=*/false, &rng);
  p.Predict(obs, mine);
  EXPECT_GT(MaxDiff(noisy, mine), 1e-4);
  for (float a : noisy) EXPECT_LE(std::abs(a), 1.0f);
}

TEST(DeployedPolicy, OnnxModelReadBackEqualsTheActor) {
  const DeployedPolicy p = DeployedPolicy::Load(WritePolicy("onnx", "walker2d", "ours"));
  const std::vector<float> inputs = RecordSensorInputs(p, 2, 0, 40);
  const std::string bytes = OnnxModel(p);
  const int n = static_cast<int>(inputs.size()) / p.obs_dim();
  EXPECT_LE(MaxDiff(EvaluateOnnx(bytes, inputs, n), ActAll(p, inputs)), 1e-6);
  bool has_layout = false, has_dt = false;
  for (const auto& [k, v] : OnnxMetadata(bytes)) {
    if (k == "obspace.layout") has_layout = v == LayoutJson(p);
    if (k == "control_dt") has_dt = v == "0.008";
  }
  EXPECT_TRUE(has_layout);
  EXPECT_TRUE(has_dt);
  EXPECT_THROW(EvaluateOnnx(bytes.substr(0, bytes.size() / 2), inputs, n), std::invalid_argument);
}

TEST(DeployedPolicy, ClipAndScaleHappenInsideTheModel) {
  const DeployedPolicy p = DeployedPolicy::Load(WritePolicy("pre", "hopper", "q_jt(clip=0.5;scale=2),z@h2"));
  ASSERT_TRUE(p.has_preprocessing());
  EXPECT_FLOAT_EQ(p.clip_hi()[0], 0.5f);
  EXPECT_FLOAT_EQ(p.scale()[0], 2.0f);
  EXPECT_FLOAT_EQ(p.scale()[4], 2.0f);  // q_jt at lag 1 too
  EXPECT_FLOAT_EQ(p.scale()[3], 1.0f);  // z
  // The env's observation is the preprocessed sensors: recorded inputs map back.
  Env env(p.task(), p.space());
  std::span<const float> obs = env.Reset(1);
  std::vector<float> sensors(static_cast<size_t>(p.obs_dim())), again(sensors.size());
  p.ToSensors(obs, sensors);
  p.Preprocess(sensors, again);
  EXPECT_LE(MaxDiff(again, std::vector<float>(obs.begin(), obs.end())), 1e-7);
  // Values beyond the clip: the model clips them as training did.
  std::vector<float> wild = sensors;
  wild[0] = 40.0f;
  wild[1] = -40.0f;
  const std::vector<float> onnx = EvaluateOnnx(OnnxModel(p), wild, 1);
  EXPECT_LE(MaxDiff(onnx, ActAll(p, wild)), 1e-6);
  std::vector<float> clipped = wild;
  clipped[0] = 0.5f;
  clipped[1] = -0.5f;
  EXPECT_LE(MaxDiff(onnx, ActAll(p, clipped)), 1e-7);
}

TEST(DeployedPolicy, LayoutCoversEveryDimensionWithUnitsAndSources) {
  const DeployedPolicy p =
      DeployedPolicy::Load(WritePolicy("layout", "strider", "sensor:imu_acc(noise=0.1),sensor:imu_gyro,q_jt,z@h2"));
  int next = 0;
  for (const LayoutEntry& e : p.layout()) {
    EXPECT_EQ(e.offset, next) << e.channel;
    next += e.size;
    EXPECT_EQ(e.units.size(), static_cast<size_t>(e.size)) << e.channel;
    EXPECT_EQ(e.labels.size(), static_cast<size_t>(e.size)) << e.channel;
    EXPECT_FALSE(e.source.empty());
  }
  EXPECT_EQ(next, p.obs_dim());
  const LayoutEntry& acc = p.layout()[0];
  EXPECT_EQ(acc.channel, "sensor:imu_acc");
  EXPECT_EQ(acc.units[0], "m/s^2");
  EXPECT_NE(acc.source.find("MJCF sensor 'imu_acc' (accelerometer on site 'imu')"), std::string::npos) << acc.source;
  EXPECT_DOUBLE_EQ(acc.corruption.noise, 0.1);
  EXPECT_EQ(p.layout()[1].units[0], "rad/s");
  EXPECT_TRUE(p.layout()[1].hardware);
  EXPECT_EQ(p.layout()[2].units[0], "rad");  // hinge encoders
  EXPECT_FALSE(p.layout()[3].hardware);       // z needs a state estimate
  EXPECT_EQ(p.layout().back().channel, "action_history");
  const std::string json = LayoutJson(p);
  EXPECT_NE(json.find("\"history_order\""), std::string::npos);
  EXPECT_NE(json.find("\"ctrlrange\""), std::string::npos);
  // A slide joint is in metres: InvertedDoublePendulum's cart.
  const DeployedPolicy idp = DeployedPolicy::Load(WritePolicy("idp", "inverted_double_pendulum", "q_jt,q_jt_dot"));
  EXPECT_EQ(idp.layout()[0].units[0], "m");
  EXPECT_EQ(idp.layout()[0].units[1], "rad");
  EXPECT_EQ(idp.layout()[1].units[0], "m/s");
}

TEST(DeployedPolicy, CHistoryHelperStacksFramesAsTheEnvDoes) {
  if (RunToEnd({"cc", "--version"}, "/dev/null") != 0) GTEST_SKIP() << "no C compiler (cc)";
  const DeployedPolicy p = DeployedPolicy::Load(WritePolicy("history", "hopper", "q_jt,z,prev_action@h3"));
  const fs::path dir = fs::temp_directory_path() / "obspace-deploy-test-history-c";
  fs::remove_all(dir);
  const std::vector<float> ex = RecordSensorInputs(p, 1, 0, 1);
  const DeployFiles f = WriteDeployment(p, dir.string(), "hop");
  // Frames (lag-0 values) and the actions applied between them, from the env.
  Env env(p.task(), p.space());
  const int od = p.obs_dim(), fd = p.space()->base_dim(), ad = p.act_dim();
  std::vector<float> frames, actions, stacked;
  std::span<const float> obs = env.Reset(2);
  Rng rng(9);
  for (int t = 0; t < 30; ++t) {
    frames.insert(frames.end(), obs.begin(), obs.begin() + fd);
    stacked.insert(stacked.end(), obs.begin(), obs.end());
    std::vector<float> a(static_cast<size_t>(ad));
    for (float& v : a) v = static_cast<float>(rng.Uniform(-1, 1));
    actions.insert(actions.end(), a.begin(), a.end());
    const StepResult r = env.Step(a);
    ASSERT_FALSE(r.truncated);
    if (r.terminated) break;
    obs = r.observation;
  }
  const int steps = static_cast<int>(frames.size()) / fd;
  auto write = [&](const std::string& name, const std::vector<float>& v) {
    std::ofstream o(dir / name, std::ios::binary);
    o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
  };
  write("frames.f32", frames);
  write("actions.f32", actions);
  std::ofstream(dir / "driver.c") << "#include <stdio.h>\n#include \"policy.h\"\n"
                                     "int main(void) {\n"
                                     "  float frame[HOP_FRAME_DIM], action[HOP_ACT_DIM];\n"
                                     "  FILE* fr = fopen(\"frames.f32\", \"rb\"); FILE* ac = fopen(\"actions.f32\", \"rb\");\n"
                                     "  FILE* out = fopen(\"stacked.f32\", \"wb\");\n"
                                     "  hop_history h; int t = 0;\n"
                                     "  while (fread(frame, sizeof(float), HOP_FRAME_DIM, fr) == HOP_FRAME_DIM) {\n"
                                     "    if (t == 0) hop_history_reset(&h, frame); else hop_history_push(&h, frame, action);\n"
                                     "    fwrite(hop_history_obs(&h), sizeof(float), HOP_OBS_DIM, out);\n"
                                     "    if (fread(action, sizeof(float), HOP_ACT_DIM, ac) != HOP_ACT_DIM) break;\n"
                                     "    ++t;\n  }\n  fclose(fr); fclose(ac); fclose(out);\n  return hop_self_check() ? 0 : 3;\n}\n";
  const std::string exe = (dir / "driver").string();
  ASSERT_EQ(RunToEnd({"cc", "-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-O1", "-I" + dir.string(), "-o",
                      exe, (dir / "driver.c").string(), f.source, "-lm"},
                     (dir / "cc.log").string()),
            0)
      << ReadTextFile((dir / "cc.log").string());
  const fs::path cwd = fs::current_path();
  fs::current_path(dir);
  const int rc = RunToEnd({exe}, (dir / "run.log").string());
  fs::current_path(cwd);
  ASSERT_EQ(rc, 0) << "self-check failed or the driver crashed";
  std::vector<float> got(static_cast<size_t>(steps) * od);
  std::ifstream in(dir / "stacked.f32", std::ios::binary);
  in.read(reinterpret_cast<char*>(got.data()), static_cast<std::streamsize>(got.size() * 4));
  ASSERT_EQ(in.gcount(), static_cast<std::streamsize>(got.size() * 4));
  EXPECT_EQ(got, stacked);
}

TEST(DeployedPolicy, DeploymentIsWrittenWholeOrNotAtAll) {
  const DeployedPolicy p = DeployedPolicy::Load(WritePolicy("write", "inverted_double_pendulum", "oai"));
  const fs::path base = fs::temp_directory_path() / "obspace-deploy-test-out";
  fs::remove_all(base);
  fs::create_directories(base / "taken");
  std::ofstream(base / "taken" / "notes.txt") << "mine\n";
  EXPECT_THROW(WriteDeployment(p, (base / "taken").string(), "idp"), std::invalid_argument);
  EXPECT_TRUE(fs::exists(base / "taken" / "notes.txt"));
  const DeployFiles f = WriteDeployment(p, (base / "fresh").string(), "idp");
  EXPECT_TRUE(fs::exists(f.onnx) && fs::exists(f.header) && fs::exists(f.source) && fs::exists(f.layout));
  WriteDeployment(p, (base / "fresh").string(), "idp");  // an earlier deployment is replaced
  int entries = 0;
  for (const auto& e : fs::directory_iterator(base)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 2);  // taken, fresh: no temporary folder left
  // Folders that hold no policy, with a line naming them.
  try {
    DeployedPolicy::Load((base / "taken").string());
    FAIL() << "a folder without a policy loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("taken"), std::string::npos) << e.what();
  }
  EXPECT_THROW(DeployedPolicy::Load((base / "missing").string()), std::invalid_argument);
}

}  // namespace
}  // namespace obspace
