// centibug._core: the C++ library for Python. The pure-Python package `centibug`
// (python/centibug/__init__.py) re-exports it with a friendlier surface.
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "centibug/errors.h"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() = "centibug: sensor-based local path planning for multi-link robots (C++ core)";

  // InputError carries its place: file, line (1-based, 0 = unknown), field and message.
  static py::exception<centibug::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const centibug::InputError& error) {
      const py::object type = input_error;  // the class object, called to make an instance
      py::object instance = type(error.what());
      instance.attr("file") = error.file();
      instance.attr("line") = error.line();
      instance.attr("field") = error.field();
      instance.attr("message") = error.message();
      PyErr_SetObject(type.ptr(), instance.ptr());
    }
  });

  centibug::python::BindScenario(m);
  centibug::python::BindSimulation(m);
  centibug::python::BindPlanner(m);
  centibug::python::BindBench(m);
}
