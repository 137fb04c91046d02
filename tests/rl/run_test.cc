// The run lifecycle (rl/run.h) and users' callbacks (rl/callbacks.h):
// CallbackList gives every event to every member in order and stops when
// any member says stop; a callback's state comes back exactly after a stop
// and resume, and a checkpoint keeps the state of a callback the resumed
// run is not given; clashing state names and unreadable states are refused
// naming the callback; OpenRun sets a torn checkpoint aside and starts over;
// FinishRun writes scores.yaml and policy.ckpt.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/point_mass.h"
#include "common/stop_at.h"
#include "obspace/rl/callbacks.h"
#include "obspace/rl/learner.h"
#include "obspace/rl/run.h"
#include "obspace/util/files.h"
#include "obspace/util/tensor_archive.h"

namespace obspace {
namespace {

// Counts every event it sees; its counts are its state.
class Counter : public TrainCallback {
 public:
  explicit Counter(std::string name) : name_(std::move(name)) {}
  bool OnStep(int64_t) override {
    ++steps;
    return true;
  }
  void OnEpisode(const EpisodeRecord& e) override {
    ++episodes;
    return_sum += e.ret;
  }
  void OnEvaluation(const EvalResult& e) override {
    ++evaluations;
    best = std::max(best, e.mean);
  }
  void OnLog(const LogRow&) override { ++logs; }
  std::string StateName() const override { return name_; }
  void SaveState(TensorArchive& ar) const override {
    ar.PutI64("counts", std::vector<int64_t>{steps, episodes, evaluations, logs});
    ar.PutF64("sums", std::vector<double>{return_sum, best});
  }
  void LoadState(const TensorArchive& ar) override {
    const std::vector<int64_t> c = ar.I64("counts");
    const std::vector<double> r = ar.F64("sums");
    steps = c.at(0), episodes = c.at(1), evaluations = c.at(2), logs = c.at(3);
    return_sum = r.at(0), best = r.at(1);
  }

  int64_t steps = 0, episodes = 0, evaluations = 0, logs = 0;
  double return_sum = 0.0, best = -std::numeric_limits<double>::infinity();

 private:
  std::string name_;
};

// Writes "<tag>:<event>" to a shared log; says stop at `stop_at`.
class Recorder : public TrainCallback {
 public:
  Recorder(std::vector<std::string>* log, std::string tag, int64_t stop_at = -1)
      : log_(log), tag_(std::move(tag)), stop_at_(stop_at) {}
  bool OnStep(int64_t step) override {
    log_->push_back(tag_ + ":step" + std::to_string(step));
    return step != stop_at_;
  }
  void OnEpisode(const EpisodeRecord&) override { log_->push_back(tag_ + ":episode"); }
  void OnEvaluation(const EvalResult&) override { log_->push_back(tag_ + ":evaluation"); }
  void OnLog(const LogRow&) override { log_->push_back(tag_ + ":log"); }

 private:
  std::vector<std::string>* log_;
  std::string tag_;
  int64_t stop_at_;
};

std::string RunDir(const std::string& name) {
  const std::string dir = testing::TempDir() + "obspace_run_test_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

TrainConfig Config() { return ShortPointMassConfig(1000, 5, "fused"); }  // evaluations every 200, logs every 100

void ExpectSameCounts(const Counter& a, const Counter& b) {
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.episodes, b.episodes);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(a.logs, b.logs);
  EXPECT_EQ(a.return_sum, b.return_sum);  // the same episodes, summed in the same order
  EXPECT_EQ(a.best, b.best);
}

TEST(CallbackList, GivesEveryEventToEveryMemberInOrderAndStopsWhenAnySays) {
  std::vector<std::string> log;
  Recorder a(&log, "a"), b(&log, "b", /*stop_at=*/2);
  CallbackList list({&a, &b});
  EXPECT_EQ(list.size(), 2u);
  EXPECT_TRUE(list.OnStep(1));
  EXPECT_FALSE(list.OnStep(2));  // b stops; a still sees the step
  list.OnEpisode(EpisodeRecord{});
  list.OnEvaluation(EvalResult{});
  list.OnLog(LogRow{});
  const std::vector<std::string> want = {"a:step1", "b:step1", "a:step2", "b:step2", "a:episode",
                                         "b:episode", "a:evaluation", "b:evaluation", "a:log", "b:log"};
  EXPECT_EQ(log, want);
}

TEST(CallbackList, RefusesTwoCallbacksKeepingStateUnderOneName) {
  Counter a("counter"), b("counter"), c("other");
  std::vector<std::string> log;
  Recorder plain(&log, "p");
  CallbackList inner({&a});
  CallbackList list({&plain, &plain, &inner, &c});  // stateless callbacks may repeat
  try {
    list.Add(&b);
    FAIL() << "a second 'counter' was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'counter'"), std::string::npos) << e.what();
  }
  std::vector<TrainCallback*> stateful;
  list.Stateful(stateful);
  ASSERT_EQ(stateful.size(), 2u);
  EXPECT_EQ(stateful[0], &a);
  EXPECT_EQ(stateful[1], &c);
}

TEST(RunLifecycle, ACallbacksStateComesBackExactlyAfterAStopAndResume) {
  const TrainConfig cfg = Config();
  Counter whole("counter");
  {
    const auto l = OpenRun("whole", cfg, RunDir("whole"), PointMassTask());
    l->Learn(&whole);
  }
  ASSERT_EQ(whole.steps, 1000);
  ASSERT_EQ(whole.evaluations, 5);
  ASSERT_GT(whole.episodes, 0);

  const std::string dir = RunDir("stopped");
  {
    Counter first("counter");
    StopAt stop(400);
    CallbackList list({&first, &stop});
    const auto l = OpenRun("stopped", cfg, dir, PointMassTask());
    EXPECT_EQ(l->Learn(&list), 400);  // the end writes the checkpoint, the counter's state in it
    EXPECT_EQ(first.steps, 400);
  }
  Counter resumed("counter");  // a new object: all it knows comes from the checkpoint
  const auto l = OpenRun("stopped", cfg, dir, PointMassTask());
  ASSERT_EQ(l->steps_done(), 400);
  l->Learn(&resumed);
  ExpectSameCounts(resumed, whole);
}

TEST(RunLifecycle, ACheckpointKeepsTheStateOfACallbackTheResumedRunIsNotGiven) {
  const TrainConfig cfg = Config();
  const std::string dir = RunDir("kept");
  {
    Counter c("counter");
    StopAt stop(300);
    CallbackList list({&c, &stop});
    OpenRun("kept", cfg, dir, PointMassTask())->Learn(&list);
  }
  {
    StopAt stop(600);  // steps 301..600 without the counter
    OpenRun("kept", cfg, dir, PointMassTask())->Learn(&stop);
  }
  Counter c("counter");
  Counter fresh("fresh");  // new to the run: starts from nothing
  CallbackList list({&c, &fresh});
  OpenRun("kept", cfg, dir, PointMassTask())->Learn(&list);
  EXPECT_EQ(c.steps, 300 + 400);
  EXPECT_EQ(c.evaluations, 1 + 2);  // at 200; then 800 and 1000
  EXPECT_EQ(fresh.steps, 400);
}

// Stands in for a kill: throws at a step.
class KillAt : public TrainCallback {
 public:
  explicit KillAt(int64_t at) : at_(at) {}
  bool OnStep(int64_t step) override {
    if (step == at_) throw std::runtime_error("killed");
    return true;
  }

 private:
  int64_t at_;
};

TEST(RunLifecycle, APeriodicCheckpointHoldsTheCallbacksStateOfItsStep) {
  TrainConfig cfg = Config();
  cfg.checkpoint_freq = 200;
  Counter whole("counter");
  OpenRun("whole", cfg, RunDir("periodic_whole"), PointMassTask())->Learn(&whole);
  const std::string dir = RunDir("periodic");
  {
    Counter c("counter");
    KillAt kill(517);  // after the checkpoint at 400, before the one at 600
    CallbackList list({&c, &kill});
    const auto l = OpenRun("periodic", cfg, dir, PointMassTask());
    EXPECT_THROW(l->Learn(&list), std::runtime_error);
  }
  Counter resumed("counter");
  const auto l = OpenRun("periodic", cfg, dir, PointMassTask());
  ASSERT_EQ(l->steps_done(), 400);
  l->Learn(&resumed);
  ExpectSameCounts(resumed, whole);
}

TEST(RunLifecycle, ASecondLearnKeepsTheCallbacksLiveStateAndEverySaveHasIt) {
  const TrainConfig cfg = Config();
  const std::string dir = RunDir("twice");
  {
    Counter c("counter");
    StopAt stop(300);
    CallbackList list({&c, &stop});
    OpenRun("twice", cfg, dir, PointMassTask())->Learn(&list);
  }
  Counter c("counter");
  const auto l = OpenRun("twice", cfg, dir, PointMassTask());
  StopAt stop(500);
  CallbackList first({&c, &stop});
  l->Learn(&first);  // 301..500: the state from the checkpoint, then live
  ASSERT_EQ(c.steps, 500);
  l->Learn(&c);  // goes on to 1000 in the same process: not handed the step-300 state again
  EXPECT_EQ(c.steps, 1000);
  // A save without the callback keeps the last state it had.
  l->SaveCheckpoint(dir + "/manual.ckpt");
  Counter reread("counter");
  reread.LoadState(TensorArchive::Parse(TensorArchive::ReadFile(dir + "/manual.ckpt").Bytes("callback:counter"), "t"));
  EXPECT_EQ(reread.steps, 1000);
}

// A counter whose state reader wants an entry its writer never wrote.
class Misreader : public Counter {
 public:
  Misreader() : Counter("counter") {}
  void LoadState(const TensorArchive& ar) override { ar.F64("no_such_entry"); }
};

TEST(RunLifecycle, AStateItsCallbackCannotReadIsRefusedNamingTheCallback) {
  const TrainConfig cfg = Config();
  const std::string dir = RunDir("misread");
  {
    Counter c("counter");
    StopAt stop(200);
    CallbackList list({&c, &stop});
    OpenRun("misread", cfg, dir, PointMassTask())->Learn(&list);
  }
  Misreader m;
  const auto l = OpenRun("misread", cfg, dir, PointMassTask());
  try {
    l->Learn(&m);
    FAIL() << "an unreadable callback state was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("training callback 'counter'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(l->steps_done(), 200);  // nothing trained
}

TEST(RunLifecycle, OpenRunSetsATornCheckpointAsideAndStartsOver) {
  const std::string dir = RunDir("torn");
  std::filesystem::create_directories(dir);
  WriteFileAtomic(dir + "/checkpoint.ckpt", "OBSARCH1 and then nothing an archive needs");
  const auto l = OpenRun("torn", Config(), dir, PointMassTask());
  EXPECT_EQ(l->steps_done(), 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/checkpoint.ckpt"));
  int aside = 0;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    aside += f.path().filename().string().rfind("checkpoint.ckpt.unreadable-", 0) == 0;
  EXPECT_EQ(aside, 1);
}

TEST(RunLifecycle, FinishRunWritesScoresAndThePolicy) {
  TrainConfig cfg = Config();
  cfg.total_steps = 300;
  cfg.test_episodes = 2;
  const std::string dir = RunDir("finish");
  const auto l = OpenRun("finish", cfg, dir, PointMassTask());
  l->Learn();
  const Scores s = FinishRun(*l);
  EXPECT_EQ(s.episodes, static_cast<int64_t>(l->episodes().size()));
  const std::string scores = ReadTextFile(dir + "/scores.yaml");
  EXPECT_EQ(scores.rfind("steps: 300\nepisodes: " + std::to_string(s.episodes) + "\n", 0), 0u) << scores;
  const TensorArchive policy = TensorArchive::ReadFile(dir + "/policy.ckpt");
  EXPECT_EQ(policy.kind(), "policy");
  EXPECT_EQ(policy.Text("config"), ToYaml(l->config()));
  EXPECT_EQ(policy.Text("provenance_record"), l->ProvenanceRecordLine());
  EXPECT_FALSE(policy.Has("rb_obs"));  // no replay buffer
}

}  // namespace
}  // namespace obspace
