#include "world/ray_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

namespace centibug::internal {
namespace {

// The shapes are grown by this much [m]: far above kGeomEps (the exact test's grazing
// tolerance) plus rounding, so the filter never rules out a contact the exact test finds.
constexpr double kFilterMargin = 1e-7;

}  // namespace

void RayFilters::Build(const std::vector<Shape>& shapes) {
  entries_.assign(shapes.size(), Entry{});
  planes_.clear();
  circles_.clear();
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    Entry& entry = entries_[i];
    if (const auto* circle = std::get_if<Circle>(&shapes[i])) {
      entry.kind = Kind::kCircle;
      entry.first = static_cast<std::uint32_t>(circles_.size());
      circles_.push_back(Circle{circle->center, circle->radius + kFilterMargin});
      continue;
    }
    const Polygon& polygon = std::get<Polygon>(shapes[i]);
    const std::size_t n = polygon.vertices.size();
    // Only convex, counter-clockwise polygons are half-plane intersections; others keep
    // the box test alone.
    if (n < 3 || !IsConvex(polygon) || !(SignedArea(polygon) > 0.0)) continue;
    entry.kind = Kind::kConvex;
    entry.first = static_cast<std::uint32_t>(planes_.size());
    entry.count = static_cast<std::uint32_t>(n);
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 a = polygon.vertices[k];
      const Vec2 e = polygon.vertices[(k + 1) % n] - a;
      const Vec2 normal{e.y, -e.x};  // outward for a CCW polygon
      planes_.push_back(
          Plane{normal.x, normal.y, Dot(normal, a) + kFilterMargin * Norm(normal), kGeomEps / Norm(e)});
    }
  }
}

RayFilters::Bound RayFilters::EntryBound(std::size_t i, Vec2 o, Vec2 d, double limit) const {
  const Entry& entry = entries_[i];
  const Bound reject{std::numeric_limits<double>::infinity(), false};
  switch (entry.kind) {
    case Kind::kBoxOnly:
      return Bound{};
    case Kind::kCircle: {
      const Circle& c = circles_[entry.first];
      const Vec2 m = o - c.center;
      const double b = Dot(m, d);
      const double cc = NormSquared(m) - c.radius * c.radius;
      if (cc <= 0.0) return Bound{};  // origin inside
      if (b > 0.0) return reject;     // outside and heading away
      const double disc = b * b - cc;
      if (disc < 0.0) return reject;
      const double t = -b - std::sqrt(disc);
      return t <= limit ? Bound{std::max(t, 0.0), false} : reject;
    }
    case Kind::kConvex: {
      double t_enter = 0.0;
      double t_exit = limit;
      bool clear = false;
      const Plane* plane = planes_.data() + entry.first;
      for (std::uint32_t k = 0; k < entry.count; ++k, ++plane) {
        const double num = plane->c - (plane->nx * o.x + plane->ny * o.y);
        const double den = plane->nx * d.x + plane->ny * d.y;
        clear = clear || num < 0.0;
        if (den == 0.0) {
          if (num < 0.0) return reject;
        } else if (den > 0.0) {
          t_exit = std::min(t_exit, num / den);
        } else {
          t_enter = std::max(t_enter, num / den);
        }
        if (t_enter > t_exit) return reject;
      }
      return Bound{t_enter, clear};
    }
  }
  return Bound{};
}

namespace {

// Core's WithinRange (src/core/ray_cast.cc), its answer in *t: false for none.
bool WithinRange(double* t, double max_range) {
  if (!(*t >= -kGeomEps) || !(*t <= max_range + kGeomEps)) return false;
  *t = std::clamp(*t, 0.0, std::max(max_range, 0.0));
  return true;
}

}  // namespace

bool RayFilters::ConvexRayCast(std::size_t i, const Polygon& polygon, const Ray& ray, Vec2 d,
                               double* t_hit) const {
  const Entry& entry = entries_[i];
  const Vec2 o = ray.origin;
  const std::size_t n = polygon.vertices.size();
  // Each vertex's offset from the ray's line and position along it, once: RayCastSegment
  // computes them with the same expressions for both edges that share the vertex.
  constexpr std::size_t kMaxKept = 8;
  double offs[kMaxKept + 1];
  double ts[kMaxKept + 1];
  const bool keep = n <= kMaxKept;
  if (keep) {
    for (std::size_t k = 0; k < n; ++k) {
      const Vec2 v = polygon.vertices[k] - o;
      offs[k] = Cross(d, v);
      ts[k] = Dot(v, d);
    }
    offs[n] = offs[0];
    ts[n] = ts[0];
  }
  // Plain doubles with flags, not std::optional, in this loop: the same values, but the
  // optionals went through the stack and stalled on store forwarding.
  bool found = false;
  double best_edge = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = polygon.vertices[k];
    const Vec2 b = polygon.vertices[k + 1 < n ? k + 1 : 0];
    // RayCastSegment from here on; the origin is > kGeomEps from every edge and d != 0.
    const Vec2 e = b - a;
    const double off_a = keep ? offs[k] : Cross(d, a - o);
    const double off_b = keep ? offs[k + 1] : Cross(d, b - o);
    // Both ends on one side of the ray's line, each by more than twice the grazing
    // tolerance: the line crosses the edge's line more than kGeomEps beyond an end, so
    // RayCastSegment finds nothing here (no u within tolerance, no grazing end).
    if ((off_a > 2.0 * kGeomEps && off_b > 2.0 * kGeomEps) ||
        (off_a < -2.0 * kGeomEps && off_b < -2.0 * kGeomEps)) {
      continue;
    }
    const double ta = keep ? ts[k] : Dot(a - o, d);
    const double tb = keep ? ts[k + 1] : Dot(b - o, d);
    double hit = 0.0;
    if (std::abs(off_a) <= kGeomEps && std::abs(off_b) <= kGeomEps) {
      if (std::max(ta, tb) < -kGeomEps) continue;
      hit = std::max(std::min(ta, tb), 0.0);
    } else {
      bool has_best = false;
      double best = 0.0;
      const double denom = Cross(d, e);
      if (denom != 0.0) {
        const Vec2 ao = a - o;
        // Cross(ao, d) is -Cross(d, ao) = -off_a bit for bit (the same two products).
        const double u = -off_a / denom;
        const double u_tol = planes_[entry.first + k].u_tolerance;
        if (u >= -u_tol && u <= 1.0 + u_tol) {
          const double t = Cross(ao, e) / denom;
          if (t >= -kGeomEps) {
            best = t;
            has_best = true;
          }
        }
      }
      if (std::abs(off_a) <= kGeomEps && ta >= 0.0 && (!has_best || ta < best)) {
        best = ta;
        has_best = true;
      }
      if (std::abs(off_b) <= kGeomEps && tb >= 0.0 && (!has_best || tb < best)) {
        best = tb;
        has_best = true;
      }
      if (!has_best) continue;
      hit = best;
    }
    if (WithinRange(&hit, ray.max_range) && (!found || hit < best_edge)) {
      best_edge = hit;
      found = true;
    }
  }
  if (found) *t_hit = best_edge;
  return found;
}

}  // namespace centibug::internal
