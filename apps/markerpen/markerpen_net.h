#pragma once

// stereotrack markerpen net: the printable net of a marker body (SVG, one sheet, or PDF pages
// of A4 or Letter with glue tabs; at true size: print at 100 %, the scale bar is 100 mm) and
// its markerpen.yaml, so a user can build one.

#include <string>

namespace stereotrack::apps {

struct NetArgs {
  /// truncated-icosahedron, dodecahedron or cube.
  std::string polyhedron = "truncated-icosahedron";
  double edge_mm = 25;
  /// 0: the largest that fits every face with a margin (22 mm on the 25 mm truncated
  /// icosahedron, as the simulator builds it).
  double marker_mm = 0;
  double shaft_length_mm = 120;
  std::string dictionary = "DICT_4X4_50";
  /// The whole unfolding on one sheet, at true size.
  std::string svg;
  /// The net cut into pieces that fit `paper`, with glue tabs, one page each, at true size.
  std::string pdf;
  /// a4 or letter.
  std::string paper = "a4";
  std::string model;
};

// Throws UsageError for a marker that does not fit, Error for files that cannot be written.
void RunNet(const NetArgs& args);

}  // namespace stereotrack::apps
