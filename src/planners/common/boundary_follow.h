// Boundary following for the classic bug planners (Bug1, Bug2, DistBug, VisBug-21,
// TangentBug and the rest on bug_base.h): the head is a disc of radius r that keeps a
// clearance c >= r from every obstacle point it has seen, with the wall on a chosen side, in
// stop-turn-go legs that the chain's joint limit accepts. The followers follow the head's path
// (follow-the-leader), so a head path at clearance >= r keeps the whole chain collision-free.
#pragma once

#include <optional>

#include "centibug/planner.h"
#include "planners/common/steering.h"

namespace centibug::planners {

struct FollowParams {
  double clearance = 0.063;                ///< [m] c: head centre to the wall
  double step = 0.03;                      ///< [m] length of one following leg
  double search = 0.4;                     ///< [m] how far from the head a wall point still counts
  double sweep_increment = DegToRad(3.0);  ///< [rad] between candidate leg directions
  double max_correction = DegToRad(30.0);  ///< [rad] steering toward c off the tangent
  double check_slack = 0.005;              ///< [m] legs are checked at c minus this
  double probe = 2.0;                      ///< look-ahead of a leg check, in legs
  double drive_step = 0.01;                ///< [m] v * dt: one creep of a leg
  double creep_limit = 0.3;                ///< [m] longest creep to ease the joint limit
  int max_reverses = 30;                   ///< consecutive back-ups before the follower gives up
  /// The legs' SteerParams tolerances (SteerTolerances widens them with drifting odometry).
  double arrive_tolerance = 1e-6;  ///< [m] a leg ends this close to its end
  double lateral_tolerance = 0.0;  ///< [m] SteerParams::lateral_tolerance
};

/// Keeps the nearest known obstacle point on one side of the head at clearance c. Each leg: take
/// the nearest seen point within `search`, sweep candidate directions from "straight at it" away
/// from it (clockwise for a wall on the left), and drive the first that keeps clearance c
/// for one step and that the joint limit allows. A convex corner turns the head round the
/// corner, a concave one turns it away; when no direction fits the chain backs up one step.
/// Each leg is driven by StraightLeg (steering.h). Step reports kBlocked when the follower is
/// boxed in (it never reports kArrived).
class BoundaryFollower {
 public:
  /// side +1: wall on the head's left (the obstacle is circled clockwise); -1: on the right.
  void Start(const FollowParams& params, int side);
  void Cancel() { leg_.Cancel(); }
  int side() const { return side_; }
  MoveResult Step(const Observation& observation, const KnownPoints& known);

 private:
  std::optional<double> ChooseDirection(const Observation& observation,
                                        const KnownPoints& known) const;
  /// When nothing fits and there is no path to back along: a free leg in any direction the
  /// joint limit allows, else a creep straight on, else a turn in place toward free space;
  /// nullopt when none is possible.
  std::optional<MotionCommand> Unbox(const Observation& observation, const KnownPoints& known);

  FollowParams params_;
  int side_ = 1;
  StraightLeg leg_;
  int reverses_ = 0;                  ///< consecutive back-ups
  bool backed_up_ = false;            ///< the last move was a back-up
  std::optional<double> reverse_to_;  ///< reversible distance to back up to [m]
  std::optional<double> new_ground_;  ///< [m] reversible distance where the back-ups began
};

}  // namespace centibug::planners
