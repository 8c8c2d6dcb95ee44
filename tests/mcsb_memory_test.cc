// MCSB's memories (S_obs, T1, SG, decision points) grow with the explored area, not with
// time: a planner held in one place for a long time ends with what it had early on.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "centibug/motion_models.h"
#include "centibug/planner.h"
#include "centibug/range_sensor.h"
#include "centibug/robot.h"
#include "centibug/world.h"
#include "planners/mcsb.h"

namespace centibug {
namespace {

using planners::McsbParams;
using planners::McsbPlanner;

// A wall across the way to the goal and a disc bouncing in front of it, so the planner
// keeps deciding, seeing a moving obstacle and waiting.
World BlockedWorld() {
  World world;
  world.AddStatic(MakeRectangle(Pose2{{2.0, 0.0}, 0.0}, 0.2, 6.0));
  world.AddMoving(Circle{{0.0, 0.0}, 0.2}, BounceMotion({1.2, -1.5}, {1.2, 1.5}, 0.3));
  return world;
}

// Steps the planner `steps` times from a chain that never moves (its commands are dropped),
// and returns the memory counts.
McsbPlanner::MemoryStats HeldInPlace(int steps, int* ran, Decision* last = nullptr) {
  const World world = BlockedWorld();
  Problem problem;
  problem.start = {0.0, 0.0};
  problem.goal = {4.0, 0.0};
  const Chain chain(problem.chain, Pose2{problem.start, 0.0});
  McsbParams params;
  McsbPlanner planner(params);
  planner.Reset(problem);
  *ran = 0;
  for (int step = 0; step < steps; ++step, ++*ran) {
    Observation observation;
    observation.time = step * problem.dt;
    observation.rakes = chain.RakePoses();
    observation.scan = Sense(world, observation.time, chain.SensorPose(), problem.sensor, nullptr);
    observation.allowed_turn = TurnLimits(chain.AllowedTurn(+1), chain.AllowedTurn(-1));
    observation.reversible_distance = chain.ReversibleDistance();
    Decision decision = planner.Step(observation);
    const bool running = decision.status == PlannerStatus::kRunning;
    if (last != nullptr) *last = std::move(decision);
    if (!running) break;
  }
  return planner.Memory();
}

TEST(McsbMemoryTest, CountsDoNotGrowWithTimeInOnePlace) {
  int ran_early = 0;
  int ran_late = 0;
  const McsbPlanner::MemoryStats early = HeldInPlace(2000, &ran_early);
  Decision last;
  const McsbPlanner::MemoryStats late = HeldInPlace(20000, &ran_late, &last);
  // Held in one place, it plans (waits, pans, decides) until the decision engine's no-progress
  // guard ends it, 300 s on: long enough for the comparison to mean something.
  const double held_s = static_cast<double>(ran_late) * Problem{}.dt;
  EXPECT_EQ(last.status, PlannerStatus::kStuck);
  EXPECT_NE(last.reason.find("no progress"), std::string::npos) << last.reason;
  EXPECT_NEAR(held_s, planners::DecisionEngine::kMaxStillTime, 1.0);
  std::printf("early: S_obs %zu T1 %zu SG %zu waypoints %zu\n", early.static_points, early.visited,
              early.sub_goals, early.waypoints);
  std::printf("late: S_obs %zu T1 %zu SG %zu waypoints %zu\n", late.static_points, late.visited,
              late.sub_goals, late.waypoints);
  EXPECT_GT(early.static_points, 0u);  // it did see the wall
  EXPECT_EQ(late.visited, early.visited);
  EXPECT_EQ(late.waypoints, early.waypoints);
  // The wall's returns are merged per centimetre: a few more from scan-to-scan jitter at
  // most, not one per scan.
  EXPECT_LE(late.static_points, early.static_points + early.static_points / 10);
  EXPECT_LE(late.sub_goals, early.sub_goals + 4);
}

}  // namespace
}  // namespace centibug
