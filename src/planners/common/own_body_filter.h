// The planner's own footprint filter (issue 10 item 4). With sensor.self_filter on, the
// sensor already reports beams that stop on the robot's own followers as unknown (NaN,
// Scan::own_body). With it off they arrive as ordinary returns; this filter, run at each
// planner family's one perception entry (DecisionEngine::Step, BoundaryBugBase::Step),
// treats them the same way from the planner's own observed rake poses, as ROS
// laser_filters' LaserScanFootprintFilter (ros-perception/laser_filters) does with the
// robot's footprint: a return that lands on a
// follower's rectangle (grown by a tolerance for the sensor's noise) is unknown, never an
// obstacle and never free space. So a planner sees the same scan whichever way the
// sensor's filter is set (noise-free: bit for bit).
#pragma once

#include "centibug/planner.h"

namespace centibug::planners {

class OwnBodyFilter {
 public:
  /// `observation` as the planner should see it: `observation` itself when none of its
  /// returns lies on the followers (rakes 1..N-1 of observation.rakes), else a copy held
  /// here (valid until the next call) with those returns NaN and own_body set.
  const Observation& Apply(const Observation& observation, const Problem& problem);

 private:
  Observation filtered_;
};

/// Whether world point `p` lies on follower rectangle `rake` (centre pose) of `def`, grown
/// by `margin` [m] on every side.
bool OnRake(Vec2 p, const Pose2& rake, const RakeDef& def, double margin);

}  // namespace centibug::planners
