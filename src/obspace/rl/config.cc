#include "obspace/rl/config.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>
#include <functional>
#include <span>
#include <stdexcept>

#include "obspace/config/schema.h"
#include "obspace/env/space_on_task.h"
#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"
#include "obspace/util/numbers.h"

namespace obspace {
namespace {

// One config key: its text type, the values it may take, what it means, how
// to set it from text and print it, and the check Validate() applies. This
// table is the only list of keys: YAML in and out, --set, Validate and the
// docs table (ConfigKeys) all read it.
// Fields added after trial ids were first derived from ToYaml's text carry the
// text of their default in `omit_at`: ToYaml leaves them out at that value, so
// the ids of existing trials and probes (hashes of that text) stay valid.
// A key's default is get() of a default TrainConfig (the sb3 preset); its
// flag is `--set key=value` for every key alike.
struct Field : config::Field<TrainConfig> {
  std::function<bool(const TrainConfig&)> ok;  // null: any value that parses
  const char* omit_at = nullptr;
  bool identity_only = false;  // written by IdentityText only (a key kept for old ids and as input)
  Field(const char* key, const char* type, const char* valid, const char* doc,
        std::function<void(TrainConfig&, const std::string&)> set, std::function<std::string(const TrainConfig&)> get,
        std::function<bool(const TrainConfig&)> ok = nullptr, const char* omit_at = nullptr, bool identity_only = false)
      : config::Field<TrainConfig>{key, type, nullptr, valid, doc, nullptr, std::move(set), std::move(get)},
        ok(std::move(ok)),
        omit_at(omit_at),
        identity_only(identity_only) {}
};

// The project's one number parser (util/numbers.h), under the names this file uses.
double ParseDouble(const std::string& key, const std::string& v) { return ParseNumber(key, v); }
int64_t ParseInt(const std::string& key, const std::string& v) { return ParseInteger(key, v); }

}  // namespace

std::string InputGroupsText(const InputGroups& groups) {
  std::string out;
  for (const auto& [name, channels] : groups) {
    out += (out.empty() ? "" : ";") + name + "=";
    for (size_t i = 0; i < channels.size(); ++i) out += (i ? "," : "") + channels[i];
  }
  return out;
}

InputGroups ParseInputGroupsText(const std::string& key, const std::string& text) {
  InputGroups groups;
  std::string s;
  for (char ch : text)
    if (ch != ' ' && ch != '"' && ch != '\'') s += ch;
  for (const std::string& item : s.empty() ? std::vector<std::string>{} : SplitList(s, ';')) {
    const size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == item.size()) {
      throw std::invalid_argument(
          fmt::format("{} item '{}' must be NAME=channel[,channel...], e.g. vel=c1_dot,z", key, item));
    }
    const std::vector<std::string> channels = SplitList(item.substr(eq + 1));
    for (const std::string& c : channels)
      if (c.empty()) throw std::invalid_argument(fmt::format("{} item '{}' has an empty channel name", key, item));
    const std::string name = item.substr(0, eq);
    for (char ch : name) {
      if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '.' && ch != '-') {
        throw std::invalid_argument(
            fmt::format("{} group name '{}' must be letters, digits, '_', '.' or '-'", key, name));
      }
    }
    for (const auto& g : groups)
      if (g.first == name) throw std::invalid_argument(fmt::format("{} names group '{}' twice", key, name));
    groups.emplace_back(name, channels);
  }
  return groups;
}

uint64_t ParseSeed(const std::string& what, const std::string& text) {
  std::string s;
  for (char c : text)
    if (c != '_') s += c;
  double x = -1;
  try {
    x = ParseDouble(what, s);
  } catch (const std::invalid_argument&) {
    x = -1;  // not a number: the seed's own message below
  }
  if (x != std::floor(x) || x < 0 || x > static_cast<double>(kMaxSeed)) {
    throw std::invalid_argument(fmt::format("{}='{}' is invalid: a seed is an integer in 0..{} (2^53 - 1)", what, text, kMaxSeed));
  }
  return static_cast<uint64_t>(x);
}

namespace {

std::vector<int> ParseIntList(const std::string& key, const std::string& v) {
  std::string s;
  for (char c : v)
    if (c != '[' && c != ']' && c != ' ') s += c;
  std::vector<int> out;
  if (!s.empty())
    for (const std::string& item : SplitList(s)) {
      const int64_t x = ParseInt(key, item);
      if (!std::in_range<int>(x)) throw std::invalid_argument(fmt::format("{}='{}': {} is out of range", key, v, item));
      out.push_back(static_cast<int>(x));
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

#define STR_FIELD(key, member, valid, doc, ok) \
  Field{key, "text", valid, doc, [](TrainConfig& c, const std::string& v) { c.member = v; }, \
        [](const TrainConfig& c) { return c.member; }, ok}
#define INT_FIELD(key, member, valid, doc, ok)                                                                   \
  Field{key, "integer", valid, doc,                                                                           \
        [](TrainConfig& c, const std::string& v) {                                                           \
          const int64_t x = ParseInt(key, v);                                                                 \
          if (!std::in_range<decltype(c.member)>(x))                                                          \
            throw std::invalid_argument(fmt::format("{}={} is invalid: must be {}", key, v, valid));          \
          c.member = static_cast<decltype(c.member)>(x);                                                      \
        },                                                                                                     \
        [](const TrainConfig& c) { return std::to_string(c.member); }, ok}
#define DBL_FIELD(key, member, valid, doc, ok) \
  Field{key, "number", valid, doc, [](TrainConfig& c, const std::string& v) { c.member = ParseDouble(key, v); }, \
        [](const TrainConfig& c) { return Num(c.member); }, ok}
#define CHECK(expr) [](const TrainConfig& c) { return static_cast<bool>(expr); }

// Every channel of the groups is in the space, and in one group only.
bool GroupsInSpace(const InputGroups& groups, const SpaceSpec& space) {
  std::vector<std::string> seen;
  for (const auto& g : groups)
    for (const std::string& ch : g.second) {
      if (!space.Has(ch) || std::find(seen.begin(), seen.end(), ch) != seen.end()) return false;
      seen.push_back(ch);
    }
  return true;
}

const config::Schema<TrainConfig, Field>& Table() {
  static const config::Schema<TrainConfig, Field> kFields("config key", {
      STR_FIELD("task", task, "a task name or Gymnasium id (obspace tasks)", "the task to train on", nullptr),
      Field{"space", "space", "a preset, a channel list and @hN (docs/observations.md)",
            "observation space, its history included, e.g. ours@h2",
            [](TrainConfig& c, const std::string& v) {
              try {
                c.space = ParseSpaceOnTask(v, c.task);  // the task is set first (ResolveTrainConfig)
              } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(fmt::format("space='{}': {}", v, e.what()));
              }
            },
            [](const TrainConfig& c) { return c.space.ToString(); },
            CHECK(!c.space.channels.empty() && c.space.history >= 1 && c.space.history <= kMaxHistory)},
      // After trial ids were first derived: left out while unset ("same").
      Field{"critic_space", "space", "same, or a space as for `space`",
            "the critics' observation (asymmetric actor-critic, e.g. the privileged full state gc); "
            "same: the actor's space",
            [](TrainConfig& c, const std::string& v) {
              if (v == "same" || v.empty()) {
                c.critic_space.reset();
                return;
              }
              try {
                c.critic_space = ParseSpaceOnTask(v, c.task);
              } catch (const std::invalid_argument& e) {
                throw std::invalid_argument(fmt::format("critic_space='{}': {} (or 'same': the actor's space)", v, e.what()));
              }
            },
            [](const TrainConfig& c) { return c.critic_space ? c.critic_space->ToString() : std::string("same"); },
            CHECK(!c.critic_space || (!c.critic_space->channels.empty() && c.critic_space->history >= 1 &&
                                      c.critic_space->history <= kMaxHistory)),
            "same"},
      // Input only: history=N (N > 0) sets the space's history (applied after
      // `space` by ResolveTrainConfig); 0 keeps the space's own.
      Field{"history", "integer", "0..64 (input only)",
            "sets the space's history N (o_t..o_{t-N+1}, a_{t-1}..); 0 keeps the space's own; "
            "never written (config.yaml has it in `space`)",
            [](TrainConfig& c, const std::string& v) {
              const int64_t n = ParseInt("history", v);
              if (n < 0 || n > kMaxHistory) {
                throw std::invalid_argument(
                    fmt::format("history={} is invalid: must be in 0..{} (0 = as in space)", v, kMaxHistory));
              }
              if (n > 0) c.space.history = static_cast<int>(n);
            },
            [](const TrainConfig&) { return std::string("0"); }, nullptr, nullptr, /*identity_only=*/true},
      INT_FIELD("total_steps", total_steps, "in 1..10000000000", "env steps to train",
                CHECK(c.total_steps >= 1 && c.total_steps <= 10'000'000'000)),
      Field{"seed", "integer", "in 0..9007199254740991 (2^53 - 1)", "seeds env, actions, minibatches and network init",
            [](TrainConfig& c, const std::string& v) { c.seed = ParseSeed("seed", v); },
            [](const TrainConfig& c) { return std::to_string(c.seed); }, CHECK(c.seed <= kMaxSeed)},
      INT_FIELD("threads", threads, "in [1, 256]", "OpenBLAS / LibTorch threads (one trial per core: 1)",
                CHECK(c.threads >= 1 && c.threads <= 256)),
      INT_FIELD("eval_freq", eval_freq, ">= 0", "env steps between deterministic evaluations (0 = never)",
                CHECK(c.eval_freq >= 0)),
      INT_FIELD("eval_episodes", eval_episodes, "in 1..100000", "episodes per evaluation (fixed seeds)",
                CHECK(c.eval_episodes >= 1 && c.eval_episodes <= 100000)),
      INT_FIELD("test_episodes", test_episodes, "in 0..100000", "episodes of the final Test score (the paper's)",
                CHECK(c.test_episodes >= 0 && c.test_episodes <= 100000)),
      INT_FIELD("log_interval", log_interval, ">= 1", "env steps between progress.csv rows",
                CHECK(c.log_interval >= 1)),
      INT_FIELD("checkpoint_freq", checkpoint_freq, ">= 0", "env steps between checkpoints (0 = only at the end)",
                CHECK(c.checkpoint_freq >= 0)),
      // After trial ids were first derived: left out while empty.
      Field{"stop_below", "list", "step:return pairs with increasing steps >= 1, e.g. 7500:812.5,15000:900",
            "stop training after that step when the mean training-episode return so far is below the value "
            "(the fast search's race); empty: never",
            [](TrainConfig& c, const std::string& v) {
              c.stop_below.clear();
              std::string s;
              for (char ch : v)
                if (ch != '[' && ch != ']' && ch != ' ' && ch != '"' && ch != '\'') s += ch;
              for (const std::string& item : s.empty() ? std::vector<std::string>{} : SplitList(s)) {
                const size_t colon = item.find(':');
                if (colon == std::string::npos) {
                  throw std::invalid_argument(
                      fmt::format("stop_below item '{}' must be step:return, e.g. 7500:812.5", item));
                }
                c.stop_below.emplace_back(ParseInt("stop_below", item.substr(0, colon)),
                                          ParseDouble("stop_below", item.substr(colon + 1)));
              }
            },
            [](const TrainConfig& c) {
              std::string out;
              for (const auto& [step, v] : c.stop_below) out += fmt::format("{}{}:{:.17g}", out.empty() ? "" : ",", step, v);
              return out;
            },
            [](const TrainConfig& c) {
              for (size_t i = 0; i < c.stop_below.size(); ++i) {
                if (c.stop_below[i].first < 1 || (i > 0 && c.stop_below[i].first <= c.stop_below[i - 1].first)) return false;
              }
              return true;
            },
            ""},
      // After trial ids were first derived (2026-12-22): left out while off.
      Field{"mask_groups", "text", "empty, or NAME=channel,...;NAME=... over channels of the space, each in one group",
            "groups of the space's channels hidden at random per episode (zero-filled, one 0/1 visibility input "
            "per group; the one-run search's masked method); empty: none",
            [](TrainConfig& c, const std::string& v) { c.mask.groups = ParseInputGroupsText("mask_groups", v); },
            [](const TrainConfig& c) { return InputGroupsText(c.mask.groups); },
            [](const TrainConfig& c) { return GroupsInSpace(c.mask.groups, c.space); }, ""},
      Field{"mask_rate", "number", "in (0, 1)", "probability that a mask group is hidden in an episode",
            [](TrainConfig& c, const std::string& v) { c.mask.rate = ParseDouble("mask_rate", v); },
            [](const TrainConfig& c) { return Num(c.mask.rate); }, CHECK(c.mask.rate > 0 && c.mask.rate < 1), "0.5"},
      Field{"lasso_groups", "text",
            "empty, or NAME=channel,...;NAME=... over channels of the space, each in one group (not with mask_groups)",
            "groups of the space's channels whose input-layer columns a group lasso shrinks after every update "
            "(the one-run search's gates method; sac.backend fused); empty: none",
            [](TrainConfig& c, const std::string& v) { c.lasso.groups = ParseInputGroupsText("lasso_groups", v); },
            [](const TrainConfig& c) { return InputGroupsText(c.lasso.groups); },
            [](const TrainConfig& c) {
              return GroupsInSpace(c.lasso.groups, c.space) && (c.lasso.groups.empty() || c.mask.groups.empty()) &&
                     (c.lasso.groups.empty() || c.sac.backend == "fused");
            },
            ""},
      Field{"lasso_penalty", "number", "> 0",
            "the group lasso's weight: after each update every group's column norm shrinks by learning rate x it x "
            "sqrt(group dims)",
            [](TrainConfig& c, const std::string& v) { c.lasso.penalty = ParseDouble("lasso_penalty", v); },
            [](const TrainConfig& c) { return Num(c.lasso.penalty); }, CHECK(c.lasso.penalty > 0), "0.1"},
      STR_FIELD("sac_preset", sac_preset, "sb3, sb3-zoo, paper",
                "base hyperparameters, applied before every sac.* key (docs/sac.md)",
                CHECK(c.sac_preset == "sb3" || c.sac_preset == "sb3-zoo" || c.sac_preset == "paper")),
      STR_FIELD("sac.backend", sac.backend, "fused, torch",
                "fused: the hand-written engine (sac.gemm kernels); torch: LibTorch (the obspace-torch binary)",
                CHECK(c.sac.backend == "fused" || c.sac.backend == "torch")),
      // After trial ids were first derived (2026-12-19): left out at openblas,
      // the kernel of every run before, so their ids and configs stay valid.
      Field{"sac.gemm", "text", "onednn, openblas",
            "the fused engine's GEMM kernel: onednn (oneDNN matmul, this CPU's fastest units) or openblas "
            "(cblas_sgemm, the kernel of runs before 2026-12-19)",
            [](TrainConfig& c, const std::string& v) { c.sac.gemm = v; }, [](const TrainConfig& c) { return c.sac.gemm; },
            CHECK(c.sac.gemm == "onednn" || c.sac.gemm == "openblas"), "openblas"},
      Field{"sac.precision", "text", "fp32, or bf16 with sac.backend=fused and sac.gemm=onednn",
            "the fused engine's matmul inputs: fp32, or bf16 with fp32 accumulation and fp32 master weights "
            "(sac.gemm=onednn on a CPU with AMX or AVX512-BF16)",
            [](TrainConfig& c, const std::string& v) { c.sac.precision = v; },
            [](const TrainConfig& c) { return c.sac.precision; },
            CHECK(c.sac.precision == "fp32" ||
                  (c.sac.precision == "bf16" && c.sac.gemm == "onednn" && c.sac.backend == "fused")),
            "fp32"},
      DBL_FIELD("sac.learning_rate", sac.learning_rate, "in (0, 1]", "Adam step size of actor, critics and temperature",
                CHECK(c.sac.learning_rate > 0 && c.sac.learning_rate <= 1)),
      INT_FIELD("sac.buffer_size", sac.buffer_size, "in 1..1000000000", "replay capacity in transitions (capped at total_steps)",
                CHECK(c.sac.buffer_size >= 1 && c.sac.buffer_size <= 1'000'000'000)),
      INT_FIELD("sac.batch_size", sac.batch_size, "in 1..65536", "minibatch size",
                CHECK(c.sac.batch_size >= 1 && c.sac.batch_size <= 65536)),
      DBL_FIELD("sac.tau", sac.tau, "in (0, 1]", "Polyak coefficient of the target critics",
                CHECK(c.sac.tau > 0 && c.sac.tau <= 1)),
      DBL_FIELD("sac.gamma", sac.gamma, "in [0, 1]", "discount", CHECK(c.sac.gamma >= 0 && c.sac.gamma <= 1)),
      INT_FIELD("sac.learning_starts", sac.learning_starts, ">= 0", "uniform random actions before learning",
                CHECK(c.sac.learning_starts >= 0)),
      INT_FIELD("sac.train_freq", sac.train_freq, ">= 1", "env steps between updates", CHECK(c.sac.train_freq >= 1)),
      INT_FIELD("sac.gradient_steps", sac.gradient_steps, "in 0..1000", "updates per train_freq",
                CHECK(c.sac.gradient_steps >= 0 && c.sac.gradient_steps <= 1000)),
      INT_FIELD("sac.target_update_interval", sac.target_update_interval, ">= 1", "updates between Polyak steps",
                CHECK(c.sac.target_update_interval >= 1)),
      Field{"sac.hidden", "list", "one or more layer sizes in [1, 65536]", "hidden layers of actor and each critic",
            [](TrainConfig& c, const std::string& v) { c.sac.hidden = ParseIntList("sac.hidden", v); },
            [](const TrainConfig& c) { return IntList(c.sac.hidden); },
            CHECK(!c.sac.hidden.empty() && std::all_of(c.sac.hidden.begin(), c.sac.hidden.end(),
                                                       [](int h) { return h >= 1 && h <= 65536; }))},
      DBL_FIELD("sac.init_temperature", sac.init_temperature, "> 0", "initial entropy coefficient alpha (auto)",
                CHECK(c.sac.init_temperature > 0)),
      DBL_FIELD("sac.target_entropy", sac.target_entropy, "any number", "entropy target; 0 = -dim(A)", nullptr),
      Field{"sac.ent_coef", "auto or number", "auto or a number > 0",
            "auto: alpha learned towards target_entropy; a number: alpha fixed, no temperature update",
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
            [](const TrainConfig& c) { return c.sac.ent_coef ? Num(*c.sac.ent_coef) : std::string("auto"); },
            CHECK(!c.sac.ent_coef || *c.sac.ent_coef > 0), "auto"},
      DBL_FIELD("sac.dropout", sac.dropout, "in [0, 1)", "dropout on the actor's input layer (Algorithm 2)",
                CHECK(c.sac.dropout >= 0 && c.sac.dropout < 1)),
      DBL_FIELD("sac.log_std_min", sac.log_std_min, "< sac.log_std_max", "clamp of the actor's log std",
                CHECK(c.sac.log_std_min < c.sac.log_std_max)),
      DBL_FIELD("sac.log_std_max", sac.log_std_max, "> sac.log_std_min", "clamp of the actor's log std", nullptr),
  });
  return kFields;
}

std::span<const Field> Fields() { return Table().fields(); }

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
    // The network size is the task's (TaskSpec::paper_hidden); tasks outside
    // the registry (user or test tasks) get the locomotion size.
    sac.hidden = TaskSpec{}.paper_hidden;
    try {
      sac.hidden = TaskSpecOf(task).paper_hidden;
    } catch (const std::exception&) {
    }
  } else {
    throw std::invalid_argument("unknown SAC preset '" + preset + "'; valid presets: sb3, sb3-zoo, paper");
  }
}

void SetConfigValue(TrainConfig& cfg, const std::string& key, const std::string& value) { Table().Set(cfg, key, value); }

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
  if (check_task) TaskSpecOf(cfg.task);  // throws listing the valid tasks (a task file: its own keys)
  ApplySacPreset(cfg.sac_preset, cfg.task, cfg.sac);
  // task and sac_preset are final from the first pass (the last given wins):
  // setting them again in order would parse a space given before a later
  // task (a file's, then --task) against the earlier one.
  for (const auto& [k, v] : kvs)
    if (k != "history" && k != "task_content" && k != "task" && k != "sac_preset")
      SetConfigValue(cfg, k, v);  // task_content: IdentityText's, derived
  for (const auto& [k, v] : kvs)
    if (k == "history") SetConfigValue(cfg, k, v);  // after `space`, whatever the order given
  return cfg;
}

void Validate(const TrainConfig& c, bool check_task) {
  if (check_task) TaskSpecOf(c.task);  // throws with the valid task names
  for (const Field& f : Fields()) {
    if (f.ok && !f.ok(c)) throw std::invalid_argument(fmt::format("{}={} is invalid: must be {}", f.key, f.get(c), f.valid));
  }
}

std::vector<ConfigKey> ConfigKeys() {
  const TrainConfig defaults;
  std::vector<ConfigKey> out;
  for (const Field& f : Fields()) out.push_back({f.key, f.type, f.get(defaults), f.valid, f.doc, f.omit_at ? f.omit_at : ""});
  return out;
}

std::string ConfigKeysMarkdown() { return Table().Markdown({}, /*with_flag=*/false); }

std::string ConfigKeysListing() { return Table().Listing(); }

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
std::string IdentityText(const TrainConfig& cfg) {
  // A task file's content is part of what was trained (built-in tasks: "").
  const std::string content = TaskContentHash(cfg.task);
  return WriteFields(cfg, /*identity=*/true) + (content.empty() ? "" : "task_content: " + content + "\n");
}

std::string RunKey(const TrainConfig& cfg) {
  TrainConfig c = cfg;
  c.checkpoint_freq = 0;
  c.log_interval = 1;
  c.stop_below.clear();
  return IdentityText(c);
}

KeyValues StoredKeyValues(const std::string& text) { return WithOmittedKeys(FlattenYaml(YAML::Load(text))); }

KeyValues WithOmittedKeys(KeyValues kvs) {
  for (const Field& f : Fields()) {
    if (f.omit_at == nullptr) continue;
    const bool given = std::any_of(kvs.begin(), kvs.end(), [&](const auto& kv) { return kv.first == f.key; });
    if (!given) kvs.emplace_back(f.key, f.omit_at);
  }
  return kvs;
}

std::vector<std::string> OmittedKeysOfWrittenConfig(const KeyValues& kvs) {
  TrainConfig cfg;
  try {
    cfg = ResolveTrainConfig(WithOmittedKeys(kvs), /*check_task=*/false);
  } catch (const std::exception&) {
    return {};  // not a config at all: the caller's own resolve names what is wrong
  }
  const auto given = [&](const std::string& key) {
    return std::any_of(kvs.begin(), kvs.end(), [&](const auto& kv) { return kv.first == key; });
  };
  // ToYaml's text of the config these pairs resolve to as a stored config
  // (the omitted keys at their stored values): a file that gives every key
  // of it was written by ToYaml (a run's config.yaml).
  for (const auto& [k, v] : FlattenYaml(YAML::Load(ToYaml(cfg)))) {
    if (!given(k)) return {};
  }
  std::vector<std::string> out;
  for (const Field& f : Fields()) {
    if (f.omit_at != nullptr && !given(f.key)) out.push_back(f.key);
  }
  return out;
}

TrainConfig FromYaml(const std::string& text) {
  // Stored configs may name tasks built outside the registry (checkpoints of custom tasks).
  return ResolveTrainConfig(StoredKeyValues(text), /*check_task=*/false);
}

KeyValues ParseSetFlags(const std::vector<std::string>& sets) {
  KeyValues out;
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("--set '" + s + "' must be key=value (e.g. sac.learning_rate=1e-3)");
    }
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

}  // namespace obspace
