// The schema room: a setting declared once. A Field names its key, the
// shape of its value, its default, its valid values in words, its meaning,
// its command-line flag, how its text is read and checked, and how it is
// printed. A Schema is a table of Fields. From that table come the lookup
// by key, the unknown-key error that lists the valid keys, setting a value
// from text (YAML and `--set` and flags alike), the record lines, the
// listing of `obspace config` and the docs tables. So a new setting is one
// row in its table. The tables are the train config (rl/config.cc), search
// variants, probes, robustness checks and experiment keys (study/*_settings.cc,
// study/experiment.cc's ExperimentKeyRows). Numeric member tables (NumberField: a
// corruption's fields, a channel's options) are kept in obs/channels.cc.
//
// Header only; it uses util/numbers.h (the one number reader) and nothing
// else of ours.
#pragma once

#include <fmt/core.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "obspace/util/numbers.h"

namespace obspace::config {

// One setting of a T.
template <class T>
struct Field {
  const char* key;
  const char* type;          // the value's shape: number, integer, steps, bool, text, space, ...
  const char* default_text;  // as the docs show it; nullptr: get() of a default T
  const char* valid;         // the values it may take, in words; errors say "must be <valid>"
  const char* doc;
  const char* flag = nullptr;  // the command-line flag; nullptr: none
  // Reads and checks one value's text (throws std::invalid_argument naming
  // the key and the value); null for a structured setting whose reader
  // parses it (it needs a task, a YAML map or a list).
  std::function<void(T&, const std::string&)> set;
  std::function<std::string(const T&)> get;  // the value's text (numbers exact where a record reads them back)
};

// A column of a docs table beyond the common ones.
template <class F>
struct Column {
  const char* title;
  std::function<std::string(const F&)> cell;
};

// A table of fields F (a Field<T>, or a struct derived from it that adds
// the table's own columns).
template <class T, class F = Field<T>>
class Schema {
 public:
  // `what` names a setting in errors: "unknown <what> 'k'; valid: ...".
  Schema(const char* what, std::vector<F> fields) : what_(what), fields_(std::move(fields)) {
    for (size_t i = 0; i < fields_.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (std::string(fields_[i].key) == fields_[j].key)
          throw std::logic_error(fmt::format("{} '{}' is declared twice", what_, fields_[i].key));
  }

  std::span<const F> fields() const { return fields_; }

  // The entry of `key`, or nullptr.
  const F* Find(const std::string& key) const {
    for (const F& f : fields_)
      if (key == f.key) return &f;
    return nullptr;
  }

  // The keys, sorted, as "a, b, c" (unknown-key errors list them).
  std::string Keys() const {
    std::vector<std::string> keys;
    for (const F& f : fields_) keys.push_back(f.key);
    std::sort(keys.begin(), keys.end());
    std::string out;
    for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
    return out;
  }

  // The entry of `key`; an unknown key throws std::invalid_argument
  // "unknown <what> 'key'; valid: <keys>".
  const F& At(const std::string& key) const {
    const F* f = Find(key);
    if (f == nullptr) throw std::invalid_argument(fmt::format("unknown {} '{}'; valid: {}", what_, key, Keys()));
    return *f;
  }

  // Sets one value from its text, as its field reads and checks it.
  void Set(T& target, const std::string& key, const std::string& text) const {
    const F& f = At(key);
    if (!f.set) throw std::logic_error(fmt::format("{} '{}' is structured: its reader parses it", what_, key));
    f.set(target, text);
  }

  // A field's default as the docs show it.
  std::string DefaultText(const F& f) const {
    if (f.default_text != nullptr) return f.default_text;
    static const T defaults{};
    return f.get ? f.get(defaults) : std::string();
  }

  // "key: value" for each field `keep` accepts, in table order.
  std::string Lines(const T& target, const std::function<bool(const F&)>& keep) const {
    std::string out;
    for (const F& f : fields_)
      if (f.get && keep(f)) out += fmt::format("{}: {}\n", f.key, f.get(target));
    return out;
  }

  // The docs table: | key | flag | type | default | valid | <extra...> | meaning |.
  std::string Markdown(const std::vector<Column<F>>& extra = {}, bool with_flag = true, bool with_valid = true) const {
    std::string head = "| key |", rule = "|---|";
    if (with_flag) head += " flag |", rule += "---|";
    head += " type | default |", rule += "---|---|";
    if (with_valid) head += " valid |", rule += "---|";
    for (const Column<F>& c : extra) head += fmt::format(" {} |", c.title), rule += "---|";
    std::string out = head + " meaning |\n" + rule + "---|\n";
    for (const F& f : fields_) {
      out += fmt::format("| `{}` |", f.key);
      if (with_flag) out += fmt::format(" {} |", f.flag ? fmt::format("`{}`", f.flag) : "-");
      out += fmt::format(" {} | {} |", f.type, DefaultText(f));
      if (with_valid) out += fmt::format(" {} |", f.valid);
      for (const Column<F>& c : extra) out += fmt::format(" {} |", c.cell(f));
      out += fmt::format(" {} |\n", f.doc);
    }
    return out;
  }

  // `obspace config`'s listing: key, type, default, valid values and flag,
  // then `note` (when given) and the meaning.
  std::string Listing(const std::function<std::string(const F&)>& note = nullptr) const {
    size_t w = 0, tw = 0, dw = 0;
    std::vector<std::string> defaults;  // each field's, computed once
    for (const F& f : fields_) {
      defaults.push_back(DefaultText(f));
      w = std::max(w, std::string(f.key).size());
      tw = std::max(tw, std::string(f.type).size());
      dw = std::max(dw, std::min<size_t>(defaults.back().size(), 14));
    }
    std::string out;
    for (size_t i = 0; i < fields_.size(); ++i) {
      const F& f = fields_[i];
      const std::string valid = f.valid != nullptr && *f.valid ? fmt::format("valid: {}", f.valid) : "";
      std::string line = fmt::format("{:<{}}  {:<{}}  default {:<{}}  {}{}", f.key, w, f.type, tw, defaults[i], dw,
                                     valid, f.flag ? fmt::format("  (flag {})", f.flag) : "");
      line.erase(line.find_last_not_of(' ') + 1);
      out += line + fmt::format("\n{:<{}}  {}\n", "", w, (note ? note(f) : "") + f.doc);
    }
    return out;
  }

 private:
  const char* what_;
  std::vector<F> fields_;
};

// One numeric member of a T (a corruption's noise, a channel's dim):
// its key, meaning, valid values in words, the member and its check.
template <class T>
struct NumberField {
  const char* key;
  const char* doc;
  const char* valid;
  double T::*real = nullptr;  // the member, or
  int T::*integer = nullptr;  // an integer member
  bool (*ok)(double) = nullptr;

  double Get(const T& t) const { return real ? t.*real : static_cast<double>(t.*integer); }
  void Set(T& t, double v) const {
    if (real) t.*real = v;
    else t.*integer = static_cast<int>(v);
  }
  // The value of `text` when it is one this field takes (a finite number,
  // a whole one within int for an integer member, that `ok` accepts).
  std::optional<double> Read(const std::string& text) const {
    std::optional<double> v;
    if (integer) {
      const std::optional<int64_t> n = ReadInteger(text);
      if (n && *n >= std::numeric_limits<int>::min() && *n <= std::numeric_limits<int>::max()) v = static_cast<double>(*n);
    } else {
      v = ReadNumber(text);
    }
    if (v && ok && !ok(*v)) return std::nullopt;
    return v;
  }
};

// The entry of `key` in a NumberField table, or nullptr.
template <class T>
const NumberField<T>* FindNumberField(std::span<const NumberField<T>> table, const std::string& key) {
  for (const NumberField<T>& f : table)
    if (key == f.key) return &f;
  return nullptr;
}

}  // namespace obspace::config
