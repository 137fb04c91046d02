// The schema room: a table of fields gives lookup, Set, the unknown-key
// error, record lines, listings and docs tables; NumberField reads through
// the one number reader.
#include "obspace/config/schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "obspace/config/values.h"

namespace obspace::config {
namespace {

struct Toy {
  double rate = 0.5;
  int count = 3;
  std::string mode = "fast";
};

const Schema<Toy>& ToySchema() {
  static const Schema<Toy> kSchema(
      "toy setting",
      {{"rate", "number", nullptr, "in (0, 1)", "a rate", "--rate",
        [](Toy& t, const std::string& v) { t.rate = Number("rate", v, "in (0, 1)", [](double x) { return x > 0 && x < 1; }); },
        [](const Toy& t) { return Exact(t.rate); }},
       {"count", "integer", "3", "in 1..10", "a count", nullptr,
        [](Toy& t, const std::string& v) { t.count = static_cast<int>(Integer("count", v, "in 1..10", 1, 10)); },
        [](const Toy& t) { return std::to_string(t.count); }},
       {"mode", "text", "fast", "", "structured: its reader parses it", nullptr, nullptr,
        [](const Toy& t) { return t.mode; }}});
  return kSchema;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(Schema, SetsAndChecksEachValueAsItsFieldDeclares) {
  Toy t;
  ToySchema().Set(t, "rate", "0.25");
  ToySchema().Set(t, "count", "1e1");
  EXPECT_EQ(t.rate, 0.25);
  EXPECT_EQ(t.count, 10);
  EXPECT_EQ(ErrorOf([&] { ToySchema().Set(t, "rate", "1.5"); }), "rate=1.5 must be in (0, 1)");
  EXPECT_EQ(ErrorOf([&] { ToySchema().Set(t, "count", "2.5"); }), "count=2.5 must be in 1..10");
  EXPECT_EQ(t.rate, 0.25);  // a refused value leaves the setting as it was
}

TEST(Schema, UnknownKeysAreNamedWithTheValidOnesSorted) {
  Toy t;
  EXPECT_EQ(ErrorOf([&] { ToySchema().Set(t, "colour", "red"); }),
            "unknown toy setting 'colour'; valid: count, mode, rate");
  EXPECT_EQ(ToySchema().Find("colour"), nullptr);
  ASSERT_NE(ToySchema().Find("mode"), nullptr);
  EXPECT_THROW(ToySchema().Set(t, "mode", "slow"), std::logic_error);  // structured: not settable from text
}

TEST(Schema, ARepeatedKeyIsRefused) {
  const auto make = [] {
    Schema<Toy> s("toy setting", {{"rate", "number", "0.5", "", "a", nullptr, nullptr, nullptr},
                                  {"rate", "number", "0.5", "", "b", nullptr, nullptr, nullptr}});
  };
  EXPECT_EQ(ErrorOf(make), "toy setting 'rate' is declared twice");
}

TEST(Schema, DocsTableAndLinesComeFromTheRows) {
  // A default left out is printed from a default T.
  EXPECT_EQ(ToySchema().Markdown(),
            "| key | flag | type | default | valid | meaning |\n|---|---|---|---|---|---|\n"
            "| `rate` | `--rate` | number | 0.5 | in (0, 1) | a rate |\n"
            "| `count` | - | integer | 3 | in 1..10 | a count |\n"
            "| `mode` | - | text | fast |  | structured: its reader parses it |\n");
  const std::string extra = ToySchema().Markdown({{"where", [](const Field<Toy>& f) { return std::string(f.key) + "!"; }}},
                                                 /*with_flag=*/false, /*with_valid=*/false);
  EXPECT_EQ(extra.substr(0, extra.find('\n')), "| key | type | default | where | meaning |");
  EXPECT_NE(extra.find("| `count` | integer | 3 | count! | a count |"), std::string::npos);
  Toy t;
  t.count = 7;
  EXPECT_EQ(ToySchema().Lines(t, [](const Field<Toy>& f) { return std::string(f.key) != "rate"; }), "count: 7\nmode: fast\n");
  const std::string listing = ToySchema().Listing();
  EXPECT_NE(listing.find("valid: in (0, 1)  (flag --rate)"), std::string::npos) << listing;
  EXPECT_EQ(listing.find(" \n"), std::string::npos) << "no trailing blanks: " << listing;
}

struct Member {
  double level = 0;
  int taps = 0;
};

TEST(NumberField, ReadsWholeNumbersForIntegerMembersAndChecksTheRange) {
  const NumberField<Member> level{"level", "a level", ">= 0", &Member::level, nullptr, [](double v) { return v >= 0; }};
  const NumberField<Member> taps{"taps", "taps", "an integer in [0, 4]", nullptr, &Member::taps,
                                 [](double v) { return v >= 0 && v <= 4; }};
  EXPECT_EQ(level.Read("0.5"), 0.5);
  EXPECT_FALSE(level.Read("-1").has_value());
  EXPECT_FALSE(level.Read("nan").has_value());
  EXPECT_FALSE(level.Read("0.5x").has_value());
  EXPECT_EQ(taps.Read("3"), 3.0);
  EXPECT_FALSE(taps.Read("2.5").has_value());
  EXPECT_FALSE(taps.Read("5").has_value());
  EXPECT_FALSE(taps.Read("1e12").has_value());  // beyond int
  Member m;
  taps.Set(m, 2);
  level.Set(m, 0.25);
  EXPECT_EQ(m.taps, 2);
  EXPECT_EQ(taps.Get(m), 2.0);
  EXPECT_EQ(level.Get(m), 0.25);
}

}  // namespace
}  // namespace obspace::config
