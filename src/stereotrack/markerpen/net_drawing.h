#pragma once

// The marker body's net drawn for printing: the markers' black cells on their faces, cut and
// fold lines, glue tabs with the numbers that say which edge joins which, a caption and a
// 100 mm scale bar. One sheet holding the whole unfolding (SVG, for large paper), or pages of a
// paper size (PDF, for A4 and Letter) from net_pages.h.

#include <string>
#include <vector>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/markerpen/net_pages.h"
#include "stereotrack/markerpen/polyhedron_net.h"
#include "stereotrack/viz/vector_sheet.h"

namespace stereotrack {

struct PaperSize {
  /// "a4" or "letter".
  std::string name;
  Eigen::Vector2d size_mm = Eigen::Vector2d::Zero();
  /// Blank all round (mm): what printers do not reach.
  double margin_mm = 10;
  /// The strip at the bottom for the caption and the scale bar (mm).
  double caption_mm = 22;
  // What the net may cover: the page less the margins and the caption strip.
  Eigen::Vector2d PrintableArea() const;
};

// A4 (210 x 297 mm) or Letter (215.9 x 279.4 mm) by name, case-insensitive; Error naming the
// choices otherwise.
PaperSize PaperByName(const std::string& name);

// The whole unfolding on one sheet, its size the net's: faces outlined (cut along the outline,
// fold along inner edges), markers, the shaft face named, a 100 mm scale bar below.
viz::VectorSheet DrawNetSheet(const sim::Polyhedron& body,
                              const sim::MarkerLayout& layout,
                              const ArucoDetector& detector,
                              const sim::PolyhedronNet& net);

// One sheet per page of `pages`, each `paper`'s size: cut lines solid, folds dashed, glue tabs
// grey with their edge's number (the same number printed beside the edge they go under), the
// caption (`caption`, page k of n, how to cut, fold and glue) and the 100 mm scale bar.
std::vector<viz::VectorSheet> DrawNetPages(const sim::Polyhedron& body,
                                           const sim::MarkerLayout& layout,
                                           const ArucoDetector& detector,
                                           const sim::NetPages& pages,
                                           const PaperSize& paper,
                                           const std::string& caption);

/// Length of the scale bar on every sheet (mm).
inline constexpr double kScaleBarMm = 100;

}  // namespace stereotrack
