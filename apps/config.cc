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

namespace obspace::cli {

int CmdConfig(bool markdown, bool search, bool probe, bool robustness, bool experiment) {
  if (experiment) {
    fmt::print("{}", markdown ? obspace::ExperimentKeysMarkdown() : obspace::ExperimentKeysListing());
    return 0;
  }
  if (robustness) {
    fmt::print("{}", markdown ? obspace::RobustnessSettingsMarkdown()
                              : obspace::RobustnessSchema().Listing());
    return 0;
  }
  if (probe) {
    fmt::print("{}", markdown ? obspace::ProbeSettingsMarkdown() : obspace::ProbeSchema().Listing());
    return 0;
  }
  if (search) {
    if (markdown) {
      fmt::print("{}", obspace::SearchSettingsMarkdown());
      return 0;
    }
    fmt::print("{}", obspace::SearchSchema().Listing([](const obspace::SearchSetting& st) {
      return *st.method ? fmt::format("{}: ", st.method) : std::string();
    }));
    return 0;
  }
  if (markdown) {
    fmt::print("{}", obspace::ConfigKeysMarkdown());
    return 0;
  }
  fmt::print("{}", obspace::ConfigKeysListing());
  return 0;
}

}  // namespace obspace::cli
