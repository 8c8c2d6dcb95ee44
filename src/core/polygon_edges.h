// Internal helper shared by the geometry sources: edge i of a polygon.
#pragma once

#include <cstddef>

#include "centibug/geometry.h"

namespace centibug::internal {

/// Edge from vertex i to vertex i+1 (wrapping). A one-vertex polygon has one zero-length edge.
inline Segment EdgeAt(const Polygon& polygon, std::size_t i) {
  const std::size_t n = polygon.vertices.size();
  return {polygon.vertices[i], polygon.vertices[(i + 1) % n]};
}

/// The segments cross at interior points of both, and are not parallel to within rounding
/// (distance.cc; SegmentsIntersect and DistanceSegmentSegment are built on it).
bool ProperlyCross(const Segment& s, const Segment& t);

}  // namespace centibug::internal
