#include "numpy_image.h"

#include <fmt/format.h>

#include "stereotrack/util/error.h"

namespace stereotrack::python {

BorrowedImage BorrowImage(const py::object& image, const std::string& what) {
  if (image.is_none()) return {image, cv::Mat()};
  if (!py::isinstance<py::array>(image)) {
    throw UsageError(fmt::format("{}: expected a NumPy image (as cv2.imread gives), got {}",
                                 what,
                                 py::str(py::type::of(image)).cast<std::string>()));
  }
  py::array array = py::reinterpret_borrow<py::array>(image);
  if (!array.dtype().is(py::dtype::of<uint8_t>())) {
    throw UsageError(fmt::format("{}: expected a uint8 image (as cv2.imread gives), got {}",
                                 what,
                                 py::str(array.dtype()).cast<std::string>()));
  }
  const int channels = array.ndim() == 3 ? static_cast<int>(array.shape(2)) : 1;
  if ((array.ndim() != 2 && array.ndim() != 3) || (channels != 1 && channels != 3)) {
    throw UsageError(fmt::format(
        "{}: expected an HxWx3 (BGR) or HxW (grey) image, got an array of {} dimensions{}",
        what,
        array.ndim(),
        array.ndim() == 3 ? fmt::format(" with {} channels", channels) : std::string()));
  }
  // Rows may sit anywhere (a crop), but each row's pixels must be packed.
  const bool packed_rows = array.strides(1) == channels && (channels == 1 || array.strides(2) == 1);
  if (!packed_rows || array.strides(0) < 0) {
    array = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(array);
  }
  const cv::Mat mat(static_cast<int>(array.shape(0)),
                    static_cast<int>(array.shape(1)),
                    CV_8UC(channels),
                    const_cast<void*>(array.data()),
                    static_cast<size_t>(array.strides(0)));
  return {array, mat};
}

py::object ArrayFromImage(const cv::Mat& image) {
  if (image.empty()) return py::none();
  CHECK(image.depth() == CV_8U, "images handed to Python are 8-bit");
  // The capsule owns a header of the Mat, so the pixels live as long as the array.
  auto* owner = new cv::Mat(image);
  py::capsule keep(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  std::vector<py::ssize_t> shape = {image.rows, image.cols};
  std::vector<py::ssize_t> strides = {static_cast<py::ssize_t>(image.step[0]),
                                      static_cast<py::ssize_t>(image.elemSize())};
  if (image.channels() > 1) {
    shape.push_back(image.channels());
    strides.push_back(1);
  }
  return py::array(py::dtype::of<uint8_t>(), shape, strides, owner->data, keep);
}

std::vector<Eigen::VectorXd> PointsFromArray(const py::object& points,
                                             int dims,
                                             const std::string& what) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  } catch (const py::error_already_set&) {
  }
  const bool many = array && array.ndim() == 2 && array.shape(1) == dims;
  const bool one = array && array.ndim() == 1 && array.shape(0) == dims;
  if (!many && !one) {
    throw UsageError(
        fmt::format("{}: expected an Nx{} array of numbers (or {} numbers)", what, dims, dims));
  }
  const py::ssize_t n = array.ndim() == 1 ? 1 : array.shape(0);
  std::vector<Eigen::VectorXd> out(n, Eigen::VectorXd(dims));
  const double* data = array.data();
  for (py::ssize_t i = 0; i < n; ++i) {
    for (int k = 0; k < dims; ++k) out[i][k] = data[i * dims + k];
  }
  return out;
}

}  // namespace stereotrack::python
