// Rigid hitch placement on the head's path (robot-internal): docs/robot.md "Rigid hitch".
#pragma once

#include "centibug/robot.h"

namespace centibug::robot_detail {

/// Arc length [m] of the point of `path` behind arc `arc` whose straight distance from the
/// point at `arc` first reaches `chord` [m] > 0, walking back along the path: where a
/// follower's centre sits when its predecessor's centre is at `arc`. 0 (the path's start)
/// if the path behind is too short (a validated chain never asks for that).
double ChordBack(const Path& path, double arc, double chord);
/// ChordBack with the point at `arc` already known (`centre` = path.PointAt(arc)).
double ChordBack(const Path& path, double arc, Vec2 centre, double chord);

/// The same walking forward: arc [m] of the first point ahead of `arc` at a straight distance
/// of `chord`, or the path's length if there is none.
double ChordForward(const Path& path, double arc, double chord);

/// Whether ChordBack(., s + d, chord) jumps for some d in [0, chord] of a straight drive of
/// the head from arc `s` of `path` (the path beyond s abandoned) along `heading` [rad]: where
/// a follower one chord behind would leap along the path instead of sliding. Beyond d =
/// chord the follower is on the drive itself and slides.
bool ChordJumpsDrivingOn(const Path& path, double s, double heading, double chord);

/// The largest turn t in [0, max_turn] [rad] of the head at arc `s`, from `heading` in the
/// direction `sign` (+1 CCW, -1 CW), such that no heading of [0, t] of that turn is one from
/// which ChordJumpsDrivingOn would leap: the headings that leap form intervals (one per path
/// vertex, worked out exactly), and a turn may not stop inside one, so it may not enter one.
double LeapFreeTurn(const Path& path, double s, double heading, double chord, int sign,
                    double max_turn);

}  // namespace centibug::robot_detail
