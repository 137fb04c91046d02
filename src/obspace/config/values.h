// The value readers of the schemas' fields (schema.h): each reads a value's
// text and checks it as its field declares, or throws std::invalid_argument
// "key=text must be <valid>". Numbers come from util/numbers.h.
#pragma once

#include <fmt/core.h>

#include <cctype>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "obspace/util/numbers.h"

namespace obspace::config {

// Every digit a double holds: record text that reads back to the same value.
inline std::string Exact(double x) { return fmt::format("{:.17g}", x); }

// A number that `ok` accepts.
inline double Number(const char* key, const std::string& text, const char* valid, bool (*ok)(double)) {
  double x = 0;
  try {
    x = ParseNumber(key, text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(fmt::format("{}={} must be {}", key, text, valid));
  }
  if (!ok(x)) throw std::invalid_argument(fmt::format("{}={} must be {}", key, text, valid));
  return x;
}

// A whole number in [lo, hi].
inline int64_t Integer(const char* key, const std::string& text, const char* valid, int64_t lo, int64_t hi) {
  int64_t x = 0;
  try {
    x = ParseInteger(key, text);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(fmt::format("{}={} must be {}", key, text, valid));
  }
  if (x < lo || x > hi) throw std::invalid_argument(fmt::format("{}={} must be {}", key, text, valid));
  return x;
}

// true/yes/y/on or false/no/n/off, in any case (what YAML 1.1 reads as a bool).
inline bool Bool(const char* key, const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true" || s == "yes" || s == "y" || s == "on") return true;
  if (s == "false" || s == "no" || s == "n" || s == "off") return false;
  throw std::invalid_argument(fmt::format("{}={} must be true or false", key, text));
}

// A table's error as its flag says it: "key=..." or "key '...'" becomes
// "--flag=..." (a corruption's "corruption '...'" becomes "--corruption '...'").
inline std::string AsFlagError(const std::string& key, const char* flag, const std::string& msg) {
  if (flag == nullptr) return msg;
  if (msg.rfind(key, 0) == 0) return std::string(flag) + msg.substr(key.size());
  if (msg.rfind("corruption ", 0) == 0) return "--" + msg;
  return msg;
}

}  // namespace obspace::config
