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

BorrowedPair BorrowPairItem(const py::handle& item, int index) {
  if (py::isinstance<StereoFrame>(item)) {
    // A source's frame holds its own images; nothing to borrow.
    return {BorrowedImage(), BorrowedImage(), item.cast<StereoFrame>()};
  }
  const py::tuple t = py::reinterpret_borrow<py::object>(item).cast<py::tuple>();
  if (t.size() != 3) {
    throw UsageError(fmt::format(
        "frames[{}]: expected a StereoFrame or a (left, right, time_s) tuple, got {} items",
        index,
        t.size()));
  }
  return BorrowPair(t[0], t[1], t[2].cast<double>(), std::nullopt, index);
}

}  // namespace stereotrack::python
