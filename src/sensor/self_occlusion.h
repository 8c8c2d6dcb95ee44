// Self-occlusion (issue 10 item 4): the robot's own rakes are solid to its range sensor, as
// they are to a real lidar mounted on the head. Beams are cast against the true rectangles
// of the followers (rakes 1..N-1; the head carries the sensor at its centre and is not
// cast). The ROS-style footprint filter that then reports these beams as "own body" is in
// range_sensor.cc (sensor.self_filter, docs/robot.md "The range sensor").
#pragma once

#include <span>

#include "centibug/geometry.h"
#include "centibug/world.h"

namespace centibug::sensor_internal {

/// body_ranges[i] = distance [m] along beam i of `fan` to the nearest polygon of `body`
/// (convex, world frame) within fan.max_range, or +inf; 0 when the origin lies inside one.
/// Each polygon is cast only against the beams whose angles reach its bounding circle.
/// body_ranges.size() must equal fan.directions.size().
void CastOwnBody(const RayFan& fan, std::span<const Polygon> body, std::span<double> body_ranges);

}  // namespace centibug::sensor_internal
