#pragma once

// pen.yaml (OpenCV FileStorage YAML): diameter_mm, green_start_mm, green_end_mm,
// yellow_start_mm, yellow_end_mm, optional tip_offset_mm, and the colour boxes green_hsv_min,
// green_hsv_max, yellow_hsv_min, yellow_hsv_max (3-vectors; missing boxes take the reference's
// rule). README shows an example.

#include <string>

#include "stereotrack/pen/pen_description.h"

namespace stereotrack {

// Throws Error naming the file and key for a missing or malformed key, or a description that
// fails PenDescription::Check.
PenDescription ReadPenFile(const std::string& path);

// Writes every key (atomically: a temporary file renamed into place). Throws Error, naming the
// file, for a description that fails PenDescription::Check (nothing is written then).
void WritePenFile(const std::string& path, const PenDescription& pen);

}  // namespace stereotrack
