// Running scenarios from Python: the decision types, the observation a planner sees, one
// call for a whole run, and a Simulation to step through (the Env in env.py wraps it).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "bindings.h"
#include "centibug/metrics.h"
#include "centibug/output.h"
#include "centibug/reference.h"
#include "centibug/robot.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "convert.h"
#include "python_planner.h"

namespace py = pybind11;

namespace centibug::python {
namespace {

py::tuple PointTuple(Vec2 p) { return py::make_tuple(p.x, p.y); }

// The scenario with the run's overrides: another planner type changes the name metrics
// report; a seed replaces sim.seed.
ScenarioDef WithOverrides(ScenarioDef scenario, const py::object& planner,
                          std::optional<std::uint64_t> seed) {
  if (py::isinstance<py::str>(planner)) {
    scenario.planner.type = planner.cast<std::string>();
  } else if (!planner.is_none()) {
    scenario.planner.type = py::str(py::type::of(planner).attr("__name__"));
  }
  if (seed) scenario.sim.seed = *seed;
  return scenario;
}

// A simulation that owns its scenario and world (a Python user cannot keep a C++ World
// alive for the simulator), so nothing dangles whatever Python collects.
class Simulation {
 public:
  Simulation(const ScenarioDef& scenario, const py::object& planner, const PlannerParams& params,
             std::optional<std::uint64_t> seed)
      : scenario_(WithOverrides(scenario, planner, seed)),
        world_(std::make_unique<World>(BuildWorld(scenario_))),
        simulator_(*world_, BuildProblem(scenario_), scenario_.sim,
                   planner.is_none()
                       ? MakePlanner(scenario_.planner.type, scenario_.planner.params)
                       : PlannerFrom(planner, params)) {}

  void Reset() {
    const py::gil_scoped_release release;
    simulator_.Reset();
  }
  bool Step(const std::optional<Decision>& decision) {
    const py::gil_scoped_release release;
    return decision ? simulator_.Step(*decision) : simulator_.Step();
  }
  bool RunToEnd() {
    const py::gil_scoped_release release;
    while (simulator_.Step()) {
    }
    return simulator_.Done();
  }
  Simulator& simulator() { return simulator_; }
  const ScenarioDef& scenario() const { return scenario_; }
  // result.json's text for the trace so far (the Python side parses it into a dict).
  std::string MetricsJson() const {
    return ResultJson(scenario_, ComputeMetrics(scenario_, simulator_.trace()));
  }

 private:
  ScenarioDef scenario_;
  std::unique_ptr<World> world_;
  Simulator simulator_;
};

void BindTypes(py::module_& m) {
  py::enum_<CommandType>(m, "CommandType")
      .value("stop", CommandType::kStop)
      .value("turn", CommandType::kTurn)
      .value("forward", CommandType::kForward)
      .value("reverse", CommandType::kReverse)
      .value("pan", CommandType::kPan);
  py::enum_<PlannerStatus>(m, "PlannerStatus")
      .value("running", PlannerStatus::kRunning)
      .value("reached", PlannerStatus::kReached)
      .value("unreachable", PlannerStatus::kUnreachable)
      .value("stuck", PlannerStatus::kStuck)
      .value("error", PlannerStatus::kError);

  py::class_<Decision>(m, "Decision",
                       "What a planner does this step: a command (at most v*dt or omega*dt of "
                       "it happens per step) and its status.")
      .def(py::init([](CommandType command, double amount, PlannerStatus status,
                       std::string reason) {
             Decision decision;
             decision.command = {command, amount};
             decision.status = status;
             decision.reason = std::move(reason);
             return decision;
           }),
           py::arg("command") = CommandType::kStop, py::arg("amount") = 0.0,
           py::arg("status") = PlannerStatus::kRunning, py::arg("reason") = "")
      .def_property(
          "command", [](const Decision& d) { return d.command.type; },
          [](Decision& d, CommandType type) { d.command.type = type; })
      .def_property(
          "amount", [](const Decision& d) { return d.command.amount; },
          [](Decision& d, double amount) { d.command.amount = amount; })
      .def_readwrite("status", &Decision::status)
      .def_readwrite("reason", &Decision::reason)
      .def_property(
          "mode", [](const Decision& d) { return d.overlay.mode; },
          [](Decision& d, std::string mode) { d.overlay.mode = std::move(mode); },
          "shown in the player and the snapshots")
      .def_property(
          "target",
          [](const Decision& d) -> py::object {
            return d.overlay.target ? py::object(PointTuple(*d.overlay.target)) : py::none();
          },
          [](Decision& d, const std::optional<std::pair<double, double>>& target) {
            d.overlay.target = target ? std::optional<Vec2>(Vec2{target->first, target->second})
                                      : std::nullopt;
          },
          "where the head is going, (x, y) or None (drawn in the player)")
      .def("__repr__", [](const Decision& d) {
        return "Decision(command=" + std::string(py::str(py::cast(d.command.type))) +
               ", amount=" + std::to_string(d.command.amount) +
               ", status=" + std::string(py::str(py::cast(d.status))) + ")";
      });

  py::class_<Observation>(m, "Observation", "What the planner sees at the start of a step.")
      .def_readonly("time", &Observation::time)
      .def_property_readonly("rakes", [](const Observation& o) { return PosesArray(o.rakes); },
                             "(K, 3) [x, y, heading] of every rake, head first (odometry)")
      .def_readonly("sensor_pan", &Observation::sensor_pan)
      .def_property_readonly("ranges",
                             [](const Observation& o) { return DoubleArray(o.scan.ranges); },
                             "(B,) ranges in LaserScan layout (beam 0 on the right); inf = none, "
                             "nan = unknown (own body with sensor.self_filter)")
      .def_property_readonly(
          "own_body",
          [](const Observation& o) {
            py::array_t<bool> mask(static_cast<py::ssize_t>(o.scan.size()));
            auto out = mask.mutable_unchecked<1>();
            for (std::size_t i = 0; i < o.scan.size(); ++i) {
              out(static_cast<py::ssize_t>(i)) = o.scan.OwnBody(i);
            }
            return mask;
          },
          "(B,) bool: the beam's return was the robot's own body (reported as nan)")
      .def_property_readonly("angle_min", [](const Observation& o) { return o.scan.angle_min; })
      .def_property_readonly("angle_increment",
                             [](const Observation& o) { return o.scan.angle_increment; })
      .def_property_readonly("range_min", [](const Observation& o) { return o.scan.range_min; })
      .def_property_readonly("range_max", [](const Observation& o) { return o.scan.range_max; })
      .def_property_readonly("sensor_pose",
                             [](const Observation& o) {
                               const Pose2& p = o.scan.sensor_pose;
                               return py::make_tuple(p.position.x, p.position.y, p.heading);
                             })
      .def_property_readonly(
          "allowed_turn_ccw", [](const Observation& o) { return o.allowed_turn.ccw(); },
          "[rad] largest CCW head turn the joint limit permits now (worked out when asked; "
          "ask during the step)")
      .def_property_readonly(
          "allowed_turn_cw", [](const Observation& o) { return o.allowed_turn.cw(); },
          "[rad] largest CW head turn, a positive number")
      .def_readonly("reversible_distance", &Observation::reversible_distance)
      .def_readonly("reverse_jackknifed", &Observation::reverse_jackknifed,
                    "The last step's reverse was cut short: the passive trailers would "
                    "jack-knife (robot.kinematics trailer).");

  py::class_<Problem>(m, "Problem", "The task and the robot, given to a planner's reset().")
      .def_property_readonly("start", [](const Problem& p) { return PointTuple(p.start); })
      .def_readonly("start_heading", &Problem::start_heading)
      .def_property_readonly("goal", [](const Problem& p) { return PointTuple(p.goal); })
      .def_readonly("goal_tolerance", &Problem::goal_tolerance)
      .def_readonly("dt", &Problem::dt)
      .def_property_readonly("rakes", [](const Problem& p) { return p.chain.rakes; })
      .def_property_readonly("speed", [](const Problem& p) { return p.chain.speed; })
      .def_property_readonly("turn_rate", [](const Problem& p) { return p.chain.turn_rate; })
      .def_property_readonly("hitch_spacing",
                             [](const Problem& p) { return p.chain.hitch_spacing; })
      .def_property_readonly("max_joint_angle",
                             [](const Problem& p) { return p.chain.max_joint_angle; })
      .def_property_readonly("kinematics",
                             [](const Problem& p) { return KinematicsName(p.chain.kinematics); })
      .def_property_readonly("virtual_radius",
                             [](const Problem& p) { return VirtualRadius(p.chain.rake); })
      .def_property_readonly("fov", [](const Problem& p) { return p.sensor.fov; })
      .def_property_readonly("range_max", [](const Problem& p) { return p.sensor.range_max; })
      .def_property_readonly("pan_limit", [](const Problem& p) { return p.sensor.pan_limit; })
      .def_property_readonly("self_filter", [](const Problem& p) { return p.sensor.self_filter; });
}

}  // namespace

void BindSimulation(py::module_& m) {
  BindTypes(m);

  py::class_<Simulation>(m, "Simulation",
                         "One run, step by step (reset, then step until done).")
      .def(py::init<const ScenarioDef&, const py::object&, const PlannerParams&,
                    std::optional<std::uint64_t>>(),
           py::arg("scenario"), py::arg("planner") = py::none(),
           py::arg("params") = PlannerParams{}, py::arg("seed") = py::none())
      .def("reset", &Simulation::Reset)
      .def("step", &Simulation::Step, py::arg("decision") = py::none(),
           "One step with `decision`, or with the planner's when None; returns not done")
      .def("run_to_end", &Simulation::RunToEnd)
      .def_property_readonly("done", [](Simulation& s) { return s.simulator().Done(); })
      .def_property_readonly("observation",
                             [](Simulation& s) { return s.simulator().observation(); })
      .def_property_readonly("time",
                             [](Simulation& s) {
                               const Trace& t = s.simulator().trace();
                               return t.frames.empty() ? 0.0 : t.frames.back().time;
                             })
      .def_property_readonly("steps",
                             [](Simulation& s) { return s.simulator().trace().frames.size(); })
      .def_property_readonly("outcome",
                             [](Simulation& s) -> py::object {
                               if (!s.simulator().Done()) return py::none();
                               return py::str(OutcomeName(s.simulator().trace().outcome));
                             })
      .def_property_readonly("reason",
                             [](Simulation& s) { return s.simulator().trace().reason; })
      .def_property_readonly("problem", [](Simulation& s) { return s.simulator().problem(); })
      .def("trace_arrays", [](Simulation& s) { return TraceArrays(s.simulator().trace()); })
      .def("trace_hash",
           [](Simulation& s) {
             char text[17];
             std::snprintf(text, sizeof text, "%016llx",
                           static_cast<unsigned long long>(TraceHash(s.simulator().trace())));
             return std::string(text);
           })
      .def("metrics_json", &Simulation::MetricsJson)
      .def("write_outputs",
           [](Simulation& s, const std::string& out_dir) {
             const World world = BuildWorld(s.scenario());
             WriteRunOutputs(out_dir, s.scenario(), world, s.simulator().trace(),
                             ComputeMetrics(s.scenario(), s.simulator().trace()));
           },
           py::arg("out_dir"), "result.json, trace.csv, snapshots.svg, player.html");

  m.def(
      "compare_svg",
      [](const ScenarioDef& scenario, const std::vector<std::pair<std::string, py::object>>& entries) {
        // As `centibug compare`: same robot, sensor, seed and world; planners other than the
        // scenario's own take their defaults; the optimal reference dashed.
        const World world = BuildWorld(scenario);
        std::vector<Trace> traces;
        traces.reserve(entries.size());
        std::vector<ComparedRun> runs;
        py::list metrics;
        for (const auto& [label, planner] : entries) {
          ScenarioDef variant = WithOverrides(scenario, planner, std::nullopt);
          if (py::isinstance<py::str>(planner) && variant.planner.type != scenario.planner.type) {
            const PlannerInfo* info = FindPlanner(variant.planner.type);
            if (info == nullptr) throw py::value_error("unknown planner '" + label + "'");
            variant.planner.params = ResolveParams(*info, {});
          }
          variant.sim.scan_record_every = 0;
          Simulator simulator(world, BuildProblem(variant), variant.sim,
                              PlannerFrom(planner, py::isinstance<py::str>(planner)
                                                       ? variant.planner.params
                                                       : PlannerParams{}));
          {
            const py::gil_scoped_release release;
            traces.push_back(simulator.Run());
          }
          const Metrics run_metrics = ComputeMetrics(variant, traces.back());
          metrics.append(py::make_tuple(label, ResultJson(variant, run_metrics)));
          runs.push_back({label, &traces.back(), run_metrics});
        }
        const ReferencePath reference = OptimalPath(scenario);
        const std::string svg = CompareSvg(
            scenario, world, runs, reference.found ? reference.points : std::vector<Vec2>{},
            reference.found ? reference.length_m : 0.0);
        return py::make_tuple(svg, metrics);
      },
      py::arg("scenario"), py::arg("planners"));
}

}  // namespace centibug::python
