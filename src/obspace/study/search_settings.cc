#include "obspace/study/search_settings.h"

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "obspace/search/one_run.h"
#include "obspace/search/search.h"
#include "obspace/config/values.h"

namespace obspace {
namespace {

using config::Bool;
using config::Exact;
using config::Integer;
using config::Number;

#define NUMBER(member, valid, test)                                                                      \
  [](SearchVariant& v, const std::string& t) {                                                           \
    v.member = Number(#member, t, valid, [](double x) { return static_cast<bool>(test); });              \
  },                                                                                                     \
      [](const SearchVariant& v) { return Exact(v.member); }
#define INTEGER(member, valid, lo, hi)                                                                            \
  [](SearchVariant& v, const std::string& t) { v.member = static_cast<decltype(v.member)>(Integer(#member, t, valid, lo, hi)); }, \
      [](const SearchVariant& v) { return std::to_string(v.member); }
#define BOOL(member)                                                         \
  [](SearchVariant& v, const std::string& t) { v.member = Bool(#member, t); }, \
      [](const SearchVariant& v) { return std::string(v.member ? "true" : "false"); }
#define PARSED_ELSEWHERE nullptr, nullptr

const config::Schema<SearchVariant, SearchSetting>& Table() {
  static const config::Schema<SearchVariant, SearchSetting> kTable("search setting", {
      {"steps", "steps", "200000", "a whole number >= 1 (e.g. 30000 or 3e4), or a map of tasks to steps with `default`",
       "K: training steps per candidate (the paper: 200k, 30k on InvertedDoublePendulum); a one-run method's selector "
       "run trains K steps",
       "", "--steps", JobRecord::kFixed, PARSED_ELSEWHERE},
      {"metric", "text", "all", "all, half or test",
       "a candidate's score: all (mean return of its training episodes, the paper's), half (of those ending in the "
       "second half) or test (its final deterministic episodes)",
       "", "--metric", JobRecord::kFixed,
       [](SearchVariant& v, const std::string& t) {
         try {
           ParseScoreMetric(t);
         } catch (const std::invalid_argument&) {
           throw std::invalid_argument(fmt::format("metric='{}' must be all, half or test", t));
         }
         v.metric = t;
       },
       [](const SearchVariant& v) { return v.metric; }},
      {"grouping", "text", "semantic", "semantic or random (custom when `groups` is given)",
       "the candidate groups: the paper's semantic groups of the task, or its channels in random groups of the same "
       "sizes",
       "", "--grouping", JobRecord::kFixed,
       [](SearchVariant& v, const std::string& t) {
         if (t != "semantic" && t != "random" && t != "custom")
           throw std::invalid_argument(fmt::format("grouping='{}' must be semantic or random (or custom, given groups)", t));
         v.grouping = t;
       },
       [](const SearchVariant& v) { return v.grouping; }},
      {"groups", "groups", "(the grouping's)", "a map of group names to channel lists, e.g. {vel: [c1_dot, z]}",
       "custom candidate groups (the flag: NAME=ch1,ch2, repeatable); replaces the grouping", "", "--group",
       JobRecord::kFixed, PARSED_ELSEWHERE},
      {"start", "space", "rs", "a space on the task (docs/observations.md)",
       "the start space; with @realistic every candidate trains on corrupted sensors", "", "--start", JobRecord::kNone,
       PARSED_ELSEWHERE},
      {"prune", "bool", "true", "true or false", "Algorithm 2 after each acceptance (false: the ablation)", "",
       "--no-prune", JobRecord::kFixed, BOOL(prune)},
      {"dropout", "number", "0.1", "in [0, 1)", "input dropout of Algorithm 2's policy (0: the no-dropout ablation)", "",
       "--dropout", JobRecord::kFixed, NUMBER(dropout, "in [0, 1)", x >= 0 && x < 1)},
      {"threshold", "number", "0.05", "a finite number", "Algorithm 2's importance threshold", "", "--threshold",
       JobRecord::kFixed, NUMBER(threshold, "a finite number", std::isfinite(x))},
      {"probe_steps", "steps", "0", "a whole number >= 0 (e.g. 30000 or 3e4)",
       "training steps of Algorithm 2's policy (0: K)", "", "--probe-steps", JobRecord::kFixed,
       INTEGER(probe_steps, "a whole number >= 0 (e.g. 30000 or 3e4)", 0, 1'000'000'000'000)},
      {"probe_episodes", "integer", "10", "in 1..100000",
       "deterministic episodes per score of Algorithm 2, and per candidate of the masked method", "",
       "--probe-episodes", JobRecord::kFixed, INTEGER(probe_episodes, "in 1..100000", 1, 100000)},
      {"seeds", "seeds", "the experiment's", "a count in 1..1000, or a list of seeds", "the search seeds", "", nullptr,
       JobRecord::kNone, PARSED_ELSEWHERE},
      {"critic_space", "space", "same", "same, or a space on the task",
       "a fixed critic space for every candidate (a privileged critic while the actor's space is searched)", "paper",
       "--critic-space", JobRecord::kFixed, PARSED_ELSEWHERE},
      {"race", "race", "none", "none, default (0.25:0.1,0.5:0.05) or fraction:margin checks",
       "the fast mode: candidates race the incumbent's curve and stop where they fall behind (docs/search.md); the "
       "flag --fast is --race default",
       "paper", "--race", JobRecord::kFixed,
       [](SearchVariant& v, const std::string& t) { v.race = ParseRace(t); },
       [](const SearchVariant& v) { return RaceText(v.race); }},
      {"hardware_only", "bool", "false", "true or false",
       "propose only channels real hardware measures directly (the channel table's hardware column)", "",
       "--hardware-only", JobRecord::kNone, BOOL(hardware_only)},
      {"method", "text", "paper", "paper, masked, saliency or gates",
       "paper (Algorithm 1), or a one-run method: masked (one run hiding random groups, then Algorithm 1's rounds "
       "scored on it), saliency (input gradients of one run on every group) or gates (one run under an input-layer "
       "group lasso)",
       "", "--method", JobRecord::kUnlessDefault,
       [](SearchVariant& v, const std::string& t) {
         ParseSelectMethod(t);  // throws naming the valid methods
         v.method = t;
       },
       [](const SearchVariant& v) { return v.method; }},
      {"mask_rate", "number", "0.5", "in (0, 1)", "probability that a group is hidden in an episode", "masked",
       "--mask-rate", JobRecord::kWithMethod, NUMBER(mask_rate, "in (0, 1)", x > 0 && x < 1)},
      {"mask_margin", "number", "0", "a finite number >= 0",
       "accept a group only when its gain exceeds this many standard errors of the paired episode differences "
       "(0: Algorithm 1's strictly greater)",
       "masked", "--mask-margin", JobRecord::kUnlessDefault,
       NUMBER(mask_margin, "a finite number >= 0", std::isfinite(x) && x >= 0)},
      {"saliency_threshold", "number", "0.25", "a finite number >= 0",
       "keep a group whose actor saliency is at least this times the start space's", "saliency",
       "--saliency-threshold", JobRecord::kWithMethod,
       NUMBER(saliency_threshold, "a finite number >= 0", std::isfinite(x) && x >= 0)},
      {"saliency_states", "integer", "4096", "in 1..1000000",
       "replay-buffer states the gradients are averaged over (all of them when the buffer holds fewer)", "saliency",
       "--saliency-states", JobRecord::kUnlessDefault, INTEGER(saliency_states, "in 1..1000000", 1, 1'000'000)},
      {"saliency_reference", "text", "start", "start or strongest",
       "what a group's saliency is relative to: the start space's, or the largest of the start's and every "
       "group's (a start that carries little then does not make every group look salient)",
       "saliency", "--saliency-reference", JobRecord::kUnlessDefault,
       [](SearchVariant& v, const std::string& t) {
         if (t != "start" && t != "strongest")
           throw std::invalid_argument(fmt::format("saliency_reference='{}' must be start or strongest", t));
         v.saliency_reference = t;
       },
       [](const SearchVariant& v) { return v.saliency_reference; }},
      {"gate_penalty", "number", "0.1", "a finite number > 0", "the input-layer group lasso's weight", "gates",
       "--gate-penalty", JobRecord::kWithMethod, NUMBER(gate_penalty, "a finite number > 0", std::isfinite(x) && x > 0)},
      {"gate_threshold", "number", "0.1", "a finite number >= 0",
       "keep a group whose column norm per input is at least this times the start space's", "gates",
       "--gate-threshold", JobRecord::kWithMethod,
       NUMBER(gate_threshold, "a finite number >= 0", std::isfinite(x) && x >= 0)},
  });
  return kTable;
}

#undef NUMBER
#undef INTEGER
#undef BOOL
#undef PARSED_ELSEWHERE

}  // namespace

const config::Schema<SearchVariant, SearchSetting>& SearchSchema() { return Table(); }

std::span<const SearchSetting> SearchSettings() { return Table().fields(); }

const SearchSetting* FindSearchSetting(const std::string& key) { return Table().Find(key); }

std::string SearchSettingKeys() { return Table().Keys(); }

void SetSearchSetting(SearchVariant& v, const std::string& key, const std::string& text) { Table().Set(v, key, text); }

void CheckSearchMethod(SearchVariant& v, const std::vector<std::string>& given) {
  const SelectMethod method = ParseSelectMethod(v.method);
  for (const std::string& key : given) {
    const SearchSetting* s = FindSearchSetting(key);
    if (s == nullptr || *s->method == '\0' || v.method == s->method) continue;
    if (key == "race") throw std::invalid_argument("race is the paper search's fast mode; method " + v.method + " trains one run");
    if (key == "critic_space")
      throw std::invalid_argument("critic_space is for method paper (a one-run method's critics see its space)");
    throw std::invalid_argument(fmt::format("{} is a setting of method {}", key, s->method));
  }
  if (!v.race.empty() && v.metric != "all") throw std::invalid_argument("race needs metric all (the fast mode races on the All score)");
  // One selector run: no Algorithm 2 to prune with.
  if (method != SelectMethod::kPaper) v.prune = false;
}

std::string SearchJobRecordLines(const SearchVariant& v) {
  static const SearchVariant defaults;
  return Table().Lines(v, [&](const SearchSetting& s) {
    const bool with_method = s.record == JobRecord::kWithMethod && v.method == s.method;
    const bool away = s.record == JobRecord::kUnlessDefault && s.get(v) != s.get(defaults);
    return with_method || away;
  });
}

std::string MethodSettingLines(const SearchVariant& v) {
  if (v.method == "paper") return "";
  return Table().Lines(v, [&](const SearchSetting& s) { return v.method == s.method; });
}

std::string SearchSettingsMarkdown() {
  return Table().Markdown({{"method", [](const SearchSetting& s) { return std::string(*s.method ? s.method : "all"); }}});
}

}  // namespace obspace
