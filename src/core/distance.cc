// Closest points, containment and distances.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <variant>

#include "centibug/geometry.h"
#include "core/polygon_edges.h"

namespace centibug {

using internal::EdgeAt;
using internal::ProperlyCross;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Distance between segments that do not properly cross: attained at an endpoint.
double EndpointDistance(const Segment& s, const Segment& t) {
  return std::min({DistancePointSegment(s.a, t), DistancePointSegment(s.b, t),
                   DistancePointSegment(t.a, s), DistancePointSegment(t.b, s)});
}

double DistanceToBoundary(Vec2 p, const Polygon& polygon) {
  double best = kInf;
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    best = std::min(best, DistancePointSegment(p, EdgeAt(polygon, i)));
  }
  return best;
}

}  // namespace

// Strictly opposite signs: the segments cross at interior points of both. Not for segments
// parallel to within rounding: on two collinear edges (a straight chain's rakes side by side
// along a diagonal) the four orientations are rounding noise of either sign, and two
// disjoint edges 15 mm apart came out "crossing" (a false self-collision in full.yaml);
// such segments are left to the endpoint distance, which is exact for them.
bool internal::ProperlyCross(const Segment& s, const Segment& t) {
  const double d1 = Cross(t.b - t.a, s.a - t.a);
  const double d2 = Cross(t.b - t.a, s.b - t.a);
  const double d3 = Cross(s.b - s.a, t.a - s.a);
  const double d4 = Cross(s.b - s.a, t.b - s.a);
  if (!(((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
        ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))) {
    return false;
  }
  constexpr double kParallelSine = 1e-12;  // |sin| of the angle between the segments
  return std::abs(Cross(s.b - s.a, t.b - t.a)) >
         kParallelSine * Norm(s.b - s.a) * Norm(t.b - t.a);
}

Vec2 ClosestPointOnSegment(Vec2 p, const Segment& segment) {
  const Vec2 d = segment.b - segment.a;
  const double len2 = NormSquared(d);
  if (len2 == 0.0) return segment.a;  // zero-length segment is a point
  const double t = std::clamp(Dot(p - segment.a, d) / len2, 0.0, 1.0);
  return segment.a + d * t;
}

double DistancePointSegment(Vec2 p, const Segment& segment) {
  return Distance(p, ClosestPointOnSegment(p, segment));
}

bool PointInPolygon(Vec2 p, const Polygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  if (n == 0) return false;
  // The boundary (within kGeomEps) is inside; decide that first so the crossing count below
  // never has to deal with points on edges.
  if (DistanceToBoundary(p, polygon) <= kGeomEps) return true;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon.vertices[j];
    const Vec2 b = polygon.vertices[i];
    // Half-open rule on y so a horizontal ray through a vertex counts it once.
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x_cross = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x_cross) inside = !inside;
    }
  }
  return inside;
}

double DistancePointPolygon(Vec2 p, const Polygon& polygon) {
  if (polygon.vertices.empty()) return kInf;
  if (PointInPolygon(p, polygon)) return 0.0;
  return DistanceToBoundary(p, polygon);
}

double DistancePointShape(Vec2 p, const Shape& shape) {
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    return std::max(0.0, Distance(p, circle->center) - circle->radius);
  }
  return DistancePointPolygon(p, std::get<Polygon>(shape));
}

bool SegmentsIntersect(const Segment& s, const Segment& t) {
  // Touching, collinear overlap and degenerate (point) segments all fall to the distance test.
  return ProperlyCross(s, t) || EndpointDistance(s, t) <= kGeomEps;
}

double DistanceSegmentSegment(const Segment& s, const Segment& t) {
  return ProperlyCross(s, t) ? 0.0 : EndpointDistance(s, t);
}

}  // namespace centibug
