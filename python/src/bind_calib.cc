// Boards, corner detection and calibration: from detected corners (calibrate_camera,
// calibrate_rig) or from images as `stereotrack calibrate` does (calibrate).

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "calibrate/calibration_job.h"
#include "numpy_image.h"
#include "stereotrack/calib/board.h"
#include "stereotrack/calib/board_detector.h"
#include "stereotrack/calib/calibration.h"
#include "stereotrack/calib/coverage.h"
#include "stereotrack/calib/stereo_calibration.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {
namespace {

std::vector<CalibrationView> Views(const BoardSpec& board,
                                   const std::vector<BoardObservation>& observations,
                                   const char* side) {
  const std::vector<cv::Point3f> corners = board.CornerPositions();
  std::vector<CalibrationView> views;
  for (size_t i = 0; i < observations.size(); ++i) {
    if (!observations[i].found) continue;
    views.push_back(MakeView(fmt::format("{}view {}", side, i), corners, observations[i]));
  }
  return views;
}

MonoCalibrationOptions MonoOptions(bool rational_model, double max_view_error_px) {
  MonoCalibrationOptions options;
  options.rational_model = rational_model;
  options.max_view_error_px = max_view_error_px;
  CheckKeywords(options);
  return options;
}

void BindBoards(py::module_& m) {
  py::class_<BoardSpec>(m,
                        "Board",
                        "A calibration board as users type it: chessboard:COLSxROWS:SQUARE_MM "
                        "(inner corners) or charuco:SXxSY:SQUARE_MM:MARKER_MM:DICTIONARY.")
      .def(py::init(&ParseBoardSpec), py::arg("spec"))
      .def_property_readonly("inner_corners",
                             [](const BoardSpec& b) {
                               return std::make_pair(b.InnerCorners().width,
                                                     b.InnerCorners().height);
                             })
      .def_readonly("square_mm", &BoardSpec::square_mm)
      .def_property_readonly(
          "corner_positions",
          [](const BoardSpec& b) {
            std::vector<Eigen::Vector3d> points;
            for (const cv::Point3f& p : b.CornerPositions()) points.emplace_back(p.x, p.y, p.z);
            return ArrayFromPoints<3>(points);
          },
          "Board-frame positions (Nx3, mm) of every corner, by corner id.")
      .def("__str__", &BoardSpec::ToString)
      .def("__repr__", [](const BoardSpec& b) { return fmt::format("Board('{}')", b.ToString()); });

  py::class_<BoardObservation>(m, "BoardObservation", "A board's corners found in one image.")
      .def(py::init([](bool found, const std::vector<int>& ids, const py::object& pixels) {
             BoardObservation o;
             o.found = found;
             o.ids = ids;
             for (const Eigen::VectorXd& p : PointsFromArray(pixels, 2, "pixels")) {
               o.pixels.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]));
             }
             if (o.ids.size() != o.pixels.size()) {
               throw UsageError(fmt::format(
                   "BoardObservation: {} ids for {} pixels", o.ids.size(), o.pixels.size()));
             }
             return o;
           }),
           py::arg("found"),
           py::arg("ids"),
           py::arg("pixels"),
           "Corners found by other means: their ids (into Board.corner_positions) and pixels.")
      .def_readonly("found", &BoardObservation::found, "Enough corners to use the view.")
      .def_readonly("ids", &BoardObservation::ids)
      .def_property_readonly("pixels", [](const BoardObservation& o) {
        std::vector<Eigen::Vector2d> pixels;
        for (const cv::Point2f& p : o.pixels) pixels.emplace_back(p.x, p.y);
        return ArrayFromPoints<2>(pixels);
      });

  py::class_<BoardDetector>(m, "BoardDetector", "Finds a board's corners to subpixel precision.")
      .def(py::init([](const BoardSpec& board, int subpix_window) {
             BoardDetectorOptions options;
             options.subpix_window = subpix_window;
             CheckKeywords(options);
             return std::make_unique<BoardDetector>(board, options);
           }),
           py::arg("board"),
           py::kw_only(),
           py::arg("subpix_window") = BoardDetectorOptions().subpix_window)
      .def(
          "detect",
          [](const BoardDetector& d, const py::object& image) {
            const BorrowedImage borrowed = BorrowImage(image, "image");
            py::gil_scoped_release release;
            return d.Detect(borrowed.mat);
          },
          py::arg("image"));
}

void BindCalibration(py::module_& m) {
  py::class_<ViewReport>(m, "ViewReport", "One view's error in the calibration.")
      .def_readonly("name", &ViewReport::name)
      .def_readonly("rms_px", &ViewReport::rms_px)
      .def_readonly("num_points", &ViewReport::num_points)
      .def_readonly("rejected", &ViewReport::rejected);
  py::class_<MonoCalibration>(m,
                              "MonoCalibration",
                              "One camera calibrated from board views (Zhang's method): the "
                              "camera, its RMS error, each view's report.")
      .def_readonly("camera", &MonoCalibration::camera)
      .def_readonly("rms_px", &MonoCalibration::rms_px)
      .def_readonly("views", &MonoCalibration::views)
      .def_readonly("std_dev",
                    &MonoCalibration::std_dev,
                    "Standard deviations of fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6.");
  py::class_<StereoCalibration>(
      m,
      "StereoCalibration",
      "A stereo rig calibrated from board views: the rig, the stereo RMS and epipolar errors, each "
      "pair's report, and each camera's own calibration.")
      .def_readonly("rig", &StereoCalibration::rig)
      .def_readonly("rms_px", &StereoCalibration::rms_px)
      .def_readonly("epipolar_px", &StereoCalibration::epipolar_px)
      .def_readonly("views", &StereoCalibration::views)
      .def_readonly("left", &StereoCalibration::left)
      .def_readonly("right", &StereoCalibration::right);

  m.def(
      "calibrate_camera",
      [](const std::vector<BoardObservation>& observations,
         const BoardSpec& board,
         std::pair<int, int> image_size,
         bool rational_model,
         double max_view_error_px) {
        const std::vector<CalibrationView> views = Views(board, observations, "");
        const MonoCalibrationOptions options = MonoOptions(rational_model, max_view_error_px);
        py::gil_scoped_release release;
        return CalibrateMono(views, {image_size.first, image_size.second}, options);
      },
      py::arg("observations"),
      py::arg("board"),
      py::arg("image_size"),
      py::kw_only(),
      py::arg("rational_model") = false,
      py::arg("max_view_error_px") = MonoCalibrationOptions().max_view_error_px,
      "One camera from its board observations (those not found are left out); views worse "
      "than max_view_error_px are rejected, worst first.");
  m.def(
      "calibrate_rig",
      [](const std::vector<BoardObservation>& left,
         const std::vector<BoardObservation>& right,
         const BoardSpec& board,
         std::pair<int, int> image_size,
         bool rational_model,
         bool refine_intrinsics,
         double max_view_error_px) {
        if (left.size() != right.size()) {
          throw UsageError(fmt::format(
              "calibrate_rig: {} left observations for {} right ones (one per pair expected)",
              left.size(),
              right.size()));
        }
        const std::vector<cv::Point3f> corners = board.CornerPositions();
        std::vector<StereoCalibrationView> stereo;
        for (size_t i = 0; i < left.size(); ++i) {
          if (left[i].found && right[i].found) {
            stereo.push_back(MakeStereoView(fmt::format("pair {}", i), corners, left[i], right[i]));
          }
        }
        StereoCalibrationOptions options;
        options.mono = MonoOptions(rational_model, max_view_error_px);
        options.refine_intrinsics = refine_intrinsics;
        options.max_view_error_px = max_view_error_px;
        CheckKeywords(options);
        const auto left_views = Views(board, left, "left ");
        const auto right_views = Views(board, right, "right ");
        py::gil_scoped_release release;
        return CalibrateStereo(
            left_views, right_views, stereo, {image_size.first, image_size.second}, options);
      },
      py::arg("left_observations"),
      py::arg("right_observations"),
      py::arg("board"),
      py::arg("image_size"),
      py::kw_only(),
      py::arg("rational_model") = false,
      py::arg("refine_intrinsics") = false,
      py::arg("max_view_error_px") = StereoCalibrationOptions().max_view_error_px,
      "A stereo rig from the observations of each pair (left[i] with right[i]): each camera "
      "from all its views, then the pose from the views both saw.");
  m.def(
      "calibrate",
      [](const std::string& images,
         const std::string& left,
         const std::string& right,
         const std::string& list,
         const std::string& board,
         const std::string& out,
         const std::string& poses,
         const std::string& coverage,
         bool rational_model,
         bool time,
         bool rolling) {
        apps::CalibrationJob job;
        job.images = images;
        job.left = left;
        job.right = right;
        job.list = list;
        job.board = board;
        job.out = out;
        job.poses = poses;
        job.coverage = coverage;
        job.calibration.mono.rational_model = rational_model;
        job.time = time;
        job.rolling = rolling;
        job.Check();
        std::string summary;
        {
          py::gil_scoped_release release;
          summary = apps::RunCalibration(job).dump();
        }
        return DictFromJson(summary);
      },
      py::kw_only(),
      py::arg("images") = "",
      py::arg("left") = "",
      py::arg("right") = "",
      py::arg("list") = "",
      py::arg("board") = apps::CalibrationJob().board,
      py::arg("out") = "",
      py::arg("poses") = "",
      py::arg("coverage") = "",
      py::arg("rational_model") = false,
      py::arg("time") = false,
      py::arg("rolling") = false,
      "`stereotrack calibrate` from images: one camera (images) or a rig (left and right, or "
      "list: OpenCV's stereo image list); writes out (rig or camera file), poses and the "
      "coverage picture where named, and returns the summary that `calibrate --json` prints. "
      "time: left and right are a video of a moving board, and the rig's time offset is found "
      "too (rolling: each camera's readout too), as `calibrate --time [--rolling]`.");
  m.def(
      "corner_coverage",
      [](const std::vector<BoardObservation>& observations,
         const BoardSpec& board,
         std::pair<int, int> image_size,
         std::pair<int, int> cells) {
        const CoverageGrid grid = CornerCoverage(Views(board, observations, ""),
                                                 {},
                                                 {image_size.first, image_size.second},
                                                 {cells.first, cells.second});
        py::array_t<int> counts({grid.cells.height, grid.cells.width});
        std::copy(grid.counts.begin(), grid.counts.end(), counts.mutable_data());
        return counts;
      },
      py::arg("observations"),
      py::arg("board"),
      py::arg("image_size"),
      py::arg("cells") = std::make_pair(8, 6),
      "Corners per cell of a grid laid over the image (rows x cols array): poorly covered "
      "edges are the usual cause of a bad calibration.");
}

}  // namespace

void BindCalib(py::module_& m) {
  BindBoards(m);
  BindCalibration(m);
}

}  // namespace stereotrack::python
