// Reading YAML files the same strict way everywhere: a syntax error, a key
// given twice or a value of the wrong type is one line naming the file, the
// full key path and the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace obspace {

// Parses `text` (`what` names it in errors, e.g. "experiment 'fig1'") and
// refuses a map key given twice, naming the key path and both lines.
// Throws std::invalid_argument.
YAML::Node LoadYamlText(const std::string& text, const std::string& what);

// The same for a file; a missing or unreadable file is an error naming it.
YAML::Node LoadYamlFile(const std::string& path, const std::string& what);

// The dotted key path of the node at `mark` under `root` ("searches.main.dropout",
// "spaces[2]"), or "" when no node starts there.
std::string KeyPathAt(const YAML::Node& root, const YAML::Mark& mark);

// Runs `parse` and turns a yaml-cpp conversion error into one line naming
// the key path, the bad value and its line: "<what>: searches.main.dropout:
// 'abc' (line 15) is not a valid value here".
template <class F>
auto WithKeyPaths(const YAML::Node& root, const std::string& what, F&& parse) -> decltype(parse());

// The scalar text of the node at `mark` ("" when not a scalar).
std::string ScalarAt(const YAML::Node& root, const YAML::Mark& mark);

template <class F>
auto WithKeyPaths(const YAML::Node& root, const std::string& what, F&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const YAML::Exception& e) {
    const std::string path = KeyPathAt(root, e.mark);
    const std::string value = ScalarAt(root, e.mark);
    if (path.empty()) throw std::invalid_argument(what + ": " + e.what());
    throw std::invalid_argument(what + ": " + path + ": '" + value + "' (line " + std::to_string(e.mark.line + 1) +
                                ") is not a valid value here (" + e.msg + ")");
  }
}

}  // namespace obspace
