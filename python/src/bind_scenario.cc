// Scenarios from Python: load a file or YAML text (errors as centibug.InputError with file,
// line, field), validate as `centibug validate` does, and the planner registry.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>

#include "bindings.h"
#include "centibug/planner.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"

namespace py = pybind11;

namespace centibug::python {
namespace {

LoadOptions Options(const std::optional<std::string>& data_dir) {
  LoadOptions options;
  if (data_dir) options.data_dir = *data_dir;
  return options;
}

py::dict ParamSpecDict(const ParamSpec& spec) {
  py::dict item;
  item["name"] = spec.name;
  item["default"] = spec.default_value;
  item["min"] = spec.min_value;
  item["max"] = spec.max_value;
  item["unit"] = spec.unit;
  item["help"] = spec.help;
  item["special"] = spec.special_value ? py::cast(*spec.special_value) : py::none();
  return item;
}

py::dict PlannerDict(const PlannerInfo& info, bool builtin) {
  py::dict item;
  item["name"] = info.name;
  item["summary"] = info.summary;
  item["citation"] = info.citation;
  item["builtin"] = builtin;
  item["calibration"] = info.calibration;  // straight, still: baselines, not planners
  py::list params;
  for (const ParamSpec& spec : info.params) params.append(ParamSpecDict(spec));
  item["params"] = params;
  return item;
}

}  // namespace

void BindScenario(py::module_& m) {
  py::class_<ScenarioDef>(m, "Scenario", "A parsed, validated scenario (see load_scenario).")
      .def_readonly("name", &ScenarioDef::name)
      .def_readonly("description", &ScenarioDef::description)
      .def_readonly("source", &ScenarioDef::source)
      .def_property_readonly("planner", [](const ScenarioDef& s) { return s.planner.type; })
      .def_property_readonly("planner_params",
                             [](const ScenarioDef& s) { return s.planner.params; })
      .def_property(
          "seed", [](const ScenarioDef& s) { return s.sim.seed; },
          [](ScenarioDef& s, std::uint64_t seed) { s.sim.seed = seed; })
      .def_property(
          "max_time", [](const ScenarioDef& s) { return s.sim.max_time; },
          [](ScenarioDef& s, double max_time) {
            if (!(max_time > 0.0)) throw py::value_error("max_time must be > 0");
            s.sim.max_time = max_time;
          })
      .def_property(
          "scan_record_every", [](const ScenarioDef& s) { return s.sim.scan_record_every; },
          [](ScenarioDef& s, int every) {
            if (every < 0) throw py::value_error("scan_record_every must be >= 0");
            s.sim.scan_record_every = every;
          })
      .def_property_readonly("start",
                             [](const ScenarioDef& s) {
                               return py::make_tuple(s.start.position.x, s.start.position.y,
                                                     s.start.heading);
                             })
      .def_property_readonly("goal",
                             [](const ScenarioDef& s) { return py::make_tuple(s.goal.x, s.goal.y); })
      .def_property_readonly("dt", [](const ScenarioDef& s) { return s.dt; })
      .def_property_readonly("rakes", [](const ScenarioDef& s) { return s.robot.rakes; })
      .def_property_readonly("obstacles", [](const ScenarioDef& s) { return s.obstacles.size(); })
      .def_property_readonly("moving_obstacles",
                             [](const ScenarioDef& s) { return s.moving.size(); })
      .def("with_planner",
           [](const ScenarioDef& s, const std::string& type, const PlannerParams& params) {
             const PlannerInfo* info = FindPlanner(type);
             if (info == nullptr) throw py::value_error("unknown planner '" + type + "'");
             ScenarioDef copy = s;
             copy.planner = PlannerSpec{type, ResolveParams(*info, params)};
             return copy;
           },
           py::arg("type"), py::arg("params") = PlannerParams{},
           "A copy that runs planner `type` with `params` (defaults for the rest)")
      .def("__repr__", [](const ScenarioDef& s) {
        return "<centibug.Scenario '" + s.name + "' planner " + s.planner.type + ">";
      });

  m.def(
      "load_scenario",
      [](const std::string& path, const std::optional<std::string>& data_dir) {
        return LoadScenario(path, Options(data_dir));
      },
      py::arg("path"), py::arg("data_dir") = py::none(),
      "Reads and validates a scenario file; `data:` paths resolve against data_dir");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& source_name, const std::string& base_dir,
         const std::optional<std::string>& data_dir) {
        return ParseScenario(text, source_name, base_dir, Options(data_dir));
      },
      py::arg("text"), py::arg("source_name") = "<text>", py::arg("base_dir") = ".",
      py::arg("data_dir") = py::none(), "The same from YAML text");
  m.def("default_scenario", &DefaultScenario, "The built-in default (the paper's Figure 12)");
  m.def(
      "validate",
      [](const ScenarioDef& scenario) {
        CheckRunnable(scenario);  // what `centibug validate` does after loading
      },
      py::arg("scenario"), "Builds the world, planner and simulator a run needs (or raises)");

  m.def("planners", [] {
    py::list out;
    for (const PlannerInfo& info : PlannerRegistry()) out.append(PlannerDict(info, true));
    for (const std::string& name : UserPlannerNames()) {
      if (const PlannerInfo* info = FindPlanner(name)) out.append(PlannerDict(*info, false));
    }
    return out;
  });
}

}  // namespace centibug::python
