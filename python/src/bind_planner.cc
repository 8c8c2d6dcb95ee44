// Planners written in Python, registered by name: scenarios, run() and bench suites then
// find them like the built-in ones, and the simulator judges them the same way.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../../examples/own-planner/straight_planner.h"
#include "bindings.h"
#include "centibug/planner.h"
#include "python_planner.h"

namespace py = pybind11;

namespace centibug::python {
namespace {

// A Python object kept by C++ beyond any Python call (the registry lives until exit): its
// reference is dropped with the GIL, or left alone once the interpreter has gone.
class HeldObject {
 public:
  explicit HeldObject(py::object object) : object_(new py::object(std::move(object))) {}
  ~HeldObject() {
    if (Py_IsInitialized()) {
      const py::gil_scoped_acquire gil;
      delete object_;
    }
  }
  HeldObject(const HeldObject&) = delete;
  HeldObject& operator=(const HeldObject&) = delete;
  const py::object& get() const { return *object_; }

 private:
  py::object* object_;
};

ParamSpec SpecFrom(const py::dict& item) {
  ParamSpec spec;
  spec.name = item["name"].cast<std::string>();
  spec.default_value = item["default"].cast<double>();
  spec.min_value = item.contains("min") ? item["min"].cast<double>() : spec.default_value;
  spec.max_value = item.contains("max") ? item["max"].cast<double>() : spec.default_value;
  spec.unit = item.contains("unit") ? item["unit"].cast<std::string>() : "";
  spec.help = item.contains("help") ? item["help"].cast<std::string>() : "";
  if (!(spec.min_value <= spec.default_value && spec.default_value <= spec.max_value)) {
    throw py::value_error("parameter '" + spec.name + "': default outside [min, max]");
  }
  return spec;
}

}  // namespace

void BindPlanner(py::module_& m) {
  m.def(
      "register_planner",
      [](const std::string& name, const py::object& factory, const std::vector<py::dict>& params,
         const std::string& summary, const std::string& citation, bool replace) {
        if (!PyCallable_Check(factory.ptr())) throw py::type_error("factory must be callable");
        PlannerInfo info;
        info.name = name;
        info.summary = summary;
        info.citation = citation;
        for (const py::dict& item : params) info.params.push_back(SpecFrom(item));
        auto held = std::make_shared<HeldObject>(factory);
        info.make = [held](const PlannerParams& resolved) -> std::unique_ptr<Planner> {
          const py::gil_scoped_acquire gil;
          return std::make_unique<PythonPlanner>(held->get()(py::cast(resolved)));
        };
        try {
          RegisterPlanner(std::move(info), replace);
        } catch (const std::invalid_argument& error) {
          throw py::value_error(error.what());
        }
      },
      py::arg("name"), py::arg("factory"), py::arg("params") = std::vector<py::dict>{},
      py::arg("summary") = "", py::arg("citation") = "", py::arg("replace") = false,
      "Registers factory(params: dict) -> planner object under `name`");
  m.def("register_example_planners", &own_planner::RegisterStraightPlanner,
        "Registers the tutorial's C++ planner `straight` (examples/own-planner): the C++ twin "
        "of a Python planner, for comparing their step times");
}

}  // namespace centibug::python
