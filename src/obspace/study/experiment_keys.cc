#include "obspace/study/experiment_keys.h"

#include <fmt/core.h>

#include <deque>
#include <stdexcept>
#include <vector>

#include "obspace/rl/config.h"
#include "obspace/study/experiment.h"

namespace obspace {
namespace {

// A train key's row: its type, default and meaning from the train config
// key of that name (the strings live as long as the table).
ExperimentKey WithTrainKey(ExperimentKey k) {
  if (!k.train) return k;
  static std::deque<std::string> texts;
  for (const ConfigKey& c : ConfigKeys()) {
    if (c.key != k.key) continue;
    k.type = texts.emplace_back(c.type).c_str();
    k.default_text = texts.emplace_back(c.default_text).c_str();
    k.doc = texts.emplace_back("every trial's train config key " + c.key + ": " + c.doc).c_str();
    return k;
  }
  throw std::logic_error(std::string("experiment key '") + k.key + "' is marked train but is no train config key");
}

const config::Schema<Experiment, ExperimentKey>& Table() {
  static const config::Schema<Experiment, ExperimentKey> kTable = [] {
    std::vector<ExperimentKey> rows = ExperimentKeyRows();
    for (ExperimentKey& k : rows) k = WithTrainKey(k);
    return config::Schema<Experiment, ExperimentKey>("experiment key", std::move(rows));
  }();
  return kTable;
}

}  // namespace

const config::Schema<Experiment, ExperimentKey>& ExperimentKeySchema() { return Table(); }

std::span<const ExperimentKey> ExperimentKeys() { return Table().fields(); }

const ExperimentKey* FindExperimentKey(const std::string& key) { return Table().Find(key); }

std::string ExperimentKeyList() { return Table().Keys(); }

std::string ExperimentKeysMarkdown() { return Table().Markdown({}, /*with_flag=*/false, /*with_valid=*/false); }

std::string ExperimentKeysListing() { return Table().Listing(); }

}  // namespace obspace
