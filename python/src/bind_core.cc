// Cameras, rigs, their timing and rectification (core/), and triangulation of matched pixels.

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "bindings.h"
#include "numpy_image.h"
#include "poses.h"
#include "stereotrack/core/camera.h"
#include "stereotrack/core/rectification.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/estimate/plane.h"
#include "stereotrack/estimate/two_view_triangulation.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {

Eigen::Matrix4d MatrixFromPose(const Rigid3d& pose) {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  matrix.topRows<3>() = pose.ToMatrix();
  return matrix;
}

Rigid3d PoseFromMatrix(const Eigen::Matrix4d& matrix, const std::string& what) {
  const Eigen::Matrix3d rotation = matrix.topLeftCorner<3, 3>();
  const double off = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).norm();
  if (!(off < 1e-6) || !(rotation.determinant() > 0) ||
      !matrix.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw UsageError(fmt::format(
        "{}: expected a 4x4 rigid transform [R t; 0 0 0 1] with R a rotation (R^T R - I is "
        "{:.2g} off)",
        what,
        off));
  }
  return Rigid3d(rotation, matrix.topRightCorner<3, 1>().eval());
}

namespace {

template <int Dims>
std::vector<Eigen::Matrix<double, Dims, 1>> Fixed(const py::object& points, const char* what) {
  std::vector<Eigen::Matrix<double, Dims, 1>> out;
  for (const Eigen::VectorXd& p : PointsFromArray(points, Dims, what)) out.emplace_back(p);
  return out;
}

// Applies `f` to each point of an Nx`In` array, giving an Nx`Out` array.
template <int In, int Out, typename F>
py::array_t<double> Map(const py::object& points, const char* what, F f) {
  std::vector<Eigen::Matrix<double, Out, 1>> out;
  for (const auto& p : Fixed<In>(points, what)) out.push_back(f(p));
  return ArrayFromPoints<Out>(out);
}

// A Camera method on one raw pixel, over an Nx2 array of them.
template <int Out, typename Method>
auto OverPixels(Method method) {
  return [method](const Camera& c, const py::object& pixels) {
    return Map<2, Out>(pixels, "pixels", [&](const Eigen::Vector2d& p) { return (c.*method)(p); });
  };
}

// Matched raw pixels: two Nx2 arrays of one length.
std::pair<std::vector<Eigen::Vector2d>, std::vector<Eigen::Vector2d>> PixelPairs(
    const py::object& left, const py::object& right) {
  auto pairs = std::make_pair(Fixed<2>(left, "left_pixels"), Fixed<2>(right, "right_pixels"));
  if (pairs.first.size() != pairs.second.size()) {
    throw UsageError(
        fmt::format("right_pixels: expected as many points as left_pixels ({}), got {}",
                    pairs.first.size(),
                    pairs.second.size()));
  }
  return pairs;
}

void BindCamera(py::module_& m) {
  py::class_<Camera>(m,
                     "Camera",
                     "A calibrated camera: image size and OpenCV's pinhole model with its "
                     "distortion (k1 k2 p1 p2 k3, and k4 k5 k6 when rational). Operations work "
                     "on single points, as the pipelines undistort only what they found.")
      .def(py::init<int, int, const Camera::Params&>(),
           py::arg("width"),
           py::arg("height"),
           py::arg("params"),
           "params: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6.")
      .def_static(
          "from_opencv",
          [](const Eigen::Matrix3d& k, const std::vector<double>& dist, std::pair<int, int> size) {
            cv::Matx33d camera_matrix;
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) camera_matrix(r, c) = k(r, c);
            return Camera::FromOpenCv(
                camera_matrix, cv::Mat(dist, true).reshape(1, 1), {size.first, size.second});
          },
          py::arg("camera_matrix"),
          py::arg("distortion"),
          py::arg("image_size"),
          "From OpenCV's camera matrix K, its distortion vector (4, 5, 8, 12 or 14 "
          "coefficients) and the image size (width, height).")
      .def_property_readonly("width", &Camera::width)
      .def_property_readonly("height", &Camera::height)
      .def_property_readonly(
          "image_size",
          [](const Camera& c) { return std::make_pair(c.width(), c.height()); },
          "(width, height) in pixels.")
      .def_property_readonly("params", &Camera::params, "fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6.")
      .def_property_readonly(
          "camera_matrix",
          [](const Camera& c) {
            Eigen::Matrix3d k;
            const cv::Matx33d m = c.CameraMatrix();
            for (int r = 0; r < 3; ++r)
              for (int col = 0; col < 3; ++col) k(r, col) = m(r, col);
            return k;
          },
          "OpenCV's K.")
      .def_property_readonly(
          "distortion",
          [](const Camera& c) {
            const cv::Mat d = c.DistortionCoeffs();
            return std::vector<double>(d.begin<double>(), d.end<double>());
          },
          "OpenCV's distortion vector (k1 k2 p1 p2 k3, or 8 values when rational).")
      .def(
          "project",
          [](const Camera& c, const py::object& points) {
            return Map<3, 2>(points, "points", [&](const Eigen::Vector3d& p) {
              return p.z() > 0
                         ? c.Project(p)
                         : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
            });
          },
          py::arg("points"),
          "Pixels (Nx2) of points in the camera frame (Nx3, mm), as cv2.projectPoints; NaN "
          "for points not in front of the camera.")
      .def("undistort_points",
           OverPixels<2>(&Camera::UndistortPoint),
           py::arg("pixels"),
           "Normalised undistorted coordinates (X/Z, Y/Z) of raw pixels (Nx2), as "
           "cv2.undistortPoints without R and P, iterated to convergence.")
      .def("undistort_pixels",
           OverPixels<2>(&Camera::UndistortPixel),
           py::arg("pixels"),
           "The same points in ideal (distortion-free) pixels: K applied to undistort_points.")
      .def("unproject",
           OverPixels<3>(&Camera::Unproject),
           py::arg("pixels"),
           "Unit viewing rays (Nx3, camera frame) through raw pixels (Nx2).")
      .def("__repr__", [](const Camera& c) {
        return fmt::format("Camera({}x{}, fx={:.1f}, fy={:.1f}, cx={:.1f}, cy={:.1f}{})",
                           c.width(),
                           c.height(),
                           c.fx(),
                           c.fy(),
                           c.cx(),
                           c.cy(),
                           c.IsRational() ? ", rational" : "");
      });
}

void BindRig(py::module_& m) {
  py::class_<RigTiming>(m,
                        "RigTiming",
                        "When a rig's cameras expose: camera c exposes row v of a frame at "
                        "stamp_c + offset_c + v * readout_c / image_height (offset_left = 0, "
                        "offset_right = time_offset_s + clock_drift_ppm * 1e-6 * stamp_right).")
      .def(py::init([](double time_offset_s,
                       double readout_left_s,
                       double readout_right_s,
                       double clock_drift_ppm) {
             RigTiming timing{time_offset_s, readout_left_s, readout_right_s, clock_drift_ppm};
             timing.Check("RigTiming");
             return timing;
           }),
           py::arg("time_offset_s") = 0.0,
           py::arg("readout_left_s") = 0.0,
           py::arg("readout_right_s") = 0.0,
           py::arg("clock_drift_ppm") = 0.0)
      .def_readonly("time_offset_s",
                    &RigTiming::time_offset_s,
                    "The right camera's exposure minus the left's, for frames paired together "
                    "(s).")
      .def_readonly("readout_left_s", &RigTiming::readout_left_s, "Left rolling readout (s).")
      .def_readonly("readout_right_s", &RigTiming::readout_right_s, "Right rolling readout (s).")
      .def_readonly("clock_drift_ppm",
                    &RigTiming::clock_drift_ppm,
                    "The right clock's rate minus the left's (ppm): the offset grows with the "
                    "stamps.")
      .def_property_readonly("synchronised", &RigTiming::Synchronised)
      .def("__repr__", [](const RigTiming& t) {
        return fmt::format(
            "RigTiming(time_offset_s={}, readout_left_s={}, readout_right_s={}, "
            "clock_drift_ppm={})",
            t.time_offset_s,
            t.readout_left_s,
            t.readout_right_s,
            t.clock_drift_ppm);
      });

  py::class_<StereoRig>(m,
                        "StereoRig",
                        "Two calibrated cameras, the pose between them and when they expose. "
                        "The rig frame is the left camera's.")
      .def(py::init([](const Camera& left, const Camera& right, const Eigen::Matrix4d& pose) {
             return StereoRig(left, right, PoseFromMatrix(pose, "left_from_right"));
           }),
           py::arg("left"),
           py::arg("right"),
           py::arg("left_from_right"),
           "left_from_right: 4x4, the right camera's pose in the left's frame (mm).")
      .def_property_readonly("left", &StereoRig::left)
      .def_property_readonly("right", &StereoRig::right)
      .def_property_readonly("left_from_right",
                             [](const StereoRig& r) { return MatrixFromPose(r.left_from_right()); })
      .def_property_readonly(
          "right_from_left",
          [](const StereoRig& r) { return MatrixFromPose(r.right_from_left()); },
          "OpenCV's R, T (x_right = R x_left + T) as a 4x4 matrix.")
      .def_property_readonly("image_size",
                             [](const StereoRig& r) {
                               return std::make_pair(r.image_size().width, r.image_size().height);
                             })
      .def_property_readonly("baseline_mm", &StereoRig::BaselineMm)
      .def_property("timing",
                    &StereoRig::timing,
                    &StereoRig::set_timing,
                    "When the cameras expose; set a new RigTiming to change it (checked).")
      .def_property_readonly("essential_matrix", &StereoRig::EssentialMatrix)
      .def_property_readonly("fundamental_matrix",
                             &StereoRig::FundamentalMatrix,
                             "F for ideal (undistorted) pixels: F = K_r^-T E K_l^-1.")
      .def(
          "epipolar_distance_px",
          [](const StereoRig& r, const py::object& left, const py::object& right) {
            const auto [l, rr] = PixelPairs(left, right);
            std::vector<double> out;
            for (size_t i = 0; i < l.size(); ++i) out.push_back(r.EpipolarDistancePx(l[i], rr[i]));
            return py::array_t<double>(out.size(), out.data());
          },
          py::arg("left_pixels"),
          py::arg("right_pixels"),
          "Per raw pixel pair: both undistorted, the mean distance of each to the other's "
          "epipolar line (ideal pixels).")
      .def(
          "triangulate",
          [](const StereoRig& r,
             const py::object& left,
             const py::object& right,
             const std::string& method) {
            const TriangulationMethod how = ParseTriangulationMethod(method);
            const auto [l, rr] = PixelPairs(left, right);
            std::vector<Eigen::Vector3d> out;
            for (size_t i = 0; i < l.size(); ++i) {
              const std::optional<Eigen::Vector3d> p = Triangulate(how,
                                                                   r.left().UndistortPoint(l[i]),
                                                                   r.right().UndistortPoint(rr[i]),
                                                                   r.right_from_left());
              out.push_back(
                  p.value_or(Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())));
            }
            return ArrayFromPoints<3>(out);
          },
          py::arg("left_pixels"),
          py::arg("right_pixels"),
          py::arg("method") = "optimal",
          "Points (Nx3, rig frame, mm) from matched raw pixels (Nx2 each); method: optimal, "
          "midpoint, dlt or iterative-dlt (as `planes --triangulation`). NaN rows where the "
          "rays are parallel or the point lies behind a camera.")
      .def("__repr__", [](const StereoRig& r) {
        return fmt::format("StereoRig({}x{}, baseline {:.1f} mm{})",
                           r.image_size().width,
                           r.image_size().height,
                           r.BaselineMm(),
                           r.timing().Synchronised() ? "" : ", unsynchronised");
      });
}

Eigen::MatrixXd FromMatx(const double* values, int rows, int cols) {
  Eigen::MatrixXd out(rows, cols);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) out(r, c) = values[r * cols + c];
  return out;
}

std::tuple<int, int, int, int> FromRect(const cv::Rect& r) { return {r.x, r.y, r.width, r.height}; }

void BindRectification(py::module_& m) {
  py::class_<Rectification>(
      m, "Rectification", "cv2.stereoRectify's result (CALIB_ZERO_DISPARITY) for a rig.")
      .def_property_readonly("r1", [](const Rectification& r) { return FromMatx(r.r1.val, 3, 3); })
      .def_property_readonly("r2", [](const Rectification& r) { return FromMatx(r.r2.val, 3, 3); })
      .def_property_readonly("p1", [](const Rectification& r) { return FromMatx(r.p1.val, 3, 4); })
      .def_property_readonly("p2", [](const Rectification& r) { return FromMatx(r.p2.val, 3, 4); })
      .def_property_readonly("q", [](const Rectification& r) { return FromMatx(r.q.val, 4, 4); })
      .def_property_readonly(
          "image_size",
          [](const Rectification& r) { return std::make_pair(r.size.width, r.size.height); })
      .def_property_readonly(
          "valid_left",
          [](const Rectification& r) { return FromRect(r.valid_left); },
          "(x, y, width, height) of the all-valid rectangle.")
      .def_property_readonly("valid_right",
                             [](const Rectification& r) { return FromRect(r.valid_right); })
      .def_property_readonly("valid_area_fraction", &Rectification::ValidAreaFraction);

  m.def(
      "rectify",
      [](const StereoRig& rig, double alpha) {
        RectifyOptions options;
        options.alpha = alpha;
        return Rectify(rig, options);
      },
      py::arg("rig"),
      py::arg("alpha") = 0.0,
      "Rectifies the rig (cv2.stereoRectify, CALIB_ZERO_DISPARITY); alpha 0 keeps only valid "
      "pixels, 1 every source pixel.");
  m.def(
      "rectify_images",
      [](const StereoRig& rig, const py::object& left, const py::object& right, double alpha) {
        const BorrowedImage l = BorrowImage(left, "left");
        const BorrowedImage r = BorrowImage(right, "right");
        RectifyOptions options;
        options.alpha = alpha;
        cv::Mat out_left, out_right;
        {
          py::gil_scoped_release release;
          const Rectification rectification = Rectify(rig, options);
          const RectifyMaps maps = MakeRectifyMaps(rig, rectification);
          cv::remap(l.mat, out_left, maps.left_map1, maps.left_map2, cv::INTER_LINEAR);
          cv::remap(r.mat, out_right, maps.right_map1, maps.right_map2, cv::INTER_LINEAR);
        }
        return py::make_tuple(ArrayFromImage(out_left), ArrayFromImage(out_right));
      },
      py::arg("rig"),
      py::arg("left"),
      py::arg("right"),
      py::arg("alpha") = 0.0,
      "The rectified pair (left, right) of raw images.");
}

void BindPlane(py::module_& m) {
  py::class_<Plane>(m, "Plane", "A plane n . x + d = 0 (unit normal n, d in mm).")
      .def(py::init([](const Eigen::Vector3d& normal, double d) {
             if (!(normal.norm() > 0)) throw UsageError("Plane: the normal must not be zero");
             return Plane{normal.normalized(), d / normal.norm()};
           }),
           py::arg("normal"),
           py::arg("d"))
      .def_readonly("normal", &Plane::normal)
      .def_readonly("d", &Plane::d, "The offset (mm).")
      .def(
          "signed_distance",
          [](const Plane& p, const py::object& points) {
            std::vector<double> out;
            for (const auto& x : Fixed<3>(points, "points")) out.push_back(p.SignedDistance(x));
            return py::array_t<double>(out.size(), out.data());
          },
          py::arg("points"),
          "Signed distances (mm) of points (Nx3).")
      .def("__repr__", [](const Plane& p) {
        return fmt::format("Plane(normal=[{:.4f}, {:.4f}, {:.4f}], d={:.2f})",
                           p.normal.x(),
                           p.normal.y(),
                           p.normal.z(),
                           p.d);
      });
}

}  // namespace

void BindCore(py::module_& m) {
  BindPlane(m);
  BindCamera(m);
  BindRig(m);
  BindRectification(m);
}

}  // namespace stereotrack::python
