// The one straight-leg mover of every planner (M2): stop-turn-go steering of the head toward
// a point within the chain's joint limit, the one turn clamp, and the one result type of a
// move. MCSB, the sudden-point bugs, the boundary bugs (legs toward the goal and each
// boundary-following leg) and the calibration planners all move through SteerTo.
#pragma once

#include "centibug/planner.h"
#include "planners/common/corridor.h"

namespace centibug::planners {

/// [rad] a head turn smaller than this is no turn: the head faces its target.
inline constexpr double kAngleTolerance = 1e-6;

struct SteerParams {
  double radius = 0.05;            ///< [m] virtual-circle radius used for the corridor checks
  double nudge = 0.03;             ///< [m] forward creep that lets the chain straighten
  double arrive_tolerance = 1e-3;  ///< [m]
  double angle_tolerance = kAngleTolerance;  ///< [rad]
  /// [m] a turn below kSmallTurn that would move the aim at the target sideways by less
  /// than this is not made: the head drives on (0: every turn above angle_tolerance). Set
  /// with drifting odometry (SteerTolerances), whose corrected heading wanders by a fraction
  /// of a milliradian a step: re-aiming for that would make every other step a turn.
  double lateral_tolerance = 0.0;
};

/// [rad] the largest turn that SteerParams::lateral_tolerance lets be.
inline constexpr double kSmallTurn = 0.01;

/// Whether the head faces `target` as `params` count it: the turn it would need is within
/// angle_tolerance, or small enough that lateral_tolerance lets it be.
bool FacesTarget(const Observation& observation, Vec2 target, const SteerParams& params);

/// [m] with drifting odometry a target counts as arrived at this close: the corrected pose
/// (docs/algorithms/scan-localisation.md) moves by millimetres when a scan is matched, and
/// a micrometre target would be circled for ever.
inline constexpr double kDriftArriveTolerance = 0.005;

/// With drifting odometry: raises params->arrive_tolerance to kDriftArriveTolerance and sets
/// the lateral tolerance to half of it (so a target is still arrived at); else leaves the
/// arrive tolerance and sets the lateral one to 0.
void SteerTolerances(const Problem& problem, SteerParams* params);

/// kArrived: the head is at the target; kBlocked: the move would bring the virtual circle too
/// close to a known point, or (boundary following) no move fits at all.
enum class MoveState { kMoving, kArrived, kBlocked };

struct MoveResult {
  MoveState state = MoveState::kMoving;
  MotionCommand command;
};

/// [rad] the largest head turn the joint limit permits now in the sense of `turn` (+ = CCW).
double AllowedTurn(const Observation& observation, double turn);
/// `turn` [rad] cut to what the joint limit permits now, its sign kept.
double ClampTurn(const Observation& observation, double turn);
/// Whether the joint limit permits the whole of `turn` [rad] now, to within `tolerance`.
bool TurnFits(const Observation& observation, double turn, double tolerance = kAngleTolerance);
/// AllowedTurn(observation, turn) > value, with as little of the search as the answer needs.
bool TurnRoomAbove(const Observation& observation, double turn, double value);

/// One step toward `target`: turn in place until facing it, then drive straight. When the
/// joint limit stops a turn short, creep forward `nudge` metres (if that is free) so the
/// followers line up, then turn again. kBlocked when the straight corridor to the target (or
/// the creep) would bring the virtual circle closer than `radius` to a known point.
MoveResult SteerTo(const Observation& observation, Vec2 target, const KnownPoints& known,
                   const SteerParams& params);

/// Angle the head must still turn to face `target` [rad], + = CCW.
double TurnNeeded(const Observation& observation, Vec2 target);

/// Adds a forward `command` that creeps (the head not yet facing `target`, FacesTarget) to
/// *creep [m]; whether *creep now exceeds `limit` [m].
bool CreptTooFar(const Observation& observation, const MotionCommand& command, Vec2 target,
                 const SteerParams& params, double limit, double* creep);

/// SteerTo along a direction: one straight leg of `length` [m] toward the world `direction`
/// [rad]. While the joint limit stops the turn, the leg keeps its direction (its end moves
/// with the creeping head: a leg's end a few cm off the heading would otherwise pull the
/// head round it in a curl); once the head faces it, its end is fixed and SteerTo drives
/// there. Given up (kBlocked) once the creeps add up to more than `creep_limit` [m].
class StraightLeg {
 public:
  void Configure(const SteerParams& params, double creep_limit);
  void Start(double direction, double length);
  void Cancel() { active_ = false; }
  bool active() const { return active_; }
  /// One step; an inactive leg reports kArrived. The leg ends (inactive) on kArrived or
  /// kBlocked.
  MoveResult Step(const Observation& observation, const KnownPoints& known);

 private:
  SteerParams params_;
  double creep_limit_ = 0.3;
  bool active_ = false;
  bool facing_ = false;  ///< the head has faced the leg's direction: its end is fixed
  double direction_ = 0.0;
  double length_ = 0.0;
  Vec2 end_;
  double creep_ = 0.0;
};

}  // namespace centibug::planners
