#include "planners/common/corridor.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "planners/common/scan_features.h"

namespace centibug::planners {

namespace {

// The squared least distance of the move from p, or nothing when the move does not bring
// the circle within `radius` of p and nearer to it than at the start.
std::optional<double> BlockingApproach2(Vec2 p, Vec2 from, Vec2 to, double radius) {
  const Vec2 d = to - from;
  const double len2 = NormSquared(d);
  const double t = len2 > 0.0 ? std::clamp(Dot(p - from, d) / len2, 0.0, 1.0) : 0.0;
  // Closest approach at the start: the move leads away from p (or passes it no nearer).
  if (t <= 0.0) return std::nullopt;
  const double closest2 = NormSquared(from + d * t - p);
  if (closest2 < radius * radius && closest2 < NormSquared(from - p)) return closest2;
  return std::nullopt;
}

bool BlocksMove(Vec2 p, Vec2 from, Vec2 to, double radius) {
  return BlockingApproach2(p, from, to, radius).has_value();
}

template <typename Test>
bool AnyKnown(const KnownPoints& known, const Aabb& box, Test&& test) {
  if (known.scan_points) {
    for (const Vec2& p : *known.scan_points) {
      if (p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y &&
          test(p)) {
        return true;
      }
    }
  }
  if (known.memory == nullptr) return false;
  return known.memory->AnyInBox(box, [&](Vec2 p) {
    return test(p) && !(known.current && ScanSeesThrough(*known.current, p, kStaleMargin));
  });
}

}  // namespace

bool CorridorBlocked(const KnownPoints& known, Vec2 from, Vec2 to, double radius) {
  const Aabb box{{std::min(from.x, to.x) - radius, std::min(from.y, to.y) - radius},
                 {std::max(from.x, to.x) + radius, std::max(from.y, to.y) + radius}};
  return AnyKnown(known, box, [&](Vec2 p) { return BlocksMove(p, from, to, radius); });
}

bool CorridorBlockedUnless(const KnownPoints& known, Vec2 from, Vec2 to, double radius,
                           const std::function<bool(Vec2, double)>& tolerated) {
  const Aabb box{{std::min(from.x, to.x) - radius, std::min(from.y, to.y) - radius},
                 {std::max(from.x, to.x) + radius, std::max(from.y, to.y) + radius}};
  return AnyKnown(known, box, [&](Vec2 p) {
    const std::optional<double> closest2 = BlockingApproach2(p, from, to, radius);
    return closest2 && !tolerated(p, std::sqrt(*closest2));
  });
}

bool CircleBlocked(const KnownPoints& known, Vec2 center, double radius) {
  const Aabb box{{center.x - radius, center.y - radius}, {center.x + radius, center.y + radius}};
  const double r2 = radius * radius;
  return AnyKnown(known, box, [&](Vec2 p) { return NormSquared(p - center) < r2; });
}

}  // namespace centibug::planners
