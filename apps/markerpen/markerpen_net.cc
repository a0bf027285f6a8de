#include "markerpen/markerpen_net.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "stereotrack/detect/aruco.h"
#include "stereotrack/io/atomic_file.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/markerpen/markerpen_scene.h"
#include "stereotrack/markerpen/net_drawing.h"
#include "stereotrack/markerpen/net_pages.h"
#include "stereotrack/markerpen/polyhedron_net.h"
#include "stereotrack/util/error.h"
#include "stereotrack/viz/vector_sheet.h"

namespace stereotrack::apps {
namespace {

sim::Polyhedron Body(const NetArgs& args) {
  if (args.polyhedron == "truncated-icosahedron") return sim::TruncatedIcosahedron(args.edge_mm);
  if (args.polyhedron == "dodecahedron") return sim::Dodecahedron(args.edge_mm);
  if (args.polyhedron == "cube") return sim::Cube(args.edge_mm);
  throw UsageError(fmt::format(
      "--polyhedron {}: expected truncated-icosahedron, dodecahedron or cube", args.polyhedron));
}

}  // namespace

void RunNet(const NetArgs& args) {
  if (args.svg.empty() && args.pdf.empty() && args.model.empty()) {
    throw UsageError("markerpen net: give --svg FILE, --pdf FILE and/or --model FILE");
  }
  const PaperSize paper = PaperByName(args.paper);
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
  const std::string caption = fmt::format(
      "stereotrack markerpen net: {}, {:g} mm edges, {:g} mm "
      "markers ({})",
      args.polyhedron,
      args.edge_mm,
      options.marker_length_mm,
      args.dictionary);
  if (!args.svg.empty()) {
    const sim::PolyhedronNet net = UnfoldPolyhedron(body, 10);
    const std::string comment = caption + "; print at 100 %; " +
                                (net.joined ? "cut along the outline, fold along the inner edges"
                                            : "cut out each face and glue it on the body");
    WriteTextFile(args.svg, viz::SheetSvg(DrawNetSheet(body, layout, detector, net), comment));
  }
  std::string pages_written;
  if (!args.pdf.empty()) {
    sim::NetPagesOptions pages_options;
    pages_options.area_mm = paper.PrintableArea();
    const sim::NetPages pages = LayOutNetOnPages(body, pages_options);
    viz::WriteSheetsPdf(args.pdf, DrawNetPages(body, layout, detector, pages, paper, caption));
    pages_written = fmt::format("; wrote {} ({} {} page{}, {} piece{})",
                                args.pdf,
                                pages.page_count,
                                paper.name == "a4" ? "A4" : "Letter",
                                pages.page_count == 1 ? "" : "s",
                                pages.piece_count,
                                pages.piece_count == 1 ? "" : "s");
  }
  std::cout << fmt::format("{} with {} markers of {} mm ({}){}{}{}\n",
                           args.polyhedron,
                           layout.ids.size(),
                           options.marker_length_mm,
                           args.dictionary,
                           args.svg.empty() ? "" : "; wrote " + args.svg,
                           pages_written,
                           args.model.empty() ? "" : "; wrote " + args.model);
}

}  // namespace stereotrack::apps
