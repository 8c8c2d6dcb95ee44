#include "python_planner.h"

#include <pybind11/stl.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace py = pybind11;

namespace centibug::python {

PythonPlanner::PythonPlanner(py::object planner)
    : planner_(std::make_unique<py::object>(std::move(planner))) {}

PythonPlanner::~PythonPlanner() {
  const py::gil_scoped_acquire gil;
  planner_.reset();
}

void PythonPlanner::Reset(const Problem& problem) {
  const py::gil_scoped_acquire gil;
  planner_->attr("reset")(problem);
}

Decision PythonPlanner::Step(const Observation& observation) {
  const py::gil_scoped_acquire gil;
  const py::object result = planner_->attr("step")(observation);
  try {
    return result.cast<Decision>();
  } catch (const py::cast_error&) {
    throw std::runtime_error("a Python planner's step() must return a centibug.Decision, got " +
                             std::string(py::str(py::type::of(result))));
  }
}

std::unique_ptr<Planner> PlannerFrom(const py::object& planner, const PlannerParams& params) {
  if (py::isinstance<py::str>(planner)) {
    const std::string name = planner.cast<std::string>();
    if (FindPlanner(name) == nullptr) throw std::invalid_argument("unknown planner '" + name + "'");
    return MakePlanner(name, params);
  }
  if (!params.empty()) {
    throw std::invalid_argument("params go with a planner name; a planner object has its own");
  }
  if (!py::hasattr(planner, "step") || !py::hasattr(planner, "reset")) {
    throw std::invalid_argument("a planner must be a name or an object with reset() and step()");
  }
  return std::make_unique<PythonPlanner>(planner);
}

}  // namespace centibug::python
