// What the decision engine and MCSB do for a train of passive trailers (robot.kinematics
// trailer; docs/robot.md "Trailer kinematics"): the creep a turn round needs, the leg
// predicted as the head creeps and turns, a follower allowed as near to a remembered point as
// the head came, and whole runs that used to fail (turning round inside the U, a side-step
// from a head-on box, a crossing box's trail left in memory).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "centibug/planner.h"
#include "centibug/robot.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "planners/common/decision_moves.h"
#include "planners/common/point_memory.h"
#include "planners/common/trailer_sweep.h"
#include "robot/trailer.h"
#include "scene_runner.h"

namespace centibug::planners {
namespace {

Problem TrailerProblem() {
  Problem problem;
  problem.chain.kinematics = Kinematics::kTrailer;
  return problem;
}

// A straight train, head at `head` facing `heading`.
Observation StraightTrain(const ChainDef& def, Vec2 head, double heading) {
  Observation observation;
  observation.rakes = Chain(def, Pose2{head, heading}).RakePoses();
  return observation;
}

// Points every centimetre along the segment a -> b.
void AddWall(Vec2 a, Vec2 b, std::vector<Vec2>* points) {
  const int n = static_cast<int>(Distance(a, b) / 0.01);
  for (int i = 0; i <= n; ++i) points->push_back(a + (b - a) * (static_cast<double>(i) / n));
}

TEST(TrailerTurnRound, NeedsMoreCreepThanAChainLengthAndTheEngineAllowsIt) {
  const Problem trailer = TrailerProblem();
  const SteerParams steer = ChainSteerParams(trailer, VirtualRadius(trailer.chain.rake));
  const double creep = TrailerTurnRoundCreep(trailer.chain, steer.nudge);
  // The old limit (one chain length) gave a turn round up before the head faced back.
  EXPECT_GT(creep, ChainLength(trailer.chain));
  EXPECT_LT(creep, 3.0 * ChainLength(trailer.chain));
  EXPECT_GE(CreepLimit(trailer, steer), creep);
  // The paper's chain keeps its limit.
  Problem leader = trailer;
  leader.chain.kinematics = Kinematics::kFollowTheLeader;
  EXPECT_EQ(CreepLimit(leader, steer), ChainLength(leader.chain));
  // Creeping and turning that far turns the head round, within the joint limit throughout.
  Chain train(trailer.chain, Pose2{{0.0, 0.0}, 0.0});
  double turned = 0.0;
  for (double crept = 0.0; crept < creep + 1e-9;) {
    const double turn = train.Turn(kPi - turned);
    turned += turn;
    if (turn <= 1e-9) {
      train.Forward(steer.nudge);
      crept += steer.nudge;
    }
    ASSERT_LE(robot_detail::HeadingSpread(train.RakePoses()),
              trailer.chain.max_joint_angle + 1e-9);
  }
  EXPECT_NEAR(turned, kPi, 1e-9);
}

// u_trap_inside at its decision point: inside the U, facing its closed end, the sub-goal past
// the left arm's end behind the train. Turned as far as the joint limit lets (90 degrees, to
// face the left arm) and driven straight on, the train would meet the arm; creeping and
// turning as the engine steers, it turns round inside the U.
TEST(TrailerSweep, ACutShortTurnIsAlsoPredictedAsTheHeadCreepsAndTurns) {
  const Problem problem = TrailerProblem();
  std::vector<Vec2> walls;
  AddWall({1.75, 1.8}, {1.75, 2.95}, &walls);
  AddWall({1.75, 2.95}, {3.25, 2.95}, &walls);
  AddWall({3.25, 2.95}, {3.25, 1.8}, &walls);
  const KnownPoints known{&walls, nullptr, nullptr};
  const Observation observation = StraightTrain(problem.chain, {2.5, 2.5}, kPi / 2.0);
  const Vec2 sub_goal{1.857, 1.686};
  const double r = VirtualRadius(problem.chain.rake);
  const SteerParams steer = ChainSteerParams(problem, r);
  const TrailerCreep creep{steer.nudge, steer.angle_tolerance, CreepLimit(problem, steer)};
  EXPECT_TRUE(TrailerSweepBlocked(observation, problem, known, sub_goal, r));
  EXPECT_FALSE(TrailerSweepBlocked(observation, problem, known, sub_goal, r, creep));
  // With the paper's creep limit the head gives the sub-goal up before it faces it.
  const TrailerCreep short_creep{steer.nudge, steer.angle_tolerance, ChainLength(problem.chain)};
  EXPECT_TRUE(TrailerSweepBlocked(observation, problem, known, sub_goal, r, short_creep));
}

// A straight train driving on along a line its head has driven: a remembered point 0.035 m
// beside that line is within r of every follower's track, and each comes nearer to it as it
// passes. The head passed it as near, so with the head's track it does not block; it does
// when the head passed farther away, and when it is a return of this scan (which may be a
// moving obstacle that has come in since the head passed).
TEST(TrailerSweep, AFollowerMayComeAsNearToARememberedPointAsTheHeadCame) {
  const Problem problem = TrailerProblem();
  const double r = VirtualRadius(problem.chain.rake);
  const Vec2 point{-0.03, 0.035};
  PointMemory memory;
  memory.Insert(point);
  const KnownPoints remembered{nullptr, &memory, nullptr};
  const Observation observation = StraightTrain(problem.chain, {0.0, 0.0}, 0.0);
  const Vec2 ahead{0.1, 0.0};
  std::vector<Vec2> track;
  for (int i = 0; i <= 50; ++i) track.push_back({-0.5 + 0.01 * i, 0.0});
  EXPECT_TRUE(TrailerSweepBlocked(observation, problem, remembered, ahead, r));
  EXPECT_FALSE(
      TrailerSweepBlocked(observation, problem, remembered, ahead, r, std::nullopt, &track));
  const std::vector<Vec2> returns{point};
  const KnownPoints seen_now{&returns, nullptr, nullptr};
  EXPECT_TRUE(TrailerSweepBlocked(observation, problem, seen_now, ahead, r, std::nullopt, &track));
  // A head that passed farther away (0.01 m to the other side) does not excuse the followers.
  for (Vec2& p : track) p.y = -0.01;
  EXPECT_TRUE(
      TrailerSweepBlocked(observation, problem, remembered, ahead, r, std::nullopt, &track));
}

ScenarioDef AsTrailer(const std::string& scene) {
  ScenarioDef scenario = centibug_test::LoadScene(scene);
  scenario.robot.kinematics = Kinematics::kTrailer;
  return scenario;
}

void ExpectReachedCleanly(const std::string& scene, bool may_reverse) {
  const ScenarioDef scenario = AsTrailer(scene);
  const Trace trace = RunScenario(scenario, BuildWorld(scenario));
  EXPECT_EQ(trace.outcome, Outcome::kReached) << scene << ": " << trace.reason;
  EXPECT_TRUE(trace.collisions.empty()) << scene;
  for (const Frame& frame : trace.frames) {
    ASSERT_LE(robot_detail::HeadingSpread(frame.rakes), scenario.robot.max_joint_angle + 1e-9)
        << scene << " step " << frame.step;
    if (!may_reverse) {
      ASSERT_NE(frame.command.type, CommandType::kReverse) << scene << " step " << frame.step;
    }
  }
}

// It used to end "every sub-goal has been tried": the train turns round inside the U,
// forward only, as the paper's chain does.
TEST(TrailerRun, McsbTurnsRoundInsideTheU) { ExpectReachedCleanly("u_trap_inside", false); }

// It used to be hit standing, after side-steps one way and the other toward sub-goals round
// the head-on box's virtual obstacle kept the corner-cut margin.
TEST(TrailerRun, McsbSideStepsTheHeadOnBox) { ExpectReachedCleanly("moving_head_on", true); }

// It used to time out: the crossing box's trail, remembered while it was taken for still,
// blocked the trailers behind the head, where the scan cannot see through it.
TEST(TrailerRun, McsbGetsPastTheTrailOfTheStopTurnGoBox) {
  ExpectReachedCleanly("moving_stop_turn_go", true);
}

}  // namespace
}  // namespace centibug::planners
