#include "stereo_tracker.h"

#include <fmt/format.h>

#include "stereotrack/util/error.h"

namespace stereotrack::python {

BorrowedPair BorrowPair(const py::object& left,
                        const py::object& right,
                        double time_s,
                        std::optional<double> right_time_s,
                        int index) {
  BorrowedPair pair{BorrowImage(left, "left"), BorrowImage(right, "right"), StereoFrame()};
  if (!pair.left.mat.empty() && !pair.right.mat.empty() &&
      pair.left.mat.size() != pair.right.mat.size()) {
    throw UsageError(fmt::format("left and right: images of one size expected, got {}x{} and {}x{}",
                                 pair.left.mat.cols,
                                 pair.left.mat.rows,
                                 pair.right.mat.cols,
                                 pair.right.mat.rows));
  }
  pair.frame.index = index;
  pair.frame.time_s = time_s;
  pair.frame.right_time_s = right_time_s;
  pair.frame.left = pair.left.mat;
  pair.frame.right = pair.right.mat;
  pair.frame.left_name = fmt::format("left frame {}", index);
  pair.frame.right_name = fmt::format("right frame {}", index);
  return pair;
}

BorrowedPair BorrowPairItem(const py::handle& item, size_t position, int index) {
  if (py::isinstance<StereoFrame>(item)) {
    // A source's frame holds its own images; nothing to borrow.
    return {BorrowedImage(), BorrowedImage(), item.cast<StereoFrame>()};
  }
  std::optional<double> time_s;
  py::sequence t;
  if (py::isinstance<py::sequence>(item) && !py::isinstance<py::str>(item)) {
    t = py::reinterpret_borrow<py::sequence>(item);
    if (t.size() == 3) {
      try {
        time_s = t[2].cast<double>();
      } catch (const py::cast_error&) {
      }
    }
  }
  if (!time_s) {
    throw UsageError(
        fmt::format("frames: item {} is not a StereoFrame or a (left, right, time_s) tuple (a {})",
                    position,
                    py::str(py::type::of(item)).cast<std::string>()));
  }
  return BorrowPair(t[0], t[1], *time_s, std::nullopt, index);
}

}  // namespace stereotrack::python
