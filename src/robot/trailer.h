// Passive on-axle trailer hitches (robot-internal): docs/robot.md "Trailer kinematics".
// The N-trailer system (C. Altafini, "Some properties of the general n-trailer", Int. J.
// Control 74(4), 2001; J.-P. Laumond, "Controllability of a multibody mobile robot", IEEE
// Trans. Robotics and Automation 9(6), 1993): a trailer's wheels roll without slipping, so
// its centre moves only along its heading, and a rigid bar of length h joins that centre to
// its leader's centre. When the leader's centre moves along a straight line the trailer's
// centre traces a tractrix, which has a closed form.
#pragma once

#include <vector>

#include "centibug/geometry.h"

namespace centibug::robot_detail {

/// The trailer's pose after its leader's centre moves straight from `leader_from` to
/// `leader_to` [m], the trailer starting at `trailer` (its centre h [m] from leader_from,
/// heading towards it). Exact for that straight move, forward or backward: with phi the
/// angle between the move's direction and the bar (trailer centre to leader centre),
/// tan(phi / 2) falls as exp(-d / h) over a move of d (the tractrix); pushed (|phi| > pi/2)
/// it grows, which is how a reversed train jack-knifes. The new centre is exactly h from
/// leader_to, heading along the bar.
Pose2 Tow(Vec2 leader_from, Vec2 leader_to, const Pose2& trailer, double h);

/// The headings of `poses` (head first) unwrapped along the chain (each within pi of the
/// one before, as its joint angle says) and their spread max - min [rad]. While the head
/// drives forward in a straight line no trailer's heading leaves the range of its own and
/// its leader's, so the spread never grows: a spread within the joint limit keeps every joint
/// within it for the whole drive.
double HeadingSpread(const std::vector<Pose2>& poses);

/// The lowest and highest unwrapped heading of the followers (poses[1..]), in the frame in
/// which the head's heading is poses[0].heading [rad]. Requires poses.size() >= 2.
struct HeadingRange {
  double low = 0.0;
  double high = 0.0;
};
HeadingRange FollowerHeadingRange(const std::vector<Pose2>& poses);

}  // namespace centibug::robot_detail
