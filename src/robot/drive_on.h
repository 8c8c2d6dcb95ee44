// Largest joint angle while the chain drives straight on after a turn (robot-internal).
#pragma once

#include "centibug/robot.h"

namespace centibug::robot_detail {

/// Largest |joint angle| [rad] (WrapAngle(heading(i - 1) - heading(i)), i = 1..rakes - 1,
/// the head's joint included) at any moment while the chain, its head at arc `s` [m] of
/// `path` and turned to `heading` [rad], drives straight on along that heading for ever,
/// with rigid hitches of `spacing` [m] (robot_detail::ChordBack); `back_arc` [m] is where rake
/// min(2, rakes - 1) sits now (Chain keeps it). Only joints that the drive
/// can still change are evaluated: one whose rakes all lie on the travelled path repeats a
/// configuration the path alone fixed. Requires rakes >= 2 and spacing > 0. Returns as soon
/// as a joint above `stop_above` [rad] is found (then some value above it).
double MaxJointDrivingOn(const Path& path, double s, double back_arc, double heading,
                         double spacing, int rakes, double stop_above);

}  // namespace centibug::robot_detail
