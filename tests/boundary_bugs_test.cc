// The boundary-following bugs (Bug1, Bug2, DistBug, VisBug-21, TangentBug) on the canonical
// static scenes: zero collisions, determinism, parameters, guards, and the point-robot path bounds of
// Lumelsky & Stepanov (1987) for the disc head at the following clearance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/metrics.h"
#include "centibug/planner.h"
#include "centibug/scenario.h"
#include "planners/common/boundary_follow.h"
#include "scene_runner.h"

namespace centibug {
namespace {

using BugRun = centibug_test::SceneRun;

// `planner` at its defaults plus `overrides` on the shipped scene.
BugRun RunWithParams(const std::string& scene, const std::string& planner,
                     const PlannerParams& overrides) {
  return centibug_test::RunScene(scene, planner, overrides);
}

BugRun RunWith(const std::string& scene, const std::string& planner) {
  return centibug_test::RunScene(scene, planner);
}

// Each boundary bug's outcome and trace on every shipped scene: tests/golden/conformance.txt
// (conformance_test.cc). The tests here pin behaviour the table cannot show.

// TangentBug inside the U starts at a local minimum with every wall beyond the follower's
// reach: it must approach the blocking wall and go round an arm, not "return" to its start.
TEST(BoundaryBugsTangentBug, LeavesTheUInsteadOfClosingALoopAtTheStart) {
  const BugRun run = RunWith("u_trap_inside", "tangentbug");
  ASSERT_EQ(run.trace.outcome, Outcome::kReached) << run.trace.reason;
  // Out of the U round an arm (1.2 m long) and up to the goal: far more than the 0.3 m of
  // the early false return.
  const double d = Distance(run.scenario.start.position, run.scenario.goal);
  EXPECT_GT(run.metrics.head_path_length_m, d + 1.0);
}

// DistBug's leaving rule d(x,T) - R(x) <= d_min - F (d_min over the whole path) makes every
// hit at least F - step closer to the goal than the last, so it terminates; in small_maze
// with F = 0.1 m the progress per leave is small and the run needs ~112 m (~950 s), more
// than the scene's 600 s. With F = 0.3 m it gets through in time.
TEST(BoundaryBugsDistBug, SmallMazeWithLargerStepF) {
  const BugRun run = RunWithParams("small_maze", "distbug", {{"dist_step", 0.3}});
  EXPECT_EQ(run.trace.outcome, Outcome::kReached) << run.trace.reason;
  EXPECT_EQ(run.metrics.collisions, 0);
  const BugRun slow = RunWith("small_maze", "distbug");
  EXPECT_EQ(slow.metrics.collisions, 0);
  std::cout << "[ info ] distbug small_maze with defaults: " << OutcomeName(slow.trace.outcome)
            << " after " << slow.metrics.head_path_length_m << " m (" << slow.trace.reason
            << ")\n";
}

TEST(BoundaryBugsGuards, PathBudgetEndsTheRunAsStuckWithAReason) {
  const BugRun run = RunWithParams("small_maze", "distbug", {{"max_path", 10.0}});
  EXPECT_EQ(run.trace.outcome, Outcome::kStuck) << run.trace.reason;
  EXPECT_NE(run.trace.reason.find("max_path"), std::string::npos) << run.trace.reason;
  EXPECT_LT(run.metrics.head_path_length_m, 10.5);
}

// Bug1 circles the whole connected wall of the room map (far longer than the 600 s allow).
// It must never call the reachable goal unreachable: it did when a leave passed a weaker
// free-range test than the MoveTo that followed ("blocked again right at the leave point").
TEST(BoundaryBugsMovingAi, Bug1DoesNotCallTheReachableGoalUnreachable) {
  const BugRun run = RunWith("movingai_random", "bug1");
  EXPECT_EQ(run.metrics.collisions, 0);
  EXPECT_NE(run.trace.outcome, Outcome::kUnreachable) << run.trace.reason;
  std::cout << "[ info ] bug1 movingai_random: " << OutcomeName(run.trace.outcome) << " after "
            << run.metrics.head_path_length_m << " m (" << run.trace.reason << ")\n";
}

TEST(BoundaryBugsDeterminism, SameTraceHashTwice) {
  for (const char* planner : {"bug1", "bug2", "distbug", "visbug21", "tangentbug"}) {
    const BugRun a = RunWith("u_trap", planner);
    const BugRun b = RunWith("u_trap", planner);
    EXPECT_EQ(a.metrics.trace_hash, b.metrics.trace_hash) << planner;
  }
}

// long_wall: one convex obstacle (3.0 x 0.1 m) that the M-line crosses twice. Inflated by the
// following clearance c = r + margin its perimeter is 2 (3.0 + 0.1) + 2 pi c.
double InflatedWallPerimeter(const ScenarioDef& scenario) {
  const double c = VirtualRadius(scenario.robot.rake) + 0.02;  // the default margin
  return 2.0 * (3.0 + 0.1) + 2.0 * kPi * c;
}

TEST(BoundaryBugsTheory, Bug1PathWithinDPlusOneAndAHalfPerimeters) {
  const BugRun run = RunWith("long_wall", "bug1");
  ASSERT_EQ(run.trace.outcome, Outcome::kReached) << run.trace.reason;
  const double d = Distance(run.scenario.start.position, run.scenario.goal);
  const double p = InflatedWallPerimeter(run.scenario);
  EXPECT_LE(run.metrics.head_path_length_m, d + 1.5 * p);
  // Bug1 circles the whole obstacle before it leaves: at least D + the perimeter - the wall
  // crossing it skips (a weak lower bound that catches a planner that never circles).
  EXPECT_GE(run.metrics.head_path_length_m, d + 0.5 * p);
}

TEST(BoundaryBugsTheory, Bug2PathWithinDPlusHalfSumOfCrossingsTimesPerimeter) {
  const BugRun run = RunWith("long_wall", "bug2");
  ASSERT_EQ(run.trace.outcome, Outcome::kReached) << run.trace.reason;
  const double d = Distance(run.scenario.start.position, run.scenario.goal);
  const double p = InflatedWallPerimeter(run.scenario);
  const int crossings = 2;  // the M-line enters and leaves the wall once
  EXPECT_LE(run.metrics.head_path_length_m, d + 0.5 * crossings * p);
}

TEST(BoundaryBugsRegistry, EveryPlannerHasItsParameters) {
  for (const char* planner : {"bug1", "bug2", "distbug", "visbug21", "tangentbug"}) {
    const PlannerInfo* info = FindPlanner(planner);
    ASSERT_NE(info, nullptr) << planner;
    const PlannerParams params = ResolveParams(*info, {});
    EXPECT_EQ(params.count("margin"), 1u);
    EXPECT_EQ(params.count("turn_left"), 1u);
    EXPECT_THROW(ResolveParams(*info, {{"margin", -1.0}}), std::invalid_argument);
  }
  EXPECT_EQ(ResolveParams(*FindPlanner("distbug"), {}).count("dist_step"), 1u);
}

TEST(BoundaryBugsParams, TurnRightAlsoReachesTheGoal) {
  const BugRun run = RunWithParams("long_wall", "bug2", {{"turn_left", 0.0}});
  EXPECT_EQ(run.trace.outcome, Outcome::kReached) << run.trace.reason;
  // Turning right goes round the wall's other end: the path mirrors the left one's side.
  double max_x = -1e9;
  for (const Frame& f : run.trace.frames) max_x = std::max(max_x, f.rakes.front().position.x);
  EXPECT_GT(max_x, 4.0);
}

// Within the first chain length the chain has no path behind it (reversible distance 0). A
// follower in a dead-end pocket that opens behind it used to give up there ("boxed in");
// it must turn toward the way out instead.
TEST(BoundaryFollowerStart, DeadEndWithNoPathBehindTurnsTowardTheWayOut) {
  planners::PointMemory memory;
  auto add = [&](Vec2 p) { memory.Insert(p); };
  // Side walls at y = +-0.07 and an end wall at x = 0.08; open toward -x.
  for (double x = -0.3; x <= 0.08; x += 0.005) {
    add({x, 0.07});
    add({x, -0.07});
  }
  for (double y = -0.07; y <= 0.07; y += 0.005) add({0.08, y});
  Observation observation;
  observation.rakes = {Pose2{{0.0, 0.0}, 0.0}};
  observation.allowed_turn = TurnLimits(kPi, kPi);
  observation.reversible_distance = 0.0;
  planners::FollowParams params;  // clearance 0.063 m: only legs toward -x fit
  planners::BoundaryFollower follower;
  follower.Start(params, 1);
  const planners::MoveResult result =
      follower.Step(observation, planners::KnownPoints{nullptr, &memory, nullptr});
  ASSERT_EQ(result.state, planners::MoveState::kMoving);
  ASSERT_EQ(result.command.type, CommandType::kTurn);
  // Toward -x: a turn of more than 150 degrees either way.
  EXPECT_GT(std::abs(result.command.amount), DegToRad(150.0));
}

}  // namespace
}  // namespace centibug
