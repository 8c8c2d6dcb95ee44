// Safety checks on the robot's virtual circle (M5, M6): is the corridor of half-width r along
// a straight move, or the circle at a point, free of every obstacle point the robot knows?
#pragma once

#include <functional>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/range_sensor.h"
#include "planners/common/point_memory.h"

namespace centibug::planners {

/// [m] a remembered point is stale when the current scan sees this far past it.
inline constexpr double kStaleMargin = 0.03;

/// What the robot knows of obstacles: this step's returns and the remembered static points.
struct KnownPoints {
  const std::vector<Vec2>* scan_points = nullptr;
  const PointMemory* memory = nullptr;
  /// When set, remembered points this scan sees through are stale (an obstacle that has
  /// moved away) and are ignored.
  const Scan* current = nullptr;
};

/// Whether moving the circle of `radius` straight from `from` to `to` brings it closer than
/// `radius` to a known point. A point the circle is already too close to blocks only if the
/// move brings the circle nearer to it (so the robot may always back away from contact).
bool CorridorBlocked(const KnownPoints& known, Vec2 from, Vec2 to, double radius);

/// CorridorBlocked, except that a point does not block when `tolerated(p, closest)` holds,
/// `closest` being the circle's least distance to p over the move [m].
bool CorridorBlockedUnless(const KnownPoints& known, Vec2 from, Vec2 to, double radius,
                           const std::function<bool(Vec2, double)>& tolerated);

/// Whether a circle at `center` is closer than `radius` to any known point.
bool CircleBlocked(const KnownPoints& known, Vec2 center, double radius);

}  // namespace centibug::planners
