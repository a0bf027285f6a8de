// Sparse planes: PlanesPipeline (the pipeline of `stereotrack planes`): matched features on an
// unrectified pair, their triangulated points and the planes among them. Matches come as NumPy
// arrays (one row per match), planes as a list.

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "numpy_image.h"
#include "stereo_tracker.h"
#include "stereotrack/planes/planes_pipeline.h"

namespace stereotrack::python {
namespace {

using PlanesTracker = StereoTracker<PlanesPipeline>;

template <typename T, typename Get>
py::array_t<T> Column(const PlanesResult& r, Get get) {
  py::array_t<T> out(static_cast<py::ssize_t>(r.matches.size()));
  auto view = out.template mutable_unchecked<1>();
  for (size_t i = 0; i < r.matches.size(); ++i) view(i) = get(r.matches[i]);
  return out;
}

template <int Dims, typename Get>
py::array_t<double> Rows(const PlanesResult& r, Get get) {
  std::vector<Eigen::Matrix<double, Dims, 1>> rows;
  for (const StereoMatch& match : r.matches) rows.push_back(get(match));
  return ArrayFromPoints<Dims>(rows);
}

void BindResults(py::module_& m) {
  py::class_<FoundPlane>(m, "FoundPlane", "A plane found in a pair (rig frame, mm).")
      .def_readonly("id", &FoundPlane::id, "Stable while the plane is seen in consecutive pairs.")
      .def_readonly("plane", &FoundPlane::plane)
      .def_property_readonly("normal", [](const FoundPlane& p) { return p.plane.normal; })
      .def_property_readonly("d_mm", [](const FoundPlane& p) { return p.plane.d; })
      .def_readonly("inliers", &FoundPlane::inliers)
      .def_readonly("rms_mm", &FoundPlane::rms_mm)
      .def_property_readonly(
          "hull_mm",
          [](const FoundPlane& p) { return ArrayFromPoints<3>(p.hull_mm); },
          "Corners (Nx3) of the inliers' convex hull on the plane.")
      .def_readonly("area_mm2", &FoundPlane::area_mm2)
      .def_readonly("kind", &FoundPlane::kind, "floor, table, wall, ceiling or other.")
      .def("__repr__", [](const FoundPlane& p) {
        return fmt::format(
            "FoundPlane(id={}, {}, {} inliers, d={:.0f} mm)", p.id, p.kind, p.inliers, p.plane.d);
      });
  py::class_<PlanesResult>(m, "PlanesResult", "The matches and planes of one stereo pair.")
      .def_readonly("frame", &PlanesResult::frame)
      .def_readonly("time_s", &PlanesResult::time_s)
      .def_readonly("found", &PlanesResult::found, "At least one plane.")
      .def_readonly("message", &PlanesResult::message)
      .def_readonly("keypoints_left", &PlanesResult::keypoints_left)
      .def_readonly("keypoints_right", &PlanesResult::keypoints_right)
      .def_readonly("matching_sigma_px", &PlanesResult::matching_sigma_px)
      .def_readonly("planes", &PlanesResult::planes, "Largest first.")
      .def_property_readonly(
          "left_px",
          [](const PlanesResult& r) {
            return Rows<2>(r, [](const StereoMatch& s) { return s.left_px; });
          },
          "Matches' raw left pixels (Nx2).")
      .def_property_readonly("right_px",
                             [](const PlanesResult& r) {
                               return Rows<2>(r, [](const StereoMatch& s) { return s.right_px; });
                             })
      .def_property_readonly(
          "points_mm",
          [](const PlanesResult& r) {
            return Rows<3>(r, [](const StereoMatch& s) { return s.point_mm; });
          },
          "Triangulated points (Nx3, rig frame; meaningful where triangulated).")
      .def_property_readonly("triangulated",
                             [](const PlanesResult& r) {
                               return Column<bool>(
                                   r, [](const StereoMatch& s) { return s.triangulated; });
                             })
      .def_property_readonly("sigma_mm",
                             [](const PlanesResult& r) {
                               return Column<double>(
                                   r, [](const StereoMatch& s) { return s.sigma_mm; });
                             })
      .def_property_readonly(
          "hamming",
          [](const PlanesResult& r) {
            return Column<int>(r, [](const StereoMatch& s) { return s.hamming; });
          },
          "Descriptor distances; -1 for matches found by correlation.")
      .def_property_readonly(
          "plane_index",
          [](const PlanesResult& r) {
            return Column<int>(r, [](const StereoMatch& s) { return s.plane; });
          },
          "Index into planes per match, -1 for none.")
      .def_property_readonly(
          "epipolar_px",
          [](const PlanesResult& r) {
            return Column<double>(r, [](const StereoMatch& s) { return s.epipolar_px; });
          },
          "Each match's signed distance from its epipolar line (right image px, + below).")
      .def("__repr__", [](const PlanesResult& r) {
        return fmt::format("PlanesResult(frame={}, {} matches, {} planes)",
                           r.frame,
                           r.matches.size(),
                           r.planes.size());
      });
}

void BindPipeline(py::module_& m) {
  const PlanesOptions defaults;
  py::class_<PlanesTracker> pipeline(m,
                                     "PlanesPipeline",
                                     "The pipeline of `stereotrack planes`: binary features "
                                     "matched along epipolar bands, triangulated, planes by "
                                     "RANSAC, stable ids and classes.");
  pipeline.def(py::init([](const StereoRig& rig,
                           const std::string& method,
                           const std::string& triangulation,
                           int features,
                           double band_px,
                           double min_depth_mm,
                           double max_depth_mm,
                           int max_planes,
                           bool subpixel,
                           bool epipolar_search,
                           uint64_t seed,
                           bool photometric_links,
                           const Eigen::Vector3d& up,
                           bool rectified) {
                 PlanesOptions options;
                 options.triangulation = ParseTriangulationMethod(triangulation);
                 options.features.max_features = features;
                 options.band_px = band_px;
                 options.min_depth_mm = min_depth_mm;
                 options.max_depth_mm = max_depth_mm;
                 options.planes.max_planes = max_planes;
                 options.subpixel = subpixel;
                 options.epipolar_search = epipolar_search;
                 options.planes.seed = seed;
                 options.photometric_links = photometric_links;
                 options.labels.up = up;
                 options.rectified = rectified;
                 CheckKeywords(options);
                 return PlanesTracker([=] { return CreatePlanesPipeline(method, rig, options); });
               }),
               py::arg("rig"),
               py::kw_only(),
               py::arg("method") = "default",
               py::arg("triangulation") = "optimal",
               py::arg("features") = defaults.features.max_features,
               py::arg("band_px") = defaults.band_px,
               py::arg("min_depth_mm") = defaults.min_depth_mm,
               py::arg("max_depth_mm") = defaults.max_depth_mm,
               py::arg("max_planes") = defaults.planes.max_planes,
               py::arg("subpixel") = defaults.subpixel,
               py::arg("epipolar_search") = defaults.epipolar_search,
               py::arg("seed") = defaults.planes.seed,
               py::arg("photometric_links") = defaults.photometric_links,
               py::arg("up") = defaults.labels.up,
               py::arg("rectified") = defaults.rectified,
               "The options of `stereotrack planes` under the same names (--no-subpixel is "
               "subpixel=False; up as X, Y, Z in the rig frame).");
  DefineStereoProcess(pipeline, "PlanesResult");
}

}  // namespace

void BindPlanes(py::module_& m) {
  BindResults(m);
  BindPipeline(m);
}

}  // namespace stereotrack::python
