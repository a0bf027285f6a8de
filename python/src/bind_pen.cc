// The stereo pen: pen.yaml, PenTracker (the pipeline of `stereotrack pen`, default or baseline)
// and WritingSurface (pen-down, altitude, azimuth and strokes from the tracked tips).

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "stereo_tracker.h"
#include "stereotrack/pen/pen_file.h"
#include "stereotrack/pen/pen_pipeline.h"
#include "stereotrack/pen/writing_surface.h"

namespace stereotrack::python {
namespace {

using PenTracker = StereoTracker<PenPipeline>;

void BindPenDescription(py::module_& m) {
  py::class_<PenDescription>(m,
                             "PenDescription",
                             "The stereo pen as pen.yaml describes it: its diameter, the green "
                             "and yellow bands' edges from the tip (mm) and a tip correction.")
      .def(py::init<>())
      .def_readwrite("diameter_mm", &PenDescription::diameter_mm)
      .def_readwrite("green_start_mm", &PenDescription::green_start_mm)
      .def_readwrite("green_end_mm", &PenDescription::green_end_mm)
      .def_readwrite("yellow_start_mm", &PenDescription::yellow_start_mm)
      .def_readwrite("yellow_end_mm", &PenDescription::yellow_end_mm)
      .def_readwrite("tip_offset_mm", &PenDescription::tip_offset_mm)
      .def("__repr__", [](const PenDescription& p) {
        return fmt::format("PenDescription(diameter_mm={}, green {}-{} mm, yellow {}-{} mm)",
                           p.diameter_mm,
                           p.green_start_mm,
                           p.green_end_mm,
                           p.yellow_start_mm,
                           p.yellow_end_mm);
      });
  m.def("read_pen", &ReadPenFile, py::arg("path"), "Reads a pen.yaml.");
  m.def("write_pen", &WritePenFile, py::arg("path"), py::arg("pen"), "Writes a pen.yaml.");
}

void BindPenResult(py::module_& m) {
  py::class_<PenResult>(m, "PenResult", "The pen in one stereo frame (rig frame, mm).")
      .def_readonly("frame", &PenResult::frame)
      .def_readonly("time_s", &PenResult::time_s)
      .def_readonly("found", &PenResult::found)
      .def_readonly("message", &PenResult::message, "Why not found (empty when found).")
      .def_readonly("tip_mm", &PenResult::tip_mm, "The tip in the rig (left camera) frame.")
      .def_readonly("axis", &PenResult::axis, "Unit axis from the tip towards the back end.")
      .def_readonly("tip_spread_mm",
                    &PenResult::tip_spread_mm,
                    "RMS of the per-edge tip estimates about their mean.")
      .def_readonly("edges_used", &PenResult::edges_used)
      .def_readonly("stereo_disagreement_mm",
                    &PenResult::stereo_disagreement_mm,
                    "Left/right disagreement of the tip along the axis.")
      .def_readonly("acquired", &PenResult::acquired, "The whole frame was searched.")
      .def_readonly("measured_in_both",
                    &PenResult::measured_in_both,
                    "Both images measured the one pen (found or not): tip_px_by_view holds.")
      .def_property_readonly(
          "tip_px_by_view",
          [](const PenResult& r) {
            return py::make_tuple(r.tip_px_by_view[0], r.tip_px_by_view[1]);
          },
          "The tip where each image alone puts it, in that image (raw px; left, right): a match "
          "for the rig's epipolar health.")
      .def_property_readonly(
          "edge_px_by_view",
          [](const PenResult& r) {
            py::list edges;
            for (const PenEdgePixels& e : r.edge_px_by_view) {
              edges.append(py::make_tuple(e.edge, e.left_px, e.right_px));
            }
            return edges;
          },
          "Each band edge both images measured, on the axis where each image alone puts it "
          "(list of (edge, left, right): edge 0-3 from the tip, raw px): matches for refine_rig "
          "off "
          "the writing surface.")
      .def("__repr__", [](const PenResult& r) {
        if (!r.found) return fmt::format("PenResult(frame={}, not found: {})", r.frame, r.message);
        return fmt::format("PenResult(frame={}, tip_mm=[{:.2f}, {:.2f}, {:.2f}])",
                           r.frame,
                           r.tip_mm.x(),
                           r.tip_mm.y(),
                           r.tip_mm.z());
      });
}

void BindPenTracker(py::module_& m) {
  py::class_<PenTracker> tracker(m,
                                 "PenTracker",
                                 "The pipeline of `stereotrack pen`: the pen's tip and axis in "
                                 "each stereo frame. Feed the results to a WritingSurface for "
                                 "pen-down, tilt and strokes.");
  tracker.def(
      py::init(
          [](const StereoRig& rig, std::optional<PenDescription> pen, const std::string& method) {
            const PenDescription description = pen.value_or(PenDescription());
            // The tracker makes its first pipeline now: a bad method is refused here.
            return PenTracker([=] { return CreatePenPipeline(method, rig, description); });
          }),
      py::arg("rig"),
      py::arg("pen") = py::none(),
      py::kw_only(),
      py::arg("method") = "default",
      "pen: the PenDescription (read_pen), default: the default pen; method: default "
      "or baseline (the reference algorithm), as `pen --method`.");
  DefineStereoProcess(tracker, "PenResult");
}

void BindWritingSurface(py::module_& m) {
  py::class_<HandwritingRow>(m,
                             "HandwritingRow",
                             "A tracked frame on the writing surface: pen-down, height, "
                             "altitude and azimuth (degrees), stroke number and the tip in the "
                             "surface's x, y (mm).")
      .def_readonly("pen", &HandwritingRow::pen)
      .def_readonly("surface_known", &HandwritingRow::surface_known)
      .def_readonly("height_mm", &HandwritingRow::height_mm)
      .def_readonly("altitude_deg", &HandwritingRow::altitude_deg)
      .def_readonly("azimuth_deg", &HandwritingRow::azimuth_deg)
      .def_readonly("pen_down", &HandwritingRow::pen_down)
      .def_readonly("stroke", &HandwritingRow::stroke, "From 0 while the pen is down, else -1.")
      .def_readonly("on_surface_mm", &HandwritingRow::on_surface_mm)
      .def("__repr__", [](const HandwritingRow& r) {
        return fmt::format(
            "HandwritingRow(frame={}, pen_down={}, stroke={})", r.pen.frame, r.pen_down, r.stroke);
      });
  py::class_<WritingSurface>(m,
                             "WritingSurface",
                             "Turns PenResults into handwriting: the plane the tip keeps "
                             "returning to (or a known one), pen-down with hysteresis, tilt. Rows "
                             "are held back until the plane is known, then released in order; "
                             "flush() releases the rest at the end.")
      .def(py::init([](std::optional<Plane> plane, double down_mm, double up_mm, int min_points) {
             WritingSurfaceOptions options;
             options.fixed_plane = plane;
             options.down_mm = down_mm;
             options.up_mm = up_mm;
             options.min_points = min_points;
             CheckKeywords(options);
             return WritingSurface(options);
           }),
           py::kw_only(),
           py::arg("plane") = py::none(),
           py::arg("down_mm") = WritingSurfaceOptions().down_mm,
           py::arg("up_mm") = WritingSurfaceOptions().up_mm,
           py::arg("min_points") = WritingSurfaceOptions().min_points,
           "plane: a known surface (rig frame), else fitted to the tips; pen-down below down_mm "
           "and up above up_mm over it; min_points tips before the plane is fitted.")
      .def("add", &WritingSurface::Add, py::arg("result"), "The rows ready (possibly none).")
      .def("flush", &WritingSurface::Flush, "Every row still held.")
      .def_property_readonly("plane", &WritingSurface::plane, "The surface, None until known.")
      .def_property_readonly("why_no_plane", &WritingSurface::WhyNoPlane);
}

}  // namespace

void BindPen(py::module_& m) {
  BindPenDescription(m);
  BindPenResult(m);
  BindPenTracker(m);
  BindWritingSurface(m);
}

}  // namespace stereotrack::python
