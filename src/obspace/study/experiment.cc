#include "obspace/study/experiment.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "obspace/obs/space.h"
#include "obspace/tasks/registry.h"

namespace obspace {
namespace {

const std::set<std::string> kKeys = {"name", "tasks", "spaces", "seeds", "steps", "sac_preset", "eval_freq",
                                     "eval_episodes", "test_episodes", "log_interval", "checkpoint_freq",
                                     "threads", "set"};
const char* kTrainKeys[] = {"sac_preset", "eval_freq", "eval_episodes", "test_episodes", "log_interval",
                            "checkpoint_freq", "threads"};

std::string Scalar(const YAML::Node& n) { return n.as<std::string>(); }

// A space entry as canonical text (YAML maps go through the space parser).
std::string SpaceText(const YAML::Node& n) {
  const SpaceSpec spec = SpaceSpecFromYaml(n);
  return spec.ToString();
}

int64_t Scaled(int64_t v, double scale) {
  if (v <= 0) return v;  // 0 keeps its meaning ("never")
  return std::max<int64_t>(1, static_cast<int64_t>(std::llround(static_cast<double>(v) * scale)));
}

}  // namespace

std::string TrialId(const std::string& config_yaml) {
  // FNV-1a 64 over the resolved config: ids survive restarts and machines.
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : config_yaml) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

Experiment ParseExperiment(const std::string& yaml_text, const std::string& name, double scale) {
  auto bad = [&](const std::string& what) { throw std::invalid_argument("experiment '" + name + "': " + what); };
  if (!(scale > 0.0 && scale <= 1.0)) bad(fmt::format("--scale={} must be in (0, 1]", scale));
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    bad(std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) bad("must be a YAML map (tasks, spaces, seeds, steps, ...)");
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (!kKeys.count(k)) {
      std::string valid;
      for (const std::string& v : kKeys) valid += (valid.empty() ? "" : ", ") + v;
      bad("unknown key '" + k + "'; valid keys: " + valid);
    }
  }
  Experiment exp;
  exp.name = root["name"] ? Scalar(root["name"]) : name;
  exp.source_yaml = yaml_text;
  exp.scale = scale;
  if (!root["tasks"] || !root["tasks"].IsSequence() || root["tasks"].size() == 0) bad("'tasks' must be a non-empty list");
  if (!root["spaces"] || !root["spaces"].IsSequence() || root["spaces"].size() == 0) bad("'spaces' must be a non-empty list");
  std::vector<std::string> tasks, spaces;
  for (const auto& t : root["tasks"]) {
    try {
      tasks.push_back(FindTask(Scalar(t)).spec.name);
    } catch (const std::invalid_argument& e) {
      bad(e.what());
    }
  }
  for (const auto& s : root["spaces"]) {
    try {
      spaces.push_back(SpaceText(s));
    } catch (const std::exception& e) {
      bad(std::string("space: ") + e.what());
    }
  }
  std::vector<uint64_t> seeds;
  if (!root["seeds"]) {
    seeds = {0};
  } else if (root["seeds"].IsSequence()) {
    for (const auto& s : root["seeds"]) seeds.push_back(s.as<uint64_t>());
  } else {
    const int n = root["seeds"].as<int>();
    if (n < 1 || n > 1000) bad(fmt::format("seeds={} must be in [1, 1000] or a list", n));
    for (int i = 0; i < n; ++i) seeds.push_back(static_cast<uint64_t>(i));
  }
  KeyValues common;
  for (const char* k : kTrainKeys)
    if (root[k]) common.emplace_back(k, Scalar(root[k]));
  if (root["set"]) {
    if (!root["set"].IsMap()) bad("'set' must be a map of train config keys");
    const KeyValues s = FlattenYaml(root["set"]);
    common.insert(common.end(), s.begin(), s.end());
  }
  for (const std::string& task : tasks) {
    std::string steps_text = "1000000";
    if (root["steps"]) {
      const YAML::Node st = root["steps"];
      if (st.IsMap()) {
        if (st[task]) {
          steps_text = Scalar(st[task]);
        } else if (st["default"]) {
          steps_text = Scalar(st["default"]);
        } else {
          bad("'steps' has no entry for task '" + task + "' and no 'default'");
        }
      } else {
        steps_text = Scalar(st);
      }
    }
    for (const std::string& space : spaces) {
      for (uint64_t seed : seeds) {
        KeyValues kvs = {{"task", task}, {"space", space}, {"seed", std::to_string(seed)}, {"total_steps", steps_text}};
        kvs.insert(kvs.end(), common.begin(), common.end());
        Trial t;
        try {
          t.config = ResolveTrainConfig(kvs);
          TrainConfig& c = t.config;
          c.total_steps = Scaled(c.total_steps, scale);
          c.eval_freq = Scaled(c.eval_freq, scale);
          c.log_interval = Scaled(c.log_interval, scale);
          c.checkpoint_freq = Scaled(c.checkpoint_freq, scale);
          c.sac.learning_starts = std::min<int64_t>(Scaled(c.sac.learning_starts, scale), c.total_steps);
          Validate(c);
        } catch (const std::invalid_argument& e) {
          bad(e.what());
        }
        t.config_yaml = ToYaml(t.config);
        t.id = TrialId(t.config_yaml);
        exp.trials.push_back(std::move(t));
      }
    }
  }
  std::set<std::string> ids;
  for (const Trial& t : exp.trials)
    if (!ids.insert(t.id).second) bad("two trials have the same configuration (space or seed listed twice?)");
  return exp;
}

Experiment LoadExperiment(const std::string& path, double scale) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument("cannot read experiment file '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseExperiment(ss.str(), std::filesystem::path(path).stem().string(), scale);
}

}  // namespace obspace
