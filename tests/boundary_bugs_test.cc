// The boundary-following bugs (Bug1, Bug2, DistBug, VisBug-21, TangentBug) on the canonical
// static scenes: outcome, zero collisions, determinism, and the point-robot path bounds of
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

struct Case {
  std::string planner;
  std::string scene;
  Outcome outcome;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.planner << " on " << c.scene << " -> " << OutcomeName(c.outcome);
}

std::string Name(const testing::TestParamInfo<Case>& info) {
  return info.param.planner + "_" + info.param.scene;
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  const char* all[] = {"bug1", "bug2", "distbug", "visbug21", "tangentbug"};
  for (const char* planner : all) {
    for (const char* scene :
         {"open_field", "long_wall", "u_trap", "wide_gap", "static_field", "narrow_gap"}) {
      cases.push_back({planner, scene, Outcome::kReached});
    }
    cases.push_back({planner, "enclosed_goal", Outcome::kUnreachable});
  }
  for (const char* planner : {"bug1", "bug2", "distbug", "visbug21", "tangentbug"}) {
    cases.push_back({planner, "u_trap_inside", Outcome::kReached});
  }
  // DistBug on small_maze: see DistBugSmallMaze below.
  for (const char* planner : {"bug1", "bug2", "visbug21", "tangentbug"}) {
    cases.push_back({planner, "small_maze", Outcome::kReached});
  }
  // The MovingAI room map (bug1 runs out of time there: see BoundaryBugsMovingAi below).
  for (const char* planner : {"bug2", "distbug", "visbug21", "tangentbug"}) {
    cases.push_back({planner, "movingai_random", Outcome::kReached});
  }
  // With a physical body (issue 10: rigid hitches, self-collision) these runs curl the chain
  // until the head would meet its own rakes; the body guard stops them (outcome stuck) before
  // the simulator would judge a self-collision. Their boundary following plans for the head.
  // (The sensor's self-occlusion added the visbug21 and long_wall rows: walls behind the
  // body are no longer seen through it.)
  // (Since followers may not leap along the path, docs/robot.md, tangentbug no longer curls
  // on long_wall and enclosed_goal: it reaches the one and proves the other unreachable.)
  const std::pair<const char*, const char*> curled[] = {
      {"tangentbug", "u_trap"},          {"distbug", "movingai_random"},
      {"tangentbug", "movingai_random"}, {"visbug21", "u_trap"},
      {"visbug21", "u_trap_inside"}};
  for (Case& c : cases) {
    for (const auto& [planner, scene] : curled) {
      if (c.planner == planner && c.scene == scene) c.outcome = Outcome::kStuck;
    }
  }
  return cases;
}

class BoundaryBugs : public testing::TestWithParam<Case> {};

TEST_P(BoundaryBugs, OutcomeWithoutCollisions) {
  const Case& c = GetParam();
  const BugRun run = RunWith(c.scene, c.planner);
  EXPECT_EQ(std::string(OutcomeName(run.trace.outcome)), std::string(OutcomeName(c.outcome)))
      << run.trace.reason;
  EXPECT_EQ(run.metrics.collisions, 0);
  EXPECT_LT(run.metrics.max_off_tracking_m, 1e-9);
  if (c.outcome == Outcome::kUnreachable) {
    EXPECT_FALSE(run.trace.reason.empty());
  }
  if (c.outcome == Outcome::kStuck) {
    EXPECT_NE(run.trace.reason.find("body guard"), std::string::npos) << run.trace.reason;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, BoundaryBugs, testing::ValuesIn(Cases()), Name);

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
  planners::SeenPoints seen;
  auto add = [&](Vec2 p) {
    Scan scan;
    scan.sensor_pose = {{0.0, 0.0}, AngleOf(p)};
    scan.angle_increment = 1.0;
    scan.range_max = 10.0;
    scan.ranges = {Norm(p)};
    seen.Add(scan);
  };
  // Side walls at y = +-0.07 and an end wall at x = 0.08; open toward -x.
  for (double x = -0.3; x <= 0.08; x += 0.005) {
    add({x, 0.07});
    add({x, -0.07});
  }
  for (double y = -0.07; y <= 0.07; y += 0.005) add({0.08, y});
  Observation observation;
  observation.rakes = {Pose2{{0.0, 0.0}, 0.0}};
  observation.allowed_turn_ccw = kPi;
  observation.allowed_turn_cw = kPi;
  observation.reversible_distance = 0.0;
  planners::FollowParams params;  // clearance 0.063 m: only legs toward -x fit
  planners::BoundaryFollower follower;
  follower.Start(params, 1);
  const planners::FollowResult result = follower.Step(observation, seen);
  ASSERT_EQ(result.state, planners::FollowState::kMoving);
  ASSERT_EQ(result.command.type, CommandType::kTurn);
  // Toward -x: a turn of more than 150 degrees either way.
  EXPECT_GT(std::abs(result.command.amount), DegToRad(150.0));
}

}  // namespace
}  // namespace centibug
