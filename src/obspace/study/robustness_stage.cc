#include "obspace/study/robustness_stage.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>
#include <tuple>

#include "obspace/study/executor.h"
#include "obspace/study/store.h"
#include "obspace/util/files.h"

namespace obspace {

std::string RobustnessOptionsText(const RobustnessOptions& opt) {
  std::string c;
  for (const std::string& k : opt.corruptions) c += (c.empty() ? "" : " | ") + k;
  return fmt::format("corruptions: {}; episodes: {}; seed: {}; per_channel: {}; levels: {}", c, opt.episodes, opt.seed,
                     opt.per_channel, opt.levels);
}

std::string RobustnessYaml(const TrialRobustness& r) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "trial" << YAML::Value << r.id << YAML::Key << "task" << YAML::Value << r.task;
  e << YAML::Key << "space" << YAML::Value << r.space << YAML::Key << "seed" << YAML::Value << r.seed;
  e << YAML::Key << "episodes" << YAML::Value << r.episodes;
  e << YAML::Key << "options" << YAML::Value << r.options;
  e << YAML::Key << "clean" << YAML::Value << YAML::Flow << YAML::BeginSeq << r.result.clean_mean
    << r.result.clean_std << YAML::EndSeq;
  e << YAML::Key << "cells" << YAML::Value << YAML::BeginSeq;
  for (const RobustnessCell& c : r.result.cells) {
    e << YAML::Flow << YAML::BeginSeq << c.channel << c.corruption << c.mean << c.std << YAML::EndSeq;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "levels" << YAML::Value << YAML::BeginSeq;
  for (const LevelPoint& p : r.result.levels) {
    e << YAML::Flow << YAML::BeginSeq << p.kind << p.level << p.mean << p.std << YAML::EndSeq;
  }
  e << YAML::EndSeq << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

TrialRobustness RobustnessFromYaml(const std::string& text, const std::string& where) {
  try {
    const YAML::Node n = YAML::Load(text);
    TrialRobustness r;
    r.id = n["trial"].as<std::string>();
    r.task = n["task"].as<std::string>();
    r.space = n["space"].as<std::string>();
    r.seed = n["seed"].as<uint64_t>();
    r.episodes = n["episodes"].as<int>();
    if (n["options"]) r.options = n["options"].as<std::string>();
    r.result.clean_mean = n["clean"][0].as<double>();
    r.result.clean_std = n["clean"][1].as<double>();
    for (const auto& c : n["cells"]) {
      r.result.cells.push_back({c[0].as<std::string>(), c[1].as<std::string>(), c[2].as<double>(), c[3].as<double>()});
    }
    for (const auto& p : n["levels"]) {
      r.result.levels.push_back({p[0].as<std::string>(), p[1].as<double>(), p[2].as<double>(), p[3].as<double>()});
    }
    return r;
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("robustness file '" + where + "' cannot be read: " + e.what());
  }
}

namespace {

std::string ResultPath(const std::string& exp_dir, const std::string& id) {
  return exp_dir + "/robustness/" + id + ".yaml";
}

}  // namespace

RobustnessStageSummary RunRobustnessStage(const Experiment& exp, const std::string& exp_dir) {
  RobustnessStageSummary sum;
  if (!exp.robustness) return sum;
  auto store = ResultStore::Open(StorePath(exp_dir), ResultStore::Mode::kExisting);
  std::set<std::string> done;
  for (const TrialRow& row : store->Trials(exp.name))
    if (row.status == TrialStatus::kDone) done.insert(row.spec.id);
  MakeDirInside(exp_dir, exp_dir + "/robustness");
  for (const Trial& t : exp.trials) {
    if (!done.count(t.id)) continue;
    const std::string out = ResultPath(exp_dir, t.id);
    const std::string options = RobustnessOptionsText(*exp.robustness);
    const bool have_file = std::filesystem::exists(out);
    if (have_file && RobustnessFromYaml(ReadTextFile(out), out).options == options) {
      ++sum.skipped;
      continue;
    }
    const std::string dir = TrialDir(exp_dir, t.id);
    if (!std::filesystem::exists(dir + "/policy.ckpt") && !std::filesystem::exists(dir + "/checkpoint.ckpt")) {
      // A committed result whose policy did not survive (policies are not
      // committed) stays: nothing could replace it.
      ++(have_file ? sum.kept_old : sum.missing);
      continue;
    }
    try {
      const auto lp = LoadPolicy(dir);
      TrialRobustness r{t.id, t.config.task, t.SpaceLabel(), t.config.seed, exp.robustness->episodes, options,
                        EvaluateRobustness(*lp, *exp.robustness)};
      WriteFileAtomic(out, RobustnessYaml(r));
      ++sum.evaluated;
    } catch (const std::exception& e) {
      fmt::print(stderr, "obspace: robustness of trial {} ({} {} seed {}) failed: {}\n", t.id, t.config.task,
                 t.SpaceLabel(), t.config.seed, e.what());
      ++sum.failed;
    }
  }
  return sum;
}

std::vector<TrialRobustness> ReadRobustness(const std::string& exp_dir) {
  std::vector<TrialRobustness> out;
  const std::string dir = exp_dir + "/robustness";
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    if (f.path().extension() != ".yaml") continue;
    out.push_back(RobustnessFromYaml(ReadTextFile(f.path().string()), f.path().string()));
  }
  std::sort(out.begin(), out.end(), [](const TrialRobustness& a, const TrialRobustness& b) {
    return std::tie(a.task, a.space, a.seed, a.id) < std::tie(b.task, b.space, b.seed, b.id);
  });
  return out;
}

}  // namespace obspace
