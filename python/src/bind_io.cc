// Rig and camera files in every format `stereotrack rig` reads, and frame sources (any source
// string the command line takes) as Python iterators.

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>

#include "bindings.h"
#include "numpy_image.h"
#include "stereotrack/io/frame_source.h"
#include "stereotrack/io/rig_file.h"
#include "stereotrack/io/stereo_source.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {
namespace {

LoadCalibrationOptions LoadOptions(const std::string& extrinsics,
                                   const std::string& ros_right,
                                   std::optional<std::pair<int, int>> image_size) {
  LoadCalibrationOptions options;
  options.extrinsics_path = extrinsics;
  options.ros_right_path = ros_right;
  if (image_size) options.image_size = cv::Size(image_size->first, image_size->second);
  return options;
}

void BindFiles(py::module_& m) {
  const char* load_doc =
      "Formats are told from the keys: an OpenCV rig or camera file (M1 D1 M2 D2 R T ..., or "
      "camera_matrix ...), OpenCV's intrinsics.yml with its extrinsics.yml (the sibling file "
      "unless `extrinsics` names it; `image_size` where it stores none), or ROS camera_info "
      "YAML (`ros_right` for the right camera of a pair).";
  m.def(
      "read_rig",
      [](const std::string& path,
         const std::string& extrinsics,
         const std::string& ros_right,
         std::optional<std::pair<int, int>> image_size) {
        return ReadRig(path, LoadOptions(extrinsics, ros_right, image_size));
      },
      py::arg("path"),
      py::kw_only(),
      py::arg("extrinsics") = "",
      py::arg("ros_right") = "",
      py::arg("image_size") = py::none(),
      (std::string("Reads a stereo rig. ") + load_doc).c_str());
  m.def(
      "read_camera",
      [](const std::string& path,
         const std::string& extrinsics,
         std::optional<std::pair<int, int>> image_size) {
        return ReadCamera(path, LoadOptions(extrinsics, "", image_size));
      },
      py::arg("path"),
      py::kw_only(),
      py::arg("extrinsics") = "",
      py::arg("image_size") = py::none(),
      (std::string("Reads one camera. ") + load_doc).c_str());
  m.def(
      "load_calibration",
      [](const std::string& path,
         const std::string& extrinsics,
         const std::string& ros_right,
         std::optional<std::pair<int, int>> image_size) {
        const CalibrationFile file =
            LoadCalibration(path, LoadOptions(extrinsics, ros_right, image_size));
        py::dict out;
        out["rig"] = file.rig ? py::cast(*file.rig) : py::none();
        out["camera"] = file.camera ? py::cast(*file.camera) : py::none();
        out["format"] = CalibrationFormatName(file.format);
        out["rms_px"] = file.rms_px ? py::cast(*file.rms_px) : py::none();
        return out;
      },
      py::arg("path"),
      py::kw_only(),
      py::arg("extrinsics") = "",
      py::arg("ros_right") = "",
      py::arg("image_size") = py::none(),
      (std::string("What a calibration file holds: a dict with rig (or None), camera (or "
                   "None), format and rms_px. ") +
       load_doc)
          .c_str());
  m.def("write_rig",
        &WriteRig,
        py::arg("path"),
        py::arg("rig"),
        py::arg("rms_px") = py::none(),
        "Writes an OpenCV rig file with every key of OpenCV's stereo_calib sample (and the "
        "timing keys where the rig is not synchronised).");
  m.def("write_camera",
        &WriteCamera,
        py::arg("path"),
        py::arg("camera"),
        py::arg("avg_reprojection_error_px") = py::none(),
        "Writes an OpenCV camera file.");
}

// A source as a Python iterator; each read with the GIL released (decoding, waiting for a
// camera).
template <typename Source, typename Item>
class Stream {
 public:
  explicit Stream(std::unique_ptr<Source> source) : source_(std::move(source)) {}
  Item Next() {
    Item item;
    bool more = false;
    {
      py::gil_scoped_release release;
      more = source_->Read(&item);
    }
    if (!more) throw py::stop_iteration();
    return item;
  }
  Source& source() { return *source_; }

 private:
  std::unique_ptr<Source> source_;
};

using StereoStream = Stream<StereoSource, StereoFrame>;
using MonoStream = Stream<FrameSource, Frame>;

void BindSources(py::module_& m) {
  py::class_<StereoFrame>(m,
                          "StereoFrame",
                          "A stereo pair as a source delivers it; unpacks as (left, right, "
                          "time_s). Images share the source's pixels (BGR uint8, or None for "
                          "a side whose frame is missing).")
      .def_readonly("index", &StereoFrame::index, "The frame's own number (gaps where missing).")
      .def_readonly("time_s", &StereoFrame::time_s, "The left camera's timestamp (s).")
      .def_readonly("right_time_s",
                    &StereoFrame::right_time_s,
                    "The right camera's own timestamp where the source has one, else None.")
      .def_property_readonly("left", [](const StereoFrame& f) { return ArrayFromImage(f.left); })
      .def_property_readonly("right", [](const StereoFrame& f) { return ArrayFromImage(f.right); })
      .def_readonly("left_name", &StereoFrame::left_name)
      .def_readonly("right_name", &StereoFrame::right_name)
      .def("__iter__",
           [](const StereoFrame& f) {
             return py::iter(
                 py::make_tuple(ArrayFromImage(f.left), ArrayFromImage(f.right), f.time_s));
           })
      .def("__repr__", [](const StereoFrame& f) {
        return fmt::format("StereoFrame(index={}, time_s={}, left='{}', right='{}')",
                           f.index,
                           f.time_s,
                           f.left_name,
                           f.right_name);
      });
  py::class_<Frame>(m, "Frame", "One camera's frame; unpacks as (image, time_s).")
      .def_readonly("index", &Frame::index)
      .def_readonly("time_s", &Frame::time_s)
      .def_property_readonly("image", [](const Frame& f) { return ArrayFromImage(f.image); })
      .def_readonly("name", &Frame::name)
      .def("__iter__",
           [](const Frame& f) {
             return py::iter(py::make_tuple(ArrayFromImage(f.image), f.time_s));
           })
      .def("__repr__", [](const Frame& f) {
        return fmt::format("Frame(index={}, time_s={}, name='{}')", f.index, f.time_s, f.name);
      });

  py::class_<StereoStream>(m, "StereoSource", "An iterator of StereoFrame (open_stereo).")
      .def("__iter__", [](StereoStream& s) -> StereoStream& { return s; })
      .def("__next__", &StereoStream::Next)
      .def("__len__",
           [](StereoStream& s) {
             const std::optional<int> n = s.source().NumFrames();
             if (!n) throw py::type_error("a live source has no length");
             return *n;
           })
      .def_property_readonly("description", [](StereoStream& s) { return s.source().Describe(); })
      .def_property_readonly(
          "num_frames",
          [](StereoStream& s) { return s.source().NumFrames(); },
          "The number of pairs where known ahead, None for live cameras.")
      .def_property_readonly(
          "unpaired",
          [](StereoStream& s) { return s.source().unpaired(); },
          "Frames with no partner on the other side.")
      .def_property_readonly(
          "dropped",
          [](StereoStream& s) { return s.source().dropped(); },
          "Frames left out for their timestamps, each with why.");
  py::class_<MonoStream>(m, "FrameSource", "An iterator of Frame (open_frames).")
      .def("__iter__", [](MonoStream& s) -> MonoStream& { return s; })
      .def("__next__", &MonoStream::Next)
      .def_property_readonly("description", [](MonoStream& s) { return s.source().Describe(); })
      .def_property_readonly("num_frames", [](MonoStream& s) { return s.source().NumFrames(); });

  auto options = [](double fps, bool grayscale, bool deliver_unpaired, bool steady_times) {
    FrameSourceOptions o;
    o.fps = fps;
    o.grayscale = grayscale;
    o.deliver_unpaired = deliver_unpaired;
    o.steady_times = steady_times;
    CheckKeywords(o);
    return o;
  };
  m.def(
      "open_stereo",
      [options](const std::string& left,
                const std::string& right,
                double fps,
                bool grayscale,
                bool deliver_unpaired,
                bool steady_times,
                bool next_right) {
        std::unique_ptr<StereoSource> source =
            OpenStereoSource(left, right, options(fps, grayscale, deliver_unpaired, steady_times));
        if (next_right) source = PairWithNextRight(std::move(source));
        return StereoStream(std::move(source));
      },
      py::arg("left"),
      py::arg("right") = "",
      py::kw_only(),
      py::arg("fps") = 30.0,
      py::arg("grayscale") = false,
      py::arg("deliver_unpaired") = false,
      py::arg("steady_times") = false,
      py::arg("next_right") = false,
      "Opens a stereo source as the command line's --left/--right do: image folders, globs, "
      "videos, v4l2:/dev/videoN, gst:PIPELINE, or with right empty an image list alternating "
      "left/right or sbs:SRC (side by side). Folders with timestamps.csv are paired by time; "
      "fps stamps sequences that carry no times. deliver_unpaired: a frame missing on one "
      "side comes with that side None instead of being left out. steady_times: a folder's "
      "frames at the steady clock its timestamps.csv jitters around. next_right: each left "
      "image with the next pair's right image, for a right camera that exposes before the left "
      "(a rig whose time_offset_s < 0), as `stereotrack pen` reads such a rig.");
  m.def(
      "open_frames",
      [options](const std::string& source, double fps, bool grayscale) {
        return MonoStream(OpenFrameSource(source, options(fps, grayscale, false, false)));
      },
      py::arg("source"),
      py::kw_only(),
      py::arg("fps") = 30.0,
      py::arg("grayscale") = false,
      "Opens one camera's frames (any source string the command line takes).");
}

}  // namespace

void BindIo(py::module_& m) {
  BindFiles(m);
  BindSources(m);
}

}  // namespace stereotrack::python
