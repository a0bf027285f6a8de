#include "stereotrack/sim/textures.h"

#include <cmath>
#include <memory>
#include <vector>

#include "stereotrack/calib/board_render.h"
#include "stereotrack/util/random.h"

namespace stereotrack::sim {
namespace {

// Hash of a lattice point to [0, 1).
float LatticeValue(int64_t x, int64_t y, uint64_t seed, int64_t period) {
  x = ((x % period) + period) % period;
  y = ((y % period) + period) % period;
  const uint64_t h = Random::Mix(
      seed, static_cast<uint64_t>(x) * 73856093ULL ^ static_cast<uint64_t>(y) * 19349663ULL);
  return static_cast<float>(h >> 40) / static_cast<float>(1ULL << 24);
}

// Value noise on a lattice that repeats every `period` cells.
float ValueNoise(double u, double v, uint64_t seed, int64_t period) {
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const auto x = static_cast<int64_t>(fu);
  const auto y = static_cast<int64_t>(fv);
  // Smoothstep weights for C1 continuity.
  const float a = static_cast<float>(u - fu);
  const float b = static_cast<float>(v - fv);
  const float wa = a * a * (3 - 2 * a);
  const float wb = b * b * (3 - 2 * b);
  const float top =
      LatticeValue(x, y, seed, period) * (1 - wa) + LatticeValue(x + 1, y, seed, period) * wa;
  const float bottom = LatticeValue(x, y + 1, seed, period) * (1 - wa) +
                       LatticeValue(x + 1, y + 1, seed, period) * wa;
  return top * (1 - wb) + bottom * wb;
}

}  // namespace

Texture BoardTexture(const BoardSpec& board, double margin_mm, double px_per_mm) {
  BoardRenderOptions options;
  options.dpi = px_per_mm * 25.4;
  options.margin_mm = margin_mm;
  auto bitmap = std::make_shared<cv::Mat>(RenderBoardImage(board, options));
  return [bitmap, px_per_mm](const LocalHit& hit) {
    // Bitmap pixel i covers [i, i + 1) / px_per_mm mm; its centre is at (i + 0.5) / px_per_mm.
    const double x = hit.uv.x() * px_per_mm - 0.5;
    const double y = hit.uv.y() * px_per_mm - 0.5;
    const int x0 = std::clamp(static_cast<int>(std::floor(x)), 0, bitmap->cols - 1);
    const int y0 = std::clamp(static_cast<int>(std::floor(y)), 0, bitmap->rows - 1);
    const int x1 = std::min(x0 + 1, bitmap->cols - 1);
    const int y1 = std::min(y0 + 1, bitmap->rows - 1);
    const float a = static_cast<float>(std::clamp(x - x0, 0.0, 1.0));
    const float b = static_cast<float>(std::clamp(y - y0, 0.0, 1.0));
    const float value =
        ((bitmap->at<uchar>(y0, x0) * (1 - a) + bitmap->at<uchar>(y0, x1) * a) * (1 - b) +
         (bitmap->at<uchar>(y1, x0) * (1 - a) + bitmap->at<uchar>(y1, x1) * a) * b) /
        255.0f;
    const float reflectance = kInkBlack + (kPaperWhite - kInkBlack) * value;
    return Colour(reflectance, reflectance, reflectance);
  };
}

Texture NoiseTexture(const Colour& base, double feature_mm, float contrast, uint64_t seed) {
  // Tabulated once over a 64 x 64 feature tile (8 samples per feature) that repeats, then
  // sampled bilinearly: hashing per ray would cost more than the rest of the trace.
  constexpr int kFeatures = 64;
  constexpr int kPerFeature = 8;
  constexpr int kSize = kFeatures * kPerFeature;
  auto table = std::make_shared<std::vector<float>>(kSize * kSize);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double u = static_cast<double>(x) / kPerFeature;
      const double v = static_cast<double>(y) / kPerFeature;
      // Two octaves, centred on zero; the second one wraps at the tile too (3 x 64 lattice).
      (*table)[y * kSize + x] = 0.65f * (ValueNoise(u, v, seed, kFeatures) - 0.5f) +
                                0.35f * (ValueNoise(3 * u, 3 * v, seed + 1, 3 * kFeatures) - 0.5f);
    }
  }
  const double samples_per_mm = kPerFeature / feature_mm;  // a product per ray, not a quotient
  return [=](const LocalHit& hit) {
    const double u = hit.uv.x() * samples_per_mm;
    const double v = hit.uv.y() * samples_per_mm;
    // The cell by truncation, moved down for negative coordinates: a floor without a call.
    int64_t iu = static_cast<int64_t>(u);
    int64_t iv = static_cast<int64_t>(v);
    iu -= u < static_cast<double>(iu);
    iv -= v < static_cast<double>(iv);
    const int x0 = static_cast<int>(iu & (kSize - 1));
    const int y0 = static_cast<int>(iv & (kSize - 1));
    const int x1 = (x0 + 1) & (kSize - 1);
    const int y1 = (y0 + 1) & (kSize - 1);
    const float a = static_cast<float>(u - static_cast<double>(iu));
    const float b = static_cast<float>(v - static_cast<double>(iv));
    const float* t = table->data();
    const float n = (t[y0 * kSize + x0] * (1 - a) + t[y0 * kSize + x1] * a) * (1 - b) +
                    (t[y1 * kSize + x0] * (1 - a) + t[y1 * kSize + x1] * a) * b;
    return Colour((base * (1.0f + contrast * 2.0f * n)).cwiseMax(0.0f).cwiseMin(1.0f));
  };
}

Texture PatchworkTexture(const Colour& base, double cell_mm, uint64_t seed) {
  return [=](const LocalHit& hit) {
    const double u = hit.uv.x() / cell_mm;
    const double v = hit.uv.y() / cell_mm;
    const auto cx = static_cast<int64_t>(std::floor(u));
    const auto cy = static_cast<int64_t>(std::floor(v));
    const double fu = u - cx;
    const double fv = v - cy;
    float level = 1.0f;
    // Two rectangles per cell, the later one on top.
    for (uint64_t k = 0; k < 2; ++k) {
      const uint64_t h = Random::Mix(
          seed + k,
          static_cast<uint64_t>(cx) * 2654435761ULL ^ static_cast<uint64_t>(cy) * 40503ULL);
      const double x0 = ((h >> 0) & 0xff) / 255.0 * 0.6;
      const double y0 = ((h >> 8) & 0xff) / 255.0 * 0.6;
      const double x1 = x0 + 0.15 + ((h >> 16) & 0xff) / 255.0 * (0.85 - x0);
      const double y1 = y0 + 0.15 + ((h >> 24) & 0xff) / 255.0 * (0.85 - y0);
      if (fu >= x0 && fu < x1 && fv >= y0 && fv < y1) {
        level = 0.15f + 1.1f * static_cast<float>((h >> 32) & 0xff) / 255.0f;
      }
    }
    return Colour((base * level).cwiseMin(1.0f));
  };
}

}  // namespace stereotrack::sim
