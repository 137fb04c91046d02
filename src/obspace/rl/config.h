// Configuration of SAC and of a training run: plain structs with documented
// defaults, one parser (YAML file + key=value overrides), one Validate().
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "obspace/obs/space.h"

namespace YAML {
class Node;
}

namespace obspace {

// SAC hyperparameters. Defaults are Stable-Baselines3's SAC defaults
// (sb3/sac/sac.py, v2.x) unless noted.
struct SacConfig {
  std::string backend = "fused";        // learner backend: fused (OpenBLAS, hand-written update) or torch (LibTorch)
  std::string gemm = "onednn";          // the fused engine's GEMM kernel: onednn or openblas (rl/gemm.h)
  std::string precision = "fp32";       // the fused engine's matmul inputs: fp32 or bf16 (onednn, bf16 CPUs)
  double learning_rate = 3e-4;          // Adam step size for actor, critics and temperature (SB3)
  int64_t buffer_size = 1'000'000;      // replay capacity in transitions (SB3); capped at total steps
  int batch_size = 256;                 // minibatch size (SB3)
  double tau = 0.005;                   // Polyak coefficient of the target critics (SB3)
  double gamma = 0.99;                  // discount (SB3)
  int64_t learning_starts = 100;        // uniform random actions before learning (SB3; zoo: 10000)
  int train_freq = 1;                   // env steps between updates (SB3)
  int gradient_steps = 1;               // updates per train_freq (SB3)
  int target_update_interval = 1;       // updates between Polyak steps (SB3)
  std::vector<int> hidden = {256, 256};  // hidden layers of actor and each critic (SB3 [256, 256])
  double init_temperature = 1.0;        // initial entropy coefficient alpha (SB3 "auto" = 1.0)
  std::optional<double> ent_coef;       // fixed entropy coefficient alpha (SB3 ent_coef=0.2); unset = "auto": learned
  double target_entropy = 0.0;          // entropy target; 0 = auto: -dim(A) (SB3)
  double dropout = 0.0;                 // dropout rate on the actor's input layer, train mode only
  double log_std_min = -20.0;           // clamp of the actor's log std (SB3)
  double log_std_max = 2.0;             // clamp of the actor's log std (SB3)
};

// Masked observation groups (the one-run search's `masked` method,
// search/one_run.h): at every episode's start each group is hidden with
// probability `rate`, its inputs zero-filled; the networks read one more
// input per group after the space's, 1 while it is visible. Evaluations and
// the Test score see every group. Empty: no masking (the inputs are the
// space's).
struct GroupMask {
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // name -> channels of the space (InputGroups)
  double rate = 0.5;
  bool Active() const { return !groups.empty(); }
  bool operator==(const GroupMask&) const = default;
};
// Input groups as text, "c1=c1;c_i=c_i,x" (the keys' text), and back; the
// parse throws std::invalid_argument naming `key` and the bad item.
using InputGroups = std::vector<std::pair<std::string, std::vector<std::string>>>;
std::string InputGroupsText(const InputGroups& groups);
InputGroups ParseInputGroupsText(const std::string& key, const std::string& text);
inline std::string GroupMaskText(const GroupMask& m) { return InputGroupsText(m.groups); }
inline GroupMask ParseGroupMaskText(const std::string& text) { return GroupMask{ParseInputGroupsText("mask_groups", text)}; }

// A group lasso on the input layer (the one-run search's `gates` method):
// after every update, each group's columns of the actor's first layer (and
// of both critics' when they read the actor's space) are shrunk towards zero
// by the proximal step of penalty * sqrt(group dims) * ||columns||, so a
// group the losses do not need ends at (near) zero weight. Empty: off.
struct GroupLasso {
  InputGroups groups;
  double penalty = 0.1;
  bool Active() const { return !groups.empty(); }
  bool operator==(const GroupLasso&) const = default;
};

// One training run.
struct TrainConfig {
  std::string task = "hopper";          // task name or Gymnasium id
  SpaceSpec space = ParseSpaceSpec("oai");  // observation space, its history included (text: "ours@h2")
  std::optional<SpaceSpec> critic_space;  // the critics' own observation (asymmetric actor-critic); unset = `space`
  int64_t total_steps = 1'000'000;      // env steps to train
  uint64_t seed = 0;                    // seeds env, actions, minibatches and network init
  int threads = 1;                      // LibTorch / OpenBLAS threads (one trial per core)
  int64_t eval_freq = 10'000;           // env steps between deterministic evaluations (0 = never)
  int eval_episodes = 5;                // episodes per evaluation
  int test_episodes = 10;               // episodes of the final "Test" score
  int64_t log_interval = 1'000;         // env steps between progress.csv rows
  int64_t checkpoint_freq = 50'000;     // env steps between checkpoints (0 = only at the end)
  std::string sac_preset = "sb3";       // base hyperparameters: sb3, sb3-zoo, paper
  // Early stop (the fast search's race): after env step `first`, training
  // ends when the mean return of the episodes ended so far is below `second`.
  std::vector<std::pair<int64_t, double>> stop_below;
  GroupMask mask;                       // masked groups (mask_groups, mask_rate); empty: none
  GroupLasso lasso;                     // input-layer group lasso (lasso_groups, lasso_penalty); empty: none
  SacConfig sac;                        // hyperparameters (after the preset and overrides)
};

// Applies a named preset to `sac`: "sb3" (defaults), "sb3-zoo" (learning_starts
// 10000, the RL Zoo's MuJoCo setting), "paper" (lr 3e-3; [64, 64] for
// InvertedDoublePendulum, [256, 256] otherwise). Throws on an unknown name.
// Seeds are integers in 0..kMaxSeed (2^53 - 1: exact in every reader of
// YAML, JSON and Python floats). ParseSeed reads one ("3", "2e5") and throws
// std::invalid_argument naming `what` and the value otherwise ("-1" included:
// never wrapped to 2^64 - 1).
inline constexpr uint64_t kMaxSeed = (uint64_t{1} << 53) - 1;
uint64_t ParseSeed(const std::string& what, const std::string& text);

void ApplySacPreset(const std::string& preset, const std::string& task, SacConfig& sac);

// Sets one field from text, e.g. ("sac.learning_rate", "1e-3") or ("total_steps", "2e5").
// Throws std::invalid_argument naming the key and the bad value, listing valid keys.
void SetConfigValue(TrainConfig& cfg, const std::string& key, const std::string& value);

using KeyValues = std::vector<std::pair<std::string, std::string>>;

// Flattens a YAML map (nested `sac:` map allowed) into key=value pairs.
KeyValues FlattenYaml(const YAML::Node& node, const std::string& prefix = "");

// `--set key=value` flags (train, search, probe) as key/value pairs; throws
// std::invalid_argument naming a flag without "=" or without a key.
KeyValues ParseSetFlags(const std::vector<std::string>& sets);

// Builds a config from key=value pairs (a YAML file's, then --set's): task and
// sac_preset are applied first, then the preset, then every pair in order.
// Throws for an unknown task unless `check_task` is false.
TrainConfig ResolveTrainConfig(const KeyValues& kvs, bool check_task = true);

// One config key as the docs show it (the table in config.cc is the only list).
struct ConfigKey {
  std::string key, type, default_text, valid, doc;
  std::string omitted_as;  // the value a stored config means by leaving the key out ("" when it is always written)
};
// Every key in order, with its default in a default TrainConfig (the sb3
// preset; `obspace config` prints them; docs/sac.md has ConfigKeysMarkdown()).
std::vector<ConfigKey> ConfigKeys();
std::string ConfigKeysMarkdown();
// `obspace config`'s listing of the keys.
std::string ConfigKeysListing();

// Checks every field; throws std::invalid_argument naming the field and value.
// `check_task` = false for tasks built outside the registry.
void Validate(const TrainConfig& cfg, bool check_task = true);

// The resolved config as YAML text (stored with every result).
std::string ToYaml(const TrainConfig& cfg);

// The text trial and probe ids hash: ToYaml's, plus the line `history: 0`
// where the history field stood before the space carried its history (ids
// of stored trials stay valid), and for a task file path `task_content:
// <hash>` (TaskContentHash: an edited robot gets new ids). Parses back like
// ToYaml's text.
std::string IdentityText(const TrainConfig& cfg);

// What two trials train alike share: IdentityText without the settings that
// change no number of the record (checkpoint_freq, log_interval) and without
// stop_below (a raced run is the whole run's prefix; study/same_runs.h says
// when one run's record stands for another trial's).
std::string RunKey(const TrainConfig& cfg);

// Parses YAML text written by ToYaml.
TrainConfig FromYaml(const std::string& text);

// The key=value pairs of YAML text written by ToYaml, with each key a stored
// config leaves out (at its omit_at value, not always today's default:
// sac.gemm was openblas before 2026-12-19) put back at that value.
KeyValues StoredKeyValues(const std::string& text);
// The same put-back on pairs already read.
KeyValues WithOmittedKeys(KeyValues kvs);
// For pairs read from a YAML file: when they give every key ToYaml writes for
// the config they resolve to (the file is a run's config.yaml), the keys the
// file leaves out that ToYaml omits at a stored value (sac.gemm: such a file
// without it trained on openblas); otherwise (a hand-written file of a few
// keys, where defaults apply) none.
std::vector<std::string> OmittedKeysOfWrittenConfig(const KeyValues& kvs);

}  // namespace obspace
