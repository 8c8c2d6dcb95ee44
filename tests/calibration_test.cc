// The calibration baselines (docs/algorithms/calibration.md): `still` never moves, `straight`
// drives the straight line at the goal blind, and both are marked so `planners: all` leaves
// them out.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "centibug/geometry.h"
#include "centibug/planner.h"
#include "scene_runner.h"

namespace centibug {
namespace {

// Distance of p from the line through a and b [m].
double OffLine(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 d = b - a;
  return std::abs(d.x * (p.y - a.y) - d.y * (p.x - a.x)) / std::hypot(d.x, d.y);
}

TEST(Calibration, BothAreRegisteredAsCalibration) {
  for (const char* name : {"straight", "still"}) {
    const PlannerInfo* info = FindPlanner(name);
    ASSERT_NE(info, nullptr) << name;
    EXPECT_TRUE(info->calibration) << name;
  }
  EXPECT_FALSE(FindPlanner("mcsb")->calibration);
}

TEST(Calibration, StillNeverMovesAndOnlyWhatMovesCanHitIt) {
  for (const char* scene : {"open_field", "moving_cross", "crowd_eth"}) {
    const centibug_test::SceneRun run = centibug_test::RunScene(scene, "still");
    ASSERT_FALSE(run.trace.frames.empty()) << scene;
    for (const Frame& frame : run.trace.frames) {
      ASSERT_EQ(frame.rakes.size(), run.trace.initial_rakes.size());
      for (std::size_t k = 0; k < frame.rakes.size(); ++k) {
        ASSERT_EQ(frame.rakes[k].position.x, run.trace.initial_rakes[k].position.x) << scene;
        ASSERT_EQ(frame.rakes[k].position.y, run.trace.initial_rakes[k].position.y) << scene;
        ASSERT_EQ(frame.rakes[k].heading, run.trace.initial_rakes[k].heading) << scene;
      }
    }
    // Standing still it can only end on the clock or hit by a moving obstacle.
    if (run.trace.outcome == Outcome::kCollision) {
      EXPECT_EQ(run.metrics.collisions_static, 0) << scene;
      EXPECT_EQ(run.metrics.collisions_at_rest, run.metrics.collisions) << scene;
    } else {
      EXPECT_EQ(run.trace.outcome, Outcome::kTimeout) << scene << ": " << run.trace.reason;
    }
  }
}

TEST(Calibration, StraightDrivesTheLineToTheGoalBlind) {
  // Nothing in the way: reached along the straight line.
  const centibug_test::SceneRun open = centibug_test::RunScene("open_field", "straight");
  EXPECT_EQ(open.trace.outcome, Outcome::kReached) << open.trace.reason;
  // A U in the way: it drives into the U's bottom, head first, without a step off the line
  // once it faces the goal (u_trap's start faces it).
  const centibug_test::SceneRun trap = centibug_test::RunScene("u_trap", "straight");
  EXPECT_EQ(trap.trace.outcome, Outcome::kCollision) << trap.trace.reason;
  EXPECT_GE(trap.metrics.collisions_static, 1);
  EXPECT_EQ(trap.metrics.collisions_head, 1);
  const Vec2 start = trap.trace.initial_rakes.front().position;
  for (const Frame& frame : trap.trace.frames) {
    EXPECT_LT(OffLine(frame.rakes.front().position, start, trap.scenario.goal), 1e-9);
  }
}

}  // namespace
}  // namespace centibug
