#include "obspace/study/search_journal.h"

#include <fmt/core.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>

namespace obspace {
namespace {

// A double exactly (NaN and infinities as YAML writes them).
std::string Num(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return fmt::format("{:.17g}", v);
}

}  // namespace

std::string JournalLine(const SearchStep& st) {
  YAML::Emitter e;
  e << YAML::Flow << YAML::BeginMap << YAML::Key << "index" << YAML::Value << st.index << YAML::Key << "group"
    << YAML::Value << st.group << YAML::Key << "space" << YAML::Value << st.space << YAML::Key << "score"
    << YAML::Value << fmt::format("{:.17g}", st.score) << YAML::Key << "accepted" << YAML::Value << st.accepted
    << YAML::Key << "pruned" << YAML::Value << YAML::BeginSeq;
  for (const std::string& p : st.pruned) e << p;
  e << YAML::EndSeq << YAML::Key << "best_after" << YAML::Value << st.best_after;
  // The fast mode's race (absent in the paper's search).
  if (!st.running.empty()) {
    e << YAML::Key << "race" << YAML::Value << st.race;
    e << YAML::Key << "running" << YAML::Value << YAML::BeginSeq;
    for (double v : st.running) e << Num(v);
    e << YAML::EndSeq;
  }
  if (st.stopped_at > 0) {
    e << YAML::Key << "stopped_at" << YAML::Value << st.stopped_at << YAML::Key << "race_score" << YAML::Value
      << Num(st.race_score) << YAML::Key << "race_limit" << YAML::Value << Num(st.race_limit);
  }
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

std::vector<SearchStep> ReadJournal(const std::string& path) {
  std::vector<SearchStep> steps;
  std::ifstream jf(path);
  std::string line;
  while (std::getline(jf, line)) {
    if (line.empty()) continue;
    try {
      const YAML::Node n = YAML::Load(line);
      SearchStep st;
      st.index = n["index"].as<int>();
      st.group = n["group"].as<std::string>();
      st.space = n["space"].as<std::string>();
      st.score = n["score"].as<double>();
      st.accepted = n["accepted"].as<bool>();
      for (const auto& p : n["pruned"]) st.pruned.push_back(p.as<std::string>());
      st.best_after = n["best_after"].as<std::string>();
      for (const auto& v : n["running"]) st.running.push_back(v.as<double>());
      if (n["race"]) st.race = n["race"].as<std::string>();
      if (n["stopped_at"]) {
        st.stopped_at = n["stopped_at"].as<int64_t>();
        st.race_score = n["race_score"].as<double>();
        st.race_limit = n["race_limit"].as<double>();
      }
      steps.push_back(st);
    } catch (const YAML::Exception&) {
      break;  // a line cut short by a kill: that step reruns
    }
  }
  return steps;
}

}  // namespace obspace
