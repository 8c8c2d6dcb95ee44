// OBSTACLE_DETECTION for moving obstacles (M8): splits each scan's obstacles into static
// (S_obs) and moving (D_obs) ones from scans alone, and estimates velocities (eq 9).
//
// The paper matches points against S_obs and a provisional set TD_obs. Here the evidence
// that something moves is free-space violation: a return lies where, a short while ago, a
// beam passed through freely. A static obstacle can never do that, however the robot moves
// and whatever part of it comes into view, so static obstacles are not taken for moving ones.
#pragma once

#include <deque>
#include <vector>

#include "centibug/planner.h"
#include "centibug/range_sensor.h"
#include "planners/common/point_memory.h"
#include "planners/common/scan_features.h"

namespace centibug::planners {

struct TrackerParams {
  double baseline = 0.3;        ///< [s] how far back a scan must be to compare against
  double history = 1.0;         ///< [s] how long scans are kept
  double free_margin = 0.03;    ///< [m] a return this much inside an old beam's free range
  /// [m] range noise allowance: a return counts as moved in only if the old scan saw through
  /// it also this much farther along its own beam (where the surface may really be). From
  /// another viewpoint a noisy return on a face beside a corner lies past the corner.
  double range_allowance = 0.0;
  double violating_fraction = 0.3;  ///< of a cluster's returns, to class it as moving
  int min_violating = 3;        ///< returns, likewise
  double gate = 0.4;            ///< [m] farthest a tracked obstacle moves between scans
  double forget = 1.0;          ///< [s] a track unseen this long is dropped
  double depth_margin = 0.05;   ///< [m] added to the visible extent (the far side is unseen)
  double confirm = 0.4;         ///< [s] an obstacle tracked this long without moving is static
};

struct MovingTrack {
  int id = 0;
  /// Visible returns' centre and radius (+ depth margin); the radius only while classed
  /// moving (0 before: nothing reads it).
  Circle extent;
  Vec2 velocity;          ///< [m/s], eq 9 over the baseline
  double first_seen = 0;  ///< [s]
  double classified_at = -1;  ///< [s] when first classed as moving (-1: not moving)
  double last_seen = 0;
  bool moving = false;
  std::deque<std::pair<double, Vec2>> centres;  ///< (time, centre) over the history window
};

struct TrackerUpdate {
  std::vector<Vec2> static_points;  ///< this scan's returns that belong to static obstacles
  std::vector<const MovingTrack*> moving;  ///< obstacles classed as moving, seen this scan
  double identification_time = 0.0;  ///< [s] DOT spent on obstacles classed moving this scan
};

class ObstacleTracker {
 public:
  explicit ObstacleTracker(TrackerParams params = {});
  /// Processes one scan. Erases from `memory` the static points that a newly classed moving
  /// obstacle left behind while it was still unknown.
  TrackerUpdate Update(const Scan& scan, const ScanFeatures& features, PointMemory* memory);

 private:
  const Scan* Reference(double now) const;
  /// Whether `reference` saw through the return `point` seen from `sensor` (and through the
  /// range allowance beyond it).
  bool SeenThrough(const Scan& reference, Vec2 sensor, Vec2 point) const;

  TrackerParams params_;
  std::deque<Scan> past_;
  std::vector<MovingTrack> tracks_;
  int next_id_ = 0;
};

}  // namespace centibug::planners
