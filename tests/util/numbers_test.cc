// The one number reader: the whole text is the number, finite unless asked.
#include "obspace/util/numbers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace obspace {
namespace {

TEST(ReadNumber, TheWholeTextIsTheNumber) {
  EXPECT_EQ(ReadNumber("0.1"), 0.1);
  EXPECT_EQ(ReadNumber("2e5"), 2e5);
  EXPECT_EQ(ReadNumber("-3"), -3.0);
  EXPECT_EQ(ReadNumber(" 5"), 5.0);  // leading blanks, as C's strtod
  for (const char* bad : {"", "1x", "x1", "5 ", "1,5", "nan", "1e999", "inf", "-inf"})
    EXPECT_FALSE(ReadNumber(bad).has_value()) << bad;
}

TEST(ReadNumber, InfinityOnlyWhenAskedAndNaNNever) {
  EXPECT_EQ(ReadNumber("inf", true), HUGE_VAL);
  EXPECT_EQ(ReadNumber("-inf", true), -HUGE_VAL);
  EXPECT_FALSE(ReadNumber("nan", true).has_value());
  EXPECT_FALSE(ReadNumber("1e999", true).has_value());  // beyond double's range is an error, not infinity
}

TEST(ReadInteger, WholeNumbersOnly) {
  EXPECT_EQ(ReadInteger("3"), 3);
  EXPECT_EQ(ReadInteger("-2"), -2);
  EXPECT_EQ(ReadInteger("2e5"), 200000);
  EXPECT_FALSE(ReadInteger("2.5").has_value());
  EXPECT_FALSE(ReadInteger("3x").has_value());
  EXPECT_FALSE(ReadInteger("").has_value());
  EXPECT_FALSE(ReadInteger("inf").has_value());
  EXPECT_FALSE(ReadInteger("1e16").has_value());  // beyond what a double counts exactly
  EXPECT_EQ(ReadInteger("9e15"), 9'000'000'000'000'000);
  EXPECT_EQ(ReadInteger("1_000"), 1000);
  EXPECT_FALSE(ReadInteger("0x4").has_value());  // decimal only
  EXPECT_FALSE(ReadNumber("0x1p4").has_value());
}

TEST(StartsWithNumber, TellsAMistypedNumberFromAWord) {
  EXPECT_TRUE(StartsWithNumber("0.1x"));
  EXPECT_TRUE(StartsWithNumber("5"));
  EXPECT_TRUE(StartsWithNumber("1e999"));
  EXPECT_TRUE(StartsWithNumber("nan"));  // a number's text, which the readers refuse
  EXPECT_FALSE(StartsWithNumber("x"));
  EXPECT_FALSE(StartsWithNumber(""));
  EXPECT_FALSE(StartsWithNumber("fast"));
}

TEST(SplitList, KeepsEmptyItemsAndTrimsBlanks) {
  EXPECT_EQ(SplitList("a,b"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(SplitList(" 0.3 , 0.1"), (std::vector<std::string>{"0.3", "0.1"}));
  EXPECT_EQ(SplitList("a,,b"), (std::vector<std::string>{"a", "", "b"}));
  EXPECT_EQ(SplitList("a,"), (std::vector<std::string>{"a", ""}));
  EXPECT_EQ(SplitList(""), (std::vector<std::string>{""}));
  EXPECT_EQ(SplitList("noise=0.1;delay=2", ';'), (std::vector<std::string>{"noise=0.1", "delay=2"}));
  EXPECT_EQ(SplitList("a; b", ';', /*trim=*/false), (std::vector<std::string>{"a", " b"}));
}

TEST(ParseNumberAndInteger, NameTheKeyAndTheValue) {
  EXPECT_EQ(ParseInteger("steps", "1_000_000"), 1000000);
  EXPECT_EQ(ParseInteger("steps", "2e5"), 200000);
  try {
    ParseNumber("sac.tau", "fast");
    ADD_FAILURE();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "sac.tau='fast' is not a finite number");
  }
  EXPECT_THROW(ParseInteger("steps", "1.5"), std::invalid_argument);
}

}  // namespace
}  // namespace obspace
