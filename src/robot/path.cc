// Polyline with cumulative arc length: the head's travelled path.
#include <algorithm>
#include <cassert>
#include <cmath>

#include "centibug/robot.h"

namespace centibug {
namespace {

// Points closer than this are the same point [m].
constexpr double kSamePoint = 1e-12;
// Relative tolerance on the cross product for "continues the last segment".
constexpr double kCollinear = 1e-12;

}  // namespace

void Path::Clear() {
  points_.clear();
  cumulative_.clear();
}

void Path::Append(Vec2 p) {
  if (points_.empty()) {
    points_.push_back(p);
    cumulative_.push_back(0.0);
    return;
  }
  const Vec2 last = points_.back();
  if (Distance(p, last) < kSamePoint) return;
  const std::size_t n = points_.size();
  if (n >= 2) {
    // A straight run extends the last segment instead of adding a point, so that long
    // straight drives keep the path (and PointAt's search) small.
    const Vec2 before = points_[n - 2];
    const Vec2 d1 = last - before;
    const Vec2 d2 = p - last;
    if (Dot(d1, d2) > 0.0 && std::abs(Cross(d1, d2)) <= kCollinear * Norm(d1) * Norm(d2)) {
      points_[n - 1] = p;
      cumulative_[n - 1] = cumulative_[n - 2] + Distance(before, p);
      return;
    }
  }
  points_.push_back(p);
  cumulative_.push_back(cumulative_.back() + Distance(last, p));
}

void Path::TruncateAt(double s) {
  if (points_.empty() || s >= Length()) return;
  const Vec2 end = PointAt(s);
  // Keep every point strictly before s, then add the point at s.
  const auto first_after = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const auto keep = static_cast<std::size_t>(first_after - cumulative_.begin());
  points_.resize(std::max<std::size_t>(keep, 1));
  cumulative_.resize(points_.size());
  if (Distance(points_.back(), end) >= kSamePoint) {
    cumulative_.push_back(cumulative_.back() + Distance(points_.back(), end));
    points_.push_back(end);
  }
}

double Path::Length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }

Vec2 Path::PointAt(double s) const {
  assert(!points_.empty());
  if (s <= 0.0) return points_.front();
  if (s >= Length()) return points_.back();
  // Segment k = [points_[k], points_[k + 1]] with cumulative_[k] <= s < cumulative_[k + 1].
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const auto k = static_cast<std::size_t>(it - cumulative_.begin()) - 1;
  const double seg = cumulative_[k + 1] - cumulative_[k];
  const double f = seg > 0.0 ? (s - cumulative_[k]) / seg : 0.0;
  return points_[k] + (points_[k + 1] - points_[k]) * f;
}

Vec2 Path::TangentAt(double s) const {
  if (points_.size() < 2) return {1.0, 0.0};
  // At (or within kSamePoint before) a vertex, use the segment leaving it: a chain that
  // reversed onto the vertex still lies along that segment.
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s + kSamePoint);
  auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin(), 1)) - 1;
  k = std::min(k, points_.size() - 2);
  return Normalized(points_[k + 1] - points_[k]);
}

Path::Segment Path::SegmentBehind(double s) const {
  if (points_.size() < 2) return {};
  const auto it = std::lower_bound(cumulative_.begin(), cumulative_.end(), s);
  auto k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - cumulative_.begin(), 1)) - 1;
  k = std::min(k, points_.size() - 2);
  return {cumulative_[k], Normalized(points_[k + 1] - points_[k])};
}

}  // namespace centibug
