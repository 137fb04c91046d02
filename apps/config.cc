// `obspace config`: every training config key with its type, default, valid
// values and meaning (the one table in src/obspace/rl/config.cc); with
// --search, --probe, --robustness or --experiment, that table instead
// (src/obspace/study/*_settings.cc, experiment_keys.cc).
#include <fmt/core.h>

#include <algorithm>
#include <string>

#include "apps/commands.h"
#include "obspace/rl/config.h"
#include "obspace/study/experiment_keys.h"
#include "obspace/study/probe_settings.h"
#include "obspace/study/robustness_settings.h"
#include "obspace/study/search_settings.h"
#include "obspace/study/setting_values.h"

namespace obspace::cli {

int CmdConfig(bool markdown, bool search, bool probe, bool robustness, bool experiment) {
  if (experiment) {
    fmt::print("{}", markdown ? obspace::ExperimentKeysMarkdown() : obspace::ExperimentKeysListing());
    return 0;
  }
  if (robustness) {
    fmt::print("{}", markdown ? obspace::RobustnessSettingsMarkdown()
                              : obspace::setting_values::Listing(obspace::RobustnessSettings()));
    return 0;
  }
  if (probe) {
    fmt::print("{}", markdown ? obspace::ProbeSettingsMarkdown() : obspace::setting_values::Listing(obspace::ProbeSettings()));
    return 0;
  }
  if (search) {
    if (markdown) {
      fmt::print("{}", obspace::SearchSettingsMarkdown());
      return 0;
    }
    size_t w = 0;
    for (const auto& st : obspace::SearchSettings()) w = std::max(w, std::string(st.key).size());
    for (const auto& st : obspace::SearchSettings()) {
      fmt::print("{:<{}}  {:<8} default {:<12} valid: {}{}\n{:<{}}  {}{}\n", st.key, w, st.type, st.default_text, st.valid,
                 st.flag ? fmt::format("  (flag {})", st.flag) : "", "", w, *st.method ? fmt::format("{}: ", st.method) : "",
                 st.doc);
    }
    return 0;
  }
  if (markdown) {
    fmt::print("{}", obspace::ConfigKeysMarkdown());
    return 0;
  }
  const auto keys = obspace::ConfigKeys();
  size_t w = 0;
  for (const auto& k : keys) w = std::max(w, k.key.size());
  for (const auto& k : keys) {
    fmt::print("{:<{}}  {:<14} default {:<12} valid: {}\n{:<{}}  {}\n", k.key, w, k.type, k.default_text, k.valid, "",
               w, k.doc);
  }
  return 0;
}

}  // namespace obspace::cli
