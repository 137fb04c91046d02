#include "obspace/util/numbers.h"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

namespace obspace {

double ParseNumber(const std::string& key, const std::string& v) {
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

int64_t ParseInteger(const std::string& key, const std::string& v) {
  std::string s;
  for (char c : v)
    if (c != '_') s += c;
  const double x = ParseNumber(key, s);
  if (x != std::floor(x) || std::abs(x) > 9e15) {
    throw std::invalid_argument(fmt::format("{}='{}' is not an integer", key, v));
  }
  return static_cast<int64_t>(x);
}

}  // namespace obspace
