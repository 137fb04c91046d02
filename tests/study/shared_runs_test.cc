// Two searches of one experiment that need the same run (the paper's search
// and the fast mode share the start space and the Algorithm 2 policies of
// the spaces both accept) train it once: the second waits for the first and
// reads its result, even when both ask at the same moment.
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <mutex>
#include <string>
#include <thread>

#include "obspace/study/experiment.h"
#include "obspace/study/search_stage.h"
#include "obspace/util/files.h"

namespace obspace {
namespace {

namespace fs = std::filesystem;

// Scripted candidates: a space's training return grows with its channel
// count, so every round accepts (and probes) something; each run takes long
// enough that two searches asking together would overlap.
class CountingExecutor final : public StageExecutor {
 public:
  int slots() const override { return 4; }

  TrialOutcome RunCandidate(const Trial& t) override {
    Count("trial " + t.id);
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    const double level = 100.0 * static_cast<double>(t.config.space.ToString().size());
    TrialOutcome o;
    o.id = t.id;
    o.ok = true;
    for (int i = 1; i <= 10; ++i) {
      const int64_t step = t.config.total_steps * i / 10;
      o.episodes.push_back(EpisodeRecord{step, level * i / 10.0, 10, true});
    }
    double sum = 0.0;
    for (const EpisodeRecord& e : o.episodes) sum += e.ret;
    o.scores.all = sum / static_cast<double>(o.episodes.size());
    o.scores.half = o.scores.test = o.scores.all;
    o.scores.episodes = static_cast<int64_t>(o.episodes.size());
    return o;
  }

  std::string RunProbe(const std::string& dir) override {
    Count("probe " + fs::path(dir).filename().string());
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    YAML::Emitter e;
    e << YAML::BeginMap << YAML::Key << "base_score" << YAML::Value << 1000.0 << YAML::Key << "base_std"
      << YAML::Value << 1.0 << YAML::Key << "removed" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq
      << YAML::Key << "channels" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq << YAML::EndMap;
    WriteFileAtomic(dir + "/probe_result.yaml", std::string(e.c_str()) + "\n");
    return "";
  }

  std::map<std::string, int> counts() {
    std::lock_guard lock(mu_);
    return counts_;
  }

 private:
  void Count(const std::string& key) {
    std::lock_guard lock(mu_);
    ++counts_[key];
  }
  std::mutex mu_;
  std::map<std::string, int> counts_;
};

TEST(SharedRunsTest, TwoSearchesTrainASharedRunOnce) {
  const std::string dir = (fs::temp_directory_path() / ("obspace-shared-" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  const Experiment exp = ParseExperiment(R"(
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 1000, metric: all}
  twin: {steps: 1000, metric: all}
seeds: 2
sac_preset: paper
)",
                                         "shared");
  RunOptions opt;
  opt.exp_dir = dir;
  opt.jobs = 4;
  opt.quiet = true;
  CountingExecutor exec;
  const SearchStageSummary sum = RunSearchStage(exp, opt, &exec);
  EXPECT_EQ(sum.failed, 0);
  ASSERT_EQ(sum.completed, 4);
  const std::map<std::string, int> counts = exec.counts();
  int probes = 0;
  for (const auto& [key, n] : counts) {
    EXPECT_EQ(n, 1) << key << " ran " << n << " times";
    probes += key.rfind("probe ", 0) == 0;
  }
  EXPECT_GT(probes, 0);
  // The twin searches (same settings) decide alike and select the same space.
  for (size_t j = 0; j < sum.results.size(); ++j) ASSERT_TRUE(sum.results[j].ok) << sum.results[j].message;
  EXPECT_EQ(sum.results[0].selected_space.ToString(), sum.results[2].selected_space.ToString());
  fs::remove_all(dir);
}

TEST(SharedRunsTest, PaperAndFastModeShareTheStartSpaceAndProbes) {
  const std::string dir = (fs::temp_directory_path() / ("obspace-shared-pf-" + std::to_string(getpid()))).string();
  fs::remove_all(dir);
  const Experiment exp = ParseExperiment(R"(
tasks: [inverted_double_pendulum]
searches:
  paper: {steps: 1000, metric: all}
  fast: {steps: 1000, metric: all, race: default}
seeds: 2
sac_preset: paper
)",
                                         "shared-pf");
  RunOptions opt;
  opt.exp_dir = dir;
  opt.jobs = 2;
  opt.quiet = true;
  CountingExecutor exec;
  const SearchStageSummary sum = RunSearchStage(exp, opt, &exec);
  ASSERT_EQ(sum.completed, 4);
  for (const auto& [key, n] : exec.counts()) EXPECT_EQ(n, 1) << key << " ran " << n << " times";
  // Each seed's start space was trained once for both modes.
  EXPECT_GE(sum.candidates_reused, 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace obspace
