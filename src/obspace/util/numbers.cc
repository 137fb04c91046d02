#include "obspace/util/numbers.h"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

namespace obspace {

std::optional<double> ReadNumber(const std::string& text, bool allow_inf) {
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {  // not a number, or beyond double's range
    return std::nullopt;
  }
  if (used == 0 || used != text.size() || std::isnan(x) || (!allow_inf && !std::isfinite(x))) return std::nullopt;
  return x;
}

double ParseNumber(const std::string& key, const std::string& v) {
  const std::optional<double> x = ReadNumber(v);
  if (!x) throw std::invalid_argument(fmt::format("{}='{}' is not a finite number", key, v));
  return *x;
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
