#include "stereotrack/util/natural_sort.h"

#include <gtest/gtest.h>

namespace stereotrack {
namespace {

TEST(NaturalSort, DigitRunsCompareByValue) {
  std::vector<std::string> names = {
      "img10.png", "img2.png", "img1.png", "img01.png", "a.png", "img9b.png", "img9a.png"};
  NaturalSort(&names);
  const std::vector<std::string> expected = {
      "a.png", "img1.png", "img01.png", "img2.png", "img9a.png", "img9b.png", "img10.png"};
  EXPECT_EQ(names, expected);
}

TEST(NaturalSort, IsAStrictWeakOrder) {
  EXPECT_FALSE(NaturalLess("x5", "x5"));
  EXPECT_TRUE(NaturalLess("x5", "x05") != NaturalLess("x05", "x5"));
  EXPECT_TRUE(NaturalLess("x", "x1"));
  EXPECT_FALSE(NaturalLess("x1", "x"));
}

TEST(NumberInFileName, TakesTheLastDigitRunOfTheStem) {
  EXPECT_EQ(NumberInFileName("/data/left07.jpg"), 7);
  EXPECT_EQ(NumberInFileName("right14.jpg"), 14);
  EXPECT_EQ(NumberInFileName("/cam2/000123.png"), 123);
  EXPECT_EQ(NumberInFileName("shot3_frame0042.png"), 42);
  EXPECT_EQ(NumberInFileName("/x/y/frame.png"), std::nullopt);
  EXPECT_EQ(NumberInFileName("cam1.v2/frame.png"), std::nullopt);
}

}  // namespace
}  // namespace stereotrack
