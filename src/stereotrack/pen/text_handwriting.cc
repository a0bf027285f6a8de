#include "stereotrack/pen/text_handwriting.h"

#include <algorithm>
#include <cmath>

#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

// A point the tip passes at a time, and whether it moved there with the pen down.
struct Waypoint {
  double time_s;
  Eigen::Vector2d tip_mm;
  bool pen_down;
};

// The strokes of `text` laid out in mm, in writing order.
std::vector<std::vector<Eigen::Vector2d>> LayOut(const StrokeFont& font,
                                                 const std::string& text,
                                                 const TextHandwritingOptions& options) {
  const double scale = options.letter_height_mm / font.cap_height;
  std::vector<std::vector<Eigen::Vector2d>> strokes;
  double cursor = 0;  // font units along the line
  double base_mm = 0;
  for (const char c : text) {
    if (c == '\n') {
      cursor = 0;
      base_mm -= options.line_spacing * options.letter_height_mm;
      continue;
    }
    const auto glyph = font.glyphs.find(c);
    THROW_CHECK(glyph != font.glyphs.end(),
                "text handwriting: the font has no glyph for '{}' (character code {})",
                c,
                static_cast<int>(static_cast<unsigned char>(c)));
    for (const auto& stroke : glyph->second.strokes) {
      std::vector<Eigen::Vector2d> placed;
      for (const Eigen::Vector2d& p : stroke) {
        placed.emplace_back((cursor - glyph->second.left + p.x()) * scale, base_mm - p.y() * scale);
      }
      strokes.push_back(std::move(placed));
    }
    cursor += glyph->second.right - glyph->second.left;
  }
  return strokes;
}

}  // namespace

void TextHandwritingOptions::Check() const {
  THROW_CHECK(letter_height_mm > 0 && letter_height_mm <= 200,
              "text handwriting: letter height must be 0..200 mm, got {}",
              letter_height_mm);
  THROW_CHECK(writing_speed_mm_s > 0 && travel_speed_mm_s > 0,
              "text handwriting: writing and travel speeds must be positive");
  THROW_CHECK(min_lift_s >= 0 && line_spacing > 0 && rate_hz > 0,
              "text handwriting: lift time must be >= 0, line spacing and rate positive");
  THROW_CHECK(altitude_deg > 15 && altitude_deg <= 85,
              "text handwriting: altitude must be 15..85 degrees (it sways by 5), got {}",
              altitude_deg);
}

std::vector<HandwritingSample> TextHandwriting(const StrokeFont& font,
                                               const std::string& text,
                                               const TextHandwritingOptions& options) {
  options.Check();
  const std::vector<std::vector<Eigen::Vector2d>> strokes = LayOut(font, text, options);
  THROW_CHECK(!strokes.empty(), "text handwriting: \"{}\" has nothing to write", text);
  // The tip's path: down along every stroke, up from each stroke's end to the next start.
  std::vector<Waypoint> path{{0.0, strokes.front().front(), false}};
  for (size_t k = 0; k < strokes.size(); ++k) {
    const std::vector<Eigen::Vector2d>& stroke = strokes[k];
    const double lift = (stroke.front() - path.back().tip_mm).norm();
    if (k > 0) {
      path.push_back(
          {path.back().time_s + std::max(options.min_lift_s, lift / options.travel_speed_mm_s),
           stroke.front(),
           false});
    }
    for (size_t i = 1; i < stroke.size(); ++i) {
      const double length = (stroke[i] - stroke[i - 1]).norm();
      path.push_back({path.back().time_s + length / options.writing_speed_mm_s, stroke[i], true});
    }
  }
  // Sampled at the tablet's rate until the first sample at or after the end (where the tip
  // rests); a sample is down where the segment it lies on is.
  std::vector<HandwritingSample> samples;
  size_t segment = 1;
  const double duration = path.back().time_s;
  const int last = static_cast<int>(std::ceil(duration * options.rate_hz - 1e-9));
  for (int k = 0; k <= last; ++k) {
    const double t = k / options.rate_hz;
    while (segment + 1 < path.size() && path[segment].time_s < t) ++segment;
    const Waypoint& a = path[segment - 1];
    const Waypoint& b = segment < path.size() ? path[segment] : a;
    const double span = b.time_s - a.time_s;
    const double w = span > 0 ? std::clamp((t - a.time_s) / span, 0.0, 1.0) : 1.0;
    HandwritingSample s;
    s.time_s = t;
    const Eigen::Vector2d tip = a.tip_mm + w * (b.tip_mm - a.tip_mm);
    s.x_mm = tip.x();
    s.y_mm = tip.y();
    s.pen_down = b.pen_down;
    s.altitude_deg = options.altitude_deg + 5 * std::sin(0.9 * t);
    s.azimuth_deg = options.azimuth_deg + 10 * std::sin(0.6 * t + 1);
    s.pressure = s.pen_down ? 0.5 : 0.0;
    samples.push_back(s);
  }
  return samples;
}

}  // namespace stereotrack::sim
