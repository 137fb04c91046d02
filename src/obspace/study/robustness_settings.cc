#include "obspace/study/robustness_settings.h"

#include <fmt/core.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "obspace/config/values.h"

namespace obspace {
namespace {

using config::Bool;
using config::Integer;

std::vector<std::string> SplitCorruptions(const std::string& text) {
  std::vector<std::string> out;
  for (const std::string& item : SplitList(text)) {
    if (item.empty()) {
      throw std::invalid_argument(fmt::format("corruptions={} must be a non-empty list of corruptions as channel "
                                              "options, e.g. dropout=0.5,noise=0.1;delay=1",
                                              text));
    }
    ParseCorruption(item);  // "corruption '<item>': ..." naming the bad field
    out.push_back(item);
  }
  return out;
}

std::string JoinCorruptions(const std::vector<std::string>& c) {
  std::string out;
  for (const std::string& k : c) out += (out.empty() ? "" : ",") + k;
  return out;
}

const config::Schema<RobustnessOptions>& Table() {
  static const config::Schema<RobustnessOptions> kTable("robustness setting", {
      {"corruptions", "corruptions", "dropout=0.5,delay=2,noise=0.1,noise=0.5",
       "a non-empty list of corruptions as channel options (docs/observations.md), e.g. dropout=0.5 or "
       "noise=0.1;delay=1",
       "the table's corruptions: each on each channel alone and on all channels at once (the flag is repeatable)",
       "--corruption",
       [](RobustnessOptions& o, const std::string& t) { o.corruptions = SplitCorruptions(t); },
       [](const RobustnessOptions& o) { return JoinCorruptions(o.corruptions); }},
      {"episodes", "integer", "5", "in 1..100000",
       "deterministic episodes per cell, on the same seeds in every cell", "--episodes",
       [](RobustnessOptions& o, const std::string& t) {
         o.episodes = static_cast<int>(Integer("episodes", t, "in 1..100000", 1, 100000));
       },
       [](const RobustnessOptions& o) { return std::to_string(o.episodes); }},
      {"seed", "integer", "12345", "a seed in 0..2^53-1", "the seed of each cell's first episode", "--seed",
       [](RobustnessOptions& o, const std::string& t) { o.seed = ParseSeed("seed", t); },
       [](const RobustnessOptions& o) { return std::to_string(o.seed); }},
      {"per_channel", "bool", "true", "true or false",
       "each corruption on each channel alone too (false: on all channels at once only)", "--no-per-channel",
       [](RobustnessOptions& o, const std::string& t) { o.per_channel = Bool("per_channel", t); },
       [](const RobustnessOptions& o) { return std::string(o.per_channel ? "true" : "false"); }},
      {"levels", "bool", "true", "true or false",
       "the level sweeps: noise, dropout and delay at rising levels on every channel at once (the report's figures)",
       "--no-levels",
       [](RobustnessOptions& o, const std::string& t) { o.levels = Bool("levels", t); },
       [](const RobustnessOptions& o) { return std::string(o.levels ? "true" : "false"); }},
  });
  return kTable;
}

}  // namespace

const config::Schema<RobustnessOptions>& RobustnessSchema() { return Table(); }

std::span<const RobustnessSetting> RobustnessSettings() { return Table().fields(); }

const RobustnessSetting* FindRobustnessSetting(const std::string& key) { return Table().Find(key); }

std::string RobustnessSettingKeys() { return Table().Keys(); }

void SetRobustnessSetting(RobustnessOptions& o, const std::string& key, const std::string& text) {
  Table().Set(o, key, text);
}

std::string RobustnessSettingsMarkdown() { return Table().Markdown(); }

}  // namespace obspace
