#include "stereotrack/pen/hershey_font.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

constexpr int kHeaderColumns = 8;

// Parses one glyph's coordinate pairs (after the header) into its edges and strokes.
StrokeGlyph ParseGlyph(const std::string& pairs) {
  StrokeGlyph glyph;
  glyph.left = pairs[0] - 'R';
  glyph.right = pairs[1] - 'R';
  std::vector<Eigen::Vector2d> stroke;
  for (size_t i = 2; i + 1 < pairs.size(); i += 2) {
    if (pairs[i] == ' ' && pairs[i + 1] == 'R') {
      if (!stroke.empty()) glyph.strokes.push_back(std::move(stroke));
      stroke.clear();
      continue;
    }
    stroke.emplace_back(pairs[i] - 'R', pairs[i + 1] - 'R');
  }
  if (!stroke.empty()) glyph.strokes.push_back(std::move(stroke));
  return glyph;
}

}  // namespace

StrokeFont ReadHersheyFont(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    THROW_CHECK(std::filesystem::exists(path) || path != kDefaultHersheyFont,
                "hershey font {}: not found; Debian's package hershey-fonts-data installs it "
                "(or give another .jhf file)",
                path);
    ThrowError("hershey font {}: cannot open", path);
  }
  StrokeFont font;
  std::string line;
  int line_number = 0;
  int character = ' ';  // an int: a file of over 95 glyphs must not wrap a char round
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(' ') == std::string::npos) continue;
    THROW_CHECK(static_cast<int>(line.size()) >= kHeaderColumns + 2,
                "hershey font {} line {}: expected a glyph number (5 columns), a vertex count (3 "
                "columns) and the edge pair",
                path,
                line_number);
    int count = 0;
    try {
      std::stoi(line.substr(0, 5));
      count = std::stoi(line.substr(5, 3));
    } catch (const std::exception&) {
      ThrowError(
          "hershey font {} line {}: the first 8 columns are not two numbers", path, line_number);
    }
    std::string pairs = line.substr(kHeaderColumns);
    // A glyph with more pairs than its line holds continues on the following lines.
    while (static_cast<int>(pairs.size()) < 2 * count && std::getline(in, line)) {
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      pairs += line;
    }
    THROW_CHECK(count >= 1 && static_cast<int>(pairs.size()) >= 2 * count,
                "hershey font {} line {}: {} vertex pairs announced, {} characters found",
                path,
                line_number,
                count,
                pairs.size());
    pairs.resize(2 * count);
    StrokeGlyph glyph = ParseGlyph(pairs);
    THROW_CHECK(glyph.right >= glyph.left,
                "hershey font {} line {}: the glyph's right edge ('{}') is left of its left edge "
                "('{}')",
                path,
                line_number,
                pairs[1],
                pairs[0]);
    if (character <= '~') font.glyphs[static_cast<char>(character)] = std::move(glyph);
    ++character;
  }
  THROW_CHECK(!font.glyphs.empty(), "hershey font {}: no glyphs", path);
  // The capital height: the vertical extent of "H" where the font has one.
  const auto h = font.glyphs.find('H');
  if (h != font.glyphs.end() && !h->second.strokes.empty()) {
    double top = 1e300;
    double bottom = -1e300;
    for (const auto& stroke : h->second.strokes) {
      for (const Eigen::Vector2d& p : stroke) {
        top = std::min(top, p.y());
        bottom = std::max(bottom, p.y());
      }
    }
    if (bottom > top) font.cap_height = bottom - top;
  }
  return font;
}

}  // namespace stereotrack
