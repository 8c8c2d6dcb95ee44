// Metrics: pure functions of (scenario, trace).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "centibug/scenario.h"
#include "centibug/simulator.h"

namespace centibug {

struct Metrics {
  std::string outcome;
  std::string reason;
  double sim_time_s = 0.0;
  /// [s] TC of section 3.2: sum over rakes of C_i = distance_i / v + rotation_i / omega +
  /// sum of DOT (so the DOT sum counts once per rake). The head's rotation includes pans.
  double time_cost_tc_s = 0.0;
  double head_path_length_m = 0.0;
  std::vector<double> link_path_length_m;  ///< one per rake, head first
  /// [m] closest any rake came to any obstacle, capped at kClearanceCap.
  double min_clearance_m = 0.0;
  /// No obstacle ever came within kClearanceCap: min_clearance_m is only the cap (result.json
  /// writes null, the CLI "none within 10 m").
  bool clearance_capped = false;
  /// [m] closest any rake came to a moving obstacle, capped at kClearanceCap.
  double min_clearance_moving_m = 0.0;
  /// No moving obstacle (or none within kClearanceCap): min_clearance_moving_m is the cap.
  bool moving_clearance_capped = false;
  int collisions = 0;
  int collisions_static = 0;
  int collisions_moving = 0;
  int collisions_self = 0;  ///< rake against rake of the same chain
  /// Collisions by the part of the chain that made them (rake 0; the last rake; any other),
  /// whatever it met. A chain of one rake has a head only.
  int collisions_head = 0;
  int collisions_body = 0;
  int collisions_tail = 0;
  /// Collisions in a step in which the head did not drive (waiting, panning or turning in
  /// place): what a pedestrian does to a robot that stands in its way.
  int collisions_at_rest = 0;
  /// Share [0, 1] of the run's simulated time with some rake closer than kDiscomfortDistance
  /// to a moving obstacle (the discomfort of crowd-navigation benchmarks).
  double discomfort = 0.0;
  /// [s] simulated time the head stood still (no drive) while a moving obstacle within
  /// kApproachDistance of the chain came closer.
  double still_while_approached_s = 0.0;
  double first_collision_time_s = -1.0;  ///< -1 if none
  std::int64_t steps = 0;
  double planner_us_per_step = 0.0;  ///< wall-clock (not part of the trace hash)
  std::string planner;
  std::uint64_t seed = 0;
  /// [m] largest distance of a rake centre (any frame) from the polyline of head positions,
  /// which starts with the initial straight chain (tail to head).
  double max_off_tracking_m = 0.0;
  /// [m] when the planner reports its localised head pose (PlannerOverlay::estimated_head):
  /// the largest and the last distance of that estimate from the true head pose at the same
  /// instant (the start of its step); -1 when it reports none.
  double localisation_error_max_m = -1.0;
  double localisation_error_final_m = -1.0;
  std::uint64_t trace_hash = 0;
};

/// [m] A moving obstacle nearer than this to any rake counts toward Metrics::discomfort.
inline constexpr double kDiscomfortDistance = 0.2;
/// [m] A moving obstacle within this of the chain that comes closer while the head stands
/// still counts toward Metrics::still_while_approached_s.
inline constexpr double kApproachDistance = 1.0;

/// Uses the trace only, except for the planner name and seed taken from `scenario`.
Metrics ComputeMetrics(const ScenarioDef& scenario, const Trace& trace);

}  // namespace centibug
