// Checkpoints: a run stopped, saved, loaded into a fresh learner and continued
// is bit-identical to the uninterrupted run (stopped mid-episode, with
// evaluations and updates on both sides of the stop), for each backend.
// Checkpoints of either backend load into the other. Bad checkpoints fail
// with UnreadableCheckpoint (torn, foreign) or std::invalid_argument (another
// run's) naming the file; a failed write keeps the last good checkpoint.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/rl/learner.h"
#include "obspace/torch/torch_sac.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/files.h"
#include "obspace/util/provenance.h"
#include "obspace/util/tensor_archive.h"
#include "common/point_mass.h"
#include "common/stop_at.h"

namespace obspace {

// Defined in trivial_task_test.cc.

namespace {

constexpr int64_t kSteps = 600;

TrainConfig HopperConfig(int64_t steps, const std::string& backend = "fused") {
  TrainConfig cfg;
  cfg.sac.backend = backend;
  cfg.task = "hopper";
  cfg.space = ParseSpaceSpec("oai");
  cfg.total_steps = steps;
  cfg.seed = 3;
  cfg.eval_freq = 200;
  cfg.eval_episodes = 2;
  cfg.test_episodes = 0;
  cfg.log_interval = 100;
  cfg.checkpoint_freq = 0;
  cfg.sac.hidden = {64, 64};
  cfg.sac.batch_size = 64;
  cfg.sac.learning_starts = 100;
  cfg.sac.backend = backend;
  return cfg;
}

std::string TempPath(const std::string& name) {
  const std::string path = testing::TempDir() + "obspace_rl_ckpt_" + name;
  std::filesystem::remove(path);
  return path;
}

template <typename F>
std::string InvalidArgumentMessage(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected std::invalid_argument, got: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected std::invalid_argument";
  return "";
}

// Every learned value of the learner (networks, targets, optimizer moments,
// temperature), in a fixed order, with a name for messages.
std::vector<std::pair<std::string, std::vector<float>>> NamedState(SacLearner& l) {
  const SacState s = l.backend().ExportState();
  return {{"actor", s.actor},
          {"critic", s.critic},
          {"target", s.critic_target},
          {"actor_opt.m", s.actor_opt.m},
          {"actor_opt.v", s.actor_opt.v},
          {"critic_opt.m", s.critic_opt.m},
          {"critic_opt.v", s.critic_opt.v},
          {"log_alpha", {s.log_alpha}},
          {"alpha_opt", {s.alpha_opt.m[0], s.alpha_opt.v[0]}},
          {"steps", {static_cast<float>(s.actor_opt.step), static_cast<float>(s.critic_opt.step),
                     static_cast<float>(s.alpha_opt.step), static_cast<float>(s.num_updates)}}};
}

// Bit-exact equality of everything a run records and learns.
void ExpectSameRun(SacLearner& a, SacLearner& b) {
  EXPECT_EQ(a.steps_done(), b.steps_done());
  EXPECT_EQ(a.backend().num_updates(), b.backend().num_updates());
  ASSERT_EQ(a.episodes().size(), b.episodes().size());
  for (size_t i = 0; i < a.episodes().size(); ++i) {
    const EpisodeRecord &x = a.episodes()[i], &y = b.episodes()[i];
    EXPECT_EQ(x.step, y.step) << "episode " << i;
    EXPECT_EQ(x.ret, y.ret) << "episode " << i;
    EXPECT_EQ(x.length, y.length) << "episode " << i;
    EXPECT_EQ(x.terminated, y.terminated) << "episode " << i;
  }
  ASSERT_EQ(a.evaluations().size(), b.evaluations().size());
  for (size_t i = 0; i < a.evaluations().size(); ++i) {
    EXPECT_EQ(a.evaluations()[i].step, b.evaluations()[i].step) << "evaluation " << i;
    EXPECT_EQ(a.evaluations()[i].returns, b.evaluations()[i].returns) << "evaluation " << i;
    EXPECT_EQ(a.evaluations()[i].lengths, b.evaluations()[i].lengths) << "evaluation " << i;
  }
  ASSERT_EQ(a.log_rows().size(), b.log_rows().size());
  for (size_t i = 0; i < a.log_rows().size(); ++i) {
    const LogRow &x = a.log_rows()[i], &y = b.log_rows()[i];
    EXPECT_EQ(x.step, y.step) << "log row " << i;
    EXPECT_EQ(x.episodes, y.episodes) << "log row " << i;
    EXPECT_EQ(x.ep_rew_mean, y.ep_rew_mean) << "log row " << i;
    EXPECT_EQ(x.n_updates, y.n_updates) << "log row " << i;
    EXPECT_EQ(x.train.critic_loss, y.train.critic_loss) << "log row " << i;
    EXPECT_EQ(x.train.alpha, y.train.alpha) << "log row " << i;
  }
  const auto sa = NamedState(a), sb = NamedState(b);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i)
    EXPECT_TRUE(sa[i].second == sb[i].second) << sa[i].first << " differs";
}

// A step near `at` where no episode of `full` (the same seed's uninterrupted
// run) ends, so a stop there falls inside an episode whatever the CPU's
// numbers make the episodes' lengths.
int64_t MidEpisodeStep(const SacLearner& full, int64_t at) {
  for (;; ++at) {
    bool ends = false;
    for (const EpisodeRecord& e : full.episodes()) ends = ends || e.step == at;
    if (!ends) return at;
  }
}

// Parameterized by the backend; the uninterrupted run is trained once per backend.
class HopperCheckpoint : public testing::TestWithParam<std::string> {
 protected:
  static void TearDownTestSuite() { full_.clear(); }
  static TrainConfig Config(int64_t steps) { return HopperConfig(steps, GetParam()); }
  static SacLearner& Full() {
    auto& l = full_[GetParam()];
    if (!l) {
      l = std::make_unique<SacLearner>(Config(kSteps));
      l->Learn();
    }
    return *l;
  }
  static std::map<std::string, std::unique_ptr<SacLearner>> full_;  // the uninterrupted runs
};
std::map<std::string, std::unique_ptr<SacLearner>> HopperCheckpoint::full_;

TEST_P(HopperCheckpoint, StopSaveLoadContinueIsBitIdentical) {
  const std::string path = TempPath(GetParam() + "_half.pt");
  const int64_t half = MidEpisodeStep(Full(), kSteps / 2);
  {
    SacLearner first(Config(kSteps));
    StopAt stop(half);
    ASSERT_EQ(first.Learn(&stop), half);
    // The stop falls inside an episode, so the env and the episode's
    // running return travel through the checkpoint too.
    ASSERT_FALSE(first.episodes().empty());
    ASSERT_LT(first.episodes().back().step, half);
    ASSERT_EQ(first.evaluations().size(), 1u);  // one evaluation before the stop, two after
    first.SaveCheckpoint(path);
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  ASSERT_FALSE(std::filesystem::exists(path + ".tmp"));
  SacLearner resumed(Config(kSteps));
  resumed.LoadCheckpoint(path);
  EXPECT_EQ(resumed.steps_done(), half);
  EXPECT_EQ(resumed.Learn(), kSteps);
  ASSERT_EQ(Full().evaluations().size(), 3u);
  ExpectSameRun(Full(), resumed);
  // Not vacuous: training changed the networks from their initialization.
  SacLearner fresh(Config(kSteps));
  EXPECT_NE(fresh.backend().ExportState().actor, Full().backend().ExportState().actor);
  EXPECT_EQ(resumed.backend().name(), GetParam());
  std::filesystem::remove(path);
}

TEST_P(HopperCheckpoint, LoadingIntoAFreshLearnerRestoresPolicyAndRecords) {
  const std::string path = TempPath(GetParam() + "_end.pt");
  Full().SaveCheckpoint(path);
  SacLearner loaded(Config(kSteps));
  loaded.LoadCheckpoint(path);
  ExpectSameRun(Full(), loaded);
  // Nothing left to train; the policies act identically.
  EXPECT_EQ(loaded.Learn(), kSteps);
  std::vector<float> obs(Full().space()->dim(), 0.1f), a(3), b(3);
  Full().DeterministicPolicy()(obs, a);
  loaded.DeterministicPolicy()(obs, b);
  EXPECT_EQ(a, b);
  std::filesystem::remove(path);
}

// Reads the replay-buffer cursor {pos, full} stored in a checkpoint.
std::vector<int64_t> BufferCursor(const std::string& path) { return TensorArchive::ReadFile(path).I64("rb_cursor"); }

TEST_P(HopperCheckpoint, ResumeWithMoreStepsKeepsOnlyRealTransitions) {
  // `obspace train --resume --steps N` loads a run whose replay buffer was
  // sized to its old total_steps. Continuing must not count unwritten rows as
  // data: the continued run is the same as a run planned for N from the start.
  const std::string path = TempPath(GetParam() + "_grow.pt");
  Full().SaveCheckpoint(path);
  const std::vector<int64_t> saved = BufferCursor(path);
  SacLearner longer(Config(kSteps + 300));
  longer.LoadCheckpoint(path);
  StopAt stop(kSteps + 1);
  longer.Learn(&stop);
  const std::string path2 = TempPath(GetParam() + "_grow2.pt");
  longer.SaveCheckpoint(path2);
  // Rows written so far: the saved ones plus one (the step is a stable one).
  const int64_t saved_rows = saved[1] ? kSteps : saved[0];
  EXPECT_EQ(BufferCursor(path2), (std::vector<int64_t>{saved_rows + 1, 0}))
      << "saved cursor {" << saved[0] << ", " << saved[1] << "}";
  longer.Learn();
  SacLearner planned(Config(kSteps + 300));
  planned.Learn();
  ExpectSameRun(planned, longer);
  std::filesystem::remove(path);
  std::filesystem::remove(path2);
}

TEST_P(HopperCheckpoint, LoadsIntoTheOtherBackend) {
  // Either backend's checkpoint loads into the other: the same networks,
  // moments, temperature and records; training then continues there (with
  // that backend's own random stream, so not bit-identical to staying).
  const std::string other = GetParam() == "fused" ? "torch" : "fused";
  const std::string path = TempPath(GetParam() + "_cross.pt");
  Full().SaveCheckpoint(path);
  TrainConfig cfg = HopperConfig(kSteps + 100, other);
  SacLearner loaded(cfg);
  loaded.LoadCheckpoint(path);
  EXPECT_EQ(loaded.backend().name(), other);
  const auto sa = NamedState(Full()), sb = NamedState(loaded);
  ASSERT_EQ(sa.size(), sb.size());
  for (size_t i = 0; i < sa.size(); ++i) EXPECT_TRUE(sa[i].second == sb[i].second) << sa[i].first << " differs";
  std::vector<float> obs(Full().space()->dim(), 0.1f), a(3), b(3);
  Full().DeterministicPolicy()(obs, a);
  loaded.DeterministicPolicy()(obs, b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], 1e-5);
  EXPECT_EQ(loaded.Learn(), kSteps + 100);
  EXPECT_EQ(loaded.backend().num_updates(), Full().backend().num_updates() + 100);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Backends, HopperCheckpoint, testing::Values("fused", "torch"),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

TEST(Checkpoint, MissingFileThrowsNamingIt) {
  SacLearner l(HopperConfig(10));
  const std::string path = TempPath("does_not_exist.pt");
  const std::string msg = InvalidArgumentMessage([&] { l.LoadCheckpoint(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
}

// Expects `f` to throw UnreadableCheckpoint; returns its message.
template <class F>
std::string UnreadableMessage(F f) {
  try {
    f();
  } catch (const UnreadableCheckpoint& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
    return "";
  }
  ADD_FAILURE() << "no exception";
  return "";
}

TEST(Checkpoint, GarbageFileThrowsUnreadableNamingIt) {
  SacLearner l(HopperConfig(10));
  const std::string path = TempPath("garbage.pt");
  std::ofstream(path) << "this is not a torch archive\n";
  const std::string msg = UnreadableMessage([&] { l.LoadCheckpoint(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  std::filesystem::remove(path);
}

TEST(Checkpoint, TornFileIsUnreadableAndCanBeSetAside) {
  SacLearner l(HopperConfig(200));
  l.Learn();
  const std::string path = TempPath("torn.pt");
  l.SaveCheckpoint(path);
  EXPECT_EQ(ReadCheckpointConfig(path).total_steps, 200);
  std::filesystem::resize_file(path, std::filesystem::file_size(path) / 2);
  SacLearner fresh(HopperConfig(200));
  const std::string msg = UnreadableMessage([&] { fresh.LoadCheckpoint(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  UnreadableMessage([&] { ReadCheckpointConfig(path); });
  const std::string aside = SetAsideCheckpoint(path);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(std::filesystem::exists(aside));
  EXPECT_EQ(aside.rfind(path + ".unreadable-", 0), 0u) << aside;
  std::filesystem::remove(aside);
}

TEST(Checkpoint, AFailedWriteNamesTheFileAndKeepsTheLastGoodOne) {
  // The write of the new checkpoint fails with ENOSPC, as on a full disk
  // (util/files.cc's fault injection).
  SacLearner l(HopperConfig(200));
  l.Learn();
  const std::string path = TempPath("full.pt");
  l.SaveCheckpoint(path);
  const auto good_size = std::filesystem::file_size(path);
  ::setenv("OBSPACE_INJECT_ENOSPC", "full.pt", 1);
  try {
    l.SaveCheckpoint(path);
    ADD_FAILURE() << "the write to a full disk succeeded";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("cannot write '" + path + "'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("No space left on device"), std::string::npos) << msg;
  }
  ::unsetenv("OBSPACE_INJECT_ENOSPC");
  EXPECT_EQ(std::filesystem::file_size(path), good_size);
  SacLearner back(HopperConfig(200));
  back.LoadCheckpoint(path);
  EXPECT_EQ(back.steps_done(), 200);
  std::filesystem::remove(path);
}

// A resumed run's record names every program that trained it: one line when
// one program did (the same one resumed), the last program's line then each
// earlier one's with its steps otherwise; an old checkpoint without the
// history names its last saver only, and a malformed history never costs
// the checkpoint. The training seconds of earlier processes come along.
TEST(Checkpoint, ResumedRunRecordNamesEachProgram) {
  SacLearner a(HopperConfig(300));
  a.Learn();
  // The program's line, then the engine's GEMM kernel (the default: oneDNN
  // fp32 and the implementation it picked; OpenBLAS runs add nothing).
  const std::string engine = a.backend().EngineText();
  const std::string here = ProvenanceLine(CurrentProvenance()) + (engine.empty() ? "" : "; " + engine);
  if (a.backend().name() == "fused") {
    EXPECT_EQ(engine.rfind("GEMM onednn fp32 ", 0), 0u) << engine;
  }
  EXPECT_EQ(a.ProvenanceRecordLine(), here);
  const std::string path = TempPath("history.pt");
  a.SaveCheckpoint(path);
  EXPECT_EQ(a.earlier_seconds(), 0.0);
  {
    SacLearner b(HopperConfig(400));
    b.LoadCheckpoint(path);
    EXPECT_GT(b.earlier_seconds(), 0.0);  // a's training time comes along
    b.Learn();
    EXPECT_EQ(b.ProvenanceRecordLine(), here);  // one program: the plain line
  }
  const std::string other = "obspace 0.1.0 (0123abc); MuJoCo 2.2.2; OpenBLAS 0.3.21 Cooperlake";
  // Rewrites one text entry of the checkpoint ("" drops it).
  const auto rewrite = [&](const std::string& key, const std::string& text) {
    TensorArchive ar = TensorArchive::ReadFile(path);
    if (text.empty()) {
      ar.Erase(key);
    } else {
      ar.PutText(key, text);
    }
    WriteFileAtomic(path, ar.Serialize());
  };
  rewrite("provenance_history", "0 300 " + other + "\n");
  {
    SacLearner b(HopperConfig(400));
    b.LoadCheckpoint(path);
    EXPECT_EQ(b.steps_done(), 300);
    b.Learn();
    EXPECT_EQ(b.ProvenanceRecordLine(), here + " | steps 0-300: " + other);
    const std::vector<std::string> lines = ProvenanceLines(b.ProvenanceRecordLine());
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0], here);
    EXPECT_EQ(lines[1], other);
    // Saved again, the history keeps both programs for the next resume.
    const std::string again = TempPath("history_again.pt");
    b.SaveCheckpoint(again);
    SacLearner c(HopperConfig(500));
    c.LoadCheckpoint(again);
    c.Learn();
    EXPECT_EQ(c.ProvenanceRecordLine(), here + " | steps 0-300: " + other);
    std::filesystem::remove(again);
  }
  // As written before 2026-12-18: only the last saver, no history, no time.
  rewrite("provenance_history", "");
  rewrite("train_seconds", "");
  rewrite("provenance", "obspace: 0.1.0\ncommit: 0123abc\nmujoco: 2.2.2\nblas: OpenBLAS 0.3.21 Cooperlake\n");
  {
    SacLearner b(HopperConfig(400));
    b.LoadCheckpoint(path);
    EXPECT_EQ(b.earlier_seconds(), 0.0);
    b.Learn();
    EXPECT_EQ(b.ProvenanceRecordLine(), here + " | steps up to 300: " + other);
  }
  rewrite("provenance_history", "garbage\n");
  {
    SacLearner b(HopperConfig(400));
    b.LoadCheckpoint(path);  // the checkpoint is still used
    EXPECT_EQ(b.steps_done(), 300);
    const std::string record = b.ProvenanceRecordLine();
    EXPECT_EQ(record.rfind(here + " | steps up to 300: unknown (unreadable provenance", 0), 0u) << record;
  }
  std::filesystem::remove(path);
}

TEST(Checkpoint, OtherSpaceOrNetworkThrows) {
  const std::string path = TempPath("oai.pt");
  SacLearner oai(HopperConfig(10));
  oai.Learn();
  oai.SaveCheckpoint(path);

  TrainConfig rs_cfg = HopperConfig(10);
  rs_cfg.space = ParseSpaceSpec("rs");
  SacLearner rs(rs_cfg);
  std::string msg = InvalidArgumentMessage([&] { rs.LoadCheckpoint(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("rs"), std::string::npos) << msg;

  TrainConfig wide_cfg = HopperConfig(10);
  wide_cfg.sac.hidden = {32, 32};
  SacLearner wide(wide_cfg);
  msg = InvalidArgumentMessage([&] { wide.LoadCheckpoint(path); });
  EXPECT_NE(msg.find(path), std::string::npos) << msg;

  TrainConfig other_task = HopperConfig(10);
  other_task.task = "walker2d";
  SacLearner walker(other_task);
  msg = InvalidArgumentMessage([&] { walker.LoadCheckpoint(path); });
  EXPECT_NE(msg.find("hopper"), std::string::npos) << msg;
  std::filesystem::remove(path);
}

// An asymmetric critic (RS actor, privileged q, q_dot, contact critic): stop,
// save, load and continue is the uninterrupted run in both backends (the
// critic's replay rows, its view of the env and the loop's critic
// observation travel through the checkpoint); a checkpoint of the symmetric
// run, or of another critic space, is refused naming both.
TEST_P(HopperCheckpoint, AsymmetricCriticResumesBitIdentical) {
  TrainConfig cfg = Config(kSteps);
  cfg.space = ParseSpaceSpec("rs@realistic");
  cfg.critic_space = ParseSpaceSpec("q,q_dot,contact");
  SacLearner full(cfg);
  full.Learn();
  ASSERT_NE(full.critic_space(), nullptr);
  EXPECT_EQ(full.buffer().critic_dim(), 12);
  // The critics read 12 + 3 inputs; the actor 15 (RS).
  EXPECT_EQ(full.backend().ExportState().critic.size(), 2u * ((12 + 3) * 64 + 64 + 64 * 64 + 64 + 64 + 1));
  const std::string path = TempPath(GetParam() + "_asym.pt");
  {
    SacLearner first(cfg);
    const int64_t half = MidEpisodeStep(full, kSteps / 2);
    StopAt stop(half);
    ASSERT_EQ(first.Learn(&stop), half);
    ASSERT_LT(first.episodes().back().step, half);
    first.SaveCheckpoint(path);
  }
  SacLearner resumed(cfg);
  resumed.LoadCheckpoint(path);
  EXPECT_EQ(resumed.Learn(), kSteps);
  ExpectSameRun(full, resumed);
  // Not the symmetric run: the critic changes what is learned.
  TrainConfig sym = cfg;
  sym.critic_space.reset();
  SacLearner symmetric(sym);
  symmetric.Learn();
  EXPECT_NE(symmetric.episodes().back().ret, full.episodes().back().ret);
  std::string msg = InvalidArgumentMessage([&] { symmetric.LoadCheckpoint(path); });
  EXPECT_NE(msg.find("(critic gc,contact)"), std::string::npos) << msg;  // q,q_dot is the preset gc
  TrainConfig other = cfg;
  other.critic_space = ParseSpaceSpec("gc");
  SacLearner gc(other);
  msg = InvalidArgumentMessage([&] { gc.LoadCheckpoint(path); });
  EXPECT_NE(msg.find("(critic gc)"), std::string::npos) << msg;
  std::filesystem::remove(path);
}

// config stop_below (the fast search's race): training ends right after the
// check step when the episodes so far score below the limit, continues past
// it otherwise, and a run resumed from the stopped run's last checkpoint
// stays stopped (the decision is derived again from the episodes).
TEST(Checkpoint, StopBelowEndsTrainingAtTheCheckAndStaysEnded) {
  TrainConfig cfg = PointMassConfig(400, 2);
  cfg.sac.learning_starts = 100;
  cfg.sac.hidden = {16, 16};
  cfg.stop_below = {{150, 1e9}};  // no return reaches this
  SacLearner stopped(cfg, "", PointMassTask());
  EXPECT_EQ(stopped.Learn(), 150);
  EXPECT_TRUE(stopped.stopped_early());
  ASSERT_FALSE(stopped.episodes().empty());
  EXPECT_LE(stopped.episodes().back().step, 150);
  const std::string path = TempPath("stopped.pt");
  stopped.SaveCheckpoint(path);
  SacLearner resumed(cfg, "", PointMassTask());
  resumed.LoadCheckpoint(path);
  EXPECT_EQ(resumed.Learn(), 150);
  EXPECT_TRUE(resumed.stopped_early());
  std::filesystem::remove(path);
  cfg.stop_below = {{150, -1e9}};  // every return passes
  SacLearner passed(cfg, "", PointMassTask());
  EXPECT_EQ(passed.Learn(), 400);
  EXPECT_FALSE(passed.stopped_early());
  // The text form round trips and bad pairs name the key.
  cfg.stop_below = {{150, 812.5}, {300, -3.25}};
  EXPECT_EQ(FromYaml(ToYaml(cfg)).stop_below, cfg.stop_below);
  EXPECT_NE(ToYaml(cfg).find("stop_below: 150:812.5,300:-3.25"), std::string::npos) << ToYaml(cfg);
  TrainConfig bad;
  SetConfigValue(bad, "stop_below", "300:1,200:2");
  EXPECT_THROW(Validate(bad), std::invalid_argument);
  EXPECT_THROW(SetConfigValue(bad, "stop_below", "300"), std::invalid_argument);
  EXPECT_EQ(ToYaml(TrainConfig{}).find("stop_below"), std::string::npos);
}

TEST(Checkpoint, CustomTaskRoundTrips) {
  // SacLearner accepts tasks outside the registry; their checkpoints must load too.
  const std::string path = TempPath("point_mass.pt");
  TrainConfig cfg = PointMassConfig(200, 1);
  cfg.sac.learning_starts = 100;
  cfg.sac.hidden = {32, 32};
  SacLearner a(cfg, "", PointMassTask());
  a.Learn();
  a.SaveCheckpoint(path);
  SacLearner b(cfg, "", PointMassTask());
  EXPECT_NO_THROW(b.LoadCheckpoint(path));
  EXPECT_EQ(b.steps_done(), 200);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace obspace
