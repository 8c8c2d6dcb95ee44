// Exact continuous collision of a rigid convex polygon with a shape, both in uniform motion
// (position and heading affine in time), by certified subdivision of the time interval.
//
// In the shape's frame the polygon moves rigidly; every point y(t) of it stays within
// B = dt^2 / 8 * max|y''| of the chord between its places at the interval's ends (the
// error bound of linear interpolation), so the whole sweep lies in the convex hull of the two
// placements grown by B. An interval whose grown hull misses the shape is free; one whose
// start placement touches is a contact; the others are halved, earliest first. The bound
// shrinks with the interval, so near-misses are settled in a few halvings and contacts are
// located to kSweepResolution. This is the distance-bound certification of adaptive
// dynamic collision checking: F. Schwarzer, M. Saha, J.-C. Latombe, "Adaptive dynamic
// collision checking for single and multiple articulated robots in complex environments",
// IEEE Transactions on Robotics 21(3), 338-353, 2005, doi:10.1109/TRO.2004.838008; here
// with the hull of the two placements in place of a distance, and the bound on y'' of a
// planar rigid motion seen from a rotating frame (docs/architecture.md, "Collision check").
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "centibug/geometry.h"

namespace centibug::internal {

/// How finely a contact is located [m]: a reported contact has the polygon within
/// kGeomEps + kSweepResolution of the shape at the reported time.
inline constexpr double kSweepResolution = 1e-10;
/// Most intervals one FirstContact looks at; past it the contact is assumed (conservative).
inline constexpr int kMaxSweepNodes = 1 << 13;

/// A pose affine in time: at t, position start.position + velocity * (t - t_ref) [m] and
/// heading start.heading + turn_rate * (t - t_ref) [rad], unwrapped.
struct UniformPose {
  double t_ref = 0.0;
  Pose2 start;
  Vec2 velocity;
  double turn_rate = 0.0;
  Pose2 At(double t) const;
};

/// From `from` at t0 to `to` at t1, turning the short way (WrapAngle of the difference);
/// standing at `from` when t1 <= t0.
UniformPose UniformBetween(const Pose2& from, const Pose2& to, double t0, double t1);

/// A convex polygon (`local`, in its own frame) moving by `body`, seen from a frame moving
/// by `frame` (an obstacle's, or the world's: zero pose and rates).
class RelativeSweep {
 public:
  RelativeSweep(const Polygon& local, const UniformPose& body, const UniformPose& frame);
  /// The polygon in the frame at time t.
  Polygon At(double t) const;
  /// Bound [m] on how far any point of the polygon strays, during [a, b], from the chord
  /// between its places at a and at b.
  double Bulge(double a, double b) const;

 private:
  const Polygon* local_;
  UniformPose body_;
  UniformPose frame_;
  double reach_ = 0.0;  // farthest vertex of local from its origin
};

/// Largest distance a vertex moves between two placements of one polygon.
double MaxVertexShift(const Polygon& a, const Polygon& b);
/// Convex hull of both placements.
Polygon HullOfBoth(const Polygon& a, const Polygon& b);

/// The earliest time in [a, b] and before `before` at which the sweep touches the target,
/// or nullopt. `overlaps(polygon)` tests one placement; `within(hull, margin)` whether the
/// target comes within margin (+ kGeomEps) of a convex hull (margin 0: the overlap test).
/// Nothing is missed: no contact means the polygon stayed farther than kGeomEps from the
/// target throughout. A contact has it within kGeomEps + kSweepResolution of the target at
/// the returned time (or, after kMaxSweepNodes intervals, is assumed there).
template <typename Overlaps, typename Within>
std::optional<double> FirstContact(const RelativeSweep& sweep, double a, double b, double before,
                                   const Overlaps& overlaps, const Within& within) {
  thread_local std::vector<std::pair<double, double>> stack;
  stack.assign(1, {a, b});
  int nodes = 0;
  while (!stack.empty()) {
    const auto [lo, hi] = stack.back();
    stack.pop_back();
    if (lo >= before) continue;  // cannot beat a contact found earlier
    if (++nodes > kMaxSweepNodes) return lo;
    const Polygon at_lo = sweep.At(lo);
    const Polygon at_hi = sweep.At(hi);
    const double bulge = sweep.Bulge(lo, hi);
    if (!within(HullOfBoth(at_lo, at_hi), bulge)) continue;
    if (overlaps(at_lo)) return lo;
    // The grown hull lies within bulge + shift of at_lo, so at_lo is that close to the target.
    if (bulge + MaxVertexShift(at_lo, at_hi) <= kSweepResolution) return lo;
    const double mid = 0.5 * (lo + hi);
    stack.push_back({mid, hi});  // the later half after the earlier one
    stack.push_back({lo, mid});
  }
  return std::nullopt;
}

}  // namespace centibug::internal
