// The body guard: no built-in planner drives its head into its own chain.
#pragma once

#include <memory>
#include <optional>

#include "centibug/planner.h"
#include "planners/common/own_path.h"

namespace centibug::planner_common {

/// [m] How close the head may come to a rake of its own chain (other than its neighbour)
/// before the guard stops the move.
inline constexpr double kBodyGuardMargin = 0.005;

/// The rake (index >= 2) that the head, placed at `head` (a pose it would reach), would come
/// within kBodyGuardMargin of, at the observed poses of the others and at those poses moved
/// on by `follower_advance` [m] along their headings (where they go while the head drives
/// that far); nullopt if none.
std::optional<int> HeadMeetsOwnBody(const Observation& observation, const RakeDef& rake,
                                    const Pose2& head, double follower_advance);

/// The rake (index >= 2) that one step of `command` (a turn or a forward move) would bring
/// the head within kBodyGuardMargin of, at the observed poses; nullopt if none. Planners use
/// it to treat their own body like an obstacle on the leg ahead.
/// With `path` (known: follow_the_leader), a forward step is also tested at four instants
/// of it with the followers where the path puts them then, since round a tight curl they move
/// faster than the head and not along their headings.
std::optional<int> StepMeetsOwnBody(const Observation& observation, const Problem& problem,
                                    const MotionCommand& command,
                                    const OwnPath* path = nullptr);

/// Wraps a planner: before each turn or forward step it asks for, the head's rectangle after
/// that step (one step's worth, v dt or omega dt, inflated by kBodyGuardMargin) is tested
/// against every rake from the second follower on, at the poses the planner observes. A step
/// that would touch one ends the run `stuck`, saying which rake, instead of letting the
/// simulator find the self-collision. Sensor-based: it uses only the observed poses and the
/// robot's dimensions. Reversing retraces configurations the chain has had, and is let be,
/// except that a reverse asked for again right after the trailers jack-knifed
/// (Observation::reverse_jackknifed) ends the run `stuck` too.
std::unique_ptr<Planner> GuardBody(std::unique_ptr<Planner> planner);

}  // namespace centibug::planner_common
