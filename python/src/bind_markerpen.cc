// The marker pen: markerpen.yaml and MarkerPenTracker (the pipeline of `stereotrack markerpen
// track`) over one camera or a rig: the pen's 6-DoF pose and tip in the (first) camera's frame.

#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>

#include "bindings.h"
#include "numpy_image.h"
#include "poses.h"
#include "stereotrack/core/stereo_rig.h"
#include "stereotrack/markerpen/markerpen_file.h"
#include "stereotrack/markerpen/markerpen_pipeline.h"
#include "stereotrack/markerpen/markerpen_rig_tracker.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {
namespace {

// One camera's pipeline (any method) or a rig's tracker (the default method), fed a frame per
// camera.
class MarkerPenTracker {
 public:
  MarkerPenTracker(const Camera& camera,
                   const MarkerPenModel& model,
                   const std::string& method,
                   const MarkerPenOptions& options)
      : cameras_(1) {
    make_ = [=] {
      std::shared_ptr<MarkerPenPipeline> pipeline =
          CreateMarkerPenPipeline(method, camera, model, options);
      return [pipeline](const std::vector<Frame>& frames) { return pipeline->Process(frames[0]); };
    };
    process_ = make_();
  }
  MarkerPenTracker(const StereoRig& rig,
                   const MarkerPenModel& model,
                   const std::string& method,
                   const MarkerPenOptions& options)
      : cameras_(2) {
    if (method != "default") {
      throw UsageError(fmt::format(
          "MarkerPenTracker with a rig: only the default method uses two cameras, not '{}'",
          method));
    }
    make_ = [=] {
      auto tracker = std::make_shared<MarkerPenRigTracker>(
          std::vector<Camera>{rig.left(), rig.right()},
          std::vector<Rigid3d>{Rigid3d(), rig.right_from_left()},
          model,
          options);
      return [tracker](const std::vector<Frame>& frames) { return tracker->Process(frames); };
    };
    process_ = make_();
  }

  MarkerPenResult Process(const std::vector<py::object>& images, double time_s, int index) {
    if (static_cast<int>(images.size()) != cameras_) {
      throw UsageError(fmt::format("MarkerPenTracker: {} image{} expected (one per camera), got {}",
                                   cameras_,
                                   cameras_ == 1 ? "" : "s",
                                   images.size()));
    }
    std::vector<BorrowedImage> borrowed;
    std::vector<Frame> frames;
    for (size_t i = 0; i < images.size(); ++i) {
      borrowed.push_back(BorrowImage(images[i], i == 0 ? "image" : "right"));
      frames.push_back(Frame{index, time_s, borrowed.back().mat, fmt::format("frame {}", index)});
    }
    next_index_ = index + 1;
    py::gil_scoped_release release;
    return process_(frames);
  }
  int cameras() const { return cameras_; }
  int next_index() const { return next_index_; }
  void Reset() {
    process_ = make_();
    next_index_ = 0;
  }

 private:
  using Process_ = std::function<MarkerPenResult(const std::vector<Frame>&)>;
  int cameras_;
  std::function<Process_()> make_;
  Process_ process_;
  int next_index_ = 0;
};

MarkerPenOptions Options(double readout_s) {
  MarkerPenOptions options;
  options.readout_s = readout_s;
  CheckKeywords(options);
  return options;
}

void BindModel(py::module_& m) {
  py::class_<MarkerPenModel>(
      m, "MarkerPenModel", "markerpen.yaml: each marker's corners in the pen frame, the tip.")
      .def_readonly("dictionary", &MarkerPenModel::dictionary)
      .def_readonly("marker_length_mm", &MarkerPenModel::marker_length_mm)
      .def_readonly("ids", &MarkerPenModel::ids)
      .def_readwrite("tip_mm", &MarkerPenModel::tip_mm, "The tip in the pen frame (mm).")
      .def("__repr__", [](const MarkerPenModel& model) {
        return fmt::format("MarkerPenModel({} markers, {})", model.ids.size(), model.dictionary);
      });
  m.def("read_markerpen", &ReadMarkerPenFile, py::arg("path"), "Reads a markerpen.yaml.");
}

void BindResult(py::module_& m) {
  py::class_<MarkerPenResult>(
      m, "MarkerPenResult", "The marker pen's pose in one frame (the first camera's frame, mm).")
      .def_readonly("frame", &MarkerPenResult::frame)
      .def_readonly("time_s", &MarkerPenResult::time_s)
      .def_readonly("found", &MarkerPenResult::found)
      .def_readonly("message", &MarkerPenResult::message)
      .def_property_readonly(
          "cam_from_pen",
          [](const MarkerPenResult& r) { return MatrixFromPose(r.cam_from_pen); },
          "4x4 pose of the pen in the camera frame.")
      .def_property_readonly(
          "quaternion",
          [](const MarkerPenResult& r) {
            const Eigen::Quaterniond& q = r.cam_from_pen.rotation;
            return Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
          },
          "The pose's rotation as qw, qx, qy, qz (the pose CSV's columns).")
      .def_readonly("tip_mm", &MarkerPenResult::tip_mm)
      .def_readonly("markers", &MarkerPenResult::markers)
      .def_readonly("corners_used", &MarkerPenResult::corners_used)
      .def_readonly("rms_px", &MarkerPenResult::rms_px)
      .def_readonly("tip_sigma_mm", &MarkerPenResult::tip_sigma_mm)
      .def_readonly("acquired", &MarkerPenResult::acquired)
      .def_readonly("corner_matches",
                    &MarkerPenResult::corner_matches,
                    "Two cameras: the corners of each marker both saw (raw px; first, second).")
      .def("__repr__", [](const MarkerPenResult& r) {
        if (!r.found)
          return fmt::format("MarkerPenResult(frame={}, not found: {})", r.frame, r.message);
        return fmt::format("MarkerPenResult(frame={}, tip_mm=[{:.2f}, {:.2f}, {:.2f}], markers={})",
                           r.frame,
                           r.tip_mm.x(),
                           r.tip_mm.y(),
                           r.tip_mm.z(),
                           r.markers);
      });
}

// MarkerPenTracker(cameras, model, *, method, readout_s) for one camera or a rig.
template <typename Cameras>
void DefineInit(py::class_<MarkerPenTracker>& cls, const char* cameras, const char* doc) {
  cls.def(py::init([](const Cameras& c,
                      const MarkerPenModel& model,
                      const std::string& method,
                      double readout_s) {
            return MarkerPenTracker(c, model, method, Options(readout_s));
          }),
          py::arg(cameras),
          py::arg("model"),
          py::kw_only(),
          py::arg("method") = "default",
          py::arg("readout_s") = 0.0,
          doc);
}

void BindTracker(py::module_& m) {
  const char* options_doc =
      "method: default, baseline (the reference algorithm) or baseline-ape (one camera only); "
      "readout_s: the cameras' rolling-shutter readout (s), as `markerpen track --method "
      "--readout-s`.";
  py::class_<MarkerPenTracker> tracker(m,
                                       "MarkerPenTracker",
                                       "The pipeline of `stereotrack markerpen track`, over one "
                                       "camera or a rig.");
  DefineInit<Camera>(tracker, "camera", options_doc);
  DefineInit<StereoRig>(tracker, "rig", options_doc);
  tracker
      .def(
          "process",
          [](MarkerPenTracker& t,
             const py::object& image,
             double time_s,
             std::optional<int> index) {
            return t.Process({image}, time_s, index.value_or(t.next_index()));
          },
          py::arg("image"),
          py::arg("time_s"),
          py::kw_only(),
          py::arg("index") = py::none(),
          "One camera's frame (BGR or grey uint8); returns a MarkerPenResult.")
      .def(
          "process",
          [](MarkerPenTracker& t,
             const py::object& left,
             const py::object& right,
             double time_s,
             std::optional<int> index) {
            return t.Process({left, right}, time_s, index.value_or(t.next_index()));
          },
          py::arg("left"),
          py::arg("right"),
          py::arg("time_s"),
          py::kw_only(),
          py::arg("index") = py::none(),
          "A rig's pair; returns a MarkerPenResult in the left camera's frame.")
      .def_property_readonly("cameras", &MarkerPenTracker::cameras)
      .def("reset", &MarkerPenTracker::Reset, "Forgets everything seen, as a new tracker.");
}

}  // namespace

void BindMarkerPen(py::module_& m) {
  BindModel(m);
  BindResult(m);
  BindTracker(m);
}

}  // namespace stereotrack::python
