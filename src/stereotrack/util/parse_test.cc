#include "stereotrack/util/parse.h"

#include <gtest/gtest.h>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

TEST(Parse, SplitKeepsEmptyFields) {
  EXPECT_EQ(Split("a:b::c", ':'), (std::vector<std::string>{"a", "b", "", "c"}));
  EXPECT_EQ(Split("", ':'), (std::vector<std::string>{""}));
}

TEST(Parse, NumbersMustBeWhole) {
  EXPECT_EQ(ParseInt("42", "n"), 42);
  EXPECT_EQ(ParseInt("-3", "n"), -3);
  EXPECT_DOUBLE_EQ(ParseDouble("2.5", "x"), 2.5);
  EXPECT_THROW(ParseInt("4x", "n"), Error);
  EXPECT_THROW(ParseInt("", "n"), Error);
  EXPECT_THROW(ParseDouble("1.5mm", "x"), Error);
  EXPECT_THROW(ParseDouble("nan", "x"), Error);
}

TEST(Parse, SizeNamesWhatIsWrong) {
  EXPECT_EQ(ParseSize("640x480", "--image-size"), std::make_pair(640, 480));
  try {
    ParseSize("640-480", "--image-size");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--image-size"), std::string::npos);
  }
  EXPECT_THROW(ParseSize("0x480", "s"), Error);
}

}  // namespace
}  // namespace stereotrack
