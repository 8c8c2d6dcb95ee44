// The body guard (docs/algorithms/README.md "The body guard").
#include "planners/common/body_guard.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace centibug::planner_common {
namespace {

// The head's pose after one step of `command`, or the head as it is for other commands.
Pose2 HeadAfterStep(const Pose2& head, const MotionCommand& command, const Problem& problem) {
  if (!std::isfinite(command.amount)) return head;
  switch (command.type) {
    case CommandType::kForward: {
      const double step = std::clamp(command.amount, 0.0, problem.chain.speed * problem.dt);
      return {head.position + UnitFromAngle(head.heading) * step, head.heading};
    }
    case CommandType::kTurn: {
      const double limit = problem.chain.turn_rate * problem.dt;
      return {head.position, WrapAngle(head.heading + std::clamp(command.amount, -limit, limit))};
    }
    default:
      return head;
  }
}

// The head's rectangle at `head`, grown by kBodyGuardMargin on every side.
Polygon GrownHead(const Pose2& head, const RakeDef& rake) {
  return MakeRectangle(head, RakeLength(rake) + 2.0 * kBodyGuardMargin,
                       rake.width + 2.0 * kBodyGuardMargin);
}

}  // namespace

std::optional<int> HeadMeetsOwnBody(const Observation& observation, const RakeDef& rake,
                                    const Pose2& head, double follower_advance) {
  const Polygon grown = GrownHead(head, rake);
  for (std::size_t i = 2; i < observation.rakes.size(); ++i) {
    const Pose2& now = observation.rakes[i];
    // A follower moves toward its predecessor, along its own heading, while the head drives.
    const Pose2 later{now.position + UnitFromAngle(now.heading) * follower_advance, now.heading};
    if (PolygonsOverlap(grown, MakeRectangle(now, RakeLength(rake), rake.width)) ||
        (follower_advance > 0.0 &&
         PolygonsOverlap(grown, MakeRectangle(later, RakeLength(rake), rake.width)))) {
      return static_cast<int>(i);
    }
  }
  return std::nullopt;
}

std::optional<int> StepMeetsOwnBody(const Observation& observation, const Problem& problem,
                                    const MotionCommand& command, const OwnPath* path) {
  if (observation.rakes.size() < 3) return std::nullopt;
  if (command.type != CommandType::kForward && command.type != CommandType::kTurn) {
    return std::nullopt;
  }
  const Pose2 head = observation.rakes.front();
  const Pose2 after = HeadAfterStep(head, command, problem);
  const double step = Distance(head.position, after.position);
  if (const auto rake = HeadMeetsOwnBody(observation, problem.chain.rake, after, step)) {
    return rake;
  }
  if (path == nullptr || !path->Known() || command.type != CommandType::kForward) {
    return std::nullopt;
  }
  const RakeDef& rake = problem.chain.rake;
  for (const double part : {0.25, 0.5, 0.75, 1.0}) {
    const std::vector<Pose2> poses = path->PosesAfterDrive(head.heading, part * step);
    const Polygon grown = GrownHead(poses.front(), rake);
    for (std::size_t i = 2; i < poses.size(); ++i) {
      if (PolygonsOverlap(grown, MakeRectangle(poses[i], RakeLength(rake), rake.width))) {
        return static_cast<int>(i);
      }
    }
  }
  return std::nullopt;
}

namespace {

class BodyGuard final : public Planner {
 public:
  explicit BodyGuard(std::unique_ptr<Planner> inner) : inner_(std::move(inner)) {}

  void Reset(const Problem& problem) override {
    problem_ = problem;
    path_.Reset(problem.chain);
    inner_->Reset(problem);
  }

  Decision Step(const Observation& observation) override {
    path_.Observe(observation);
    Decision decision = inner_->Step(observation);
    if (decision.status != PlannerStatus::kRunning) return decision;
    // Passive trailers: a reverse the train could not make, asked for again, would be asked
    // for ever (a planner that knows nothing of trailers backs along its path to a place).
    if (observation.reverse_jackknifed && decision.command.type == CommandType::kReverse) {
      decision.reason = "backing further would jack-knife the passive trailers (body guard)";
      decision.status = PlannerStatus::kStuck;
      decision.command = MotionCommand{};
      return decision;
    }
    const std::optional<int> rake =
        StepMeetsOwnBody(observation, problem_, decision.command, &path_);
    if (!rake) return decision;
    decision.reason = std::string(decision.command.type == CommandType::kForward ? "driving on"
                                                                                  : "turning") +
                      " would run the head into rake " + std::to_string(*rake) +
                      " of its own chain (body guard)";
    decision.status = PlannerStatus::kStuck;
    decision.command = MotionCommand{};
    return decision;
  }

 private:
  std::unique_ptr<Planner> inner_;
  Problem problem_;
  OwnPath path_;
};

}  // namespace

std::unique_ptr<Planner> GuardBody(std::unique_ptr<Planner> planner) {
  return std::make_unique<BodyGuard>(std::move(planner));
}

}  // namespace centibug::planner_common
