// Vector, angle and pose helpers.
#include <cmath>

#include "centibug/geometry.h"

namespace centibug {

double Norm(Vec2 a) { return std::hypot(a.x, a.y); }

double Distance(Vec2 a, Vec2 b) { return Norm(a - b); }

Vec2 Normalized(Vec2 a) {
  const double n = Norm(a);
  if (n == 0.0 || !std::isfinite(n)) return n == 0.0 ? Vec2{} : a;
  return a / n;
}

Vec2 Rotated(Vec2 a, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

Vec2 UnitFromAngle(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad)}; }

double AngleOf(Vec2 a) {
  // atan2 returns -pi for (-x, -0.0); the documented range excludes -pi.
  const double angle = std::atan2(a.y, a.x);
  return angle == -kPi ? kPi : angle;
}

double WrapAngle(double angle_rad) {
  // Already in (-pi, pi]: remainder() would return it unchanged (|angle / 2 pi| <= 1/2 rounds
  // to 0, ties to even), so skip its cost, a sixth of a grid run's time.
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;
  if (!std::isfinite(angle_rad)) return angle_rad;
  // remainder() is exact and lands in [-pi, pi]; fold the -pi end onto +pi.
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  if (wrapped > kPi) wrapped -= 2.0 * kPi;
  return wrapped;
}

Vec2 TransformPoint(const Pose2& pose, Vec2 local) {
  return pose.position + Rotated(local, pose.heading);
}

}  // namespace centibug
