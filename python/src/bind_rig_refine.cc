// A knocked rig corrected from natural features (`stereotrack rig refine`): the matches of a
// pair, the refinement over many pairs' matches, and a knocked rig to try it on.

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "numpy_image.h"
#include "stereotrack/calib/rig_matches.h"
#include "stereotrack/calib/rig_refinement.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {

void BindRigRefine(py::module_& m) {
  py::class_<RigRefinement>(m,
                            "RigRefinement",
                            "A rig re-estimated from matches: the right camera's turn and the "
                            "baseline's (deg) with standard deviations, the epipolar RMS before "
                            "and after, or why the matches could not determine it.")
      .def_readonly("refused", &RigRefinement::refused, "Empty where refined.")
      .def_readonly("rig", &RigRefinement::rig, "The refined rig (the input one if refused).")
      .def_readonly("rotation_deg",
                    &RigRefinement::rotation_deg,
                    "The right camera's turn about its own x, y, z axes.")
      .def_readonly("rotation_stddev_deg", &RigRefinement::rotation_stddev_deg)
      .def_readonly("direction_deg",
                    &RigRefinement::direction_deg,
                    "The baseline's turn: down, then forward (side-by-side rig).")
      .def_readonly("direction_stddev_deg", &RigRefinement::direction_stddev_deg)
      .def_readonly("focal_scale", &RigRefinement::focal_scale)
      .def_readonly("focal_scale_stddev", &RigRefinement::focal_scale_stddev)
      .def_readonly("epipolar_rms_before_px", &RigRefinement::epipolar_rms_before_px)
      .def_readonly("epipolar_rms_after_px", &RigRefinement::epipolar_rms_after_px)
      .def_readonly("views", &RigRefinement::views)
      .def_readonly("matches", &RigRefinement::matches)
      .def_readonly("inliers", &RigRefinement::inliers)
      .def_readonly("distances", &RigRefinement::distances)
      .def_readonly("distance_rms_before_mm", &RigRefinement::distance_rms_before_mm)
      .def_readonly("distance_rms_after_mm", &RigRefinement::distance_rms_after_mm)
      .def_readonly("held",
                    &RigRefinement::held,
                    "The parameters held at the input rig's (only_determined), as named in "
                    "`rig refine`'s output.")
      .def("__repr__", [](const RigRefinement& r) {
        return r.refused.empty()
                   ? fmt::format("RigRefinement({} matches, epipolar RMS {:.3f} -> {:.3f} px)",
                                 r.inliers,
                                 r.epipolar_rms_before_px,
                                 r.epipolar_rms_after_px)
                   : fmt::format("RigRefinement(refused: {})", r.refused);
      });

  m.def(
      "match_for_rig",
      [](const py::object& left, const py::object& right, const StereoRig& rig) {
        const BorrowedImage l = BorrowImage(left, "left"), r = BorrowImage(right, "right");
        std::vector<Eigen::Vector2d> lp, rp;
        for (const RigMatch& match : MatchForRig(l.mat, r.mat, rig, 0)) {
          lp.push_back(match.left_px);
          rp.push_back(match.right_px);
        }
        return py::make_tuple(ArrayFromPoints<2>(lp), ArrayFromPoints<2>(rp));
      },
      py::arg("left"),
      py::arg("right"),
      py::arg("rig"),
      "One pair's matches for refine_rig, as `rig refine` finds them: (left, right) raw pixels, "
      "Nx2 each.");
  m.def(
      "refine_rig",
      [](const StereoRig& rig,
         const py::object& left,
         const py::object& right,
         const std::vector<int>& views,
         bool focal,
         bool direction,
         bool only_determined,
         const std::vector<std::tuple<int, int, double>>& distances) {
        const std::vector<Eigen::VectorXd> l = PointsFromArray(left, 2, "left_pixels");
        const std::vector<Eigen::VectorXd> r = PointsFromArray(right, 2, "right_pixels");
        if (l.size() != r.size() || l.size() != views.size()) {
          throw UsageError(fmt::format(
              "refine_rig: {} left pixels, {} right pixels and {} views; expected as many of each",
              l.size(),
              r.size(),
              views.size()));
        }
        std::vector<RigMatch> matches;
        for (size_t i = 0; i < l.size(); ++i) matches.push_back({l[i], r[i], views[i]});
        RigRefinementOptions options;
        options.focal = focal;
        options.direction = direction;
        options.only_determined = only_determined;
        std::vector<RigDistance> known;
        for (const auto& [first, second, mm] : distances) known.push_back({first, second, mm});
        return RefineRig(rig, matches, options, known);
      },
      py::arg("rig"),
      py::arg("left_pixels"),
      py::arg("right_pixels"),
      py::arg("views"),
      py::kw_only(),
      py::arg("focal") = false,
      py::arg("direction") = true,
      py::arg("only_determined") = false,
      py::arg("distances") = std::vector<std::tuple<int, int, double>>(),
      "The rig's right camera rotation and baseline direction (and with focal its focal length) "
      "re-estimated from raw pixel matches (Nx2 each) and the view (pair) each came from, as "
      "`stereotrack rig refine` does (direction=False: the rotation alone). Refusals come back in "
      "`refused`; with only_determined, "
      "the parameters the matches leave undetermined are held at the input's (`held`) and the "
      "rest refined. distances: (i, j, mm), matches i and j known to lie mm apart (a pen's band "
      "edges), which give the turn that moves points in depth.");
  m.def("turn_right_camera",
        &TurnRightCamera,
        py::arg("rig"),
        py::arg("turn_deg"),
        py::arg("focal_scale") = 1.0,
        "The rig with its right camera turned about its own centre (a rotation vector in its "
        "frame, deg) and its focal length scaled: a knocked rig.");
  m.def("right_rotation_difference_deg",
        &RightRotationDifferenceDeg,
        py::arg("a"),
        py::arg("b"),
        "The rotation (deg) between two rigs' right cameras.");
}

}  // namespace stereotrack::python
