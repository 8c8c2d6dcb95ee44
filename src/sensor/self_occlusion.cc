// The own body in the ray cast (see self_occlusion.h).
#include "sensor/self_occlusion.h"

#include "world/beam_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

namespace centibug::sensor_internal {
namespace {

// Grows each bounding circle far beyond kGeomEps (the exact cast's grazing tolerance) and
// the rounding of the beam angles, so the angular cull never drops a beam that touches.
constexpr double kCullMargin = 1e-6;  // [m]
// Rakes are rectangles; a body polygon with more vertices falls back to core's ray cast.
constexpr std::size_t kMaxBodyVertices = 8;

// A convex polygon as half-planes n . x <= c (outward normals), with n . origin folded in:
// the ray o + t d is inside plane k where t (n_k . d) <= slack_k = c_k - n_k . o.
struct HalfPlanes {
  struct Plane {
    double nx, ny;
    double slack;  // c - n . o: >= 0 when the origin is inside this plane
  };
  Plane planes[kMaxBodyVertices];
  std::size_t count = 0;
  bool origin_inside = true;
};

HalfPlanes PlanesOf(const Polygon& polygon, Vec2 origin) {
  HalfPlanes h;
  const std::size_t n = polygon.vertices.size();
  const double orientation = SignedArea(polygon) >= 0.0 ? 1.0 : -1.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 a = polygon.vertices[k];
    const Vec2 e = polygon.vertices[k + 1 < n ? k + 1 : 0] - a;
    const Vec2 normal{orientation * e.y, -orientation * e.x};
    const double slack = Dot(normal, a - origin);
    h.planes[h.count++] = {normal.x, normal.y, slack};
    h.origin_inside = h.origin_inside && slack >= 0.0;
  }
  return h;
}

// Where the ray (unit d) first enters the convex polygon within max_range (Cyrus-Beck
// clipping; exact up to rounding: t = slack / (n . d) is the distance along a unit d).
std::optional<double> EntryDistance(const HalfPlanes& h, Vec2 d, double max_range) {
  if (h.origin_inside) return 0.0;
  double t_enter = 0.0;
  double t_exit = max_range;
  for (std::size_t k = 0; k < h.count; ++k) {
    const HalfPlanes::Plane& p = h.planes[k];
    const double den = p.nx * d.x + p.ny * d.y;
    // A division only where the bound can move: slack / den beats t_enter (den < 0) when
    // slack < t_enter * den, and beats t_exit (den > 0) when slack < t_exit * den.
    if (den == 0.0) {
      if (p.slack < 0.0) return std::nullopt;  // parallel and outside
    } else if (den > 0.0) {
      if (p.slack < t_exit * den) t_exit = p.slack / den;  // heading out through this plane
    } else {
      if (p.slack < t_enter * den) t_enter = p.slack / den;  // heading in through it
    }
    if (t_enter > t_exit) return std::nullopt;
  }
  return t_enter;
}

// Centre and radius of a circle holding every vertex of `polygon`.
Circle BoundingCircle(const Polygon& polygon) {
  Vec2 centre{};
  for (const Vec2& v : polygon.vertices) centre = centre + v;
  centre = centre / static_cast<double>(polygon.vertices.size());
  double radius2 = 0.0;
  for (const Vec2& v : polygon.vertices) radius2 = std::max(radius2, NormSquared(v - centre));
  return {centre, std::sqrt(radius2) + kCullMargin};
}

}  // namespace

BodyBeams CastOwnBody(const RayFan& fan, std::span<const Polygon> body, std::span<double> ranges,
                      std::span<std::uint8_t> on_body) {
  const std::size_t n = fan.directions.size();
  if (ranges.size() != n || on_body.size() != n) {
    throw std::invalid_argument("CastOwnBody: ranges or on_body size != beams");
  }
  BodyBeams marked{n, 0};  // empty until a beam stops on the body
  if (n == 0) return BodyBeams{};
  // Nearest rake first: in a straight chain the followers behind rake 1 are hidden by it,
  // and a beam whose range is already nearer than a rake's bounding circle skips that rake.
  struct Target {
    double near;
    std::size_t index;
    Circle bound;
    double dist;  // [m] from the origin to the bound's centre
  };
  thread_local std::vector<Target> targets;
  targets.clear();
  for (std::size_t k = 0; k < body.size(); ++k) {
    if (body[k].vertices.empty()) continue;
    const Circle bound = BoundingCircle(body[k]);
    const double dist = std::sqrt(NormSquared(bound.center - fan.origin));
    if (dist - bound.radius > fan.max_range) continue;
    targets.push_back(Target{std::max(dist - bound.radius, 0.0), k, bound, dist});
  }
  std::sort(targets.begin(), targets.end(), [](const Target& a, const Target& b) {
    return a.near != b.near ? a.near < b.near : a.index < b.index;
  });
  const int last = static_cast<int>(n) - 1;
  for (const Target& target : targets) {
    const Polygon& polygon = body[target.index];
    // The rake's half-planes are made when the first beam gets this far: a rake hidden
    // behind a nearer one (the followers behind rake 1 of a straight chain) needs none.
    bool prepared = false;
    bool convex = false;
    HalfPlanes planes;
    const auto cast = [&](int first, int final_beam) {
      for (int b = first; b <= final_beam; ++b) {
        const std::size_t i = static_cast<std::size_t>(b);
        if (!(target.near < ranges[i])) continue;  // something nearer already
        if (!prepared) {
          convex = polygon.vertices.size() <= kMaxBodyVertices && IsConvex(polygon);
          if (convex) planes = PlanesOf(polygon, fan.origin);
          prepared = true;
        }
        const std::optional<double> hit =
            convex ? EntryDistance(planes, UnitDirection(fan.directions[i]), fan.max_range)
                   : RayCastPolygon(Ray{fan.origin, fan.directions[i], fan.max_range}, polygon);
        if (hit && *hit < ranges[i]) {
          ranges[i] = *hit;
          on_body[i] = 1;
          marked.first = std::min(marked.first, i);
          marked.end = std::max(marked.end, i + 1);
        }
      }
    };
    if (target.dist <= target.bound.radius || !(fan.angle_increment > 0.0)) {
      cast(0, last);
      continue;
    }
    internal::ForBeamsReachingDisc(target.bound.center - fan.origin, target.dist,
                                   target.bound.radius, fan.heading, fan.angle_min,
                                   fan.angle_increment, last, cast);
  }
  return marked.first < marked.end ? marked : BodyBeams{};
}

}  // namespace centibug::sensor_internal
