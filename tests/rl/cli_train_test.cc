// `obspace train` / `obspace play` end to end: the run folder's files, playing
// a trained policy, refusing to overwrite a run, resuming one, and one-line
// errors. Needs the binary: ctest sets OBSPACE_BIN (skipped otherwise).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "obspace/rl/config.h"

namespace obspace {
namespace {

struct Result {
  int rc = -1;
  std::string out;
};

// Runs a shell command, returning its exit status and what it wrote to stdout.
Result Run(const std::string& cmd) {
  Result r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof(buf), p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs the binary with `args`; `stderr_only` captures stderr and drops stdout.
Result Obspace(const std::string& args, bool stderr_only = false) {
  const std::string bin = std::getenv("OBSPACE_BIN");
  return Run("'" + bin + "' " + args + (stderr_only ? " 2>&1 >/dev/null" : " 2>&1"));
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string ReadFile(const std::string& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

class CliTrain : public testing::Test {
 protected:
  void SetUp() override {
    if (std::getenv("OBSPACE_BIN") == nullptr) GTEST_SKIP() << "OBSPACE_BIN not set (run through ctest)";
    dir_ = testing::TempDir() + "obspace_cli_train_" + std::to_string(getpid());
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::string TrainArgs(int steps) const {
    return "train --task inverted_double_pendulum --sac paper --steps " + std::to_string(steps) +
           " --set eval_freq=300 --set log_interval=300 --run '" + dir_ + "'";
  }
  std::string dir_;
};

TEST_F(CliTrain, TrainPlayRefuseResume) {
  // 1. Train: the run folder gets every file.
  Result r = Obspace(TrainArgs(600));
  ASSERT_EQ(r.rc, 0) << r.out;
  for (const char* f : {"config.yaml", "progress.csv", "episodes.csv", "evaluations.csv", "scores.yaml",
                        "policy.ckpt", "checkpoint.ckpt"})
    EXPECT_TRUE(std::filesystem::exists(dir_ + "/" + f)) << f;

  // config.yaml is the resolved config: preset, then overrides.
  const TrainConfig cfg = FromYaml(ReadFile(dir_ + "/config.yaml"));
  EXPECT_EQ(cfg.task, "inverted_double_pendulum");
  EXPECT_EQ(cfg.total_steps, 600);
  EXPECT_EQ(cfg.eval_freq, 300);
  EXPECT_EQ(cfg.sac.learning_rate, 3e-3);
  EXPECT_EQ(cfg.sac.hidden, (std::vector<int>{64, 64}));

  // progress.csv: SB3 logger keys, one row per log_interval.
  const std::vector<std::string> progress = Lines(ReadFile(dir_ + "/progress.csv"));
  ASSERT_EQ(progress.size(), 3u) << "header + rows at 300 and 600";
  const std::vector<std::string> header = Split(progress[0], ',');
  for (const char* key : {"time/total_timesteps", "rollout/ep_rew_mean", "rollout/ep_len_mean", "train/critic_loss",
                          "train/actor_loss", "train/ent_coef", "train/n_updates"})
    EXPECT_NE(std::find(header.begin(), header.end(), key), header.end()) << key;
  EXPECT_EQ(Split(progress[1], ',')[0], "300");
  EXPECT_EQ(Split(progress[2], ',')[0], "600");
  for (size_t i = 1; i < progress.size(); ++i) EXPECT_EQ(Split(progress[i], ',').size(), header.size());

  // episodes.csv: finished episodes in step order, within the 600 steps.
  const std::string episodes_before = ReadFile(dir_ + "/episodes.csv");
  const std::vector<std::string> eps = Lines(episodes_before);
  ASSERT_GE(eps.size(), 2u);
  EXPECT_EQ(eps[0], "step,return,length,terminated");
  int64_t total_len = 0, last_step = 0;
  for (size_t i = 1; i < eps.size(); ++i) {
    const auto cols = Split(eps[i], ',');
    ASSERT_EQ(cols.size(), 4u) << eps[i];
    const int64_t step = std::stoll(cols[0]);
    EXPECT_GT(step, last_step);
    last_step = step;
    total_len += std::stoll(cols[2]);
  }
  EXPECT_LE(last_step, 600);
  EXPECT_EQ(total_len, last_step) << "episode lengths add up to the step of the last one";

  const std::vector<std::string> evals = Lines(ReadFile(dir_ + "/evaluations.csv"));
  ASSERT_EQ(evals.size(), 3u) << "header + evaluations at 300 and 600";
  EXPECT_EQ(Split(evals[1], ',')[0], "300");
  EXPECT_EQ(Split(evals[2], ',')[0], "600");

  const YAML::Node scores = YAML::LoadFile(dir_ + "/scores.yaml");
  EXPECT_EQ(scores["steps"].as<int64_t>(), 600);
  EXPECT_EQ(scores["episodes"].as<int64_t>(), static_cast<int64_t>(eps.size() - 1));
  for (const char* k : {"all", "half", "test"}) EXPECT_TRUE(scores[k].IsDefined()) << k;

  // 2. Play: one line per episode.
  r = Obspace("play --run '" + dir_ + "' --episodes 2");
  ASSERT_EQ(r.rc, 0) << r.out;
  int episode_lines = 0;
  for (const std::string& line : Lines(r.out)) episode_lines += line.rfind("episode ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(episode_lines, 2) << r.out;

  // 3. The same folder again without --resume: refused, one line naming it.
  r = Obspace(TrainArgs(600), /*stderr_only=*/true);
  EXPECT_NE(r.rc, 0);
  EXPECT_EQ(Lines(r.out).size(), 1u) << r.out;
  EXPECT_NE(r.out.find(dir_), std::string::npos) << r.out;
  EXPECT_EQ(ReadFile(dir_ + "/episodes.csv"), episodes_before) << "the refused run must not touch the folder";

  // 4. --resume with more steps continues the same run.
  r = Obspace(TrainArgs(900) + " --resume");
  ASSERT_EQ(r.rc, 0) << r.out;
  const std::string episodes_after = ReadFile(dir_ + "/episodes.csv");
  EXPECT_GT(Lines(episodes_after).size(), eps.size());
  EXPECT_EQ(episodes_after.rfind(episodes_before, 0), 0u) << "the first 600 steps' episodes are kept as they were";
  const std::vector<std::string> progress2 = Lines(ReadFile(dir_ + "/progress.csv"));
  ASSERT_EQ(progress2.size(), 4u);
  EXPECT_EQ(Split(progress2[3], ',')[0], "900");
  EXPECT_EQ(YAML::LoadFile(dir_ + "/scores.yaml")["steps"].as<int64_t>(), 900);
  EXPECT_EQ(FromYaml(ReadFile(dir_ + "/config.yaml")).total_steps, 900);
}

TEST_F(CliTrain, BadValueFailsWithOneLineNamingTheKey) {
  const Result r = Obspace(TrainArgs(600) + " --set sac.tau=0", /*stderr_only=*/true);
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(Lines(r.out).size(), 1u) << r.out;
  EXPECT_NE(r.out.find("sac.tau"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir_)) << "nothing is written for an invalid config";
}

TEST_F(CliTrain, UnknownKeyFailsWithOneLine) {
  const Result r = Obspace(TrainArgs(600) + " --set sac.taux=0.1", /*stderr_only=*/true);
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(Lines(r.out).size(), 1u) << r.out;
  EXPECT_NE(r.out.find("sac.taux"), std::string::npos) << r.out;
}

// An asymmetric critic from the CLI: the run records it, play loads the
// policy (its archive holds the wider critics), resume continues it, and a
// bad critic space is one line naming it.
TEST_F(CliTrain, CriticSpaceTrainsPlaysAndResumes) {
  Result r = Obspace(TrainArgs(600) + " --space rs@realistic --critic-space gc");
  ASSERT_EQ(r.rc, 0) << r.out;
  const TrainConfig cfg = FromYaml(ReadFile(dir_ + "/config.yaml"));
  ASSERT_TRUE(cfg.critic_space.has_value());
  EXPECT_EQ(cfg.critic_space->ToString(), "gc");
  r = Obspace("play --run '" + dir_ + "' --episodes 2");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("mean return"), std::string::npos) << r.out;
  r = Obspace(TrainArgs(900) + " --space rs@realistic --critic-space gc --resume");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_EQ(YAML::LoadFile(dir_ + "/scores.yaml")["steps"].as<int64_t>(), 900);
  const Result bad = Obspace(TrainArgs(600) + "x --critic-space q,warp", /*stderr_only=*/true);
  EXPECT_EQ(bad.rc, 1);
  EXPECT_EQ(Lines(bad.out).size(), 1u) << bad.out;
  EXPECT_NE(bad.out.find("critic_space='q,warp'"), std::string::npos) << bad.out;
}

TEST_F(CliTrain, PlayWithoutARunFails) {
  const Result r = Obspace("play --run '" + dir_ + "'", /*stderr_only=*/true);
  EXPECT_EQ(r.rc, 1);
  EXPECT_EQ(Lines(r.out).size(), 1u) << r.out;
  EXPECT_NE(r.out.find(dir_), std::string::npos) << r.out;
}

}  // namespace
}  // namespace obspace
