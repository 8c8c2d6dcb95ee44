#include "planners/common/steering.h"

#include <algorithm>
#include <cmath>

namespace centibug::planners {

double AllowedTurn(const Observation& observation, double turn) {
  return observation.allowed_turn.Toward(turn);
}

// Each is an expression of the limit on turn's side, asked as a test where it can be (Passes):
// the test's answer, and so the bits, are those of the expression on the whole limit.
double ClampTurn(const Observation& observation, double turn) {
  // copysign(min(|turn|, limit), turn)
  const double want = std::abs(turn);
  if (observation.allowed_turn.Passes(turn, [want](double limit) { return limit >= want; })) {
    return std::copysign(want, turn);
  }
  return std::copysign(AllowedTurn(observation, turn), turn);
}

bool TurnFits(const Observation& observation, double turn, double tolerance) {
  // A turn within the tolerance fits whatever the limit (>= 0): no need to work it out.
  const double want = std::abs(turn);
  if (want <= tolerance) return true;
  return observation.allowed_turn.Passes(
      turn, [want, tolerance](double limit) { return want <= limit + tolerance; });
}

bool TurnRoomAbove(const Observation& observation, double turn, double value) {
  return observation.allowed_turn.Passes(turn, [value](double limit) { return limit > value; });
}

double TurnNeeded(const Observation& observation, Vec2 target) {
  const Pose2& head = observation.rakes.front();
  return WrapAngle(AngleOf(target - head.position) - head.heading);
}

MoveResult SteerTo(const Observation& observation, Vec2 target, const KnownPoints& known,
                   const SteerParams& params) {
  const Pose2& head = observation.rakes.front();
  const double distance = Distance(head.position, target);
  if (distance <= params.arrive_tolerance) return {MoveState::kArrived, {}};
  const double turn = TurnNeeded(observation, target);
  if (!FacesTarget(observation, target, params)) {
    if (TurnRoomAbove(observation, turn, params.angle_tolerance)) {
      return {MoveState::kMoving, {CommandType::kTurn, ClampTurn(observation, turn)}};
    }
    // Joint limit reached: creep forward so the chain straightens behind the head.
    const double creep = std::min(params.nudge, distance);
    const Vec2 ahead = head.position + UnitFromAngle(head.heading) * creep;
    if (CorridorBlocked(known, head.position, ahead, params.radius)) {
      return {MoveState::kBlocked, {}};
    }
    return {MoveState::kMoving, {CommandType::kForward, creep}};
  }
  if (CorridorBlocked(known, head.position, target, params.radius)) {
    return {MoveState::kBlocked, {}};
  }
  return {MoveState::kMoving, {CommandType::kForward, distance}};
}

bool FacesTarget(const Observation& observation, Vec2 target, const SteerParams& params) {
  const double turn = std::abs(TurnNeeded(observation, target));
  if (turn <= params.angle_tolerance) return true;
  if (params.lateral_tolerance <= 0.0 || turn >= kSmallTurn) return false;
  const double distance = Distance(observation.rakes.front().position, target);
  return std::sin(turn) * distance < params.lateral_tolerance;
}

void SteerTolerances(const Problem& problem, SteerParams* params) {
  params->lateral_tolerance = 0.0;
  if (!HasOdometryNoise(problem.chain.odometry)) return;
  params->arrive_tolerance = std::max(params->arrive_tolerance, kDriftArriveTolerance);
  params->lateral_tolerance = 0.5 * params->arrive_tolerance;
}

bool CreptTooFar(const Observation& observation, const MotionCommand& command, Vec2 target,
                 const SteerParams& params, double limit, double* creep) {
  if (command.type != CommandType::kForward || FacesTarget(observation, target, params)) {
    return false;
  }
  *creep += command.amount;
  return *creep > limit;
}

void StraightLeg::Configure(const SteerParams& params, double creep_limit) {
  params_ = params;
  creep_limit_ = creep_limit;
}

void StraightLeg::Start(double direction, double length) {
  active_ = true;
  facing_ = false;
  direction_ = direction;
  length_ = length;
  creep_ = 0.0;
}

MoveResult StraightLeg::Step(const Observation& observation, const KnownPoints& known) {
  if (!active_) return {MoveState::kArrived, {}};
  const Vec2 head = observation.rakes.front().position;
  if (!facing_) end_ = head + UnitFromAngle(direction_) * length_;
  MoveResult result = SteerTo(observation, end_, known, params_);
  if (result.state == MoveState::kMoving && result.command.type == CommandType::kForward) {
    if (CreptTooFar(observation, result.command, end_, params_, creep_limit_, &creep_)) {
      result = {MoveState::kBlocked, {}};
    } else if (FacesTarget(observation, end_, params_)) {
      facing_ = true;
    }
  }
  if (result.state != MoveState::kMoving) active_ = false;
  return result;
}

}  // namespace centibug::planners
