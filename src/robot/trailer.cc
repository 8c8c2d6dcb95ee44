// Passive on-axle trailers: the exact tractrix step and the heading spread (trailer.h).
#include "robot/trailer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centibug::robot_detail {

Pose2 Tow(Vec2 leader_from, Vec2 leader_to, const Pose2& trailer, double h) {
  const Vec2 move = leader_to - leader_from;
  const double d = Norm(move);
  if (!(d > 0.0)) return trailer;
  const Vec2 bar = leader_from - trailer.position;
  // phi: from the move's direction to the bar. Half angles keep the update finite for any
  // phi (the tangent form overflows at phi = pi, a train pushed straight back).
  const double phi0 = std::atan2(Cross(move, bar), Dot(move, bar));
  const double decay = std::exp(-0.5 * d / h);
  const double phi =
      2.0 * std::atan2(std::sin(0.5 * phi0) * decay, std::cos(0.5 * phi0) / decay);
  const double bar_heading = AngleOf(move) + phi;
  return {leader_to - UnitFromAngle(bar_heading) * h, WrapAngle(bar_heading)};
}

HeadingRange FollowerHeadingRange(const std::vector<Pose2>& poses) {
  double heading = poses.front().heading;
  HeadingRange range{std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 1; i < poses.size(); ++i) {
    heading -= WrapAngle(poses[i - 1].heading - poses[i].heading);
    range.low = std::min(range.low, heading);
    range.high = std::max(range.high, heading);
  }
  return range;
}

double HeadingSpread(const std::vector<Pose2>& poses) {
  if (poses.size() < 2) return 0.0;
  const HeadingRange followers = FollowerHeadingRange(poses);
  const double head = poses.front().heading;
  return std::max(followers.high, head) - std::min(followers.low, head);
}

}  // namespace centibug::robot_detail
