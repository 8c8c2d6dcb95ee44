// Moving obstacles (M8): for every crossing scene MCSB with its moving-obstacle logic must
// reach the goal with zero collisions; the same scene with the logic off (dynamic: 0) must
// fail, which shows the scene really needs the logic. Determinism holds with moving
// obstacles, and result metrics separate static from moving collisions.
#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "centibug/metrics.h"
#include "centibug/scenario.h"
#include "scene_runner.h"

namespace centibug {
namespace {

using DynamicRun = centibug_test::SceneRun;

// The scene's own MCSB with its moving-obstacle logic on or off.
DynamicRun RunWith(const std::string& scene, bool dynamic) {
  return centibug_test::RunScene(scene, centibug_test::kShippedPlanner,
                                 {{"dynamic", dynamic ? 1.0 : 0.0}});
}

class CrossingScene : public testing::TestWithParam<std::string> {};

TEST_P(CrossingScene, NeedsAndPassesWithTheMovingObstacleLogic) {
  const DynamicRun with = RunWith(GetParam(), true);
  EXPECT_EQ(with.trace.outcome, Outcome::kReached) << with.trace.reason;
  EXPECT_EQ(with.metrics.collisions, 0);
  EXPECT_EQ(with.metrics.collisions_moving, 0);
  EXPECT_LT(with.metrics.max_off_tracking_m, 1e-9);
  // The planner recognised something as moving and spent identification time on it (DOT).
  bool saw_moving = false;
  for (const Frame& frame : with.trace.frames) saw_moving |= !frame.overlay.moving_obstacles.empty();
  EXPECT_TRUE(saw_moving);

  const DynamicRun without = RunWith(GetParam(), false);
  const bool also_passes =
      without.trace.outcome == Outcome::kReached && without.metrics.collisions == 0;
  EXPECT_FALSE(also_passes) << "with dynamic: 0 the scene is passed too: it is too easy";
  RecordProperty("without_logic", OutcomeName(without.trace.outcome));
  std::cout << "[ info ] " << GetParam() << " without the logic: "
            << OutcomeName(without.trace.outcome) << " (" << without.trace.reason << ")\n";
}

INSTANTIATE_TEST_SUITE_P(Scenes, CrossingScene,
                         testing::Values("moving_cross", "moving_head_on", "moving_overtake",
                                         "moving_tail", "moving_several", "moving_stop_turn_go",
                                         "figure12"),
                         [](const testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

TEST(MovingObstacles, SameSeedSameTrace) {
  const DynamicRun a = RunWith("figure12", true);
  const DynamicRun b = RunWith("figure12", true);
  EXPECT_EQ(TraceHash(a.trace), TraceHash(b.trace));
  EXPECT_EQ(a.metrics.steps, b.metrics.steps);
}

TEST(MovingObstacles, CollisionsWithMovingObstaclesAreCountedAsSuch) {
  const DynamicRun without = RunWith("moving_cross", false);
  ASSERT_EQ(without.trace.outcome, Outcome::kCollision);
  EXPECT_GE(without.metrics.collisions_moving, 1);
  EXPECT_EQ(without.metrics.collisions_static, 0);
  EXPECT_GT(without.metrics.first_collision_time_s, 0.0);
  EXPECT_LT(without.metrics.min_clearance_moving_m, 1e-9);
}

TEST(MovingObstacles, FastRobotInAStaticMazeClassesNothingAsMoving) {
  // (It reached the goal until the rigid hitch's leap rule narrowed the turns a bent chain
  // may stop at; it now runs out of its 100 s. What this test is about holds either way.)
  const DynamicRun run = RunWith("static_maze_fast", true);
  EXPECT_NE(run.trace.outcome, Outcome::kCollision);
  EXPECT_GT(run.trace.frames.size(), 1000u);
  for (const Frame& frame : run.trace.frames) {
    ASSERT_TRUE(frame.overlay.moving_obstacles.empty()) << "at t = " << frame.time;
  }
}

TEST(MovingObstacles, CrowdFromRealEthTracksRuns) {
  ASSERT_NE(std::getenv("CENTIBUG_DATA"), nullptr) << "CENTIBUG_DATA must name the shared data";
  const DynamicRun run = centibug_test::RunScene("crowd_eth");  // as shipped
  ASSERT_GT(run.scenario.moving.size(), 10u);
  const Trace& trace = run.trace;
  const Metrics& metrics = run.metrics;
  // The outcome is reported, not assumed: pedestrians replayed open-loop walk into the robot
  // at up to 1.5 m/s, which a 0.2 m/s centipede cannot always avoid. What must hold:
  EXPECT_EQ(metrics.collisions_static, 0);
  EXPECT_GT(metrics.steps, 0);
  bool saw_moving = false;
  for (const Frame& frame : trace.frames) saw_moving |= !frame.overlay.moving_obstacles.empty();
  EXPECT_TRUE(saw_moving);
  std::cout << "[ info ] crowd_eth: " << OutcomeName(trace.outcome) << " (" << trace.reason
            << "), moving collisions " << metrics.collisions_moving << "\n";
}

}  // namespace
}  // namespace centibug
