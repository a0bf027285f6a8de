#pragma once

// What the Python trackers over a stereo pipeline (pen, ball, planes) share: process() from a
// StereoFrame or from two NumPy images and their times, process_many() over a list of frames in
// one C++ loop, and reset(). The GIL is released while a frame is processed, so a Python loop
// over a camera keeps the C++ speed and other Python threads run meanwhile.

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "numpy_image.h"
#include "stereotrack/core/frame.h"

namespace stereotrack::python {

// A pair from Python: images borrowed (numpy_image.h) for as long as this lives.
struct BorrowedPair {
  BorrowedImage left;
  BorrowedImage right;
  StereoFrame frame;
};

// `index`: the frame's number (None: the one after the last processed).
BorrowedPair BorrowPair(const py::object& left,
                        const py::object& right,
                        double time_s,
                        std::optional<double> right_time_s,
                        int index);

// Item `position` of process_many's list: a StereoFrame, or a (left, right, time_s) tuple,
// numbered `index` in the latter case.
BorrowedPair BorrowPairItem(const py::handle& item, size_t position, int index);

template <typename Pipeline>
class StereoTracker {
 public:
  using Result = decltype(std::declval<Pipeline&>().Process(std::declval<const StereoFrame&>()));
  using Factory = std::function<std::unique_ptr<Pipeline>()>;

  explicit StereoTracker(Factory make) : make_(std::move(make)), pipeline_(make_()) {}

  Result Process(const StereoFrame& frame) {
    next_index_ = frame.index + 1;
    py::gil_scoped_release release;
    return pipeline_->Process(frame);
  }
  Result ProcessImages(const py::object& left,
                       const py::object& right,
                       double time_s,
                       std::optional<double> right_time_s,
                       std::optional<int> index) {
    const BorrowedPair pair =
        BorrowPair(left, right, time_s, right_time_s, index.value_or(next_index_));
    return Process(pair.frame);
  }
  std::vector<Result> ProcessMany(const py::iterable& frames) {
    std::vector<BorrowedPair> pairs;
    for (const py::handle item : frames) {
      pairs.push_back(
          BorrowPairItem(item, pairs.size(), next_index_ + static_cast<int>(pairs.size())));
    }
    std::vector<Result> results;
    results.reserve(pairs.size());
    {
      py::gil_scoped_release release;
      for (const BorrowedPair& pair : pairs) results.push_back(pipeline_->Process(pair.frame));
    }
    if (!pairs.empty()) next_index_ = pairs.back().frame.index + 1;
    return results;
  }
  // A new pipeline, as the tracker was made.
  void Reset() {
    pipeline_ = make_();
    next_index_ = 0;
  }
  Pipeline& pipeline() { return *pipeline_; }

 private:
  Factory make_;
  std::unique_ptr<Pipeline> pipeline_;
  int next_index_ = 0;
};

// Defines process (both forms), process_many and reset on a tracker's class; `result` names
// what process returns, for the docstrings.
template <typename Tracker, typename... Extra>
void DefineStereoProcess(py::class_<Tracker, Extra...>& cls, const std::string& result) {
  cls.def("process",
          &Tracker::Process,
          py::arg("frame"),
          ("One StereoFrame from a source (open_stereo); returns a " + result + ".").c_str())
      .def("process",
           &Tracker::ProcessImages,
           py::arg("left"),
           py::arg("right"),
           py::arg("time_s"),
           py::kw_only(),
           py::arg("right_time_s") = py::none(),
           py::arg("index") = py::none(),
           ("One stereo pair: BGR uint8 images of the rig's size (as cv2.imread gives; None "
            "for a missing side), the left camera's time and, where it has its own, the "
            "right's; index: the frame's number (default: the one after the last). Returns a " +
            result + ".")
               .c_str())
      .def("process_many",
           &Tracker::ProcessMany,
           py::arg("frames"),
           ("A list of StereoFrame or (left, right, time_s) in one C++ loop (the GIL released "
            "throughout); returns a list of " +
            result + ".")
               .c_str())
      .def("reset", &Tracker::Reset, "Forgets everything seen, as a new tracker.");
}

}  // namespace stereotrack::python
