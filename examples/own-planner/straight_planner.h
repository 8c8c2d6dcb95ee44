// A complete planner in one file (docs/tutorial-own-planner.md): turn to face the goal,
// then drive at it. It looks at nothing, so it reaches open fields and hits walls: the
// simplest baseline, and the same logic as the Python StraightToGoal of the tutorial (their
// step times are compared in BENCHMARKS.md).
#pragma once

#include <cmath>
#include <memory>

#include "centibug/planner.h"

namespace own_planner {

class StraightPlanner : public centibug::Planner {
 public:
  /// Heading error [rad] below which the planner drives instead of turning.
  explicit StraightPlanner(double aim_tolerance = 1e-3) : aim_tolerance_(aim_tolerance) {}

  void Reset(const centibug::Problem& problem) override { goal_ = problem.goal; }

  centibug::Decision Step(const centibug::Observation& observation) override {
    const centibug::Pose2& head = observation.rakes.front();
    const centibug::Vec2 to_goal = goal_ - head.position;
    const double error =
        std::remainder(std::atan2(to_goal.y, to_goal.x) - head.heading, 2.0 * centibug::kPi);
    centibug::Decision decision;
    decision.overlay.mode = "straight";
    decision.overlay.target = goal_;
    if (std::abs(error) > aim_tolerance_) {
      decision.command = {centibug::CommandType::kTurn, error};
    } else {
      decision.command = {centibug::CommandType::kForward, std::hypot(to_goal.x, to_goal.y)};
    }
    return decision;
  }

 private:
  double aim_tolerance_;
  centibug::Vec2 goal_;
};

/// Makes the planner known by name to scenarios, MakePlanner and bench suites, without
/// touching the library (the other way: a file in src/planners/ and one row in
/// src/planners/registry.cc).
inline void RegisterStraightPlanner() {
  centibug::PlannerInfo info;
  info.name = "my_straight";  // the built-in `straight` is the same baseline
  info.summary = "turns to face the goal, then drives at it; sees nothing";
  info.citation = "centibug tutorial (docs/tutorial-own-planner.md)";
  info.params = {{"aim_tolerance", 1e-3, 1e-6, 0.5, "rad", "heading error that still drives"}};
  info.make = [](const centibug::PlannerParams& params) -> std::unique_ptr<centibug::Planner> {
    return std::make_unique<StraightPlanner>(params.at("aim_tolerance"));
  };
  centibug::RegisterPlanner(info, /*replace=*/true);
}

}  // namespace own_planner
