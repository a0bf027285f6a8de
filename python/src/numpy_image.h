#pragma once

// Images and point lists between NumPy and the library. An image is an HxWx3 (BGR, as
// cv2.imread gives) or HxW uint8 array; one whose rows are each contiguous is wrapped as a
// cv::Mat header over its own buffer, without a copy (any other layout is copied once into a
// contiguous one). Images handed to Python share the cv::Mat's pixels (the array keeps them
// alive). Point lists are Nx2 / Nx3 float64 arrays (a single point may be given flat).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace stereotrack::python {

namespace py = pybind11;

// An image borrowed from Python: `mat` points into `array`, which must outlive it.
struct BorrowedImage {
  py::object array;
  cv::Mat mat;
};

// `what` names the argument in messages ("left"). None gives an empty image (an unpaired
// frame). Throws UsageError for another dtype or shape.
BorrowedImage BorrowImage(const py::object& image, const std::string& what);

// The image as a NumPy array sharing its pixels (HxW or HxWxC uint8); None for an empty one.
py::object ArrayFromImage(const cv::Mat& image);

// Nx`dims` float64 points (a flat array of `dims` values is one point). Throws UsageError.
std::vector<Eigen::VectorXd> PointsFromArray(const py::object& points,
                                             int dims,
                                             const std::string& what);
// Points as an Nx`dims` float64 array.
template <int Dims>
py::array_t<double> ArrayFromPoints(const std::vector<Eigen::Matrix<double, Dims, 1>>& points) {
  py::array_t<double> array({static_cast<py::ssize_t>(points.size()), py::ssize_t{Dims}});
  auto view = array.mutable_unchecked<2>();
  for (size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < Dims; ++k) view(i, k) = points[i][k];
  }
  return array;
}

}  // namespace stereotrack::python
