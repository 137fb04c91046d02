// Training config: value parsing, presets, resolution order, validation
// messages and the YAML round trip.
#include "obspace/rl/config.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>
#include <vector>

namespace obspace {
namespace {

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

bool Contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(SetConfigValue, IntegersAcceptScientificAndUnderscores) {
  TrainConfig c;
  SetConfigValue(c, "total_steps", "2e5");
  EXPECT_EQ(c.total_steps, 200'000);
  SetConfigValue(c, "total_steps", "1_000_000");
  EXPECT_EQ(c.total_steps, 1'000'000);
  SetConfigValue(c, "sac.buffer_size", "300000");
  EXPECT_EQ(c.sac.buffer_size, 300'000);
  SetConfigValue(c, "sac.batch_size", "1e2");
  EXPECT_EQ(c.sac.batch_size, 100);
  SetConfigValue(c, "seed", "12");
  EXPECT_EQ(c.seed, 12u);
}

TEST(SetConfigValue, RejectsNonIntegersNamingKeyAndValue) {
  TrainConfig c;
  for (const std::string bad : {"abc", "1.5", "", "2e5x", "nan", "inf", "1e-1"}) {
    const std::string msg = InvalidArgumentMessage([&] { SetConfigValue(c, "total_steps", bad); });
    EXPECT_TRUE(Contains(msg, "total_steps")) << bad << ": " << msg;
    EXPECT_TRUE(Contains(msg, "'" + bad + "'")) << bad << ": " << msg;
  }
  EXPECT_EQ(c.total_steps, TrainConfig{}.total_steps) << "a rejected value leaves the field alone";
  EXPECT_THROW(SetConfigValue(c, "sac.batch_size", "64.5"), std::invalid_argument);
}

TEST(SetConfigValue, Doubles) {
  TrainConfig c;
  SetConfigValue(c, "sac.learning_rate", "1e-3");
  EXPECT_EQ(c.sac.learning_rate, 1e-3);
  SetConfigValue(c, "sac.tau", "0.02");
  EXPECT_EQ(c.sac.tau, 0.02);
  const std::string msg = InvalidArgumentMessage([&] { SetConfigValue(c, "sac.gamma", "high"); });
  EXPECT_TRUE(Contains(msg, "sac.gamma")) << msg;
  EXPECT_THROW(SetConfigValue(c, "sac.gamma", "0.9 "), std::invalid_argument) << "trailing text";
}

TEST(SetConfigValue, HiddenLists) {
  TrainConfig c;
  SetConfigValue(c, "sac.hidden", "[64, 32]");
  EXPECT_EQ(c.sac.hidden, (std::vector<int>{64, 32}));
  SetConfigValue(c, "sac.hidden", "128");
  EXPECT_EQ(c.sac.hidden, (std::vector<int>{128}));
  EXPECT_THROW(SetConfigValue(c, "sac.hidden", "[64,x]"), std::invalid_argument);
  // A size beyond int is refused, not wrapped (4294967552 would wrap to 256).
  EXPECT_THROW(SetConfigValue(c, "sac.hidden", "[4294967552]"), std::invalid_argument);
  EXPECT_THROW(SetConfigValue(c, "sac.hidden", "[]"), std::invalid_argument);
}

TEST(SetConfigValue, UnknownKeyListsValidKeys) {
  TrainConfig c;
  const std::string msg = InvalidArgumentMessage([&] { SetConfigValue(c, "sac.learning_rat", "1"); });
  EXPECT_TRUE(Contains(msg, "'sac.learning_rat'")) << msg;
  for (const char* key : {"task", "space", "total_steps", "eval_freq", "sac.learning_rate", "sac.tau",
                          "sac.hidden", "sac.dropout", "sac_preset"})
    EXPECT_TRUE(Contains(msg, key)) << key << " missing from: " << msg;
}

TEST(ApplySacPreset, PaperUsesSmallNetsOnlyForInvertedDoublePendulum) {
  SacConfig s;
  ApplySacPreset("paper", "inverted_double_pendulum", s);
  EXPECT_EQ(s.learning_rate, 3e-3);
  EXPECT_EQ(s.hidden, (std::vector<int>{64, 64}));
  ApplySacPreset("paper", "InvertedDoublePendulum-v4", s);  // Gymnasium id too
  EXPECT_EQ(s.hidden, (std::vector<int>{64, 64}));
  ApplySacPreset("paper", "hopper", s);
  EXPECT_EQ(s.learning_rate, 3e-3);
  EXPECT_EQ(s.hidden, (std::vector<int>{256, 256}));
}

TEST(ApplySacPreset, Sb3AndZoo) {
  SacConfig s;
  s.learning_rate = 1.0;
  s.hidden = {7};
  ApplySacPreset("sb3", "hopper", s);
  EXPECT_EQ(s.learning_rate, 3e-4);
  EXPECT_EQ(s.hidden, (std::vector<int>{256, 256}));
  EXPECT_EQ(s.learning_starts, 100);
  EXPECT_EQ(s.batch_size, 256);
  EXPECT_EQ(s.tau, 0.005);
  EXPECT_EQ(s.gamma, 0.99);
  ApplySacPreset("sb3-zoo", "hopper", s);
  EXPECT_EQ(s.learning_starts, 10'000);
  const std::string msg = InvalidArgumentMessage([&] { ApplySacPreset("fast", "hopper", s); });
  EXPECT_TRUE(Contains(msg, "'fast'") && Contains(msg, "paper")) << msg;
}

TEST(ResolveTrainConfig, PresetFirstThenOverridesInOrder) {
  // The override comes before the preset in the list and still wins.
  TrainConfig c = ResolveTrainConfig({{"sac.learning_rate", "1e-3"},
                                      {"sac_preset", "paper"},
                                      {"task", "inverted_double_pendulum"}});
  EXPECT_EQ(c.sac.learning_rate, 1e-3);
  EXPECT_EQ(c.sac.hidden, (std::vector<int>{64, 64})) << "the preset saw the task given after it";
  EXPECT_EQ(c.task, "inverted_double_pendulum");
  // Later pairs win over earlier ones.
  c = ResolveTrainConfig({{"sac_preset", "paper"}, {"sac.hidden", "[32]"}, {"sac.hidden", "[16,16]"}});
  EXPECT_EQ(c.sac.hidden, (std::vector<int>{16, 16}));
  EXPECT_EQ(c.sac.learning_rate, 3e-3);
  EXPECT_THROW(ResolveTrainConfig({{"task", "nosuch"}}), std::invalid_argument);
}

TEST(FlattenYaml, NestedMapsAndLists) {
  const KeyValues kv = FlattenYaml(YAML::Load("task: hopper\nsac:\n  tau: 0.01\n  hidden: [64, 64]\n"));
  ASSERT_EQ(kv.size(), 3u);
  EXPECT_EQ(kv[0], (std::pair<std::string, std::string>{"task", "hopper"}));
  EXPECT_EQ(kv[1], (std::pair<std::string, std::string>{"sac.tau", "0.01"}));
  EXPECT_EQ(kv[2], (std::pair<std::string, std::string>{"sac.hidden", "[64,64]"}));
  EXPECT_THROW(FlattenYaml(YAML::Load("- a\n- b\n")), std::invalid_argument);
}

struct BadValue {
  std::string key, value;
};

class ValidateRejects : public testing::TestWithParam<BadValue> {};

TEST_P(ValidateRejects, NamingTheKey) {
  TrainConfig c;
  SetConfigValue(c, GetParam().key, GetParam().value);
  const std::string msg = InvalidArgumentMessage([&] { Validate(c); });
  EXPECT_TRUE(Contains(msg, GetParam().key)) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    Fields, ValidateRejects,
    testing::Values(BadValue{"sac.tau", "0"}, BadValue{"sac.tau", "1.5"}, BadValue{"sac.dropout", "1"},
                    BadValue{"sac.dropout", "-0.1"}, BadValue{"sac.batch_size", "0"},
                    BadValue{"sac.hidden", "[64,0]"}, BadValue{"sac.learning_rate", "0"},
                    BadValue{"sac.gamma", "1.01"}, BadValue{"sac.buffer_size", "0"},
                    BadValue{"sac.train_freq", "0"}, BadValue{"sac.target_update_interval", "0"},
                    BadValue{"sac.init_temperature", "0"}, BadValue{"sac.log_std_min", "3"},
                    BadValue{"sac.ent_coef", "0"}, BadValue{"sac.ent_coef", "-0.2"},
                    BadValue{"sac.backend", "jax"}, BadValue{"total_steps", "0"}, BadValue{"threads", "0"},
                    BadValue{"eval_episodes", "0"}, BadValue{"log_interval", "0"},
                    BadValue{"eval_freq", "-1"}, BadValue{"task", "nosuch"}),
    [](const testing::TestParamInfo<BadValue>& info) {
      std::string name = info.param.key + "_" + std::to_string(info.index);
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

TEST(Validate, DefaultsAndPresetsPass) {
  EXPECT_NO_THROW(Validate(TrainConfig{}));
  for (const char* p : {"sb3", "sb3-zoo", "paper"})
    EXPECT_NO_THROW(Validate(ResolveTrainConfig({{"sac_preset", p}}))) << p;
  TrainConfig c;
  c.sac.tau = 1.0;  // the closed end of (0, 1]
  c.sac.gradient_steps = 0;
  EXPECT_NO_THROW(Validate(c));
}

TEST(Validate, UnregisteredTaskOnlyWithCheckTask) {
  TrainConfig c;
  c.task = "point_mass";
  EXPECT_THROW(Validate(c), std::invalid_argument);
  EXPECT_NO_THROW(Validate(c, /*check_task=*/false));
}

TEST(Yaml, RoundTripsEveryField) {
  TrainConfig c;
  c.task = "walker2d";
  c.space = ParseSpaceSpec("q_jt,noise(dim=3)@h3");
  c.critic_space = ParseSpaceSpec("gc@h2");
  c.total_steps = 123'456;
  c.seed = 42;
  c.threads = 2;
  c.eval_freq = 5000;
  c.eval_episodes = 7;
  c.test_episodes = 3;
  c.log_interval = 250;
  c.checkpoint_freq = 0;
  c.sac_preset = "paper";
  c.sac.learning_rate = 0.1 + 0.2;  // not exactly representable in short decimal
  c.sac.buffer_size = 77'777;
  c.sac.batch_size = 100;
  c.sac.tau = 0.0123;
  c.sac.gamma = 0.98;
  c.sac.learning_starts = 5000;
  c.sac.train_freq = 2;
  c.sac.gradient_steps = 3;
  c.sac.target_update_interval = 4;
  c.sac.hidden = {400, 300, 7};
  c.sac.init_temperature = 0.2;
  c.sac.target_entropy = -1.5;
  c.sac.ent_coef = 0.2;
  c.sac.dropout = 0.01;
  c.sac.log_std_min = -5;
  c.sac.log_std_max = 1.25;
  const std::string text = ToYaml(c);
  const TrainConfig d = FromYaml(text);
  EXPECT_EQ(ToYaml(d), text);
  EXPECT_EQ(d.task, c.task);
  EXPECT_EQ(d.space, c.space);
  ASSERT_TRUE(d.critic_space.has_value());
  EXPECT_EQ(*d.critic_space, *c.critic_space);
  EXPECT_EQ(d.total_steps, c.total_steps);
  EXPECT_EQ(d.seed, c.seed);
  EXPECT_EQ(d.threads, c.threads);
  EXPECT_EQ(d.eval_freq, c.eval_freq);
  EXPECT_EQ(d.eval_episodes, c.eval_episodes);
  EXPECT_EQ(d.test_episodes, c.test_episodes);
  EXPECT_EQ(d.log_interval, c.log_interval);
  EXPECT_EQ(d.checkpoint_freq, c.checkpoint_freq);
  EXPECT_EQ(d.sac_preset, c.sac_preset);
  EXPECT_EQ(d.sac.learning_rate, c.sac.learning_rate);  // exact: shortest round-trip digits
  EXPECT_EQ(d.sac.buffer_size, c.sac.buffer_size);
  EXPECT_EQ(d.sac.batch_size, c.sac.batch_size);
  EXPECT_EQ(d.sac.tau, c.sac.tau);
  EXPECT_EQ(d.sac.gamma, c.sac.gamma);
  EXPECT_EQ(d.sac.learning_starts, c.sac.learning_starts);
  EXPECT_EQ(d.sac.train_freq, c.sac.train_freq);
  EXPECT_EQ(d.sac.gradient_steps, c.sac.gradient_steps);
  EXPECT_EQ(d.sac.target_update_interval, c.sac.target_update_interval);
  EXPECT_EQ(d.sac.hidden, c.sac.hidden);
  EXPECT_EQ(d.sac.init_temperature, c.sac.init_temperature);
  EXPECT_EQ(d.sac.target_entropy, c.sac.target_entropy);
  EXPECT_EQ(d.sac.ent_coef, c.sac.ent_coef);
  EXPECT_EQ(d.sac.dropout, c.sac.dropout);
  EXPECT_EQ(d.sac.log_std_min, c.sac.log_std_min);
  EXPECT_EQ(d.sac.log_std_max, c.sac.log_std_max);
  // And the text is a plain YAML map with a nested sac section.
  const YAML::Node n = YAML::Load(text);
  ASSERT_TRUE(n.IsMap()) << text;
  EXPECT_EQ(n["space"].as<std::string>(), c.space.ToString()) << text;
  EXPECT_EQ(n["sac"]["tau"].as<double>(), c.sac.tau) << text;
}

TEST(SetConfigValue, EntCoefIsAutoOrAFixedNumber) {
  TrainConfig c;
  EXPECT_FALSE(c.sac.ent_coef.has_value());  // SB3's default: ent_coef="auto"
  SetConfigValue(c, "sac.ent_coef", "0.2");
  ASSERT_TRUE(c.sac.ent_coef.has_value());
  EXPECT_EQ(*c.sac.ent_coef, 0.2);
  EXPECT_TRUE(Contains(ToYaml(c), "ent_coef: 0.2")) << ToYaml(c);
  SetConfigValue(c, "sac.ent_coef", "auto");
  EXPECT_FALSE(c.sac.ent_coef.has_value());
  const std::string msg = InvalidArgumentMessage([&] { SetConfigValue(c, "sac.ent_coef", "auto_0.1"); });
  EXPECT_TRUE(Contains(msg, "sac.ent_coef='auto_0.1'")) << msg;
  EXPECT_TRUE(Contains(msg, "auto or a number")) << msg;
}

TEST(Yaml, FieldsAddedLaterAreLeftOutAtTheirDefault) {
  // Trial and probe ids hash ToYaml's text: a key added later must not
  // appear at its default, or every stored trial would get a new id.
  TrainConfig c;
  EXPECT_FALSE(Contains(ToYaml(c), "ent_coef")) << ToYaml(c);
  EXPECT_FALSE(FromYaml(ToYaml(c)).sac.ent_coef.has_value());
  EXPECT_FALSE(Contains(IdentityText(c), "critic_space")) << IdentityText(c);
  EXPECT_FALSE(FromYaml(ToYaml(c)).critic_space.has_value());
}

TEST(SetConfigValue, CriticSpaceIsSameOrASpace) {
  TrainConfig c;
  SetConfigValue(c, "critic_space", "gc");
  ASSERT_TRUE(c.critic_space.has_value());
  EXPECT_EQ(c.critic_space->ToString(), "gc");
  EXPECT_TRUE(Contains(ToYaml(c), "critic_space: gc")) << ToYaml(c);
  SetConfigValue(c, "critic_space", "same");
  EXPECT_FALSE(c.critic_space.has_value());
  // A bad space names the key, the value and what would be valid.
  const std::string msg = InvalidArgumentMessage([&] { SetConfigValue(c, "critic_space", "q,nosuch_channel"); });
  EXPECT_TRUE(Contains(msg, "critic_space='q,nosuch_channel'")) << msg;
  EXPECT_TRUE(Contains(msg, "same")) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// The space carries its history; `history` is only an input (the --history
// flag, old configs), applied after `space` whatever the order given.
TEST(ResolveTrainConfig, HistoryIsTheSpacesWhateverTheOrder) {
  const TrainConfig a = ResolveTrainConfig({{"history", "3"}, {"space", "rs@h2"}});
  EXPECT_EQ(a.space.history, 3);
  EXPECT_EQ(a.space.ToString(), "rs@h3");
  const TrainConfig b = ResolveTrainConfig({{"space", "rs@h2"}, {"history", "0"}});
  EXPECT_EQ(b.space.history, 2) << "0 keeps the space's own";
  EXPECT_FALSE(Contains(ToYaml(a), "history")) << ToYaml(a);
  const std::string msg = InvalidArgumentMessage([] { ResolveTrainConfig({{"history", "65"}}); });
  EXPECT_TRUE(Contains(msg, "history=65")) << msg;
  const std::string bad_space = InvalidArgumentMessage([] { ResolveTrainConfig({{"space", "rs,nope"}}); });
  EXPECT_TRUE(Contains(bad_space, "space='rs,nope'")) << bad_space;
}

// Ids hash IdentityText: ToYaml's text plus the `history: 0` line the old
// history field wrote, at its old place, so stored trials keep their ids.
TEST(Yaml, IdentityTextIsTheOldRecordText) {
  TrainConfig c;
  c.space = ParseSpaceSpec("ours@h2");
  const std::string rec = ToYaml(c), id = IdentityText(c);
  EXPECT_TRUE(Contains(id, "space: ours@h2\nhistory: 0\ntotal_steps:")) << id;
  std::string without = id;
  without.erase(without.find("history: 0\n"), std::string("history: 0\n").size());
  EXPECT_EQ(without, rec);
  EXPECT_EQ(ToYaml(FromYaml(id)), rec);
}

TEST(Yaml, DefaultsRoundTrip) {
  const TrainConfig c;
  EXPECT_EQ(ToYaml(FromYaml(ToYaml(c))), ToYaml(c));
}

// A run's config.yaml, read back as a file of key=value pairs: the keys it
// leaves out at their stored value (sac.gemm: openblas) are found and put
// back; a file of a few keys is no run's config.yaml.
TEST(Yaml, WrittenConfigGetsItsOmittedKeysBack) {
  TrainConfig c;
  c.sac.gemm = "openblas";
  const std::string text = ToYaml(c);
  ASSERT_FALSE(Contains(text, "gemm")) << text;
  const KeyValues kvs = FlattenYaml(YAML::Load(text));
  const std::vector<std::string> omitted = OmittedKeysOfWrittenConfig(kvs);
  EXPECT_NE(std::find(omitted.begin(), omitted.end(), "sac.gemm"), omitted.end());
  EXPECT_EQ(ResolveTrainConfig(WithOmittedKeys(kvs)).sac.gemm, "openblas");
  EXPECT_EQ(ResolveTrainConfig(kvs).sac.gemm, "onednn");  // what the pairs alone mean
  // An onednn run's file names its kernel: it is not among the keys put back.
  TrainConfig d;
  const KeyValues dkvs = FlattenYaml(YAML::Load(ToYaml(d)));
  const std::vector<std::string> d_omitted = OmittedKeysOfWrittenConfig(dkvs);
  EXPECT_FALSE(d_omitted.empty());  // a run's file (other keys are left out at their value)
  EXPECT_EQ(std::find(d_omitted.begin(), d_omitted.end(), "sac.gemm"), d_omitted.end());
  EXPECT_EQ(ResolveTrainConfig(WithOmittedKeys(dkvs)).sac.gemm, "onednn");
  // A hand-written file of a few keys, or one missing any key config.yaml
  // writes, keeps today's defaults.
  EXPECT_TRUE(OmittedKeysOfWrittenConfig({{"task", "hopper"}, {"space", "oai"}}).empty());
  KeyValues partial = kvs;
  partial.erase(std::remove_if(partial.begin(), partial.end(), [](const auto& kv) { return kv.first == "sac.tau"; }),
                partial.end());
  EXPECT_TRUE(OmittedKeysOfWrittenConfig(partial).empty());
  EXPECT_TRUE(OmittedKeysOfWrittenConfig({{"sac.tau", "not a number"}}).empty());
}

}  // namespace
}  // namespace obspace
