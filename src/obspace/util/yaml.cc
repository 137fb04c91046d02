#include "obspace/util/yaml.h"

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace obspace {
namespace {

std::string Child(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

void CheckDuplicates(const YAML::Node& n, const std::string& path, const std::string& what) {
  if (n.IsMap()) {
    std::map<std::string, int> seen;  // key -> line (1-based)
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      const int line = kv.first.Mark().line + 1;
      const auto [it, fresh] = seen.emplace(key, line);
      if (!fresh) {
        throw std::invalid_argument(what + ": key '" + Child(path, key) + "' is given twice (lines " +
                                    std::to_string(it->second) + " and " + std::to_string(line) + ")");
      }
      CheckDuplicates(kv.second, Child(path, key), what);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i) CheckDuplicates(n[i], path + "[" + std::to_string(i) + "]", what);
  }
}

bool Same(const YAML::Mark& a, const YAML::Mark& b) { return a.line == b.line && a.column == b.column; }

// Depth-first search for the node starting at `mark`.
bool Find(const YAML::Node& n, const YAML::Mark& mark, const std::string& path, std::string& out, YAML::Node& hit) {
  if (Same(n.Mark(), mark) && !path.empty()) {
    out = path;
    hit = n;
    return true;
  }
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
      if (Find(kv.second, mark, Child(path, key), out, hit)) return true;
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      if (Find(n[i], mark, path + "[" + std::to_string(i) + "]", out, hit)) return true;
  }
  return false;
}

}  // namespace

YAML::Node LoadYamlText(const std::string& text, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(what + ": YAML error at line " + std::to_string(e.mark.line + 1) + ", column " +
                                std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  CheckDuplicates(root, "", what);
  return root;
}

YAML::Node LoadYamlFile(const std::string& path, const std::string& what) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(what + " file '" + path + "' cannot be read (missing or not readable)");
  std::stringstream ss;
  ss << f.rdbuf();
  return LoadYamlText(ss.str(), what + " '" + path + "'");
}

std::string KeyPathAt(const YAML::Node& root, const YAML::Mark& mark) {
  std::string out;
  YAML::Node hit;
  Find(root, mark, "", out, hit);
  return out;
}

std::string ScalarAt(const YAML::Node& root, const YAML::Mark& mark) {
  std::string out;
  YAML::Node hit;
  if (Find(root, mark, "", out, hit) && hit.IsScalar()) return hit.Scalar();
  return "";
}

}  // namespace obspace
