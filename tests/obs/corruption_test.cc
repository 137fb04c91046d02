// Channel corruption (noise, bias, quantisation, delay, dropout, clip,
// scale): statistics of each, the order of operations, determinism, state
// round trips and bad specs. The probe channel `t` (simulation time) is the
// known signal: its corruption is obs - time.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "obspace/env/env.h"
#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {
namespace {


std::shared_ptr<const TaskModel> HalfCheetah() {
  // Never terminates: long episodes of a known time signal.
  static const auto task = TaskModel::Load("half_cheetah");
  return task;
}

// (observation of `t`, true time) over `steps` steps of one episode.
struct Trace {
  std::vector<double> obs, time;
};

Trace RunT(const std::string& space, uint64_t seed, int steps) {
  Env env(HalfCheetah(), ObservationSpace::Build(*HalfCheetah(), ParseSpaceSpec(space)));
  Trace tr;
  auto o = env.Reset(seed);
  tr.obs.push_back(o[0]);
  tr.time.push_back(env.data().time);
  const std::vector<float> zero(6, 0.0f);
  for (int s = 0; s < steps; ++s) {
    const StepResult r = env.Step(zero);
    tr.obs.push_back(r.observation[0]);
    tr.time.push_back(env.data().time);
  }
  return tr;
}

double Mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); }
double Std(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

std::vector<double> Errors(const Trace& tr) {
  std::vector<double> e;
  for (size_t i = 0; i < tr.obs.size(); ++i) e.push_back(tr.obs[i] - tr.time[i]);
  return e;
}

TEST(Corruption, GaussianNoiseHasTheGivenSpread) {
  const std::vector<double> e = Errors(RunT("t(noise=0.5)", 1, 999));
  ASSERT_EQ(e.size(), 1000u);
  EXPECT_NEAR(Mean(e), 0.0, 4 * 0.5 / std::sqrt(1000.0));
  EXPECT_NEAR(Std(e), 0.5, 0.05);
}

TEST(Corruption, UniformNoiseStaysInItsBand) {
  const std::vector<double> e = Errors(RunT("t(noise_uniform=0.2)", 2, 999));
  for (double x : e) ASSERT_LE(std::abs(x), 0.2 + 1e-6);
  EXPECT_NEAR(Std(e), 0.2 / std::sqrt(3.0), 0.01);
}

TEST(Corruption, BiasIsConstantWithinAnEpisodeAndDrawnPerEpisode) {
  std::vector<double> biases;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    const std::vector<double> e = Errors(RunT("t(bias=0.3)", seed, 20));
    for (double x : e) ASSERT_NEAR(x, e[0], 1e-5) << "seed " << seed;
    biases.push_back(e[0]);
  }
  EXPECT_NEAR(Mean(biases), 0.0, 4 * 0.3 / std::sqrt(300.0));
  EXPECT_NEAR(Std(biases), 0.3, 0.04);
}

TEST(Corruption, QuantisationRoundsToTheResolution) {
  const Trace tr = RunT("t(quant=0.05)", 0, 200);
  for (size_t i = 0; i < tr.obs.size(); ++i) {
    ASSERT_NEAR(tr.obs[i], std::round(tr.time[i] / 0.05) * 0.05, 1e-6);
  }
}

TEST(Corruption, DelayIsExactlyKSteps) {
  const Trace tr = RunT("t(delay=3)", 0, 50);
  for (size_t i = 0; i < tr.obs.size(); ++i) {
    const size_t from = i >= 3 ? i - 3 : 0;  // before 3 steps: the first measurement
    ASSERT_EQ(tr.obs[i], static_cast<float>(tr.time[from])) << "step " << i;
  }
}

TEST(Corruption, DropoutHoldsTheLastValueAtItsRate) {
  const Trace tr = RunT("t(dropout=0.3)", 4, 999);
  int held = 0;
  for (size_t i = 1; i < tr.obs.size(); ++i) {
    if (tr.obs[i] == tr.obs[i - 1]) {
      ++held;
    } else {
      ASSERT_EQ(tr.obs[i], static_cast<float>(tr.time[i])) << "a delivered value is the current one";
    }
  }
  EXPECT_NEAR(held / 999.0, 0.3, 0.045);  // 3 standard errors
}

TEST(Corruption, OrderIsQuantDelayThenClipAndScale) {
  // quant, delay, clip, scale are deterministic: the documented order gives exactly this.
  const Trace tr = RunT("t(quant=0.05;delay=2;clip=0.1;scale=-2)", 0, 60);
  for (size_t i = 0; i < tr.obs.size(); ++i) {
    const double m = std::round(tr.time[i >= 2 ? i - 2 : 0] / 0.05) * 0.05;
    const double want = -2 * std::clamp(static_cast<double>(static_cast<float>(m)), -0.1, 0.1);
    ASSERT_NEAR(tr.obs[i], want, 1e-6) << "step " << i;
  }
}

TEST(Corruption, SameSeedSameCorruptionAndTheDynamicsUntouched) {
  const std::string sp = "q_jt(noise=0.1;dropout=0.2;delay=1),t(bias=0.1)";
  const Trace a = RunT(sp, 7, 100), b = RunT(sp, 7, 100), c = RunT(sp, 8, 100);
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_NE(a.obs, c.obs);
  // Corruption draws from its own stream: the reward and state are the clean task's.
  Env clean(HalfCheetah());
  Env noisy(HalfCheetah(), ObservationSpace::Build(*HalfCheetah(), ParseSpaceSpec(sp)));
  clean.Reset(3);
  noisy.Reset(3);
  const std::vector<float> act(6, 0.5f);
  for (int t = 0; t < 50; ++t) ASSERT_EQ(clean.Step(act).reward, noisy.Step(act).reward);
}

TEST(Corruption, RestoredStateContinuesIdentically) {
  const auto space = ObservationSpace::Build(*HalfCheetah(), ParseSpaceSpec("q_jt(noise=0.1;delay=2;dropout=0.3),t(bias=0.2)"));
  Env a(HalfCheetah(), space), b(HalfCheetah(), space);
  a.Reset(5);
  const std::vector<float> act(6, 0.3f);
  for (int t = 0; t < 10; ++t) a.Step(act);
  b.Reset(99);
  b.RestoreState(a.SaveState());
  for (int t = 0; t < 20; ++t) {
    const StepResult ra = a.Step(act), rb = b.Step(act);
    ASSERT_TRUE(std::equal(ra.observation.begin(), ra.observation.end(), rb.observation.begin())) << t;
  }
}

TEST(Corruption, TextRoundTripsAndRealisticFillsHardwareChannels) {
  const SpaceSpec s = ParseSpaceSpec("q_jt(noise=0.01;delay=2),z(bias=0.1;scale=0.5)@h2");
  EXPECT_EQ(s.ToString(), "q_jt(noise=0.01;delay=2),z(bias=0.1;scale=0.5)@h2");
  EXPECT_EQ(ParseSpaceSpec(s.ToString()), s);
  EXPECT_EQ(s.channels[0].options.corruption.delay, 2);
  const SpaceSpec r = ParseSpaceSpec("ours@h2@realistic");
  EXPECT_TRUE(r.realistic);
  EXPECT_EQ(r.history, 2);
  EXPECT_EQ(r.ToString(), "ours@h2@realistic");
  EXPECT_EQ(ParseSpaceSpec("ours@realistic@h2"), r);
  EXPECT_EQ(ParseSpaceSpec(r.ToString()), r);
  // Applied when built: on the hardware channels the task's presets give.
  const auto hopper = TaskModel::Load("hopper");
  const auto built = ObservationSpace::Build(*hopper, r);
  EXPECT_GT(built->Find("q_jt")[0]->options.corruption.quant, 0.0);      // a 12-bit encoder
  EXPECT_GT(built->Find("theta_dot")[0]->options.corruption.bias, 0.0);  // the gyro's offset
  EXPECT_FALSE(built->Find("z")[0]->options.corruption.Active());        // not a hardware channel
  // On a task file's own RS, its sensors get their MJCF noise attribute.
  const auto strider = TaskModel::Load("strider");
  const auto srs = ObservationSpace::Build(*strider, ParseSpaceSpec("rs@realistic"));
  EXPECT_EQ(srs->Find("sensor:imu_gyro")[0]->options.corruption.noise, 0.01);
  EXPECT_EQ(srs->Find("sensor:imu_acc")[0]->options.corruption.noise, 0.05);
  // rs+c on a model without contacts still drops the contact channel.
  const auto idp = TaskModel::Load("inverted_double_pendulum");
  EXPECT_EQ(ObservationSpace::Build(*idp, ParseSpaceSpec("rs+c@realistic").Canonical())->dim(),
            ObservationSpace::Build(*idp, ParseSpaceSpec("rs"))->dim());
  // An explicit corruption is kept.
  const auto kept = ObservationSpace::Build(*hopper, ParseSpaceSpec("q_jt(noise=0.3),theta@realistic"));
  EXPECT_EQ(kept->Find("q_jt")[0]->options.corruption.noise, 0.3);
  EXPECT_EQ(kept->Find("q_jt")[0]->options.corruption.quant, 0.0);
  // An explicitly corrupted channel is not the preset's any more.
  EXPECT_EQ(ParseSpaceSpec("q_jt(noise=0.1),q_jt_dot,theta,theta_dot,c1_ddot").Canonical().name, "custom");
}

TEST(Corruption, BadSpecsSayWhatIsValid) {
  auto msg = [](const std::string& text) {
    try {
      ParseSpaceSpec(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(msg("q_jt(dropout=1.5)").find("dropout=1.5 is invalid: must be in [0, 1)"), std::string::npos);
  EXPECT_NE(msg("q_jt(delay=-1)").find("delay=-1 is invalid"), std::string::npos);
  EXPECT_NE(msg("q_jt(delay=1.5)").find("delay=1.5 is invalid"), std::string::npos);
  EXPECT_NE(msg("q_jt(noise=-0.1)").find("noise=-0.1 is invalid: must be >= 0"), std::string::npos);
  EXPECT_NE(msg("q_jt(noise=abc)").find("bad value 'abc' for option 'noise'"), std::string::npos);
  EXPECT_NE(msg("q_jt(scale=0)").find("scale=0 is invalid: must be a non-zero number"), std::string::npos);
  EXPECT_NE(msg("q_jt(jitter=1)").find("valid options: dim, contact_threshold, noise, noise_uniform"), std::string::npos);
}

}  // namespace
}  // namespace obspace
