// RunTrialGroup (a pool child's lockstep group): each member's outcome equals
// RunTrial's for the same config, and a member that cannot start fails alone.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "obspace/study/trial_runner.h"

namespace obspace {
namespace {

TrainConfig Tiny(uint64_t seed) {
  TrainConfig cfg;
  cfg.task = "inverted_double_pendulum";
  cfg.space = ParseSpaceSpec("oai");
  cfg.seed = seed;
  cfg.total_steps = 400;
  cfg.sac.hidden = {16, 16};
  cfg.sac.batch_size = 32;
  cfg.sac.learning_starts = 100;
  cfg.eval_freq = 200;
  cfg.eval_episodes = 2;
  cfg.test_episodes = 2;
  cfg.log_interval = 200;
  cfg.checkpoint_freq = 0;
  return cfg;
}

TEST(RunTrialGroup, MembersEqualTheirSingleRunsAndABadMemberFailsAlone) {
  const std::string root = ::testing::TempDir() + "/trial_group_test";
  std::filesystem::remove_all(root);
  TrainConfig bad = Tiny(3);
  bad.space = ParseSpaceSpec("q_jt,contact");  // IDP has no foot contacts: the member fails to start
  const std::vector<std::string> ids = {"a", "bad", "b"};
  const std::vector<TrainConfig> cfgs = {Tiny(1), bad, Tiny(2)};
  const std::vector<std::string> dirs = {root + "/g/a", root + "/g/bad", root + "/g/b"};
  const std::vector<TrialOutcome> group = RunTrialGroup(ids, cfgs, dirs);
  ASSERT_EQ(group.size(), 3u);
  EXPECT_FALSE(group[1].ok);
  EXPECT_NE(group[1].message.find("contact"), std::string::npos) << group[1].message;
  for (size_t i : {0u, 2u}) {
    SCOPED_TRACE(ids[i]);
    ASSERT_TRUE(group[i].ok) << group[i].message;
    const TrialOutcome single = RunTrial(ids[i], cfgs[i], root + "/single/" + ids[i]);
    ASSERT_TRUE(single.ok) << single.message;
    EXPECT_EQ(SerializeOutcome(group[i]).substr(SerializeOutcome(group[i]).find("message")),
              SerializeOutcome(single).substr(SerializeOutcome(single).find("message")))
        << "everything but the id line and the wall time";
    EXPECT_EQ(group[i].evals.size(), 2u);
    EXPECT_TRUE(std::filesystem::exists(dirs[i] + "/checkpoint.ckpt"));
  }
  EXPECT_NE(group[0].episodes.front().ret, group[2].episodes.front().ret);
  std::filesystem::remove_all(root);
}

// The outcome text a pool child hands its parent: exact, with the program's
// provenance; an outcome of an older program (no provenance line) still reads.
TEST(TrialOutcome, SerializesExactlyWithProvenance) {
  TrialOutcome o;
  o.id = "abc";
  o.ok = true;
  o.wall_seconds = 0.1 + 0.2;
  o.scores = {1.0 / 3.0, 2.5, -7.25, 2};
  o.episodes = {{10, 0.1, 10, true}, {30, -1e-300, 20, false}};
  EvalResult e;
  e.step = 30;
  e.returns = {1.5, 2.0 / 3.0};
  e.lengths = {7, 9};
  o.evals = {e};
  o.provenance = "obspace 0.1.0 (abc1234); MuJoCo 2.2.2; OpenBLAS 0.3.21 DYNAMIC_ARCH";
  const TrialOutcome back = DeserializeOutcome(SerializeOutcome(o));
  EXPECT_EQ(SerializeOutcome(back), SerializeOutcome(o));
  EXPECT_EQ(back.provenance, o.provenance);
  EXPECT_EQ(back.wall_seconds, o.wall_seconds);
  EXPECT_EQ(back.evals.at(0).returns, e.returns);
  std::string old = SerializeOutcome(o);
  old.erase(old.find("provenance "), old.find("end\n") - old.find("provenance "));
  EXPECT_EQ(DeserializeOutcome(old).provenance, "");
  EXPECT_THROW(DeserializeOutcome(old.substr(0, old.size() - 4)), std::runtime_error);
}

}  // namespace
}  // namespace obspace
