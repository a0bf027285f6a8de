#pragma once

// Textures for the scenes: printed boards from their exact geometry, and deterministic
// procedural surfaces (paper, walls, clutter) so that scenes have the texture real ones have.

#include <cstdint>

#include "stereotrack/calib/board.h"
#include "stereotrack/sim/scene.h"

namespace stereotrack::sim {

/// Reflectance of white paper and of black ink/toner.
inline constexpr float kPaperWhite = 0.85f;
inline constexpr float kInkBlack = 0.06f;

// A board printed on a Rectangle whose uv (mm) starts at the top-left of a white margin of
// margin_mm around the pattern. Sampled bilinearly from a bitmap at px_per_mm, whose edges fall
// on bitmap pixel boundaries for sizes in multiples of 1 / px_per_mm mm.
Texture BoardTexture(const BoardSpec& board, double margin_mm, double px_per_mm = 10.0);

// Smooth value noise over uv (mm) around `base`, features of about feature_mm, relative
// amplitude `contrast`; fixed by `seed`.
Texture NoiseTexture(const Colour& base, double feature_mm, float contrast, uint64_t seed);

// A patchwork of sharp-edged rectangles of random grey levels over a base colour, cells of
// cell_mm: the corners and edges binary features need (posters, tiles, books); fixed by seed.
Texture PatchworkTexture(const Colour& base, double cell_mm, uint64_t seed);

}  // namespace stereotrack::sim
