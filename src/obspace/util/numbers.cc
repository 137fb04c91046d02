#include "obspace/util/numbers.h"

#include <fmt/core.h>

#include <cmath>
#include <stdexcept>

namespace obspace {

std::optional<double> ReadNumber(const std::string& text, bool allow_inf) {
  // Decimal only: strtod would also read hexadecimal (0x10, 0x1p4).
  if (text.find_first_of("xX") != std::string::npos) return std::nullopt;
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

std::optional<int64_t> ReadInteger(const std::string& text) {
  std::string s;
  for (char c : text)
    if (c != '_') s += c;
  const std::optional<double> x = ReadNumber(s);
  if (!x || *x != std::floor(*x) || std::abs(*x) > 9e15) return std::nullopt;
  return static_cast<int64_t>(*x);
}

bool StartsWithNumber(const std::string& text) {
  size_t used = 0;
  try {
    (void)std::stod(text, &used);
  } catch (const std::out_of_range&) {
    return true;  // a number, only too large
  } catch (const std::exception&) {
    return false;
  }
  return used > 0;
}

std::vector<std::string> SplitList(const std::string& text, char sep, bool trim) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(sep, start);
    if (end == std::string::npos) end = text.size();
    std::string item = text.substr(start, end - start);
    if (trim) {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
    }
    out.push_back(std::move(item));
    start = end + 1;
  }
  return out;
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
  (void)ParseNumber(key, s);  // "is not a finite number" first
  const std::optional<int64_t> x = ReadInteger(s);
  if (!x) throw std::invalid_argument(fmt::format("{}='{}' is not an integer", key, v));
  return *x;
}

}  // namespace obspace
