// The parts of the `centibug._core` module, one function per file (module.cc calls them).
#pragma once

#include <pybind11/pybind11.h>

namespace centibug::python {

void BindScenario(pybind11::module_& m);    // bind_scenario.cc: load, validate, planners
void BindSimulation(pybind11::module_& m);  // bind_simulation.cc: run, Simulator, types
void BindPlanner(pybind11::module_& m);     // bind_planner.cc: user planners in Python
void BindBench(pybind11::module_& m);       // bind_bench.cc: suites

}  // namespace centibug::python
