// Ray casts against segments, circles and polygons. Contact within kGeomEps counts as a hit,
// so grazing rays (through a vertex, along an edge, tangent to a circle) are never lost to
// rounding.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <utility>
#include <variant>

#include "centibug/geometry.h"
#include "core/polygon_edges.h"

namespace centibug {
namespace {

// Accepts a contact at distance t (metres) when it lies in [0, max_range] up to kGeomEps.
std::optional<double> WithinRange(double t, double max_range) {
  if (!(t >= -kGeomEps) || !(t <= max_range + kGeomEps)) return std::nullopt;
  return std::clamp(t, 0.0, std::max(max_range, 0.0));
}

}  // namespace

std::optional<double> RayCastSegment(const Ray& ray, const Segment& segment) {
  const Vec2 o = ray.origin;
  // An origin on the segment is a contact at 0 whatever the direction.
  if (DistancePointSegment(o, segment) <= kGeomEps) return WithinRange(0.0, ray.max_range);
  // Distances are reported in metres even if the caller's direction is not exactly unit.
  const Vec2 d = UnitDirection(ray.direction);
  if (d == Vec2{}) return std::nullopt;  // a ray with no direction is only a point probe
  const Vec2 e = segment.b - segment.a;
  // Perpendicular offsets of the segment's endpoints from the ray's line.
  const double off_a = Cross(d, segment.a - o);
  const double off_b = Cross(d, segment.b - o);
  const double ta = Dot(segment.a - o, d);
  const double tb = Dot(segment.b - o, d);
  if (std::abs(off_a) <= kGeomEps && std::abs(off_b) <= kGeomEps) {
    // Collinear (includes a zero-length segment on the line): first point of the segment
    // at or after the origin.
    if (std::max(ta, tb) < -kGeomEps) return std::nullopt;
    return WithinRange(std::max(std::min(ta, tb), 0.0), ray.max_range);
  }
  std::optional<double> best;
  const double denom = Cross(d, e);
  if (denom != 0.0) {
    const Vec2 ao = segment.a - o;
    const double t = Cross(ao, e) / denom;
    const double u = Cross(ao, d) / denom;  // position along the segment, 0 at a, 1 at b
    const double u_tol = kGeomEps / Norm(e);
    if (u >= -u_tol && u <= 1.0 + u_tol && t >= -kGeomEps) best = t;
  }
  // An endpoint within kGeomEps of the ray is a grazing contact even when the segment is so
  // oblique that the line intersection falls outside the u tolerance.
  for (const auto& [off, t_end] : {std::pair{off_a, ta}, std::pair{off_b, tb}}) {
    if (std::abs(off) <= kGeomEps && t_end >= 0.0 && (!best || t_end < *best)) best = t_end;
  }
  if (!best) return std::nullopt;
  return WithinRange(*best, ray.max_range);
}

std::optional<double> RayCastCircle(const Ray& ray, const Circle& circle) {
  const Vec2 m = ray.origin - circle.center;
  const double r = circle.radius;
  if (Norm(m) <= r + kGeomEps) return WithinRange(0.0, ray.max_range);
  const Vec2 d = UnitDirection(ray.direction);
  if (d == Vec2{}) return std::nullopt;
  const double t_closest = -Dot(m, d);
  if (t_closest < 0.0) return std::nullopt;   // outside and heading away
  const double miss = std::abs(Cross(d, m));  // closest approach of the line to the centre
  if (miss > r + kGeomEps) return std::nullopt;
  // (r - miss)(r + miss) avoids cancellation near tangency; clamp the tolerance band to 0.
  const double half_chord = std::sqrt(std::max(0.0, (r - miss) * (r + miss)));
  return WithinRange(t_closest - half_chord, ray.max_range);
}

std::optional<double> RayCastPolygon(const Ray& ray, const Polygon& polygon) {
  if (polygon.vertices.empty()) return std::nullopt;
  if (PointInPolygon(ray.origin, polygon)) return WithinRange(0.0, ray.max_range);
  std::optional<double> best;
  for (std::size_t i = 0; i < polygon.vertices.size(); ++i) {
    const std::optional<double> t = RayCastSegment(ray, internal::EdgeAt(polygon, i));
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

std::optional<double> RayCastShape(const Ray& ray, const Shape& shape) {
  if (const auto* circle = std::get_if<Circle>(&shape)) return RayCastCircle(ray, *circle);
  return RayCastPolygon(ray, std::get<Polygon>(shape));
}

}  // namespace centibug
