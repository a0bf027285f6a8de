#include "stereotrack/markerpen/net_drawing.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

#include "stereotrack/util/error.h"

namespace stereotrack {
namespace {

using Shape = viz::VectorSheet::Shape;
using Text = viz::VectorSheet::Text;

constexpr double kCutMm = 0.2;
constexpr double kFoldDashMm = 1.5;
constexpr double kFoldGrey = 0.35;
constexpr double kTabGrey = 0.88;

Shape Line(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width, double dash = 0) {
  Shape line;
  line.points = {a, b};
  line.closed = false;
  line.stroke_mm = width;
  line.stroke_grey = dash > 0 ? kFoldGrey : 0;
  line.dash_mm = dash;
  return line;
}

// The markers' black cells, each a hair larger than its cell so that neighbouring black cells
// print without seams; and the shaft face's name.
void DrawMarkers(const sim::Polyhedron& body,
                 const sim::MarkerLayout& layout,
                 const ArucoDetector& detector,
                 const std::vector<sim::PolyhedronNet::Placement>& faces,
                 const std::vector<int>& face_page,
                 std::vector<viz::VectorSheet>& sheets) {
  for (size_t m = 0; m < layout.ids.size(); ++m) {
    const int face = layout.faces[m];
    const sim::PolyhedronNet::Placement& place = faces[face];
    const cv::Mat bits = detector.MarkerBits(layout.ids[m]);
    const int cells = bits.rows;
    const Eigen::Vector2d c0 = place.Map(layout.corners[m][0]);
    const Eigen::Vector2d dx = (place.Map(layout.corners[m][1]) - c0) / cells;
    const Eigen::Vector2d dy = (place.Map(layout.corners[m][3]) - c0) / cells;
    for (int r = 0; r < cells; ++r) {
      for (int c = 0; c < cells; ++c) {
        if (bits.at<uint8_t>(r, c) != 0) continue;  // white: the paper
        const Eigen::Vector2d o = c0 + c * dx + r * dy;
        Shape cell;
        cell.points = {o - 0.01 * (dx + dy),
                       o + 1.01 * dx - 0.01 * dy,
                       o + 1.01 * (dx + dy),
                       o - 0.01 * dx + 1.01 * dy};
        cell.fill_grey = 0;
        sheets[face_page[face]].shapes.push_back(cell);
      }
    }
  }
  const int shaft = layout.shaft_face;
  Text name;
  name.at = faces[shaft].Map(body.faces[shaft].centre);
  name.size_mm = 3;
  name.centred = true;
  name.text = "shaft";
  sheets[face_page[shaft]].texts.push_back(name);
}

// A bar of kScaleBarMm with a tick every 10 mm, its left end at `at`, and its length written.
void DrawScaleBar(const Eigen::Vector2d& at, viz::VectorSheet& sheet) {
  sheet.shapes.push_back(Line(at, at + Eigen::Vector2d(kScaleBarMm, 0), 0.5));
  for (int k = 0; k <= 10; ++k) {
    const Eigen::Vector2d x = at + Eigen::Vector2d(k * kScaleBarMm / 10, 0);
    sheet.shapes.push_back(Line(x, x - Eigen::Vector2d(0, k % 5 == 0 ? 3 : 1.5), 0.2));
  }
  Text label;
  label.at = at + Eigen::Vector2d(kScaleBarMm + 3, 1);
  label.size_mm = 3;
  label.text = fmt::format("{:g} mm", kScaleBarMm);
  sheet.texts.push_back(label);
}

}  // namespace

Eigen::Vector2d PaperSize::PrintableArea() const {
  return size_mm - Eigen::Vector2d(2 * margin_mm, 2 * margin_mm + caption_mm);
}

PaperSize PaperByName(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) {
    return static_cast<char>(std::tolower(c));
  });
  if (lower == "a4") return {"a4", Eigen::Vector2d(210, 297)};
  if (lower == "letter") return {"letter", Eigen::Vector2d(215.9, 279.4)};
  ThrowError("--paper {}: expected a4 or letter", name);
}

viz::VectorSheet DrawNetSheet(const sim::Polyhedron& body,
                              const sim::MarkerLayout& layout,
                              const ArucoDetector& detector,
                              const sim::PolyhedronNet& net) {
  std::vector<viz::VectorSheet> sheet(1);
  sheet[0].size_mm = net.size + Eigen::Vector2d(0, 20);  // room for the scale bar
  for (const std::vector<Eigen::Vector2d>& outline : net.outlines) {
    Shape face;
    face.points = outline;
    face.stroke_mm = 0.15;
    sheet[0].shapes.push_back(face);
  }
  DrawMarkers(body, layout, detector, net.faces, std::vector<int>(net.faces.size(), 0), sheet);
  DrawScaleBar(Eigen::Vector2d(10, net.size.y() + 10), sheet[0]);
  return sheet[0];
}

std::vector<viz::VectorSheet> DrawNetPages(const sim::Polyhedron& body,
                                           const sim::MarkerLayout& layout,
                                           const ArucoDetector& detector,
                                           const sim::NetPages& pages,
                                           const PaperSize& paper,
                                           const std::string& caption) {
  std::vector<viz::VectorSheet> sheets(pages.page_count);
  for (viz::VectorSheet& sheet : sheets) sheet.size_mm = paper.size_mm;
  // The layout's coordinates start at the printable area's corner.
  const Eigen::Vector2d origin = Eigen::Vector2d::Constant(paper.margin_mm);
  std::vector<sim::PolyhedronNet::Placement> faces = pages.faces;
  for (sim::PolyhedronNet::Placement& face : faces) face.offset += origin;
  for (const sim::NetPages::Tab& tab : pages.tabs) {
    Shape fill;
    for (const Eigen::Vector2d& p : tab.outline) fill.points.push_back(p + origin);
    fill.fill_grey = kTabGrey;
    sheets[tab.page].shapes.push_back(fill);
    // Its three free sides are cut; the fourth, on the face, is a fold (drawn with the edges).
    Shape cut = fill;
    cut.points = {fill.points[1], fill.points[2], fill.points[3], fill.points[0]};
    cut.closed = false;
    cut.fill_grey = -1;
    cut.stroke_mm = kCutMm;
    sheets[tab.page].shapes.push_back(cut);
  }
  for (const sim::NetPages::Edge& edge : pages.edges) {
    const bool fold = edge.label == 0 || edge.has_tab;
    sheets[edge.page].shapes.push_back(
        Line(edge.a + origin, edge.b + origin, kCutMm, fold ? kFoldDashMm : 0));
  }
  for (const sim::NetPages::Mark& mark : pages.marks) {
    Text number;
    number.at = mark.at + origin;
    number.size_mm = 2.5;
    number.angle_rad = mark.angle_rad;
    number.centred = true;
    number.text = std::to_string(mark.label);
    sheets[mark.page].texts.push_back(number);
  }
  DrawMarkers(body, layout, detector, faces, pages.face_page, sheets);
  for (int k = 0; k < pages.page_count; ++k) {
    viz::VectorSheet& sheet = sheets[k];
    const double top = paper.size_mm.y() - paper.margin_mm - paper.caption_mm;
    Text title;
    title.at = Eigen::Vector2d(paper.margin_mm, top + 6);
    title.size_mm = 3.2;
    title.text = fmt::format("{}  -  page {} of {}", caption, k + 1, pages.page_count);
    sheet.texts.push_back(title);
    for (const char* line : {"Print at 100 % (no fit to page), then check the bar below. Cut "
                             "along solid lines, fold along dashed ones,",
                             "and glue each grey tab under the edge that carries its number."}) {
      Text how = sheet.texts.back();
      how.at.y() += 4.5;
      how.size_mm = 2.6;
      how.text = line;
      sheet.texts.push_back(how);
    }
    DrawScaleBar(Eigen::Vector2d(paper.margin_mm, top + 20), sheet);
  }
  return sheets;
}

}  // namespace stereotrack
