// Strict YAML reading: duplicate keys and bad values are named by their full
// key path and line.
#include "obspace/util/yaml.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <functional>
#include <string>

namespace obspace {
namespace {

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LoadYamlText, RefusesADuplicateKeyWithBothLines) {
  EXPECT_EQ(ErrorOf([] { LoadYamlText("a: 1\nb: 2\na: 3\n", "f"); }), "f: key 'a' is given twice (lines 1 and 3)");
  EXPECT_EQ(ErrorOf([] { LoadYamlText("s:\n  m: {x: 1, y: 2}\n  n:\n    t: 1\n    t: 2\n", "f"); }),
            "f: key 's.n.t' is given twice (lines 4 and 5)");
  EXPECT_EQ(ErrorOf([] { LoadYamlText("l:\n  - {k: 1, k: 2}\n", "f"); }), "f: key 'l[0].k' is given twice (lines 2 and 2)");
  EXPECT_EQ(ErrorOf([] { LoadYamlText("a: 1\nb: {a: 2}\n", "f"); }), "");  // same key, other maps
}

TEST(LoadYamlText, SyntaxErrorsNameTheLine) {
  const std::string msg = ErrorOf([] { LoadYamlText("a: [1, 2\nb: 3\n", "f"); });
  EXPECT_EQ(msg.rfind("f: YAML error at line", 0), 0u) << msg;
}

TEST(WithKeyPaths, ABadConversionNamesTheKeyPathAndValue) {
  const YAML::Node root = LoadYamlText("searches:\n  main: {steps: 1000, dropout: abc}\nlist: [1, x]\n", "exp");
  EXPECT_EQ(ErrorOf([&] { WithKeyPaths(root, "exp", [&] { return root["searches"]["main"]["dropout"].as<double>(); }); }),
            "exp: searches.main.dropout: 'abc' (line 2) is not a valid value here (bad conversion)");
  EXPECT_EQ(ErrorOf([&] { WithKeyPaths(root, "exp", [&] { return root["list"][1].as<int>(); }); }),
            "exp: list[1]: 'x' (line 3) is not a valid value here (bad conversion)");
  EXPECT_EQ(WithKeyPaths(root, "exp", [&] { return root["list"][0].as<int>(); }), 1);
}

TEST(LoadYamlFile, AMissingFileIsNamed) {
  EXPECT_EQ(ErrorOf([] { LoadYamlFile("/nonexistent/x.yaml", "config"); }),
            "config file '/nonexistent/x.yaml' cannot be read (missing or not readable)");
}

}  // namespace
}  // namespace obspace
