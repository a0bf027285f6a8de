// The `stereotrack` Python module's entry point: the parts (bindings.h) and the exceptions.
// stereotrack::Error (bad input: a file, a key, a value) becomes stereotrack.Error, a
// RuntimeError; UsageError (a wrong argument) stereotrack.UsageError, also a ValueError. Both
// carry the C++ message unchanged.

#include <pybind11/pybind11.h>

#include <string>

#include "bindings.h"
#include "stereotrack/util/error.h"

namespace stereotrack::python {

py::object DictFromJson(const std::string& json_text) {
  return py::module_::import("json").attr("loads")(json_text);
}

}  // namespace stereotrack::python

PYBIND11_MODULE(_stereotrack, m) {
  namespace py = pybind11;
  using namespace stereotrack::python;
  m.doc() =
      "stereotrack: real-time 3D tracking with calibrated cameras (pen, ball, marker pen, "
      "planes) over the same C++ library as the command line.";
  static py::exception<stereotrack::Error> error(m, "Error", PyExc_RuntimeError);
  // A new reference kept for the life of the process, as the exception type itself is.
  static PyObject* usage_error = PyErr_NewExceptionWithDoc(
      "stereotrack.UsageError",
      "A wrong argument: a keyword or value the command line would refuse too.",
      py::make_tuple(error, py::handle(PyExc_ValueError)).ptr(),
      nullptr);
  m.attr("UsageError") = py::handle(usage_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const stereotrack::UsageError& e) {
      PyErr_SetString(usage_error, e.what());
    } catch (const stereotrack::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
  BindCore(m);
  BindIo(m);
  BindCalib(m);
  BindRigRefine(m);
  BindPen(m);
  BindBall(m);
  BindMarkerPen(m);
  BindPlanes(m);
  BindSimEval(m);
}
