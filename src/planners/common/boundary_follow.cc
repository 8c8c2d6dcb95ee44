#include "planners/common/boundary_follow.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centibug::planners {

namespace {

constexpr double kLengthTolerance = 1e-9;  // [m]

bool Reachable(const Observation& observation, double direction) {
  return TurnFits(observation, WrapAngle(direction - observation.rakes.front().heading));
}

}  // namespace

void BoundaryFollower::Start(const FollowParams& params, int side) {
  params_ = params;
  side_ = side >= 0 ? 1 : -1;
  SteerParams steer;
  steer.radius = params.clearance - params.check_slack;
  steer.nudge = params.drive_step;
  steer.arrive_tolerance = params.arrive_tolerance;
  steer.lateral_tolerance = params.lateral_tolerance;
  leg_.Configure(steer, params.creep_limit);
  leg_.Cancel();
  reverses_ = 0;
  backed_up_ = false;
  reverse_to_.reset();
  new_ground_.reset();
}

std::optional<double> BoundaryFollower::ChooseDirection(const Observation& observation,
                                                        const KnownPoints& known) const {
  const Pose2& head = observation.rakes.front();
  const std::optional<Vec2> wall = NearestKnown(known, head.position, params_.search);
  // Lost the wall (nothing seen nearby): turn toward the wall side to find it again.
  if (!wall) return head.heading + side_ * DegToRad(30.0);
  const double toward = AngleOf(*wall - head.position);
  const double now = Distance(*wall, head.position);
  // Along the wall, steered back toward clearance c by at most max_correction.
  const double tangent = toward - side_ * kPi / 2.0;
  const double correction =
      std::clamp(std::asin(std::clamp((now - params_.clearance) / params_.step, -1.0, 1.0)),
                 -params_.max_correction, params_.max_correction);
  const double desired = tangent + side_ * correction;
  // Legs are checked a little inside c (so a wall at exactly c does not block a parallel
  // leg) and over a longer probe (so a concave corner turns the head early).
  const double check = params_.clearance - params_.check_slack;
  const double probe = params_.probe * params_.step;
  const int count = static_cast<int>(
      std::floor((kPi / 2.0 + params_.max_correction + correction) / params_.sweep_increment));
  std::optional<double> first_free;
  std::optional<double> first_reachable;
  for (int k = 0; k <= count; ++k) {
    const double direction = WrapAngle(desired - side_ * k * params_.sweep_increment);
    const Vec2 unit = UnitFromAngle(direction);
    const Vec2 end = head.position + unit * params_.step;
    if (!LegFree(known, head.position, head.position + unit * probe, check) &&
        !LegFree(known, head.position, end, check)) {
      continue;
    }
    // Just backed up from a place where no leg fitted: do not drive straight back into it.
    if (backed_up_ && Distance(*wall, end) < now) continue;
    if (!first_free) first_free = direction;
    if (Reachable(observation, direction)) {
      first_reachable = direction;
      break;
    }
  }
  if (!first_free) return std::nullopt;
  if (first_reachable && *first_reachable == *first_free) return first_free;
  // The best leg needs more turn than the joint limit allows now: creep toward it if the way
  // ahead is free, else take the best leg that fits the limit, else turn in place as far as
  // the limit allows (the leg driver then creeps or reports blocked).
  const Vec2 ahead = head.position + UnitFromAngle(head.heading) * params_.drive_step;
  if (LegFree(known, head.position, ahead, check) || !first_reachable) return first_free;
  return first_reachable;
}

std::optional<MotionCommand> BoundaryFollower::Unbox(const Observation& observation,
                                                     const KnownPoints& known) {
  const Pose2& head = observation.rakes.front();
  const double check = params_.clearance - params_.check_slack;
  // Any free leg the joint limit allows, all the way round (nearest to the heading first).
  const int count = static_cast<int>(std::ceil(kPi / params_.sweep_increment));
  std::optional<double> first_free;
  for (int k = 0; k <= count; ++k) {
    for (const int sign : {1, -1}) {
      const double direction = WrapAngle(head.heading + sign * k * params_.sweep_increment);
      const Vec2 end = head.position + UnitFromAngle(direction) * params_.step;
      if (!LegFree(known, head.position, end, check)) continue;
      if (Reachable(observation, direction)) {
        leg_.Start(direction, params_.step);
        const MoveResult result = leg_.Step(observation, known);
        if (result.state == MoveState::kMoving) return result.command;
      }
      if (!first_free) first_free = direction;
    }
  }
  // Creep straight on: the chain straightens behind the head and the joint limit eases.
  const Vec2 ahead = head.position + UnitFromAngle(head.heading) * params_.drive_step;
  if (LegFree(known, head.position, ahead, check)) {
    return MotionCommand{CommandType::kForward, params_.drive_step};
  }
  // Turn in place toward the nearest free direction as far as the joint limit allows.
  if (first_free) {
    const double turn = WrapAngle(*first_free - head.heading);
    if (TurnRoomAbove(observation, turn, kAngleTolerance)) {
      return MotionCommand{CommandType::kTurn, ClampTurn(observation, turn)};
    }
  }
  return std::nullopt;
}

MoveResult BoundaryFollower::Step(const Observation& observation, const KnownPoints& known) {
  if (reverse_to_) {
    const double remaining = observation.reversible_distance - *reverse_to_;
    if (remaining > kLengthTolerance)
      return {MoveState::kMoving, {CommandType::kReverse, remaining}};
    reverse_to_.reset();
  }
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (leg_.active()) {
      const MoveResult result = leg_.Step(observation, known);
      if (result.state == MoveState::kMoving) return result;
      // A run of back-ups ends only on new ground: driving back over the backed-up path
      // and then backing up again would repeat the same short back-up for ever.
      if (result.state == MoveState::kArrived &&
          (!new_ground_ || observation.reversible_distance > *new_ground_ + kLengthTolerance)) {
        reverses_ = 0;
        backed_up_ = false;
        new_ground_.reset();
      }
    }
    const std::optional<double> direction = ChooseDirection(observation, known);
    if (!direction) break;
    leg_.Start(*direction, params_.step);
  }
  // Nothing fits (or every leg was cut short at once): back up one leg along the own path.
  leg_.Cancel();
  // Each back-up in a row goes farther (room for the chain to turn), up to the chain length.
  const double back = std::min({params_.step * (1 << std::min(reverses_, 4)), params_.creep_limit,
                                observation.reversible_distance});
  if (reverses_ >= params_.max_reverses) return {MoveState::kBlocked, {}};
  if (back <= kLengthTolerance) {
    // No path to back along (within the first chain length the reversible distance is 0):
    // turn or creep instead, and give up only when neither is possible.
    ++reverses_;
    backed_up_ = false;
    const std::optional<MotionCommand> unbox = Unbox(observation, known);
    if (!unbox) return {MoveState::kBlocked, {}};
    return {MoveState::kMoving, *unbox};
  }
  ++reverses_;
  backed_up_ = true;
  if (!new_ground_) new_ground_ = observation.reversible_distance;
  reverse_to_ = observation.reversible_distance - back;
  return {MoveState::kMoving, {CommandType::kReverse, back}};
}

}  // namespace centibug::planners
