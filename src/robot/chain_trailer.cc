// Trailer kinematics of the Chain (docs/robot.md, "Trailer kinematics"): the followers are
// passive on-axle trailers towed by their predecessors (robot_detail::Tow; the N-trailer
// system of Altafini 2001 and Laumond 1993). The head still drives stop-turn-go along its path,
// and backs along it; the trailers are pushed when it backs, and jack-knife.
#include <algorithm>
#include <cmath>

#include "centibug/robot.h"
#include "robot/trailer.h"

namespace centibug {
namespace {

// Sub-step of the head's move [m]: the tow of follower 1 is exact for any length (the head
// moves straight), that of follower i >= 2 takes its leader's chord for the leader's curved
// track, an error of order step^2 / h per step (docs/robot.md measures it).
constexpr double kTowStep = 1e-3;
// Every how many metres of the head's move the simulator gets poses for its swept test.
constexpr double kMidMoveEvery = 2.5e-3;
// Rounding allowance on the joint limit [rad] and the resolution of a jack-knife stop.
constexpr double kSpreadSlack = 1e-12;
constexpr int kStopBisections = 40;

}  // namespace

// Turning in place moves only the head, so the spread after a turn of t is known exactly:
// the head may turn until it is max_joint_angle from the follower furthest the other way.
double Chain::TrailerAllowedTurn(int sign) const {
  const robot_detail::HeadingRange followers =
      robot_detail::FollowerHeadingRange(trailer_poses_);
  const double omega = def_.max_joint_angle;
  const double room = sign >= 0 ? followers.low + omega - head_heading_
                                : head_heading_ - (followers.high - omega);
  return std::clamp(room, 0.0, kPi);
}

double Chain::TowHead(Vec2 displacement, bool limit_spread) {
  mid_move_.clear();
  const double length = Norm(displacement);
  if (!(length > 0.0)) return 1.0;
  const double h = def_.hitch_spacing;
  const double omega = def_.max_joint_angle + kSpreadSlack;
  const Vec2 start = trailer_poses_.front().position;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / kTowStep)));
  const int record_every = std::max(1, static_cast<int>(std::round(kMidMoveEvery / kTowStep)));
  // The train towed from `from` (the poses at the sub-step's start) with the head moved to
  // `head`: each follower towed by where its leader went.
  std::vector<Pose2> next = trailer_poses_;
  const auto tow_to = [&](const std::vector<Pose2>& from, Vec2 head) {
    next.front().position = head;
    for (std::size_t i = 1; i < next.size(); ++i) {
      next[i] = robot_detail::Tow(from[i - 1].position, next[i - 1].position, from[i], h);
    }
  };
  for (int k = 1; k <= steps; ++k) {
    const double fraction = static_cast<double>(k) / steps;
    tow_to(trailer_poses_, start + displacement * fraction);
    if (limit_spread && robot_detail::HeadingSpread(next) > omega) {
      // Jack-knife: keep the largest part of this sub-step that stays within the limit.
      const std::vector<Pose2> before = trailer_poses_;
      const double done = static_cast<double>(k - 1) / steps;
      double fits = 0.0;
      double fails = 1.0;
      for (int b = 0; b < kStopBisections; ++b) {
        const double mid = 0.5 * (fits + fails);
        tow_to(before, start + displacement * (done + mid / steps));
        (robot_detail::HeadingSpread(next) > omega ? fails : fits) = mid;
      }
      tow_to(before, start + displacement * (done + fits / steps));
      trailer_poses_ = next;
      return done + fits / steps;
    }
    trailer_poses_ = next;
    if (record_mid_move_ && k < steps && k % record_every == 0) {
      mid_move_.push_back({fraction, trailer_poses_});
    }
  }
  return 1.0;
}

}  // namespace centibug
