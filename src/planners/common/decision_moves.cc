#include "planners/common/decision_moves.h"

#include <algorithm>
#include <cmath>

#include "centibug/robot.h"
#include "planners/common/scan_features.h"
#include "planners/common/trailer_sweep.h"

namespace centibug::planners {

void ScanHits(const Scan& scan, std::vector<Vec2>* points) {
  // HitPoints keeps the beam directions of the last sensor heading (the same bits as
  // Scan::HitPoint, without a sincos per beam).
  thread_local std::vector<Vec2> all;
  HitPoints(scan, &all);
  points->clear();
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.HasReturn(i)) points->push_back(all[i]);
  }
}

SteerParams ChainSteerParams(const Problem& problem, double radius) {
  SteerParams steer;
  steer.radius = radius;
  steer.nudge = std::max(0.25 * problem.chain.hitch_spacing, 0.005);
  steer.arrive_tolerance = std::min(steer.arrive_tolerance, 0.5 * problem.goal_tolerance);
  SteerTolerances(problem, &steer);
  return steer;
}

double CreepLimit(const Problem& problem, const SteerParams& steer) {
  const double limit = std::max(ChainLength(problem.chain), 4.0 * steer.nudge);
  if (problem.chain.kinematics != Kinematics::kTrailer) return limit;
  return std::max(limit, TrailerTurnRoundCreep(problem.chain, steer.nudge));
}

bool HeadAtGoal(const Observation& observation, const Problem& problem, PlannerOverlay* overlay) {
  overlay->d_min = Distance(observation.rakes.front().position, problem.goal);
  return overlay->d_min <= problem.goal_tolerance;
}

std::optional<MotionCommand> FaceGoalTurn(const Observation& observation, Vec2 goal,
                                          double angle_tolerance) {
  const double turn = TurnNeeded(observation, goal);
  if (std::abs(turn) > angle_tolerance && TurnRoomAbove(observation, turn, angle_tolerance)) {
    return MotionCommand{CommandType::kTurn, ClampTurn(observation, turn)};
  }
  return std::nullopt;
}

std::optional<MotionCommand> ReverseTo(const Observation& observation, double odometry) {
  const double remaining = observation.reversible_distance - odometry;
  if (remaining > 1e-9) return MotionCommand{CommandType::kReverse, remaining};
  return std::nullopt;
}

Decision RunningDecision(MotionCommand command, const PlannerOverlay& overlay,
                         double identification_time) {
  Decision decision;
  decision.command = command;
  decision.overlay = overlay;
  decision.identification_time = identification_time;
  return decision;
}

Decision FinalDecision(PlannerStatus status, std::string reason, PlannerOverlay* overlay) {
  Decision decision;
  decision.status = status;
  decision.reason = std::move(reason);
  overlay->mode = "done";
  decision.overlay = *overlay;
  return decision;
}

}  // namespace centibug::planners
