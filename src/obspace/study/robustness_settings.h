// The settings of a robustness evaluation (rl/robustness.h's
// RobustnessOptions: the trained policy under failing sensors), each
// declared once (robustness_settings.cc): its key in an experiment file's
// `robustness:` map, its `obspace play --robustness` flag, type, default,
// valid values, meaning, and how it is parsed and checked. The experiment
// reader, play's flags and their errors, and the docs table (`obspace
// config --robustness --markdown`, docs/observations.md) read this table.
#pragma once

#include <functional>
#include <span>
#include <string>

#include "obspace/config/schema.h"
#include "obspace/rl/robustness.h"

namespace obspace {

// A robustness setting (config/schema.h): the type is corruptions (a list
// joined by ','; a bad one throws "corruption '<text>': ..."), integer or
// bool; a "--no-X" flag sets bool X false.
using RobustnessSetting = config::Field<RobustnessOptions>;

// The table.
const config::Schema<RobustnessOptions>& RobustnessSchema();

// Every robustness setting, in the docs table's order.
std::span<const RobustnessSetting> RobustnessSettings();

// The entry of `key`, or nullptr.
const RobustnessSetting* FindRobustnessSetting(const std::string& key);

// "corruptions, episodes, ..." (unknown-key errors list them).
std::string RobustnessSettingKeys();

// Sets one setting from its text. Throws std::invalid_argument (an unknown
// key names the valid ones).
void SetRobustnessSetting(RobustnessOptions& o, const std::string& key, const std::string& text);

// The docs table: | key | flag | type | default | valid | meaning |.
std::string RobustnessSettingsMarkdown();

}  // namespace obspace
