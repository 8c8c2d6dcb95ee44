// Uniform rigid motion seen from a moving frame, and the bound on its chord deviation
// (the subdivision itself is the template in swept_contact.h).
#include "world/swept_contact.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace centibug::internal {

Pose2 UniformPose::At(double t) const {
  const double dt = t - t_ref;
  return Pose2{start.position + velocity * dt, start.heading + turn_rate * dt};
}

UniformPose UniformBetween(const Pose2& from, const Pose2& to, double t0, double t1) {
  UniformPose pose{t0, from, {}, 0.0};
  if (t1 > t0) {
    const double duration = t1 - t0;
    pose.velocity = (to.position - from.position) / duration;
    pose.turn_rate = WrapAngle(to.heading - from.heading) / duration;
  }
  return pose;
}

RelativeSweep::RelativeSweep(const Polygon& local, const UniformPose& body,
                             const UniformPose& frame)
    : local_(&local), body_(body), frame_(frame) {
  for (const Vec2& v : local.vertices) reach_ = std::max(reach_, Norm(v));
}

Polygon RelativeSweep::At(double t) const {
  const Pose2 body = body_.At(t);
  const Pose2 frame = frame_.At(t);
  const Pose2 relative{Rotated(body.position - frame.position, -frame.heading),
                       body.heading - frame.heading};
  return TransformPolygon(*local_, relative);
}

// A point of the body at offset p from its origin is, in the frame,
//   y(t) = R(-phi) (c - o) + R(theta - phi) p,
// with c, o (the two origins) and theta, phi (the two headings) affine in t. Then
//   |y''| <= phi'^2 |c - o| + 2 |phi'| |c' - o'| + (theta' - phi')^2 |p|,
// |c - o| is convex in t (largest at an end), and a C2 curve strays at most
// (b - a)^2 / 8 * max |y''| from its chord over [a, b].
double RelativeSweep::Bulge(double a, double b) const {
  const double span = b - a;
  if (!(span > 0.0)) return 0.0;
  const double w = frame_.turn_rate;
  const double spin = body_.turn_rate - w;
  double curvature = spin * spin * reach_;
  if (w != 0.0) {
    const double apart = std::max(Distance(body_.At(a).position, frame_.At(a).position),
                                  Distance(body_.At(b).position, frame_.At(b).position));
    curvature += w * w * apart + 2.0 * std::abs(w) * Norm(body_.velocity - frame_.velocity);
  }
  return span * span * 0.125 * curvature;
}

double MaxVertexShift(const Polygon& a, const Polygon& b) {
  double shift = 0.0;
  for (std::size_t i = 0; i < a.vertices.size() && i < b.vertices.size(); ++i) {
    shift = std::max(shift, Distance(a.vertices[i], b.vertices[i]));
  }
  return shift;
}

Polygon HullOfBoth(const Polygon& a, const Polygon& b) {
  std::vector<Vec2> points;
  points.reserve(a.vertices.size() + b.vertices.size());
  points.insert(points.end(), a.vertices.begin(), a.vertices.end());
  points.insert(points.end(), b.vertices.begin(), b.vertices.end());
  return ConvexHull(std::move(points));
}

}  // namespace centibug::internal
