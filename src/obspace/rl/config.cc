#include "obspace/rl/config.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <stdexcept>

#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {
namespace {

// One settable field: its key, how to set it from text, how to print it.
// Fields added after trial ids were first derived from ToYaml's text carry the
// text of their default in `omit_at`: ToYaml leaves them out at that value, so
// the ids of existing trials and probes (hashes of that text) stay valid.
struct Field {
  const char* key;
  std::function<void(TrainConfig&, const std::string&)> set;
  std::function<std::string(const TrainConfig&)> get;
  const char* omit_at = nullptr;
  bool identity_only = false;  // written by IdentityText only (a key kept for old ids and as input)
};

double ParseDouble(const std::string& key, const std::string& v) {
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != v.size() || !std::isfinite(x)) {
    throw std::invalid_argument(fmt::format("{}='{}' is not a finite number", key, v));
  }
  return x;
}

int64_t ParseInt(const std::string& key, const std::string& v) {
  // Accepts 200000, 2e5 and 1_000_000 (what people type for step counts).
  std::string s;
  for (char c : v)
    if (c != '_') s += c;
  const double x = ParseDouble(key, s);
  if (x != std::floor(x) || std::abs(x) > 9e15) {
    throw std::invalid_argument(fmt::format("{}='{}' is not an integer", key, v));
  }
  return static_cast<int64_t>(x);
}

std::vector<int> ParseIntList(const std::string& key, const std::string& v) {
  std::string s;
  for (char c : v)
    if (c != '[' && c != ']' && c != ' ') s += c;
  std::vector<int> out;
  size_t start = 0;
  while (start <= s.size() && !s.empty()) {
    size_t end = s.find(',', start);
    if (end == std::string::npos) end = s.size();
    out.push_back(static_cast<int>(ParseInt(key, s.substr(start, end - start))));
    start = end + 1;
  }
  if (out.empty()) throw std::invalid_argument(fmt::format("{}='{}' must be a list like [256,256]", key, v));
  return out;
}

std::string Num(double x) { return fmt::format("{}", x); }

std::string IntList(const std::vector<int>& v) {
  std::string out = "[";
  for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

#define STR_FIELD(key, member) \
  Field{key, [](TrainConfig& c, const std::string& v) { c.member = v; }, [](const TrainConfig& c) { return c.member; }}
#define INT_FIELD(key, member)                                                                          \
  Field{key, [](TrainConfig& c, const std::string& v) { c.member = static_cast<decltype(c.member)>(ParseInt(key, v)); }, \
        [](const TrainConfig& c) { return std::to_string(c.member); }}
#define DBL_FIELD(key, member) \
  Field{key, [](TrainConfig& c, const std::string& v) { c.member = ParseDouble(key, v); }, [](const TrainConfig& c) { return Num(c.member); }}

const std::vector<Field>& Fields() {
  static const std::vector<Field> kFields = {
      STR_FIELD("task", task),
      Field{"space",
            [](TrainConfig& c, const std::string& v) {
              try {
                c.space = ParseSpaceSpec(v);
              } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(fmt::format("space='{}': {}", v, e.what()));
              }
            },
            [](const TrainConfig& c) { return c.space.ToString(); }},
      // Input only: history=N (N > 0) sets the space's history (applied after
      // `space` by ResolveTrainConfig); 0 keeps the space's own.
      Field{"history",
            [](TrainConfig& c, const std::string& v) {
              const int64_t n = ParseInt("history", v);
              if (n < 0 || n > kMaxHistory) {
                throw std::invalid_argument(
                    fmt::format("history={} is invalid: must be in 0..{} (0 = as in space)", v, kMaxHistory));
              }
              if (n > 0) c.space.history = static_cast<int>(n);
            },
            [](const TrainConfig&) { return std::string("0"); }, nullptr, /*identity_only=*/true},
      INT_FIELD("total_steps", total_steps),
      INT_FIELD("seed", seed),
      INT_FIELD("threads", threads),
      INT_FIELD("eval_freq", eval_freq),
      INT_FIELD("eval_episodes", eval_episodes),
      INT_FIELD("test_episodes", test_episodes),
      INT_FIELD("log_interval", log_interval),
      INT_FIELD("checkpoint_freq", checkpoint_freq),
      STR_FIELD("sac_preset", sac_preset),
      STR_FIELD("sac.backend", sac.backend),
      DBL_FIELD("sac.learning_rate", sac.learning_rate),
      INT_FIELD("sac.buffer_size", sac.buffer_size),
      INT_FIELD("sac.batch_size", sac.batch_size),
      DBL_FIELD("sac.tau", sac.tau),
      DBL_FIELD("sac.gamma", sac.gamma),
      INT_FIELD("sac.learning_starts", sac.learning_starts),
      INT_FIELD("sac.train_freq", sac.train_freq),
      INT_FIELD("sac.gradient_steps", sac.gradient_steps),
      INT_FIELD("sac.target_update_interval", sac.target_update_interval),
      Field{"sac.hidden", [](TrainConfig& c, const std::string& v) { c.sac.hidden = ParseIntList("sac.hidden", v); },
            [](const TrainConfig& c) { return IntList(c.sac.hidden); }},
      DBL_FIELD("sac.init_temperature", sac.init_temperature),
      DBL_FIELD("sac.target_entropy", sac.target_entropy),
      Field{"sac.ent_coef",
            [](TrainConfig& c, const std::string& v) {
              if (v == "auto") {
                c.sac.ent_coef.reset();
              } else {
                try {
                  c.sac.ent_coef = ParseDouble("sac.ent_coef", v);
                } catch (const std::invalid_argument&) {
                  throw std::invalid_argument(fmt::format("sac.ent_coef='{}' must be auto or a number > 0", v));
                }
              }
            },
            [](const TrainConfig& c) { return c.sac.ent_coef ? Num(*c.sac.ent_coef) : std::string("auto"); }, "auto"},
      DBL_FIELD("sac.dropout", sac.dropout),
      DBL_FIELD("sac.log_std_min", sac.log_std_min),
      DBL_FIELD("sac.log_std_max", sac.log_std_max),
  };
  return kFields;
}

std::string KeyList() {
  std::string out;
  for (const Field& f : Fields()) out += (out.empty() ? "" : ", ") + std::string(f.key);
  return out;
}

}  // namespace

void ApplySacPreset(const std::string& preset, const std::string& task, SacConfig& sac) {
  if (preset == "sb3") {
    sac = SacConfig{};
  } else if (preset == "sb3-zoo") {
    sac = SacConfig{};
    sac.learning_starts = 10'000;
  } else if (preset == "paper") {
    sac = SacConfig{};
    sac.learning_rate = 3e-3;
    // Tasks outside the registry (user or test tasks) get the locomotion size.
    bool idp = false;
    try {
      idp = FindTask(task).spec.name == "inverted_double_pendulum";
    } catch (const std::invalid_argument&) {
    }
    sac.hidden = idp ? std::vector<int>{64, 64} : std::vector<int>{256, 256};
  } else {
    throw std::invalid_argument("unknown SAC preset '" + preset + "'; valid presets: sb3, sb3-zoo, paper");
  }
}

void SetConfigValue(TrainConfig& cfg, const std::string& key, const std::string& value) {
  for (const Field& f : Fields()) {
    if (key == f.key) {
      f.set(cfg, value);
      return;
    }
  }
  throw std::invalid_argument("unknown config key '" + key + "'; valid keys: " + KeyList());
}

KeyValues FlattenYaml(const YAML::Node& node, const std::string& prefix) {
  if (!node.IsMap()) throw std::invalid_argument("config must be a YAML map of key: value");
  KeyValues out;
  for (const auto& kv : node) {
    const std::string key = prefix + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      const KeyValues inner = FlattenYaml(kv.second, key + ".");
      out.insert(out.end(), inner.begin(), inner.end());
    } else if (kv.second.IsSequence()) {
      std::string text = "[";
      for (size_t i = 0; i < kv.second.size(); ++i) text += (i ? "," : "") + kv.second[i].as<std::string>();
      out.emplace_back(key, text + "]");
    } else {
      out.emplace_back(key, kv.second.as<std::string>());
    }
  }
  return out;
}

TrainConfig ResolveTrainConfig(const KeyValues& kvs, bool check_task) {
  TrainConfig cfg;
  for (const auto& [k, v] : kvs)
    if (k == "task" || k == "sac_preset") SetConfigValue(cfg, k, v);
  if (check_task) FindTask(cfg.task);  // throws listing the valid tasks
  ApplySacPreset(cfg.sac_preset, cfg.task, cfg.sac);
  for (const auto& [k, v] : kvs)
    if (k != "history") SetConfigValue(cfg, k, v);
  for (const auto& [k, v] : kvs)
    if (k == "history") SetConfigValue(cfg, k, v);  // after `space`, whatever the order given
  return cfg;
}

void Validate(const TrainConfig& c, bool check_task) {
  auto bad = [](const std::string& key, const std::string& value, const std::string& valid) {
    throw std::invalid_argument(key + "=" + value + " is invalid: " + valid);
  };
  if (check_task) FindTask(c.task);  // throws with the valid task names
  if (c.space.channels.empty()) bad("space", "''", "needs at least one channel");
  if (c.space.history < 1 || c.space.history > kMaxHistory)
    bad("space", c.space.ToString(), fmt::format("history must be in 1..{}", kMaxHistory));
  if (c.total_steps < 1) bad("total_steps", std::to_string(c.total_steps), "must be >= 1");
  if (c.threads < 1 || c.threads > 256) bad("threads", std::to_string(c.threads), "must be in [1, 256]");
  if (c.eval_freq < 0) bad("eval_freq", std::to_string(c.eval_freq), "must be >= 0");
  if (c.eval_episodes < 1) bad("eval_episodes", std::to_string(c.eval_episodes), "must be >= 1");
  if (c.test_episodes < 0) bad("test_episodes", std::to_string(c.test_episodes), "must be >= 0");
  if (c.log_interval < 1) bad("log_interval", std::to_string(c.log_interval), "must be >= 1");
  if (c.checkpoint_freq < 0) bad("checkpoint_freq", std::to_string(c.checkpoint_freq), "must be >= 0");
  const SacConfig& s = c.sac;
  if (s.backend != "fused" && s.backend != "torch") bad("sac.backend", s.backend, "valid backends: fused, torch");
  if (!(s.learning_rate > 0)) bad("sac.learning_rate", Num(s.learning_rate), "must be > 0");
  if (s.buffer_size < 1) bad("sac.buffer_size", std::to_string(s.buffer_size), "must be >= 1");
  if (s.batch_size < 1) bad("sac.batch_size", std::to_string(s.batch_size), "must be >= 1");
  if (!(s.tau > 0 && s.tau <= 1)) bad("sac.tau", Num(s.tau), "must be in (0, 1]");
  if (!(s.gamma >= 0 && s.gamma <= 1)) bad("sac.gamma", Num(s.gamma), "must be in [0, 1]");
  if (s.learning_starts < 0) bad("sac.learning_starts", std::to_string(s.learning_starts), "must be >= 0");
  if (s.train_freq < 1) bad("sac.train_freq", std::to_string(s.train_freq), "must be >= 1");
  if (s.gradient_steps < 0) bad("sac.gradient_steps", std::to_string(s.gradient_steps), "must be >= 0");
  if (s.target_update_interval < 1) bad("sac.target_update_interval", std::to_string(s.target_update_interval), "must be >= 1");
  if (s.hidden.empty()) bad("sac.hidden", "[]", "needs at least one layer");
  for (int h : s.hidden)
    if (h < 1 || h > 65536) bad("sac.hidden", IntList(s.hidden), "layer sizes must be in [1, 65536]");
  if (!(s.init_temperature > 0)) bad("sac.init_temperature", Num(s.init_temperature), "must be > 0");
  if (s.ent_coef && !(*s.ent_coef > 0)) bad("sac.ent_coef", Num(*s.ent_coef), "must be auto or a number > 0");
  if (!(s.dropout >= 0 && s.dropout < 1)) bad("sac.dropout", Num(s.dropout), "must be in [0, 1)");
  if (!(s.log_std_min < s.log_std_max)) bad("sac.log_std_min", Num(s.log_std_min), "must be < sac.log_std_max");
}

namespace {

std::string WriteFields(const TrainConfig& cfg, bool identity) {
  std::string out;
  std::string section;
  for (const Field& f : Fields()) {
    if (f.omit_at != nullptr && f.get(cfg) == f.omit_at) continue;
    if (f.identity_only && !identity) continue;
    std::string key = f.key;
    const size_t dot = key.find('.');
    if (dot != std::string::npos) {
      if (section != key.substr(0, dot)) {
        section = key.substr(0, dot);
        out += section + ":\n";
      }
      // Lists (sac.hidden) are written as YAML flow sequences, scalars through the emitter.
      const std::string v = f.get(cfg);
      out += "  " + key.substr(dot + 1) + ": " + (v.size() > 1 && v.front() == '[' ? v : YAML::Dump(YAML::Node(v))) + "\n";
    } else {
      out += key + ": " + YAML::Dump(YAML::Node(f.get(cfg))) + "\n";
    }
  }
  return out;
}

}  // namespace

std::string ToYaml(const TrainConfig& cfg) { return WriteFields(cfg, /*identity=*/false); }
std::string IdentityText(const TrainConfig& cfg) { return WriteFields(cfg, /*identity=*/true); }

TrainConfig FromYaml(const std::string& text) {
  // Stored configs may name tasks built outside the registry (checkpoints of custom tasks).
  return ResolveTrainConfig(FlattenYaml(YAML::Load(text)), /*check_task=*/false);
}

}  // namespace obspace
