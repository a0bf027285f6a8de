#include "stereotrack/pen/hershey_font.h"

#include <gtest/gtest.h>

#include <fstream>

#include "stereotrack/io/test_folder.h"
#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(HersheyFont, ReadsEdgesStrokesAndContinuedLines) {
  const TestFolder folder;
  // Space (edges only); "!" with two strokes (a bar, then a dot), the second line of it
  // continued; '"' for the next code.
  Write(folder / "tiny.jhf",
        "12345  1JZ\n"
        "  714  9MWRFRT RRYQZ\n"
        "RZSZRY\n"
        "  717  6JZNFNM RVFVM\n");
  const StrokeFont font = ReadHersheyFont(folder / "tiny.jhf");
  ASSERT_EQ(font.glyphs.size(), 3u);
  const StrokeGlyph& space = font.glyphs.at(' ');
  EXPECT_EQ(space.left, 'J' - 'R');
  EXPECT_EQ(space.right, 'Z' - 'R');
  EXPECT_TRUE(space.strokes.empty());
  const StrokeGlyph& bang = font.glyphs.at('!');
  ASSERT_EQ(bang.strokes.size(), 2u);
  ASSERT_EQ(bang.strokes[0].size(), 2u);
  EXPECT_EQ(bang.strokes[0][0], Eigen::Vector2d(0, 'F' - 'R'));
  EXPECT_EQ(bang.strokes[0][1], Eigen::Vector2d(0, 'T' - 'R'));
  ASSERT_EQ(bang.strokes[1].size(), 5u);
  EXPECT_EQ(bang.strokes[1][1], Eigen::Vector2d('Q' - 'R', 'Z' - 'R'));
  EXPECT_EQ(bang.strokes[1][4], Eigen::Vector2d(0, 'Y' - 'R'));
  EXPECT_EQ(font.glyphs.at('"').strokes.size(), 2u);
  EXPECT_EQ(font.cap_height, 21);  // no "H": the Hershey default
}

TEST(HersheyFont, ReadsDebiansScriptFont) {
  // Installed by scripts/install-deps (Debian's hershey-fonts-data).
  const StrokeFont font = ReadHersheyFont(kDefaultHersheyFont);
  EXPECT_EQ(font.glyphs.size(), 95u);  // ' ' to '~'
  EXPECT_NEAR(font.cap_height, 21, 2);
  EXPECT_FALSE(font.glyphs.at('a').strokes.empty());
  EXPECT_GT(font.glyphs.at('m').right - font.glyphs.at('m').left,
            font.glyphs.at('i').right - font.glyphs.at('i').left);
}

// Lines past '~' are ignored: the code counting the glyphs must not wrap round to read them as
// other characters.
TEST(HersheyFont, LinesPastTheLastCharacterAreIgnored) {
  const TestFolder folder;
  std::string text;
  for (int i = 0; i < 300; ++i) text += "12345  1JZ\n";
  Write(folder / "long.jhf", text);
  const StrokeFont font = ReadHersheyFont(folder / "long.jhf");
  EXPECT_EQ(font.glyphs.size(), 95u);
  EXPECT_EQ(font.glyphs.begin()->first, ' ');
  EXPECT_EQ(font.glyphs.rbegin()->first, '~');
}

TEST(HersheyFont, BadFilesAreNamedWithTheLine) {
  const TestFolder folder;
  Write(folder / "short.jhf", "  714  9MWRFRT\n");
  try {
    ReadHersheyFont(folder / "short.jhf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("short.jhf line 1: 9 vertex pairs announced"),
              std::string::npos)
        << e.what();
  }
  // Found by fuzz/: edges swapped (a glyph that would advance backwards) were read.
  Write(folder / "swapped.jhf", "12345  1ZJ\n");
  try {
    ReadHersheyFont(folder / "swapped.jhf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("swapped.jhf line 1: the glyph's right edge"),
              std::string::npos)
        << e.what();
  }
  Write(folder / "words.jhf", "glyph one two\n");
  EXPECT_THROW(ReadHersheyFont(folder / "words.jhf"), Error);
  try {
    ReadHersheyFont(folder / "missing.jhf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.jhf: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace stereotrack
