// A search variant's settings, each declared once (search_settings.cc): its
// key in an experiment file's `searches.<name>`, its `obspace search` flag,
// type, default, valid values, meaning, the method it belongs to, how it is
// parsed and checked, and how it enters the search job's record. The
// experiment reader, the CLI's flags, search_job.txt, result.yaml and the
// docs table (`obspace config --search --markdown`, docs/search.md) all read
// this table, so a new search setting is one entry here (and its member of
// SearchVariant, and the code that uses it).
#pragma once

#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "obspace/config/schema.h"
#include "obspace/study/experiment.h"

namespace obspace {

// How a setting enters search_job.txt (what a rerun must match):
// kFixed: in the record's first block, whose text is frozen (every folder
// since 2026-12-18 holds it); kWithMethod: whenever its method runs (the
// one-run methods' settings of 2026-12-22); kUnlessDefault: only when it
// differs from its default, so folders written before it came stay valid
// (every setting added from now on); kNone: no decision depends on it alone
// (hardware_only shows in the groups line, start in the training lines).
enum class JobRecord { kNone, kFixed, kWithMethod, kUnlessDefault };

// A search setting (config/schema.h) with the search's own columns. Its
// type is number, integer, steps, bool, text, space, race, groups or seeds;
// set is null for a structured setting the experiment reader parses itself
// (it needs the task or a YAML map or list); get is the record's text
// (numbers exact, %.17g); a "--no-X" flag sets bool X false.
struct SearchSetting : config::Field<SearchVariant> {
  const char* method;  // "": every method; else the one method it is a setting of
  JobRecord record;
  SearchSetting(const char* key, const char* type, const char* default_text, const char* valid, const char* doc,
                const char* method, const char* flag, JobRecord record,
                std::function<void(SearchVariant&, const std::string&)> set,
                std::function<std::string(const SearchVariant&)> get)
      : config::Field<SearchVariant>{key, type, default_text, valid, doc, flag, std::move(set), std::move(get)},
        method(method),
        record(record) {}
};

// The table.
const config::Schema<SearchVariant, SearchSetting>& SearchSchema();

// Every search setting, in the docs table's order.
std::span<const SearchSetting> SearchSettings();

// The entry of `key`, or nullptr.
const SearchSetting* FindSearchSetting(const std::string& key);

// "steps, metric, grouping, ..." (unknown-key errors list them).
std::string SearchSettingKeys();

// Sets one scalar setting from its text. Throws std::invalid_argument with a
// message starting "key=value" or "key 'value'" (callers prefix where the
// value came from: "searches.main." or "--").
void SetSearchSetting(SearchVariant& v, const std::string& key, const std::string& text);

// After every setting of a variant is read: a setting given (`given` keys)
// that belongs to another method than v.method is refused; a one-run method
// refuses the paper search's race and critic space and turns pruning off.
void CheckSearchMethod(SearchVariant& v, const std::vector<std::string>& given);

// search_job.txt's lines after its fixed block: "method: X" when not the
// paper's, the method's kWithMethod settings, and every kUnlessDefault
// setting away from its default.
std::string SearchJobRecordLines(const SearchVariant& v);

// result.yaml's lines of the settings of v.method ("key: value" each; none
// for the paper's search, whose settings result.yaml never listed).
std::string MethodSettingLines(const SearchVariant& v);

// The docs table: | key | flag | type | default | valid | method | meaning |.
std::string SearchSettingsMarkdown();

}  // namespace obspace
