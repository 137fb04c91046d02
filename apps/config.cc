// `obspace config`: every training config key with its type, default, valid
// values and meaning (the one table in src/obspace/rl/config.cc).
#include <fmt/core.h>

#include <algorithm>
#include <string>

#include "apps/commands.h"
#include "obspace/rl/config.h"

namespace obspace::cli {

int CmdConfig(bool markdown) {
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
