// The settings of a probe (Algorithm 2 on one space, study/experiment.h's
// ProbeSpec), each declared once (probe_settings.cc): its key in an
// experiment file's `probes` entries, its `obspace probe` flag, type,
// default, valid values, meaning, and how it is parsed and checked. The
// experiment reader, `obspace probe`'s flags and their errors, and the docs
// table (`obspace config --probe --markdown`, docs/search.md) all read this
// table, so a new probe setting is one entry here (and its member of
// ProbeSpec, and the code that uses it).
#pragma once

#include <functional>
#include <span>
#include <string>

#include "obspace/config/schema.h"
#include "obspace/search/probe.h"
#include "obspace/study/experiment.h"

namespace obspace {

// A probe setting (config/schema.h): the type is text, space, integer,
// steps, number, rates or corruption; the default is `obspace probe`'s; set
// is null for what the readers resolve themselves (the task, the space on
// it, the seed and steps of the training config, the name).
using ProbeSetting = config::Field<ProbeSpec>;

// The table.
const config::Schema<ProbeSpec>& ProbeSchema();

// Every probe setting, in the docs table's order.
std::span<const ProbeSetting> ProbeSettings();

// The entry of `key`, or nullptr.
const ProbeSetting* FindProbeSetting(const std::string& key);

// "corruption, dropout, episodes, ..." (unknown-key errors list them).
std::string ProbeSettingKeys();

// Sets one scalar setting from its text (a list of rates as "0.3,0.1").
// Throws std::invalid_argument with a message starting "key=value".
void SetProbeSetting(ProbeSpec& p, const std::string& key, const std::string& text);

// The test's options of a probe: its episodes, threshold and corruption,
// every dimension scored too (the heatmap).
ProbeOptions ProbeOptionsOf(const ProbeSpec& p);

// The docs table: | key | flag | type | default | valid | meaning |.
std::string ProbeSettingsMarkdown();

}  // namespace obspace
