#include "stereotrack/markerpen/net_pages.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <set>
#include <tuple>

#include "stereotrack/util/error.h"

namespace stereotrack::sim {
namespace {

using Placement = PolyhedronNet::Placement;
using Polygon = std::vector<Eigen::Vector2d>;
using EdgeKey = std::pair<int, int>;

EdgeKey Key(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

Eigen::Vector2d Centre(const Polygon& polygon) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : polygon) c += p / static_cast<double>(polygon.size());
  return c;
}

cv::RotatedRect SmallestRectangle(const std::vector<Eigen::Vector2d>& points) {
  std::vector<cv::Point2f> cv_points;
  for (const Eigen::Vector2d& p : points) {
    cv_points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  return cv::minAreaRect(cv_points);
}

// Whether `points`, with `border` all round, fit a `area` in some turn.
bool Fits(const std::vector<Eigen::Vector2d>& points, double border, const Eigen::Vector2d& area) {
  const cv::Size2f size = SmallestRectangle(points).size;
  const double w = size.width + 2 * border, h = size.height + 2 * border;
  return (w <= area.x() && h <= area.y()) || (h <= area.x() && w <= area.y());
}

// One piece under construction, in its own frame.
struct Piece {
  std::vector<int> faces;
  std::vector<Polygon> tabs;
  std::vector<Eigen::Vector2d> Points(const std::vector<Polygon>& outlines) const {
    std::vector<Eigen::Vector2d> points;
    for (int f : faces) points.insert(points.end(), outlines[f].begin(), outlines[f].end());
    for (const Polygon& t : tabs) points.insert(points.end(), t.begin(), t.end());
    return points;
  }
};

// The tab of depth `depth` outside edge a-b of a face whose centre is `inside`, ends at 45°.
Polygon TabOutline(const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b,
                   const Eigen::Vector2d& inside,
                   double depth) {
  const Eigen::Vector2d u = (b - a).normalized();
  Eigen::Vector2d n(-u.y(), u.x());
  if (n.dot(0.5 * (a + b) - inside) < 0) n = -n;
  return {a, b, b + depth * (n - u), a + depth * (n + u)};
}

Eigen::Vector2d Outward(const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b,
                        const Eigen::Vector2d& inside) {
  const Eigen::Vector2d u = (b - a).normalized();
  const Eigen::Vector2d n(-u.y(), u.x());
  return n.dot(0.5 * (a + b) - inside) < 0 ? Eigen::Vector2d(-n) : n;
}

bool OverlapsAny(const Polygon& polygon, const std::vector<const Polygon*>& others) {
  for (const Polygon* other : others) {
    if (ConvexPolygonsOverlap(polygon, *other)) return true;
  }
  return false;
}

// A piece grown from `seed` over the faces not yet in one (`piece_of` < 0), by the face
// nearest its middle that overlaps none of it and keeps it, with `border` all round, within
// `area`.
struct GrownPiece {
  std::vector<int> faces;
  std::vector<Placement> placed;
  std::vector<Polygon> outlines;
  std::vector<EdgeKey> folds;
  double rectangle_mm2 = 0;
};

GrownPiece GrowPiece(const Polyhedron& body,
                     const std::map<EdgeKey, std::vector<int>>& faces_by_edge,
                     const std::vector<int>& piece_of,
                     int seed,
                     double border,
                     const Eigen::Vector2d& area) {
  GrownPiece piece;
  piece.faces = {seed};
  piece.placed = {FlattenFace(body, seed)};
  piece.outlines = {FaceOutline(body, seed, piece.placed[0])};
  THROW_CHECK(Fits(piece.outlines[0], border, area),
              "a face of {:.1f} mm edges with its glue tabs does not fit the printable area of "
              "{:.0f} x {:.0f} mm",
              body.edge_mm,
              area.x(),
              area.y());
  std::vector<Eigen::Vector2d> points = piece.outlines[0];
  auto in_piece = [&](int g) {
    return std::find(piece.faces.begin(), piece.faces.end(), g) != piece.faces.end();
  };
  for (;;) {
    Eigen::Vector2d middle = Eigen::Vector2d::Zero();
    for (const Polygon& o : piece.outlines) middle += Centre(o) / piece.outlines.size();
    // (distance to the middle, face, its placement, the edge it hangs on)
    std::vector<std::tuple<double, int, Placement, EdgeKey>> candidates;
    for (size_t k = 0; k < piece.faces.size(); ++k) {
      const std::vector<int>& ids = body.faces[piece.faces[k]].vertex_ids;
      for (size_t e = 0; e < ids.size(); ++e) {
        const int a = ids[e], b = ids[(e + 1) % ids.size()];
        for (int g : faces_by_edge.at(Key(a, b))) {
          if (piece_of[g] >= 0 || in_piece(g)) continue;
          const Placement q =
              AttachFace(FlattenFace(body, g), piece.placed[k], body.vertices[a], body.vertices[b]);
          const double distance = (q.Map(body.faces[g].centre) - middle).norm();
          candidates.emplace_back(distance, g, q, Key(a, b));
        }
      }
    }
    std::sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) {
      return std::get<0>(x) < std::get<0>(y);
    });
    bool grown = false;
    for (const auto& [distance, g, q, edge] : candidates) {
      Polygon outline = FaceOutline(body, g, q);
      std::vector<Eigen::Vector2d> more = points;
      more.insert(more.end(), outline.begin(), outline.end());
      if (!Fits(more, border, area)) continue;
      bool overlaps = false;
      for (const Polygon& o : piece.outlines)
        overlaps = overlaps || ConvexPolygonsOverlap(outline, o);
      if (overlaps) continue;
      piece.faces.push_back(g);
      piece.placed.push_back(q);
      piece.outlines.push_back(std::move(outline));
      piece.folds.push_back(edge);
      points = std::move(more);
      grown = true;
      break;
    }
    if (!grown) break;
  }
  piece.rectangle_mm2 = SmallestRectangle(points).size.area();
  return piece;
}

double Area(const Polygon& polygon) {
  double twice = 0;
  for (size_t k = 0; k < polygon.size(); ++k) {
    const Eigen::Vector2d& a = polygon[k];
    const Eigen::Vector2d& b = polygon[(k + 1) % polygon.size()];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * std::abs(twice);
}

// A small square standing in for a printed number.
Polygon MarkBox(const Eigen::Vector2d& at, double half) {
  return {at + Eigen::Vector2d(-half, -half),
          at + Eigen::Vector2d(half, -half),
          at + Eigen::Vector2d(half, half),
          at + Eigen::Vector2d(-half, half)};
}

// Where a piece goes: page, and page = rotation * piece + offset (mm in the printable area).
struct PiecePlacement {
  int page = 0;
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();
};

// Packs pieces (each a set of convex polygons) onto as few pages of `area` as a bottom-left
// fill finds: largest piece first, each at the first page where one of its turns fits, at the
// topmost, then leftmost, free place; `gap_mm` apart. The turns: its smallest rectangle's sides
// along the page's, and those turned 45°; and the four of the rectangle of its `faces` alone,
// the one it was grown to fit. The pages are rasters of 0.5 mm, and a place is free where the
// page's occupancy correlates to nothing with the piece's (cv::matchTemplate).
std::vector<PiecePlacement> PackPieces(const std::vector<std::vector<Polygon>>& pieces,
                                       const std::vector<std::vector<Polygon>>& faces,
                                       const Eigen::Vector2d& area,
                                       double gap_mm) {
  constexpr double kMmPerPx = 0.5;
  const int gap_px = static_cast<int>(std::ceil(gap_mm / kMmPerPx));
  const cv::Size page_px(static_cast<int>(area.x() / kMmPerPx),
                         static_cast<int>(area.y() / kMmPerPx));
  std::vector<cv::Mat> pages;  // occupancy, padded by gap_px all round
  std::vector<size_t> order(pieces.size());
  std::vector<double> sizes(pieces.size(), 0);
  for (size_t p = 0; p < pieces.size(); ++p) {
    order[p] = p;
    for (const Polygon& polygon : pieces[p]) sizes[p] += Area(polygon);
  }
  std::stable_sort(
      order.begin(), order.end(), [&](size_t a, size_t b) { return sizes[a] > sizes[b]; });
  std::vector<PiecePlacement> placements(pieces.size());
  for (size_t p : order) {
    std::vector<Eigen::Vector2d> points;
    for (const Polygon& polygon : pieces[p])
      points.insert(points.end(), polygon.begin(), polygon.end());
    std::vector<Eigen::Vector2d> face_points;
    for (const Polygon& polygon : faces[p])
      face_points.insert(face_points.end(), polygon.begin(), polygon.end());
    std::vector<double> angles;
    const double angle = SmallestRectangle(points).angle * M_PI / 180;
    const double grown_angle = SmallestRectangle(face_points).angle * M_PI / 180;
    for (int k = 0; k < 8; ++k) angles.push_back(-angle + k * M_PI / 4);
    for (int k = 0; k < 4; ++k) angles.push_back(-grown_angle + k * M_PI / 2);
    // Per turn: the piece's raster (1 inside), its low corner (mm), and the raster grown by
    // the gap (padded by gap_px).
    struct Turn {
      Eigen::Matrix2d rotation;
      Eigen::Vector2d low;
      cv::Mat mask, grown;
    };
    std::vector<Turn> turns;
    for (const double turn_angle : angles) {
      Turn turn;
      turn.rotation = Eigen::Rotation2Dd(turn_angle).toRotationMatrix();
      Eigen::Vector2d low = Eigen::Vector2d::Constant(INFINITY), high = -low;
      for (const Eigen::Vector2d& x : points) {
        low = low.cwiseMin(turn.rotation * x);
        high = high.cwiseMax(turn.rotation * x);
      }
      turn.low = low - Eigen::Vector2d::Constant(kMmPerPx);
      const cv::Size size(static_cast<int>(std::ceil((high.x() - turn.low.x()) / kMmPerPx)) + 2,
                          static_cast<int>(std::ceil((high.y() - turn.low.y()) / kMmPerPx)) + 2);
      if (size.width > page_px.width || size.height > page_px.height) continue;
      turn.mask = cv::Mat::zeros(size, CV_8UC1);
      for (const Polygon& polygon : pieces[p]) {
        std::vector<cv::Point> pixels;
        for (const Eigen::Vector2d& x : polygon) {
          const Eigen::Vector2d q = (turn.rotation * x - turn.low) / kMmPerPx * 16;
          pixels.emplace_back(static_cast<int>(std::lround(q.x())),
                              static_cast<int>(std::lround(q.y())));
        }
        cv::fillConvexPoly(turn.mask, pixels, cv::Scalar(1), cv::LINE_8, 4);
      }
      cv::dilate(turn.mask, turn.mask, cv::Mat());  // no pixel of the piece left out
      cv::Mat padded;
      cv::copyMakeBorder(turn.mask, padded, gap_px, gap_px, gap_px, gap_px, cv::BORDER_CONSTANT, 0);
      cv::dilate(
          padded,
          padded,
          cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * gap_px + 1, 2 * gap_px + 1)));
      padded.convertTo(turn.grown, CV_32F);
      turns.push_back(std::move(turn));
    }
    CHECK(!turns.empty(), "a piece grown to fit the page fits it in some turn");
    bool placed = false;
    for (size_t page = 0; !placed; ++page) {
      if (page == pages.size()) {
        pages.push_back(
            cv::Mat::zeros(page_px.height + 2 * gap_px, page_px.width + 2 * gap_px, CV_32F));
      }
      // The topmost, then leftmost, free place over the turns.
      int best_turn = -1;
      cv::Point best;
      for (size_t t = 0; t < turns.size(); ++t) {
        cv::Mat overlap;
        cv::matchTemplate(pages[page], turns[t].grown, overlap, cv::TM_CCORR);
        const int last_row = best_turn < 0 ? overlap.rows - 1 : std::min(best.y, overlap.rows - 1);
        for (int y = 0; y <= last_row; ++y) {
          const float* row = overlap.ptr<float>(y);
          int x = 0;
          while (x < overlap.cols && row[x] > 0.5f) ++x;
          if (x == overlap.cols) continue;
          if (best_turn < 0 || y < best.y || x < best.x) {
            best_turn = static_cast<int>(t);
            best = {x, y};
          }
          break;
        }
      }
      if (best_turn < 0) continue;
      const Turn& turn = turns[best_turn];
      cv::Mat target =
          pages[page](cv::Rect(best.x + gap_px, best.y + gap_px, turn.mask.cols, turn.mask.rows));
      cv::Mat mask;
      turn.mask.convertTo(mask, CV_32F);
      cv::max(target, mask, target);
      placements[p].page = static_cast<int>(page);
      placements[p].rotation = turn.rotation;
      placements[p].offset = Eigen::Vector2d(best.x, best.y) * kMmPerPx - turn.low;
      placed = true;
    }
  }
  return placements;
}

}  // namespace

NetPages LayOutNetOnPages(const Polyhedron& body, const NetPagesOptions& options) {
  const int n = static_cast<int>(body.faces.size());
  const Eigen::Vector2d area = options.area_mm;
  const std::map<EdgeKey, std::vector<int>> faces_by_edge = FacesByEdge(body);

  // Pieces, one after the other: from every face not yet taken a piece is grown, and the one
  // with the most faces (then the smallest rectangle) is kept.
  const double mark_border = options.mark_mm + 1.5;  // a number pokes out of the outline
  std::vector<int> piece_of(n, -1);
  std::vector<Placement> placed(n);
  std::vector<Polygon> outlines(n);
  std::set<EdgeKey> folds;
  std::vector<Piece> pieces;
  for (;;) {
    std::optional<GrownPiece> best;
    for (int seed = 0; seed < n; ++seed) {
      if (piece_of[seed] >= 0) continue;
      GrownPiece piece =
          GrowPiece(body, faces_by_edge, piece_of, seed, options.tab_mm + mark_border, area);
      if (!best || piece.faces.size() > best->faces.size() ||
          (piece.faces.size() == best->faces.size() && piece.rectangle_mm2 < best->rectangle_mm2)) {
        best = std::move(piece);
      }
    }
    if (!best) break;
    for (size_t k = 0; k < best->faces.size(); ++k) {
      const int f = best->faces[k];
      piece_of[f] = static_cast<int>(pieces.size());
      placed[f] = best->placed[k];
      outlines[f] = best->outlines[k];
    }
    folds.insert(best->folds.begin(), best->folds.end());
    pieces.push_back({best->faces, {}});
  }

  // Cut edges: numbered, a tab on the first side where one fits, the number on both sides.
  struct PieceMark {
    int piece;
    int label;
    Eigen::Vector2d at;
    Eigen::Vector2d up;
  };
  struct PieceEdge {
    int piece;
    int label;
    Eigen::Vector2d a, b;
    bool has_tab = false;
  };
  std::vector<PieceEdge> edges;
  std::vector<PieceMark> marks;
  std::vector<std::pair<int, int>> tab_labels;  // per tab: piece, label
  int label = 0;
  for (const auto& [key, sides] : faces_by_edge) {
    CHECK(sides.size() == 2, "an edge of a closed body joins two faces");
    // The edge by name: clang 14 cannot capture a structured binding.
    auto ends = [&, edge = key](int f) {
      return std::make_pair(placed[f].Map(body.vertices[edge.first]),
                            placed[f].Map(body.vertices[edge.second]));
    };
    if (folds.count(key) > 0) {
      const auto [a, b] = ends(sides[0]);
      edges.push_back({piece_of[sides[0]], 0, a, b});
      continue;
    }
    ++label;
    // A slit: both sides in one piece, meeting at a vertex (the 12° gaps where a pentagon and
    // two hexagons would close round a vertex). It closes as the piece is folded; no tab fits.
    const auto [a0, b0] = ends(sides[0]);
    const auto [a1, b1] = ends(sides[1]);
    const bool slit = piece_of[sides[0]] == piece_of[sides[1]] &&
                      ((a0 - a1).norm() < 1e-6 || (b0 - b1).norm() < 1e-6);
    bool tabbed = slit;
    for (int f : sides) {
      const auto [a, b] = ends(f);
      const Eigen::Vector2d inside = Centre(outlines[f]);
      const Eigen::Vector2d out = Outward(a, b, inside);
      const int p = piece_of[f];
      std::vector<const Polygon*> others;
      for (int g : pieces[p].faces) others.push_back(&outlines[g]);
      for (const Polygon& t : pieces[p].tabs) others.push_back(&t);
      bool tab_here = false;
      for (const double depth : {options.tab_mm, options.tab_mm / 2}) {
        if (tabbed || (b - a).norm() <= 2 * depth + 1) continue;
        const Polygon tab = TabOutline(a, b, inside, depth);
        if (OverlapsAny(tab, others)) continue;
        pieces[p].tabs.push_back(tab);
        tab_labels.emplace_back(p, label);
        marks.push_back({p, label, 0.5 * (a + b) + 0.5 * depth * out, out});
        tabbed = tab_here = true;
      }
      edges.push_back({p, label, a, b, tab_here});
      if (!tab_here && !slit) {
        marks.push_back({p, label, 0.5 * (a + b) + options.mark_mm * out, out});
      }
    }
  }

  // Pieces onto pages by their shapes (PackPieces), marks' discs included.
  std::vector<std::vector<Polygon>> shapes(pieces.size()), face_shapes(pieces.size());
  for (size_t p = 0; p < pieces.size(); ++p) {
    for (int f : pieces[p].faces) shapes[p].push_back(outlines[f]);
    face_shapes[p] = shapes[p];
    for (const Polygon& t : pieces[p].tabs) shapes[p].push_back(t);
  }
  for (const PieceMark& m : marks)
    shapes[m.piece].push_back(MarkBox(m.at, mark_border - options.mark_mm));
  const std::vector<PiecePlacement> placements =
      PackPieces(shapes, face_shapes, area, options.gap_mm);
  std::vector<int> piece_page(pieces.size());
  int page_count = 0;
  for (size_t p = 0; p < pieces.size(); ++p) {
    piece_page[p] = placements[p].page;
    page_count = std::max(page_count, placements[p].page + 1);
  }

  NetPages pages;
  pages.page_count = page_count;
  pages.piece_count = static_cast<int>(pieces.size());
  auto to_page = [&](int p, const Eigen::Vector2d& x) -> Eigen::Vector2d {
    return placements[p].rotation * x + placements[p].offset;
  };
  for (int f = 0; f < n; ++f) {
    const int p = piece_of[f];
    Placement q;
    q.linear = placements[p].rotation * placed[f].linear;
    q.offset = to_page(p, placed[f].offset);
    pages.face_page.push_back(piece_page[p]);
    pages.faces.push_back(q);
    pages.outlines.push_back(FaceOutline(body, f, q));
  }
  for (const PieceEdge& e : edges) {
    pages.edges.push_back(
        {piece_page[e.piece], e.label, to_page(e.piece, e.a), to_page(e.piece, e.b), e.has_tab});
  }
  std::vector<size_t> next_tab(pieces.size(), 0);
  for (const auto& [p, tab_label] : tab_labels) {
    NetPages::Tab tab{piece_page[p], tab_label, {}};
    for (const Eigen::Vector2d& x : pieces[p].tabs[next_tab[p]++])
      tab.outline.push_back(to_page(p, x));
    pages.tabs.push_back(tab);
  }
  for (const PieceMark& m : marks) {
    const Eigen::Vector2d up = placements[m.piece].rotation * m.up;
    // The baseline runs so that the text's top (page -y before turning) points along `up`.
    pages.marks.push_back(
        {piece_page[m.piece], m.label, to_page(m.piece, m.at), std::atan2(up.x(), -up.y())});
  }
  return pages;
}

}  // namespace stereotrack::sim
