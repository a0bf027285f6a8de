#pragma once

// Captured handwriting as files other tools read: SVG (one polyline per stroke, in mm on the
// writing surface, y flipped so the page reads as written) and W3C InkML (one trace per
// stroke with channels X, Y in mm, T in s, and the pen's azimuth OA and elevation OE in
// degrees). Both are written atomically.

#include <string>
#include <vector>

#include "stereotrack/pen/handwriting_sample.h"

namespace stereotrack {

using Stroke = std::vector<HandwritingSample>;

// Throws Error naming `path` if it cannot be written.
void WriteStrokesSvg(const std::string& path, const std::vector<Stroke>& strokes);
void WriteStrokesInkml(const std::string& path, const std::vector<Stroke>& strokes);

}  // namespace stereotrack
