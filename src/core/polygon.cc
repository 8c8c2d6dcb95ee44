// Polygon construction, transforms, and shape predicates (area, convexity, simplicity).
#include <cmath>
#include <cstddef>
#include <optional>
#include <variant>

#include "centibug/geometry.h"
#include "core/convexity.h"
#include "core/polygon_edges.h"

namespace centibug {

using internal::EdgeAt;

Polygon MakeRectangle(const Pose2& pose, double length, double width) {
  const double hl = 0.5 * length;
  const double hw = 0.5 * width;
  Polygon local{{{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}}};
  return TransformPolygon(local, pose);
}

Polygon TransformPolygon(const Polygon& local, const Pose2& pose) {
  Polygon out;
  out.vertices.reserve(local.vertices.size());
  for (const Vec2& v : local.vertices) out.vertices.push_back(TransformPoint(pose, v));
  return out;
}

Shape TransformShape(const Shape& local, const Pose2& pose) {
  if (const auto* circle = std::get_if<Circle>(&local)) {
    return Circle{TransformPoint(pose, circle->center), circle->radius};
  }
  return TransformPolygon(std::get<Polygon>(local), pose);
}

double SignedArea(const Polygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  if (n < 3) return 0.0;
  // Shoelace relative to the first vertex, which keeps far-from-origin polygons accurate.
  const Vec2 o = polygon.vertices[0];
  double twice_area = 0.0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    twice_area += Cross(polygon.vertices[i] - o, polygon.vertices[i + 1] - o);
  }
  return 0.5 * twice_area;
}

namespace internal {

bool IsConvexByTurning(const Polygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  if (n < 3) return false;
  int turn_sign = 0;
  double total_turn = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon.vertices[(i + 1) % n] - polygon.vertices[i];
    const Vec2 e2 = polygon.vertices[(i + 2) % n] - polygon.vertices[(i + 1) % n];
    const double cross = Cross(e1, e2);
    total_turn += std::atan2(cross, Dot(e1, e2));
    // Collinear vertices (turn below a relative tolerance) do not break convexity.
    if (std::abs(cross) <= kGeomEps * Norm(e1) * Norm(e2)) continue;
    const int sign = cross > 0.0 ? 1 : -1;
    if (turn_sign != 0 && sign != turn_sign) return false;
    turn_sign = sign;
  }
  // Same-sign turns are not enough: a pentagram turns one way but winds twice.
  return turn_sign != 0 && std::abs(std::abs(total_turn) - 2.0 * kPi) < 1e-6;
}

}  // namespace internal

namespace {

// IsConvexByTurning's answer for a triangle or quadrilateral whose every turn is clearly
// away from collinear, without its atan2 and two hypot per vertex (a scan with the own
// body tests 5 rakes, issue 10); nullopt when it cannot tell that cheaply.
// Why the answers agree: each |cross| is more than twice the general test's tolerance
// (squared norms within [1e-60, 1e60], so nothing under- or overflows), so that test skips no
// turn and sees the same signs (the same expressions, so the same bits), and returns false
// at the first sign change, as here. With one sign throughout, each turn between the edge
// vectors lies strictly inside (0, pi) one way; the turns of a closed cycle of vectors add
// up to a multiple of 2 pi, which for 3 or 4 turns below pi each can only be 2 pi, and the
// summed atan2 values are within ~1e-14 of it, far inside the general test's 1e-6.
std::optional<bool> QuickConvexity(const Polygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  if (n != 3 && n != 4) return std::nullopt;
  constexpr double kSmallest = 1e-60;  // [m^2] squared edge lengths the shortcut takes
  constexpr double kLargest = 1e60;
  constexpr double kClearTurn2 = 4.0 * kGeomEps * kGeomEps;  // (2 kGeomEps)^2
  int turn_sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e1 = polygon.vertices[(i + 1) % n] - polygon.vertices[i];
    const Vec2 e2 = polygon.vertices[(i + 2) % n] - polygon.vertices[(i + 1) % n];
    const double n1 = NormSquared(e1);
    const double n2 = NormSquared(e2);
    if (!(n1 >= kSmallest && n1 <= kLargest && n2 >= kSmallest && n2 <= kLargest)) {
      return std::nullopt;
    }
    const double cross = Cross(e1, e2);
    if (!(cross * cross > kClearTurn2 * n1 * n2)) return std::nullopt;
    const int sign = cross > 0.0 ? 1 : -1;
    if (turn_sign != 0 && sign != turn_sign) return false;
    turn_sign = sign;
  }
  return true;
}

}  // namespace

bool IsConvex(const Polygon& polygon) {
  if (const std::optional<bool> quick = QuickConvexity(polygon)) return *quick;
  return internal::IsConvexByTurning(polygon);
}

bool IsSimple(const Polygon& polygon) {
  const std::size_t n = polygon.vertices.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Segment ei = EdgeAt(polygon, i);
    if (Distance(ei.a, ei.b) <= kGeomEps) return false;  // repeated vertex
    for (std::size_t j = i + 1; j < n; ++j) {
      const Segment ej = EdgeAt(polygon, j);
      const bool j_follows_i = j == i + 1;
      const bool i_follows_j = i == 0 && j == n - 1;
      if (j_follows_i || i_follows_j) {
        // Adjacent edges share one vertex; they must not fold back onto each other.
        const Vec2 far_of_j = j_follows_i ? ej.b : ej.a;
        const Vec2 far_of_i = j_follows_i ? ei.a : ei.b;
        if (DistancePointSegment(far_of_j, ei) <= kGeomEps ||
            DistancePointSegment(far_of_i, ej) <= kGeomEps) {
          return false;
        }
      } else if (SegmentsIntersect(ei, ej)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace centibug
