// Env semantics common to every task: smoke runs without MuJoCo warnings,
// determinism, save/restore, truncation, instability handling and argument
// checks. Each test runs over all registered tasks.
#include "obspace/env/env.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/tasks/registry.h"
#include "obspace/util/tensor_archive.h"
#include "obspace/util/rng.h"

namespace obspace {
namespace {

std::shared_ptr<const TaskModel> LoadTask(const std::string& name) {
  return TaskModel::Load(name);
}

std::vector<float> RandomAction(Rng& rng, int n) {
  std::vector<float> a(n);
  for (float& v : a) v = static_cast<float>(rng.Uniform(-1.0, 1.0));
  return a;
}

bool AllFinite(std::span<const float> x) {
  for (float v : x)
    if (!std::isfinite(v)) return false;
  return true;
}

// Everything one step produced, copied out for bitwise comparison.
struct Record {
  std::vector<float> obs;
  double reward;
  bool terminated, truncated;
  std::vector<double> qpos;
};

Record Capture(const Env& env, const StepResult& r) {
  return Record{std::vector<float>(r.observation.begin(), r.observation.end()), r.reward,
                r.terminated, r.truncated,
                std::vector<double>(env.data().qpos, env.data().qpos + env.model().nq)};
}

void ExpectSame(const Record& a, const Record& b, int step) {
  ASSERT_EQ(a.obs.size(), b.obs.size());
  EXPECT_EQ(std::memcmp(a.obs.data(), b.obs.data(), a.obs.size() * sizeof(float)), 0)
      << "obs differ at step " << step;
  EXPECT_EQ(a.reward, b.reward) << "step " << step;
  EXPECT_EQ(a.terminated, b.terminated) << "step " << step;
  EXPECT_EQ(a.truncated, b.truncated) << "step " << step;
  EXPECT_EQ(std::memcmp(a.qpos.data(), b.qpos.data(), a.qpos.size() * sizeof(double)), 0)
      << "qpos differ at step " << step;
}

// Runs `actions` from the env's current state, resetting (without seed) when an
// episode ends, so that the RNG stream is part of what is compared.
std::vector<Record> RunActions(Env& env, const std::vector<std::vector<float>>& actions) {
  std::vector<Record> out;
  for (const auto& a : actions) {
    const StepResult r = env.Step(a);
    out.push_back(Capture(env, r));
    if (r.terminated || r.truncated) env.Reset();
  }
  return out;
}

std::vector<std::vector<float>> Actions(int n, int dim, uint64_t seed) {
  Rng rng(seed);
  std::vector<std::vector<float>> out;
  for (int i = 0; i < n; ++i) out.push_back(RandomAction(rng, dim));
  return out;
}

// Counts MuJoCo warnings for its lifetime (the library's handler is restored after).
class WarningCounter {
 public:
  WarningCounter() : previous_(mju_user_warning) {
    count_ = 0;
    mju_user_warning = [](const char*) { ++count_; };
  }
  ~WarningCounter() { mju_user_warning = previous_; }
  int count() const { return count_; }

 private:
  static inline int count_ = 0;
  void (*previous_)(const char*);
};

class EnvTest : public testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { task_ = LoadTask(GetParam()); }
  std::shared_ptr<const TaskModel> task_;
};

TEST_P(EnvTest, SmokeRandomStepsStayFiniteWithoutWarnings) {
  Env env(task_);
  WarningCounter warnings;  // after Load, which installs the library handler
  Rng rng(123);
  ASSERT_TRUE(AllFinite(env.Reset(1)));
  for (int step = 0; step < 500; ++step) {
    const StepResult r = env.Step(RandomAction(rng, env.action_dim()));
    ASSERT_EQ(r.info.mujoco_warning, -1) << "step " << step;
    ASSERT_FALSE(r.info.unstable) << "step " << step;
    ASSERT_TRUE(std::isfinite(r.reward)) << "step " << step;
    ASSERT_TRUE(AllFinite(r.observation)) << "step " << step;
    ASSERT_EQ(static_cast<int>(r.observation.size()), env.obs_dim());
    if (r.terminated || r.truncated) {
      ASSERT_TRUE(AllFinite(env.Reset()));
    }
  }
  EXPECT_EQ(env.unstable_count(), 0);
  EXPECT_EQ(warnings.count(), 0);
}

TEST_P(EnvTest, SameSeedSameActionsBitIdentical) {
  Env a(task_), b(task_);
  const auto actions = Actions(300, a.action_dim(), 9);
  const auto oa = a.Reset(42);
  const auto ob = b.Reset(42);
  ASSERT_EQ(std::memcmp(oa.data(), ob.data(), oa.size() * sizeof(float)), 0);
  const auto ra = RunActions(a, actions);
  const auto rb = RunActions(b, actions);
  for (size_t i = 0; i < ra.size(); ++i) ExpectSame(ra[i], rb[i], static_cast<int>(i));
}

TEST_P(EnvTest, SeedsAndResetStream) {
  Env env(task_);
  const auto first = [&](std::optional<uint64_t> seed) {
    const auto o = env.Reset(seed);
    return std::vector<float>(o.begin(), o.end());
  };
  const std::vector<float> s1 = first(1);
  const std::vector<float> s2 = first(2);
  EXPECT_NE(s1, s2) << "different seeds, same reset state";
  const std::vector<float> next = first(std::nullopt);
  EXPECT_NE(next, s2) << "Reset() without seed restarted the stream";
  // Reset(seed) reproduces, and the unseeded continuation is deterministic.
  EXPECT_EQ(first(1), s1);
  first(2);
  EXPECT_EQ(first(std::nullopt), next);
}

TEST_P(EnvTest, SaveRestoreReplaysBitIdentical) {
  Env env(task_);
  env.Reset(5);
  const auto warmup = Actions(37, env.action_dim(), 3);
  RunActions(env, warmup);
  const EnvState saved = env.SaveState();
  const auto actions = Actions(150, env.action_dim(), 4);
  const auto original = RunActions(env, actions);

  env.RestoreState(saved);
  const auto replay = RunActions(env, actions);
  for (size_t i = 0; i < original.size(); ++i) ExpectSame(original[i], replay[i], static_cast<int>(i));

  // A second env over the same TaskModel, never reset itself.
  Env other(task_);
  other.RestoreState(saved);
  EXPECT_EQ(other.elapsed_steps(), saved.elapsed_steps);
  const auto copy = RunActions(other, actions);
  for (size_t i = 0; i < original.size(); ++i) ExpectSame(original[i], copy[i], static_cast<int>(i));
}

TEST_P(EnvTest, RestoreRestoresRngForNextReset) {
  Env env(task_);
  env.Reset(8);
  RunActions(env, Actions(10, env.action_dim(), 1));
  const EnvState saved = env.SaveState();
  const auto o1 = env.Reset();
  const std::vector<float> after_save(o1.begin(), o1.end());
  env.Reset();  // advance the stream further
  env.RestoreState(saved);
  const auto o2 = env.Reset();
  EXPECT_EQ(std::vector<float>(o2.begin(), o2.end()), after_save);
  Env other(task_);
  other.RestoreState(saved);
  const auto o3 = other.Reset();
  EXPECT_EQ(std::vector<float>(o3.begin(), o3.end()), after_save);
}

TEST_P(EnvTest, TruncatesAtMaxEpisodeSteps) {
  Env env(task_);
  env.Reset(3);
  EnvState s = env.SaveState();
  const int64_t max_steps = task_->spec().max_episode_steps;
  ASSERT_EQ(max_steps, 1000);
  s.elapsed_steps = max_steps - 2;
  env.RestoreState(s);
  const std::vector<float> zero(env.action_dim(), 0.0f);
  const StepResult r1 = env.Step(zero);
  EXPECT_FALSE(r1.truncated);
  EXPECT_FALSE(r1.terminated);  // one quiet step from a reset state is healthy
  const StepResult r2 = env.Step(zero);
  EXPECT_TRUE(r2.truncated);
  EXPECT_FALSE(r2.terminated);
  EXPECT_EQ(env.elapsed_steps(), max_steps);
  EXPECT_THROW(env.Step(zero), std::logic_error);
  env.Reset();
  EXPECT_EQ(env.elapsed_steps(), 0);
  EXPECT_NO_THROW(env.Step(zero));
}

TEST_P(EnvTest, NonFiniteStateEndsEpisodeAsUnstable) {
  Env env(task_);
  const std::vector<float> zero(env.action_dim(), 0.0f);
  struct Case {
    bool in_qpos;
    int warning;
  };
  int64_t expected_count = 0;
  for (const Case& c : {Case{false, mjWARN_BADQVEL}, Case{true, mjWARN_BADQPOS}}) {
    SCOPED_TRACE(c.in_qpos ? "qpos" : "qvel");
    env.Reset(4);
    EnvState s = env.SaveState();
    (c.in_qpos ? s.qpos : s.qvel)[0] = std::numeric_limits<double>::quiet_NaN();
    env.RestoreState(s);
    const StepResult r = env.Step(zero);
    ++expected_count;
    EXPECT_TRUE(r.info.unstable);
    EXPECT_EQ(r.info.mujoco_warning, c.warning);
    EXPECT_TRUE(r.truncated);
    EXPECT_FALSE(r.terminated);
    EXPECT_EQ(r.reward, 0.0);
    EXPECT_TRUE(AllFinite(r.observation));
    EXPECT_EQ(env.unstable_count(), expected_count);
    EXPECT_THROW(env.Step(zero), std::logic_error);
    // A fresh episode runs normally and is not counted.
    EXPECT_TRUE(AllFinite(env.Reset()));
    const StepResult ok = env.Step(zero);
    EXPECT_FALSE(ok.info.unstable);
    EXPECT_EQ(ok.info.mujoco_warning, -1);
    EXPECT_EQ(env.unstable_count(), expected_count);
  }
}

TEST_P(EnvTest, ArgumentChecks) {
  Env env(task_);
  const std::vector<float> right(env.action_dim(), 0.0f);
  EXPECT_THROW(env.Step(right), std::logic_error);  // before any Reset
  env.Reset(0);
  const std::vector<float> short_action(env.action_dim() - 1, 0.0f);
  const std::vector<float> long_action(env.action_dim() + 1, 0.0f);
  EXPECT_THROW(env.Step(short_action), std::invalid_argument);
  EXPECT_THROW(env.Step(long_action), std::invalid_argument);
  EXPECT_EQ(env.elapsed_steps(), 0);  // a rejected action does not count
  EXPECT_NO_THROW(env.Step(right));

  EnvState s = env.SaveState();
  s.observation.push_back(0.0f);
  EXPECT_THROW(env.RestoreState(s), std::invalid_argument);
  s = env.SaveState();
  s.qvel.pop_back();
  EXPECT_THROW(env.RestoreState(s), std::invalid_argument);
}

std::vector<std::string> TaskNames() {
  std::vector<std::string> names;
  for (const TaskDefinition* t : RegisteredTasks()) names.push_back(t->spec.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(AllTasks, EnvTest, testing::ValuesIn(TaskNames()),
                         [](const testing::TestParamInfo<std::string>& info) { return info.param; });

// An env with a critic space: the actor's observations are those of the env
// without one, the critic's those of an env observing the critic space alone
// (bit for bit, with the actor's corruption on), through resets, a saved and
// restored state and a checkpoint.
TEST(EnvCriticSpace, EachViewEqualsItsOwnEnv) {
  const auto task = LoadTask("hopper");
  const auto space = [&](const char* text) { return ObservationSpace::Build(*task, ParseSpaceSpec(text)); };
  // Actor: corrupted sensors with an acceleration channel; critic: the clean
  // state and the contact flag. And the other way round (an acceleration
  // channel in the critic behind a state-only actor).
  for (const auto& [actor_text, critic_text] :
       {std::pair{"rs@realistic", "q,q_dot,contact"}, std::pair{"gc", "rs@h2"}}) {
    SCOPED_TRACE(std::string(actor_text) + " / " + critic_text);
    const auto actor = space(actor_text), critic = space(critic_text);
    Env both(task, actor, critic), alone(task, actor), critic_alone(task, critic);
    ASSERT_TRUE(both.has_critic_space());
    ASSERT_FALSE(alone.has_critic_space());
    EXPECT_EQ(both.critic_observation().size(), static_cast<size_t>(critic->dim()));
    EXPECT_EQ(alone.critic_observation().data(), alone.observation().data());
    auto same = [](std::span<const float> a, std::span<const float> b) {
      return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
    };
    for (Env* e : {&both, &alone, &critic_alone}) e->Reset(7);
    EXPECT_TRUE(same(both.observation(), alone.observation()));
    EXPECT_TRUE(same(both.critic_observation(), critic_alone.observation()));
    const auto actions = Actions(400, both.action_dim(), 8);
    EnvState mid;
    for (size_t i = 0; i < actions.size(); ++i) {
      if (i == 150) mid = both.SaveState();
      const StepResult r = both.Step(actions[i]);
      alone.Step(actions[i]);
      critic_alone.Step(actions[i]);
      ASSERT_TRUE(same(r.observation, alone.observation())) << "step " << i;
      ASSERT_TRUE(same(both.critic_observation(), critic_alone.observation())) << "step " << i;
      if (r.terminated || r.truncated)
        for (Env* e : {&both, &alone, &critic_alone}) e->Reset();
    }
    // Restore the mid-run state into a fresh env: the same critic views again.
    Env again(task, actor, critic);
    again.RestoreState(mid);
    EXPECT_TRUE(same(again.critic_observation(), mid.critic_observation));
    // A state of an env without the critic space does not fit.
    Env plain(task, actor);
    plain.Reset(1);
    EXPECT_THROW(again.RestoreState(plain.SaveState()), std::invalid_argument);
    // Checkpoint entries round trip.
    TensorArchive ar("test");
    both.Save(ar);
    Env loaded(task, actor, critic);
    loaded.Load(TensorArchive::Parse(ar.Serialize(), "env.test"));
    EXPECT_TRUE(same(loaded.critic_observation(), both.critic_observation()));
    EXPECT_TRUE(same(loaded.observation(), both.observation()));
    const auto more = Actions(50, both.action_dim(), 9);
    for (const auto& a : more) {
      const StepResult r1 = both.Step(a);
      const StepResult r2 = loaded.Step(a);
      ASSERT_TRUE(same(r1.observation, r2.observation));
      ASSERT_TRUE(same(both.critic_observation(), loaded.critic_observation()));
      if (r1.terminated || r1.truncated) {
        both.Reset();
        loaded.Reset();
      }
    }
  }
}

// A state saved from one task does not fit another.
TEST(EnvCrossTask, RestoreFromOtherTaskThrows) {
  Env hopper(LoadTask("hopper"));
  Env walker(LoadTask("walker2d"));
  hopper.Reset(0);
  EXPECT_THROW(walker.RestoreState(hopper.SaveState()), std::invalid_argument);
}

TEST(MujocoWarningName, NamesWarnings) {
  EXPECT_STREQ(MujocoWarningName(mjWARN_BADQVEL), "mjWARN_BADQVEL");
  EXPECT_STREQ(MujocoWarningName(mjWARN_BADQACC), "mjWARN_BADQACC");
  EXPECT_STREQ(MujocoWarningName(-1), "none");
  EXPECT_STREQ(MujocoWarningName(mjNWARNING), "none");
}

}  // namespace
}  // namespace obspace
