// The child side of a probe (`obspace probe-job`): a request with
// checkpoint_freq checkpoints its dropout policy's training in <dir>/run, a
// probe stopped mid-training resumes there and gives the result of one
// trained in one go, and the checkpoint goes once the result is written.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "obspace/rl/callbacks.h"
#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/study/search_stage.h"
#include "obspace/study/stage_context.h"
#include "obspace/rl/run.h"
#include "obspace/study/trial_runner.h"
#include "obspace/util/files.h"
#include "common/stop_at.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

TrainConfig SmallProbeConfig() {
  TrainConfig cfg;
  cfg.task = "hopper";
  cfg.space = ParseSpaceSpec("oai");
  cfg.total_steps = 600;
  cfg.seed = 2;
  cfg.log_interval = 200;
  cfg.sac.hidden = {32, 32};
  cfg.sac.batch_size = 32;
  cfg.sac.learning_starts = 100;
  return cfg;
}

std::string FreshDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "obspace_probe_child_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// probe_result.yaml without its wall_seconds line (the one thing that differs).
std::string ResultWithoutWall(const std::string& dir) {
  const std::string text = ReadTextFile(dir + "/probe_result.yaml");
  const size_t at = text.find("wall_seconds:");
  if (at == std::string::npos) return text;
  return text.substr(0, at) + text.substr(text.find('\n', at) + 1);
}

TEST(ProbeChildTest, AStoppedProbeResumesFromItsCheckpointWithTheSameResult) {
  ProbeOptions popt;
  popt.episodes = 2;
  popt.threshold = 0.05;
  TrainConfig cfg = SmallProbeConfig();
  const std::string request = ProbeRequest(cfg, 0.1, popt);

  // In one go, as requests written before checkpoints were (no checkpoint_freq).
  const std::string whole = FreshDir("whole");
  WriteFileAtomic(whole + "/probe.yaml", request);
  ASSERT_EQ(RunProbeChild(whole), 0);
  EXPECT_FALSE(fs::exists(whole + "/run"));

  // Checkpointing every 200 steps, stopped at 300 and run again.
  const std::string resumed = FreshDir("resumed");
  WriteFileAtomic(resumed + "/probe.yaml", request + "checkpoint_freq: 200\n");
  TrainConfig train = cfg;
  train.checkpoint_freq = 200;
  {
    const std::unique_ptr<SacLearner> l = OpenRun("probe", train, resumed + "/run");
    StopAt stop(300);
    l->Learn(&stop);
    ASSERT_LT(l->steps_done(), train.total_steps);
  }
  ASSERT_TRUE(fs::exists(resumed + "/run/checkpoint.ckpt"));
  ASSERT_GT(ReadCheckpointConfig(resumed + "/run/checkpoint.ckpt").total_steps, 0);
  testing::internal::CaptureStderr();
  const int rc = RunProbeChild(resumed);
  const std::string err = testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("resuming from checkpoint at step"), std::string::npos) << err;
  EXPECT_EQ(ResultWithoutWall(resumed), ResultWithoutWall(whole));
  EXPECT_TRUE(fs::exists(resumed + "/run/episodes.csv"));
  EXPECT_FALSE(fs::exists(resumed + "/run/checkpoint.ckpt"));  // its replay buffer is not kept
  fs::remove_all(whole);
  fs::remove_all(resumed);
}

}  // namespace
}  // namespace obspace
