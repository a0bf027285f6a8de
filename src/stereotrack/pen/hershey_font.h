#pragma once

// Hershey fonts in James Hurt's .jhf format (Debian's hershey-fonts-data installs them under
// /usr/share/hershey-fonts/): one glyph per line for ASCII 32 onwards, each `NNNNNCCC` (glyph
// number, 5 columns; vertex count, 3 columns) then that many coordinate pairs, each a character
// minus 'R'; the first pair is the left and right edge, " R" lifts the pen. A glyph longer than
// a line continues on the next.
//
// The Hershey Fonts were originally created by Dr. A. V. Hershey while working at the U. S.
// National Bureau of Standards. The format of the font data was originally created by James
// Hurt, Cognition, Inc.

#include <string>

#include "stereotrack/pen/stroke_font.h"

namespace stereotrack {

/// Script simplex: a single-stroke cursive, the closest of the Hershey fonts to handwriting.
inline constexpr const char* kDefaultHersheyFont = "/usr/share/hershey-fonts/scripts.jhf";

// Reads a .jhf file; throws Error naming the file (and the line where one is malformed), or
// saying which package installs the default fonts when the file is missing.
StrokeFont ReadHersheyFont(const std::string& path);

}  // namespace stereotrack
