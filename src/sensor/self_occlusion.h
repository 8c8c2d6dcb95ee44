// Self-occlusion (issue 10 item 4): the robot's own rakes are solid to its range sensor, as
// they are to a real lidar mounted on the head. Beams are cast against the true rectangles
// of the followers (rakes 1..N-1; the head carries the sensor at its centre and is not
// cast). The ROS-style footprint filter that then reports these beams as "own body" is in
// range_sensor.cc (sensor.self_filter, docs/robot.md "The range sensor"). Each rake is cast
// by Cyrus-Beck clipping: M. Cyrus, J. Beck, "Generalized two- and three-dimensional
// clipping", Computers & Graphics 3(1), 23-28, 1978.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "centibug/geometry.h"
#include "centibug/world.h"

namespace centibug::sensor_internal {

/// Casts the beams of `fan` against `body` (polygons, world frame; rakes are convex): where
/// beam i meets one nearer than ranges[i] (the world's range, +inf for none) within
/// fan.max_range, ranges[i] becomes that distance [m] (0 when the origin lies inside) and
/// on_body[i] = 1; other entries stay as they are. Each polygon is cast only against the
/// beams whose angles reach its bounding circle and whose range is not already nearer.
/// Returns the beams it set on_body for as [first, end) (first == end when none), so that
/// the footprint filter looks at those alone.
struct BodyBeams {
  std::size_t first = 0;
  std::size_t end = 0;
};
BodyBeams CastOwnBody(const RayFan& fan, std::span<const Polygon> body, std::span<double> ranges,
                      std::span<std::uint8_t> on_body);

}  // namespace centibug::sensor_internal
