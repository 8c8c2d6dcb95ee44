// Safety of a leg for a train of passive trailers (robot.kinematics trailer): the followers
// leave the head's path and cut corners, so the head's corridor (M5) no longer covers them.
#pragma once

#include <optional>
#include <vector>

#include "centibug/planner.h"
#include "planners/common/corridor.h"

namespace centibug::planners {

/// [m] How far past a turn the followers' sweep is predicted: by then each has settled onto
/// the head's straight line to within a small fraction of its off-tracking (the tractrix
/// decays as exp(-s / h) per link), and the head's corridor covers the rest of the leg.
double TrailerSettleDistance(const ChainDef& chain);

/// [m] How far the worst follower cuts inside a corner of the head's path when the head of
/// a straight train turns in place by the whole joint limit and drives on: the off-tracking
/// a planner keeps in hand round corners (0.074 m for the default 6-rake chain at 90 degrees).
/// Worked out with the robot's own model (Chain, trailer kinematics); 0 for one rake.
double TrailerCornerCut(const ChainDef& chain);

/// [m] The creep (forward nudges of `nudge` between turns, as SteerTo makes them) a
/// straight train needs to turn its head round by pi within the heading-spread rule: the
/// tightest turn round a train of passive trailers can make (0.55 m for the default chain,
/// against a chain length of 0.325 m). Worked out with the robot's own model.
double TrailerTurnRoundCreep(const ChainDef& chain, double nudge);

/// How the engine creeps to ease the joint limit (SteerParams::nudge and angle_tolerance,
/// and the creep after which it gives a target up).
struct TrailerCreep {
  double nudge = 0.0;    ///< [m]
  double facing = 0.0;   ///< [rad]
  double limit = 0.0;    ///< [m]
};

/// Whether the train at the observed poses, its head turned in place toward `target` (as
/// far as the joint limit lets it) and then driven straight on toward it, up to the target or
/// TrailerSettleDistance, brings any follower's circle of `radius` closer to a known point
/// than it already is and within `radius` (CorridorBlocked per follower, every 2 cm of the
/// head's drive). A turn the joint limit cuts short is predicted as that shorter turn and a
/// straight drive, which errs toward the open side; when that is blocked and `creep` is
/// given, the leg is predicted once more as the engine drives it (creep, turn, ... until
/// facing the target, head included, then straight on), and is blocked only if that is too.
/// With `head_track` (where the head has been lately, oldest first, from its own observed
/// poses), a follower may come as near to a remembered point as the head came on that track
/// or the predicted one (the premise of follow-the-leader, where the head's checks cover the
/// body): only cutting nearer than the head blocks. This scan's returns always block: what is
/// seen now may have moved in since the head passed. The prediction uses the robot's own model
/// (Chain with trailer kinematics) from its own poses: sensor-based.
bool TrailerSweepBlocked(const Observation& observation, const Problem& problem,
                         const KnownPoints& known, Vec2 target, double radius,
                         const std::optional<TrailerCreep>& creep = std::nullopt,
                         const std::vector<Vec2>* head_track = nullptr);

}  // namespace centibug::planners
