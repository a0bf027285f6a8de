// The command line from Python (run_command), and the two commands a Python user wants as
// functions: the simulator (simulate: a scene rendered into a folder with its truth) and
// eval's metrics (evaluate). Keyword arguments are the commands' own flags, so names and
// defaults are the command line's by construction: time_offset_s=0.008 is --time-offset-s 0.008,
// True a flag given, False or None one left out, a list its values joined by commas.

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.h"
#include "command_line.h"
#include "numpy_image.h"
#include "simulate/simulation_job.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {
namespace {

std::vector<std::string> Flags(const py::kwargs& options) {
  std::vector<std::string> flags;
  for (const auto& [key, value] : options) {
    std::string flag = "--" + key.cast<std::string>();
    for (char& c : flag) c = c == '_' ? '-' : c;
    if (value.is_none() || (py::isinstance<py::bool_>(value) && !value.cast<bool>())) continue;
    flags.push_back(flag);
    if (py::isinstance<py::bool_>(value)) continue;
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
      std::vector<std::string> items;
      for (const py::handle item : value) items.push_back(py::str(item).cast<std::string>());
      flags.push_back(fmt::format("{}", fmt::join(items, ",")));
    } else {
      flags.push_back(py::str(value).cast<std::string>());
    }
  }
  return flags;
}

std::string Run(const std::vector<std::string>& args) {
  py::gil_scoped_release release;
  return apps::RunCommand(args);
}

// `args` with the keyword arguments' flags after them, run.
std::string RunWithFlags(std::vector<std::string> args, const py::kwargs& options) {
  const std::vector<std::string> flags = Flags(options);
  args.insert(args.end(), flags.begin(), flags.end());
  return Run(args);
}

// A truth cell as Python has it: a number where it is one, else its text (None when empty).
py::object Cell(const std::string& cell) {
  if (cell.empty()) return py::none();
  try {
    size_t used = 0;
    const double value = std::stod(cell, &used);
    if (used == cell.size()) return py::float_(value);
  } catch (const std::exception&) {
  }
  return py::str(cell);
}

// One rendered frame for Python: each camera's first image of the frame (None where dropped
// or where a free-running camera started none), its stamp, and the truth rows as dicts.
py::dict FrameDict(const apps::SceneRendering& scene, const apps::RenderedFrame& frame) {
  py::dict out;
  out["index"] = frame.frame;
  out["time_s"] = frame.time_s;
  const char* sides[2] = {"left", "right"};
  for (int view = 0; view < 2; ++view) {
    out[sides[view]] = py::none();
    out[(std::string(sides[view]) + "_time_s").c_str()] = py::none();
  }
  for (const apps::RenderedImage& image : frame.images) {
    const std::string side = sides[image.view];
    if (!out[side.c_str()].is_none() || image.image.empty()) continue;
    out[side.c_str()] = ArrayFromImage(image.image);
    out[(side + "_time_s").c_str()] = image.stamp_s;
  }
  py::list truth;
  for (const std::vector<std::string>& row : frame.truth) {
    py::dict cells;
    for (size_t c = 0; c < row.size(); ++c) {
      cells[scene.recipe().truth_columns[c].c_str()] = Cell(row[c]);
    }
    truth.append(cells);
  }
  out["truth"] = truth;
  return out;
}

void BindRendering(py::module_& m) {
  py::class_<apps::SceneRendering>(m,
                                   "SimulatedScene",
                                   "A scene rendered in memory, frame by frame (render): a "
                                   "sequence of dicts with index, time_s, left, right (BGR "
                                   "arrays; a mono scene's image is left), left_time_s, "
                                   "right_time_s and truth (the truth.csv rows of the frame).")
      .def_property_readonly(
          "rig",
          [](const apps::SceneRendering& s) { return StereoRig(s.rig()); },
          "A copy of the rig (mono: its left camera is the scene's).")
      .def_property_readonly("camera", [](const apps::SceneRendering& s) { return s.rig().left(); })
      .def_property_readonly("mono", [](const apps::SceneRendering& s) { return s.recipe().mono; })
      .def_property_readonly("fps", [](const apps::SceneRendering& s) { return s.recipe().fps; })
      .def_property_readonly("truth_columns",
                             [](const apps::SceneRendering& s) { return s.recipe().truth_columns; })
      .def_property_readonly("description",
                             [](const apps::SceneRendering& s) { return s.recipe().description; })
      .def("__len__", [](const apps::SceneRendering& s) { return s.recipe().frames; })
      .def(
          "__getitem__",
          [](const apps::SceneRendering& s, int frame) {
            const int frames = s.recipe().frames;
            if (frame < 0) frame += frames;
            if (frame < 0 || frame >= frames) throw py::index_error("frame out of range");
            apps::RenderedFrame rendered;
            {
              py::gil_scoped_release release;
              rendered = s.Render(frame);
            }
            return FrameDict(s, rendered);
          },
          py::arg("frame"),
          "Renders frame `frame` (the same bytes simulate writes for it).")
      .def(
          "write_files",
          [](const apps::SceneRendering& s, const std::string& folder) {
            cv::FileStorage scene_yaml("scene.yaml",
                                       cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
            s.recipe().write_files(folder, scene_yaml);
            scene_yaml.release();
          },
          py::arg("folder"),
          "Writes the scene's own description files into an existing folder (pen.yaml, "
          "goal.yaml, markerpen.yaml), for the trackers that read them.");
  m.def(
      "render",
      [](const std::string& scene, const py::kwargs& options) {
        std::vector<std::string> args = {scene};
        const std::vector<std::string> flags = Flags(options);
        args.insert(args.end(), flags.begin(), flags.end());
        return std::make_unique<apps::SceneRendering>(apps::ParseSimulationJob(args));
      },
      py::arg("scene"),
      "The scene `simulate` would write, rendered in memory frame by frame as it is read "
      "(keyword arguments: simulate's flags, without out).");
}

}  // namespace

void BindSimEval(py::module_& m) {
  BindRendering(m);
  m.def("run_command",
        &Run,
        py::arg("args"),
        "Runs one stereotrack command line (without the program's name, e.g. ['pen', "
        "'--input', 'scene', '--out', 'trace.csv']) in this process and returns what it "
        "printed; errors raise stereotrack.Error / UsageError with the command's message.");
  m.def(
      "simulate",
      [](const std::string& scene, const std::string& out, const py::kwargs& options) {
        std::string line = RunWithFlags({"simulate", scene, "--out", out}, options);
        while (!line.empty() && line.back() == '\n') line.pop_back();
        return line;
      },
      py::arg("scene"),
      py::arg("out"),
      "`stereotrack simulate SCENE --out OUT` with the keyword arguments as its flags (see "
      "`stereotrack simulate --help`): renders calibration, pen, ball, markerpen or planes "
      "into the folder OUT (rig.yaml or camera.yaml, left/ right/ or cam/, truth.csv, "
      "scene.yaml, the scene's own files) and returns the line it prints. Read it back with "
      "open_stereo(OUT + '/left', OUT + '/right').");
  m.def(
      "evaluate",
      [](const std::string& truth, const std::string& estimate, const py::kwargs& options) {
        return DictFromJson(
            RunWithFlags({"eval", "--truth", truth, "--estimate", estimate, "--json"}, options));
      },
      py::arg("truth"),
      py::arg("estimate"),
      "`stereotrack eval --truth TRUTH --estimate ESTIMATE --json` as a dict: detection "
      "rate, position, angle, rotation and tip errors, pen-down precision and recall, "
      "whatever the two CSVs share (keyword arguments as its other flags, e.g. plot=...).");
}

}  // namespace stereotrack::python
