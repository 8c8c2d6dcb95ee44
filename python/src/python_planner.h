// A planner written in Python, run by the C++ simulator like a built-in one: Reset calls
// the object's reset(problem), Step its step(observation), which returns a
// centibug.Decision. Safe from any thread (the bench's workers): every call into Python
// takes the GIL.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>

#include "centibug/planner.h"

namespace centibug::python {

class PythonPlanner : public Planner {
 public:
  explicit PythonPlanner(pybind11::object planner);
  ~PythonPlanner() override;
  PythonPlanner(const PythonPlanner&) = delete;
  PythonPlanner& operator=(const PythonPlanner&) = delete;

  void Reset(const Problem& problem) override;
  Decision Step(const Observation& observation) override;

 private:
  // Behind a pointer so that the destructor can drop the reference with the GIL held.
  std::unique_ptr<pybind11::object> planner_;
};

/// The planner for `planner`: a name (built-in or registered) with `params`, or a Python
/// planner object (which takes no params).
std::unique_ptr<Planner> PlannerFrom(const pybind11::object& planner, const PlannerParams& params);

}  // namespace centibug::python
