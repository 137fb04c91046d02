// The value parsers of the settings tables (search_settings.cc,
// probe_settings.cc): each reads a value's text and checks it as its entry
// declares, or throws std::invalid_argument "key=text must be <valid>".
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "obspace/util/numbers.h"

namespace obspace::setting_values {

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

// true/yes/on or false/no/off, in any case.
inline bool Bool(const char* key, const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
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

// What every table of settings (entries with key, flag, type, default_text,
// valid and doc) answers alike.
// The entry of `key`, or nullptr.
template <class Setting>
const Setting* Find(std::span<const Setting> table, const std::string& key) {
  for (const Setting& s : table)
    if (key == s.key) return &s;
  return nullptr;
}

// The keys, sorted, as "a, b, c" (unknown-key errors list them).
template <class Setting>
std::string Keys(std::span<const Setting> table) {
  std::vector<std::string> keys;
  for (const Setting& s : table) keys.push_back(s.key);
  std::sort(keys.begin(), keys.end());
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

// The docs table: | key | flag | type | default | valid | meaning |.
template <class Setting>
std::string Markdown(std::span<const Setting> table) {
  std::string out = "| key | flag | type | default | valid | meaning |\n|---|---|---|---|---|---|\n";
  for (const Setting& s : table) {
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", s.key, s.flag ? fmt::format("`{}`", s.flag) : "-",
                       s.type, s.default_text, s.valid, s.doc);
  }
  return out;
}

// `obspace config`'s listing: key, type, default, valid values and flag, then the meaning.
template <class Setting>
std::string Listing(std::span<const Setting> table) {
  size_t w = 0;
  for (const Setting& s : table) w = std::max(w, std::string(s.key).size());
  std::string out;
  for (const Setting& s : table) {
    out += fmt::format("{:<{}}  {:<11} default {:<14} valid: {}{}\n{:<{}}  {}\n", s.key, w, s.type, s.default_text,
                       s.valid, s.flag ? fmt::format("  (flag {})", s.flag) : "", "", w, s.doc);
  }
  return out;
}

}  // namespace obspace::setting_values
