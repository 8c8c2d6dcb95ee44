// Overlap tests and shape-to-shape distances. Touching (within kGeomEps) counts as overlap.
#include <algorithm>
#include <cstddef>
#include <limits>
#include <variant>

#include "centibug/geometry.h"
#include "core/polygon_edges.h"

namespace centibug {

using internal::EdgeAt;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool AnyEdgesIntersect(const Polygon& a, const Polygon& b) {
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    const Segment ea = EdgeAt(a, i);
    for (std::size_t j = 0; j < b.vertices.size(); ++j) {
      if (SegmentsIntersect(ea, EdgeAt(b, j))) return true;
    }
  }
  return false;
}

bool BoxesMeet(const Polygon& a, const Polygon& b) {
  return Overlaps(Expanded(BoundsOf(a), kGeomEps), BoundsOf(b));
}

// One lies wholly inside the other (then any of its vertices is inside): for two non-empty
// polygons whose boundaries do not meet.
bool OneInsideOther(const Polygon& a, const Polygon& b) {
  return PointInPolygon(a.vertices[0], b) || PointInPolygon(b.vertices[0], a);
}

}  // namespace

bool PolygonsOverlap(const Polygon& a, const Polygon& b) {
  if (a.vertices.empty() || b.vertices.empty()) return false;
  if (!BoxesMeet(a, b)) return false;
  // Works for simple non-convex polygons: either the boundaries meet, or one lies inside.
  return AnyEdgesIntersect(a, b) || OneInsideOther(a, b);
}

bool PolygonCircleOverlap(const Polygon& polygon, const Circle& circle) {
  if (polygon.vertices.empty()) return false;
  if (PointInPolygon(circle.center, polygon)) return true;
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    if (DistancePointSegment(circle.center, EdgeAt(polygon, i)) <= circle.radius + kGeomEps) {
      return true;
    }
  }
  return false;
}

bool ShapeOverlapsPolygon(const Shape& shape, const Polygon& polygon) {
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    return PolygonCircleOverlap(polygon, *circle);
  }
  return PolygonsOverlap(std::get<Polygon>(shape), polygon);
}

// PolygonsOverlap(a, b) ? 0 : the least DistanceSegmentSegment over all pairs of edges, the
// same bits with each distance worked out once (the clearance search's inner loop, once per
// grid cell): two edges that do not properly cross are EndpointDistance apart, the least of
// four vertex-to-edge distances, and every vertex-to-edge distance belongs to two pairs; the
// overlap test's SegmentsIntersect is ProperlyCross or such a distance within kGeomEps.
double DistancePolygonPolygon(const Polygon& a, const Polygon& b) {
  if (a.vertices.empty() || b.vertices.empty()) return kInf;
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    const Segment ea = EdgeAt(a, i);
    for (std::size_t j = 0; j < b.vertices.size(); ++j) {
      if (internal::ProperlyCross(ea, EdgeAt(b, j))) return 0.0;
    }
  }
  double best = kInf;
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    const Segment ea = EdgeAt(a, i);
    for (const Vec2 v : b.vertices) best = std::min(best, DistancePointSegment(v, ea));
  }
  for (std::size_t j = 0; j < b.vertices.size(); ++j) {
    const Segment eb = EdgeAt(b, j);
    for (const Vec2 v : a.vertices) best = std::min(best, DistancePointSegment(v, eb));
  }
  // As PolygonsOverlap: boxes apart, no overlap; else edges that meet, or one inside the other.
  if (BoxesMeet(a, b) && (best <= kGeomEps || OneInsideOther(a, b))) return 0.0;
  return best;
}

double DistancePolygonCircle(const Polygon& polygon, const Circle& circle) {
  if (polygon.vertices.empty()) return kInf;
  return std::max(0.0, DistancePointPolygon(circle.center, polygon) - circle.radius);
}

double DistanceShapePolygon(const Shape& shape, const Polygon& polygon) {
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    return DistancePolygonCircle(polygon, *circle);
  }
  return DistancePolygonPolygon(std::get<Polygon>(shape), polygon);
}

}  // namespace centibug
