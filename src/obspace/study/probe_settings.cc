#include "obspace/study/probe_settings.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "obspace/rl/robustness.h"
#include "obspace/config/values.h"

namespace obspace {
namespace {

using config::Exact;
using config::Integer;
using config::Number;

constexpr const char* kRatesValid = "rates in [0, 1), comma-separated (a list in a file), e.g. 0.3,0.1,0.05,0.01";

std::vector<double> ParseRates(const std::string& text) {
  std::vector<double> out;
  for (const std::string& item : SplitList(text))
    out.push_back(Number("dropout", item, kRatesValid, [](double x) { return x >= 0 && x < 1; }));
  return out;
}

std::string RatesText(const std::vector<double>& rates) {
  std::string out;
  for (double r : rates) out += (out.empty() ? "" : ",") + fmt::format("{}", r);
  return out;
}

#define PARSED_ELSEWHERE nullptr, nullptr

const config::Schema<ProbeSpec>& Table() {
  static const config::Schema<ProbeSpec> kTable("probe setting", {
      {"task", "text", "hopper", "a task name or task file (.yaml); required in a file's entry",
       "the task the policies train on", "--task", PARSED_ELSEWHERE},
      {"space", "space", "ours+x", "a space on the task (docs/observations.md); required in a file's entry",
       "the space whose channels are tested", "--space", PARSED_ELSEWHERE},
      {"name", "text", "the task and space", "a name without a path separator",
       "the probe's name in the report (obspace probe names its folder with --out)", nullptr, PARSED_ELSEWHERE},
      {"seed", "integer", "0", "a seed in 0..2^53-1", "the training and evaluation seed", "--seed", PARSED_ELSEWHERE},
      {"steps", "steps", "200000", "a whole number >= 1 (e.g. 200000 or 2e5)",
       "training steps of each dropout policy", "--steps", PARSED_ELSEWHERE},
      {"dropout", "rates", "0.1", kRatesValid,
       "input dropout of the policies Algorithm 2 trains: one training and one test per rate (the paper's Figure 3: "
       "0.3, 0.1, 0.05, 0.01; a search's Algorithm 2: 0.1)",
       "--dropout",
       [](ProbeSpec& p, const std::string& t) { p.dropouts = ParseRates(t); },
       [](const ProbeSpec& p) { return RatesText(p.dropouts); }},
      {"episodes", "integer", "10", "in 1..100000",
       "deterministic episodes per score, on the same seeds for the base score and every permutation", "--episodes",
       [](ProbeSpec& p, const std::string& t) { p.episodes = static_cast<int>(Integer("episodes", t, "in 1..100000", 1, 100000)); },
       [](const ProbeSpec& p) { return std::to_string(p.episodes); }},
      {"threshold", "number", "0.05", "a finite number",
       "a channel whose importance is below it is marked for removal (Algorithm 2's threshold)", "--threshold",
       [](ProbeSpec& p, const std::string& t) {
         p.threshold = Number("threshold", t, "a finite number", [](double x) { return static_cast<bool>(std::isfinite(x)); });
       },
       [](const ProbeSpec& p) { return Exact(p.threshold); }},
      {"corruption", "corruption", "none", "none, or a corruption as key=value;... (docs/observations.md), e.g. noise=0.1",
       "laid over every channel's own corruption while the probe tests (the policies train on the space as given): "
       "importance under failing sensors",
       "--corruption",
       [](ProbeSpec& p, const std::string& t) {
         if (t == "none") {
           p.corruption.reset();
           return;
         }
         const Corruption c = ParseCorruption(t);  // "corruption '<text>': ..." naming the bad item
         if (c.Active()) {
           p.corruption = c;
         } else {
           p.corruption.reset();  // e.g. noise=0: the space as trained
         }
       },
       [](const ProbeSpec& p) { return p.corruption ? CorruptionText(*p.corruption) : std::string("none"); }},
  });
  return kTable;
}

#undef PARSED_ELSEWHERE

}  // namespace

const config::Schema<ProbeSpec>& ProbeSchema() { return Table(); }

std::span<const ProbeSetting> ProbeSettings() { return Table().fields(); }

const ProbeSetting* FindProbeSetting(const std::string& key) { return Table().Find(key); }

std::string ProbeSettingKeys() { return Table().Keys(); }

void SetProbeSetting(ProbeSpec& p, const std::string& key, const std::string& text) {
  Table().Set(p, key, text);
}

ProbeOptions ProbeOptionsOf(const ProbeSpec& p) {
  ProbeOptions o;
  o.episodes = p.episodes;
  o.threshold = p.threshold;
  o.per_dimension = true;
  o.corruption = p.corruption;
  return o;
}

std::string ProbeSettingsMarkdown() { return Table().Markdown(); }

}  // namespace obspace
