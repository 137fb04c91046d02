// Numbers from text, one way everywhere settings are read (config keys,
// search settings, flags): the whole text must be the number, and an error
// is one line naming the key and the value.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace obspace {

// The whole text as a decimal number ("0.1", "3e-3", " 5"; no hexadecimal), or nothing: the one
// reader under every number of a setting, flag, experiment or task file,
// each of which words its own error. Finite only, unless `allow_inf`
// (then inf and -inf too; NaN never).
std::optional<double> ReadNumber(const std::string& text, bool allow_inf = false);

// The whole text as a whole number ("3", "-2", also "2e5" or "1_000_000";
// no more than 9e15 in size), or nothing.
std::optional<int64_t> ReadInteger(const std::string& text);

// Whether the text begins with a number ("0.1x" does, "x" does not), so an
// error can tell a mistyped number from a word.
bool StartsWithNumber(const std::string& text);

// The items of a list written as text, split at `sep` ("a,b" -> a, b; an
// empty item stays: "a,,b" -> a, "", b; "" -> one empty item), each with
// its blanks at both ends removed unless `trim` is false. The one list splitter of settings
// (rates, corruptions, groups, race checks, network sizes, curves).
std::vector<std::string> SplitList(const std::string& text, char sep = ',', bool trim = true);

// A finite number ("0.1", "3e-3"); else "key='text' is not a finite number".
double ParseNumber(const std::string& key, const std::string& text);

// An integer, also written 2e5 or 1_000_000 (what people type for step
// counts); else "key='text' is not an integer".
int64_t ParseInteger(const std::string& key, const std::string& text);

}  // namespace obspace
