#pragma once

// A marker body's net laid out for sheets of paper (A4, Letter): its faces cut into pieces that
// each fit a page's printable area, each piece unfolded (its faces joined along fold edges), the
// pieces packed onto pages by their shapes. Every edge that is cut instead of folded carries one
// number on both of its sides and a glue tab on one, so whoever builds the body knows which edge
// is glued to which.
//
// A piece grows from one face by the neighbour nearest its middle that neither overlaps it nor
// makes it too large for the page (glue tabs included), so pieces come out compact; it is grown
// from every face not yet taken and the largest is kept, then the next piece from the rest. The
// pieces go onto pages largest first, each at the topmost free place in one of twelve turns (a
// bottom-left fill on a 0.5 mm raster). Pieces grown to a page's size leave gaps no other piece
// fills: 40 mm edges take 6 A4 pages where the faces' area would fill 3 (25 mm edges: 2, their
// faces alone covering 94 % of one page).

#include <Eigen/Core>
#include <vector>

#include "stereotrack/markerpen/polyhedron_net.h"

namespace stereotrack::sim {

struct NetPagesOptions {
  /// The printable area of a page (mm): width, height. Default: A4 less 10 mm margins and a
  /// strip for the caption and the scale bars.
  Eigen::Vector2d area_mm{190, 250};
  /// Depth of a glue tab (mm); halved where a full one would overlap a face, left out (only the
  /// numbers printed) where a half one would too.
  double tab_mm = 6;
  /// Space between pieces on a page (mm).
  double gap_mm = 4;
  /// Distance of an edge's number from the edge, on the side without a tab (mm).
  double mark_mm = 2.5;
};

struct NetPages {
  int page_count = 0;
  int piece_count = 0;
  /// Per face: its page, its map from the body frame onto that page (mm from the printable
  /// area's top left corner, y down), and its outline there.
  std::vector<int> face_page;
  std::vector<PolyhedronNet::Placement> faces;
  std::vector<std::vector<Eigen::Vector2d>> outlines;
  /// An edge on a page: a fold between two faces of one piece (label 0, listed once), or one
  /// side of a cut edge (listed once per side, both with the same label, from 1). A cut edge
  /// whose two sides meet at a vertex of one piece is a slit: it closes as the piece is folded,
  /// and has neither tab nor numbers.
  struct Edge {
    int page = 0;
    int label = 0;
    Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
    /// This side carries the cut edge's glue tab (so it is folded, under the other side).
    bool has_tab = false;
  };
  std::vector<Edge> edges;
  /// A glue tab outside one side of cut edge `label`: glued under the other side's face.
  struct Tab {
    int page = 0;
    int label = 0;
    std::vector<Eigen::Vector2d> outline;
  };
  std::vector<Tab> tabs;
  /// Where a cut edge's number is printed: on its tab, or just outside the edge. The text's top
  /// points away from the face; `angle_rad` turns the page's x axis onto its baseline.
  struct Mark {
    int page = 0;
    int label = 0;
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    double angle_rad = 0;
  };
  std::vector<Mark> marks;
};

// Throws Error when a face (with its tabs) does not fit the printable area.
NetPages LayOutNetOnPages(const Polyhedron& body, const NetPagesOptions& options = {});

}  // namespace stereotrack::sim
