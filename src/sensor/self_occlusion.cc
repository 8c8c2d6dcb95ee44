// The own body in the ray cast (see self_occlusion.h).
#include "sensor/self_occlusion.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace centibug::sensor_internal {
namespace {

// Grows each bounding circle far beyond kGeomEps (the exact cast's grazing tolerance) and
// the rounding of the beam angles, so the angular cull never drops a beam that touches.
constexpr double kCullMargin = 1e-6;  // [m]

// Centre and radius of a circle holding every vertex of `polygon`.
Circle BoundingCircle(const Polygon& polygon) {
  Vec2 centre{};
  for (const Vec2& v : polygon.vertices) centre = centre + v;
  centre = centre / static_cast<double>(polygon.vertices.size());
  double radius = 0.0;
  for (const Vec2& v : polygon.vertices) radius = std::max(radius, Distance(v, centre));
  return {centre, radius + kCullMargin};
}

}  // namespace

void CastOwnBody(const RayFan& fan, std::span<const Polygon> body, std::span<double> body_ranges) {
  const std::size_t n = fan.directions.size();
  if (body_ranges.size() != n) throw std::invalid_argument("CastOwnBody: ranges.size() != beams");
  std::fill(body_ranges.begin(), body_ranges.end(), std::numeric_limits<double>::infinity());
  if (n == 0) return;
  const int last = static_cast<int>(n) - 1;
  const double period = 2.0 * kPi / fan.angle_increment;  // beams per full turn
  const auto cast = [&](const Polygon& polygon, int first, int final_beam) {
    for (int b = first; b <= final_beam; ++b) {
      const std::size_t i = static_cast<std::size_t>(b);
      const std::optional<double> hit =
          RayCastPolygon(Ray{fan.origin, fan.directions[i], fan.max_range}, polygon);
      if (hit && *hit < body_ranges[i]) body_ranges[i] = *hit;
    }
  };
  for (const Polygon& polygon : body) {
    if (polygon.vertices.empty()) continue;
    const Circle bound = BoundingCircle(polygon);
    const Vec2 v = bound.center - fan.origin;
    const double dist = Norm(v);
    if (dist - bound.radius > fan.max_range) continue;
    if (dist <= bound.radius || !(fan.angle_increment > 0.0)) {
      cast(polygon, 0, last);
      continue;
    }
    const double half = std::asin(bound.radius / dist);
    const double rel = AngleOf(v) - fan.heading - fan.angle_min;
    // Beam indices covering [rel - half, rel + half], one to spare each side, tried a turn
    // either way since angles wrap (as World::AtTime::RayCastFan does for static shapes).
    const double lo = (rel - half) / fan.angle_increment;
    const double hi = (rel + half) / fan.angle_increment;
    for (int turn = -2; turn <= 2; ++turn) {
      const double shift = turn * period;
      const double first = std::max(std::ceil(lo + shift) - 1.0, 0.0);
      const double final_beam = std::min(std::floor(hi + shift) + 1.0, static_cast<double>(last));
      if (first <= final_beam) cast(polygon, static_cast<int>(first), static_cast<int>(final_beam));
    }
  }
}

}  // namespace centibug::sensor_internal
