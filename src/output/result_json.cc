// result.json: the run's metrics plus what is needed to reproduce and identify the run.
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "centibug/output.h"
#include "centibug/robot.h"

namespace centibug {
namespace {

using nlohmann::json;

/// JSON has no NaN / infinity: such values become null.
json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

}  // namespace

std::string ResultJson(const ScenarioDef& scenario, const Metrics& metrics) {
  json links = json::array();
  for (const double length : metrics.link_path_length_m) links.push_back(Number(length));
  json params = json::object();
  for (const auto& [name, value] : scenario.planner.params) params[name] = Number(value);

  json result = json::object();
  result["outcome"] = metrics.outcome;
  result["reason"] = metrics.reason;
  result["sim_time_s"] = Number(metrics.sim_time_s);
  result["time_cost_tc_s"] = Number(metrics.time_cost_tc_s);
  result["head_path_length_m"] = Number(metrics.head_path_length_m);
  result["link_path_length_m"] = links;
  // null when nothing came within kClearanceCap: the cap is not a measured clearance.
  result["min_clearance_m"] =
      metrics.clearance_capped ? json(nullptr) : Number(metrics.min_clearance_m);
  result["min_clearance_moving_m"] =
      metrics.moving_clearance_capped ? json(nullptr) : Number(metrics.min_clearance_moving_m);
  result["collisions"] = metrics.collisions;
  result["collisions_static"] = metrics.collisions_static;
  result["collisions_moving"] = metrics.collisions_moving;
  result["collisions_self"] = metrics.collisions_self;
  result["collisions_head"] = metrics.collisions_head;
  result["collisions_body"] = metrics.collisions_body;
  result["collisions_tail"] = metrics.collisions_tail;
  result["collisions_at_rest"] = metrics.collisions_at_rest;
  result["discomfort"] = Number(metrics.discomfort);
  result["still_while_approached_s"] = Number(metrics.still_while_approached_s);
  result["first_collision_time_s"] =
      metrics.first_collision_time_s < 0.0 ? json(nullptr) : Number(metrics.first_collision_time_s);
  result["steps"] = metrics.steps;
  result["planner_us_per_step"] = Number(metrics.planner_us_per_step);
  result["planner"] = metrics.planner.empty() ? scenario.planner.type : metrics.planner;
  result["planner_params"] = params;
  result["seed"] = metrics.seed;
  result["scenario"] = scenario.name;
  result["scenario_source"] = scenario.source;
  result["max_off_tracking_m"] = Number(metrics.max_off_tracking_m);
  if (metrics.localisation_error_max_m >= 0.0) {
    result["localisation_error_max_m"] = Number(metrics.localisation_error_max_m);
    result["localisation_error_final_m"] = Number(metrics.localisation_error_final_m);
  }
  // A string: 64-bit integers do not survive JSON readers that use doubles.
  result["trace_hash"] = fmt::format("{:016x}", metrics.trace_hash);
  result["robot"] = {
      {"rakes", scenario.robot.rakes},
      {"virtual_radius_m", Number(VirtualRadius(scenario.robot.rake))},
      {"chain_length_m", Number(ChainLength(scenario.robot))},
      {"speed", Number(scenario.robot.speed)},
      {"turn_rate", Number(scenario.robot.turn_rate)},
      {"kinematics", KinematicsName(scenario.robot.kinematics)},
  };
  result["task"] = {
      {"start",
       {Number(scenario.start.position.x), Number(scenario.start.position.y),
        Number(scenario.start.heading)}},
      {"goal", {Number(scenario.goal.x), Number(scenario.goal.y)}},
      {"goal_tolerance_m", Number(scenario.goal_tolerance)},
      {"dt_s", Number(scenario.dt)},
  };
  // `replace`: a scenario name with broken UTF-8 must not make the whole output fail.
  return result.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

}  // namespace centibug
