#include "stereotrack/pen/text_handwriting.h"

#include <gtest/gtest.h>

#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

// "l": a bar from the base line up one capital height; "v": two strokes, down and up; space.
StrokeFont TinyFont() {
  StrokeFont font;
  font.cap_height = 20;
  font.glyphs['l'] = {-5, 5, {{Eigen::Vector2d(0, 0), Eigen::Vector2d(0, -20)}}};
  font.glyphs['v'] = {-6,
                      6,
                      {{Eigen::Vector2d(-4, -10), Eigen::Vector2d(0, 0)},
                       {Eigen::Vector2d(0, 0), Eigen::Vector2d(4, -10)}}};
  font.glyphs[' '] = {-4, 4, {}};
  return font;
}

// The length the tip covers between samples that both have the pen down.
double DownLength(const std::vector<HandwritingSample>& samples) {
  double length = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    if (samples[i - 1].pen_down && samples[i].pen_down) {
      length +=
          std::hypot(samples[i].x_mm - samples[i - 1].x_mm, samples[i].y_mm - samples[i - 1].y_mm);
    }
  }
  return length;
}

TEST(TextHandwriting, WritesEachStrokeAtTheWritingSpeedAndLiftsBetween) {
  TextHandwritingOptions options;
  options.letter_height_mm = 10;  // 0.5 mm per font unit
  const std::vector<HandwritingSample> samples = TextHandwriting(TinyFont(), "l l", options);
  // Two bars of 10 mm; each glyph 5 mm wide, the space 4 mm. Between two samples that straddle
  // a set-down or a lift, part of the way is travel: at most one sample step each is missed.
  const double down_step = options.writing_speed_mm_s / options.rate_hz;
  EXPECT_LE(DownLength(samples), 20 + 1e-9);
  EXPECT_GE(DownLength(samples), 20 - 3 * down_step);
  ASSERT_GE(samples.size(), 2u);
  EXPECT_NEAR(samples.front().x_mm, 2.5, 1e-9);  // half the glyph width in
  EXPECT_NEAR(samples.front().y_mm, 0, 1e-9);
  EXPECT_TRUE(samples.front().pen_down);
  double top = -1e9;
  int lifted = 0;
  for (size_t i = 1; i < samples.size(); ++i) {
    EXPECT_NEAR(samples[i].time_s - samples[i - 1].time_s, 1 / options.rate_hz, 1e-9);
    const double step =
        std::hypot(samples[i].x_mm - samples[i - 1].x_mm, samples[i].y_mm - samples[i - 1].y_mm);
    const bool writing = samples[i - 1].pen_down && samples[i].pen_down;
    EXPECT_LE(step, (writing ? down_step : options.travel_speed_mm_s / options.rate_hz) + 1e-9)
        << i;
    top = std::max(top, samples[i].y_mm);
    lifted += !samples[i].pen_down;
  }
  EXPECT_NEAR(top, 10, down_step);  // y up the page: the bar rises one letter height
  // From the first bar's top (2.5, 10) to the second's foot (11.5, 0) at 80 mm/s.
  const double travel_s = std::hypot(9.0, 10.0) / options.travel_speed_mm_s;
  EXPECT_NEAR(lifted, travel_s * options.rate_hz, 1.5);
  EXPECT_NEAR(samples.back().x_mm, 11.5, 1e-9);
  EXPECT_NEAR(samples.back().y_mm, 10, 1e-9);
  EXPECT_NEAR(samples.back().time_s, 20 / options.writing_speed_mm_s + travel_s, 1 / 125.0);
}

TEST(TextHandwriting, ANewlineStartsBelowAndShortLiftsStillTakeTheirTime) {
  TextHandwritingOptions options;
  options.letter_height_mm = 10;
  options.min_lift_s = 0.2;
  const std::vector<HandwritingSample> samples = TextHandwriting(TinyFont(), "v\nl", options);
  // The two strokes of "v" meet: a lift of zero length still lasts min_lift_s.
  int lifted = 0;
  double lowest = 1e9;
  for (const HandwritingSample& s : samples) {
    lifted += !s.pen_down;
    lowest = std::min(lowest, s.y_mm);
  }
  EXPECT_GE(lifted, 0.2 * options.rate_hz - 1);
  EXPECT_NEAR(samples.back().y_mm, -options.line_spacing * 10 + 10, 1e-9);  // the bar's top
  EXPECT_NEAR(lowest, -options.line_spacing * 10, options.travel_speed_mm_s / options.rate_hz);
  EXPECT_NEAR(samples.back().x_mm, 2.5, 1e-9);
}

TEST(TextHandwriting, RefusesWhatItCannotWrite) {
  EXPECT_THROW(TextHandwriting(TinyFont(), "lx"), Error);
  EXPECT_THROW(TextHandwriting(TinyFont(), "   "), Error);
  TextHandwritingOptions options;
  options.writing_speed_mm_s = 0;
  EXPECT_THROW(TextHandwriting(TinyFont(), "l", options), Error);
}

}  // namespace
}  // namespace stereotrack::sim
