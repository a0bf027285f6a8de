#pragma once

// The parts of the `stereotrack` Python module, one per layer or application, each adding its
// classes and functions to the module (module.cc calls them in order: a part may use the
// classes of the parts before it in its signatures).

#include <pybind11/pybind11.h>

#include <string>

#include "stereotrack/util/error.h"

namespace stereotrack::python {

namespace py = pybind11;

void BindCore(py::module_& m);       // cameras, rigs, timing, rectification
void BindIo(py::module_& m);         // rig/camera files, frame sources
void BindCalib(py::module_& m);      // boards, detection, mono/stereo calibration
void BindRigRefine(py::module_& m);  // a knocked rig corrected from natural features
void BindPen(py::module_& m);        // PenTracker, WritingSurface, pen.yaml
void BindBall(py::module_& m);       // BallTracker, goal.yaml
void BindMarkerPen(py::module_& m);  // MarkerPenTracker, markerpen.yaml
void BindPlanes(py::module_& m);     // PlanesPipeline
void BindSimEval(py::module_& m);    // the simulator and eval's metrics

// Checks options made from keyword arguments: a value Check() refuses is a UsageError (a
// keyword the command line would refuse too), with Check()'s message.
template <typename Options>
void CheckKeywords(const Options& options) {
  try {
    options.Check();
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

// Python's dict (json.loads) of a JSON text: the command-line jobs' summaries as Python sees
// them.
py::object DictFromJson(const std::string& json_text);

}  // namespace stereotrack::python
