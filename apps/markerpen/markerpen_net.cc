#include "markerpen/markerpen_net.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/markerpen/polyhedron_net.h"
#include "stereotrack/util/error.h"

namespace stereotrack::apps {
namespace {

sim::Polyhedron Body(const NetArgs& args) {
  if (args.polyhedron == "truncated-icosahedron") return sim::TruncatedIcosahedron(args.edge_mm);
  if (args.polyhedron == "dodecahedron") return sim::Dodecahedron(args.edge_mm);
  if (args.polyhedron == "cube") return sim::Cube(args.edge_mm);
  throw UsageError(fmt::format(
      "--polyhedron {}: expected truncated-icosahedron, dodecahedron or cube", args.polyhedron));
}

std::string Polygon(const std::vector<Eigen::Vector2d>& points, const std::string& style) {
  std::string text = "<polygon points=\"";
  for (const Eigen::Vector2d& p : points) text += fmt::format("{:.3f},{:.3f} ", p.x(), p.y());
  return text + "\" " + style + "/>\n";
}

}  // namespace

void RunNet(const NetArgs& args) {
  if (args.svg.empty() && args.model.empty()) {
    throw UsageError("markerpen net: give --svg FILE and/or --model FILE");
  }
  const sim::Polyhedron body = Body(args);
  double smallest_inradius = INFINITY;
  for (size_t f = 0; f < body.faces.size(); ++f) {
    smallest_inradius = std::min(smallest_inradius, body.Inradius(static_cast<int>(f)));
  }
  sim::MarkerPenSceneOptions options;
  options.edge_mm = args.edge_mm;
  options.shaft_length_mm = args.shaft_length_mm;
  options.marker_length_mm = args.marker_mm > 0 ? args.marker_mm
                             : args.polyhedron == "truncated-icosahedron"
                                 ? 22.0 * args.edge_mm / 25.0
                                 : std::floor(10 * 0.9 * std::sqrt(2.0) * smallest_inradius) / 10;
  if (options.marker_length_mm / std::sqrt(2.0) > smallest_inradius) {
    throw UsageError(fmt::format(
        "--marker-mm {}: a marker that size does not fit on a face of this body (at most {:.1f} "
        "mm with {} mm edges)",
        options.marker_length_mm,
        std::sqrt(2.0) * smallest_inradius,
        args.edge_mm));
  }
  sim::MarkerLayout layout = sim::NominalLayout(body, options);
  layout.dictionary = args.dictionary;
  const ArucoDetector detector(args.dictionary);
  if (!args.model.empty()) {
    WriteMarkerPenFile(args.model, layout.Model(), [&](cv::FileStorage& fs) {
      fs << "polyhedron" << args.polyhedron << "edge_mm" << args.edge_mm << "shaft_face"
         << layout.shaft_face;
    });
  }
  if (!args.svg.empty()) {
    const sim::PolyhedronNet net = UnfoldPolyhedron(body, 10);
    const double height = net.size.y() + 20;  // room for the scale bar
    std::string svg = fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.2f}mm\" height=\"{1:.2f}mm\" "
        "viewBox=\"0 0 {0:.2f} {1:.2f}\">\n"
        "<!-- stereotrack markerpen net: {2}, {3} mm edges, {4} mm markers ({5}); print at 100 "
        "%; {6} -->\n",
        net.size.x(),
        height,
        args.polyhedron,
        args.edge_mm,
        options.marker_length_mm,
        args.dictionary,
        net.joined ? "cut along the outline, fold along the inner edges"
                   : "cut out each face and glue it on the body");
    for (size_t f = 0; f < body.faces.size(); ++f) {
      svg += Polygon(net.outlines[f], "fill=\"none\" stroke=\"black\" stroke-width=\"0.15\"");
    }
    for (size_t m = 0; m < layout.ids.size(); ++m) {
      const sim::PolyhedronNet::Placement& place = net.faces[layout.faces[m]];
      const cv::Mat bits = detector.MarkerBits(layout.ids[m]);
      const int cells = bits.rows;
      const Eigen::Vector2d c0 = place.Map(layout.corners[m][0]);
      const Eigen::Vector2d dx = (place.Map(layout.corners[m][1]) - c0) / cells;
      const Eigen::Vector2d dy = (place.Map(layout.corners[m][3]) - c0) / cells;
      for (int r = 0; r < cells; ++r) {
        for (int c = 0; c < cells; ++c) {
          if (bits.at<uint8_t>(r, c) != 0) continue;  // white: the paper
          const Eigen::Vector2d o = c0 + c * dx + r * dy;
          // A hair larger than the cell, so neighbouring black cells print without seams.
          svg += Polygon({o - 0.01 * (dx + dy),
                          o + 1.01 * dx - 0.01 * dy,
                          o + 1.01 * (dx + dy),
                          o - 0.01 * dx + 1.01 * dy},
                         "fill=\"black\"");
        }
      }
    }
    const Eigen::Vector2d shaft =
        net.faces[layout.shaft_face].Map(body.faces[layout.shaft_face].centre);
    svg += fmt::format(
        "<text x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"3\" text-anchor=\"middle\">shaft</text>\n",
        shaft.x(),
        shaft.y());
    svg += fmt::format(
        "<line x1=\"10\" y1=\"{0:.2f}\" x2=\"110\" y2=\"{0:.2f}\" stroke=\"black\" "
        "stroke-width=\"0.5\"/>\n<text x=\"10\" y=\"{1:.2f}\" font-size=\"4\">100 mm</text>\n",
        net.size.y() + 10,
        net.size.y() + 16);
    svg += "</svg>\n";
    WriteTextFile(args.svg, svg);
  }
  std::cout << fmt::format("{} with {} markers of {} mm ({}){}{}\n",
                           args.polyhedron,
                           layout.ids.size(),
                           options.marker_length_mm,
                           args.dictionary,
                           args.svg.empty() ? "" : "; wrote " + args.svg,
                           args.model.empty() ? "" : "; wrote " + args.model);
}

}  // namespace stereotrack::apps
