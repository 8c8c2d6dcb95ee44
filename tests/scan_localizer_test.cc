// The scan-to-map localiser (src/planners/common/scan_localizer.h): scans sensed from the
// true pose, poses given as a drifting odometry believes them.
#include "planners/common/scan_localizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/motion_models.h"
#include "centibug/planner.h"
#include "centibug/range_sensor.h"
#include "centibug/world.h"
#include "scene_runner.h"

namespace centibug {
namespace {

using planner_common::ScanLocalizer;

Polygon Box(Vec2 center, Vec2 size) {
  const Vec2 h = size * 0.5;
  return Polygon{{{center.x - h.x, center.y - h.y},
                  {center.x + h.x, center.y - h.y},
                  {center.x + h.x, center.y + h.y},
                  {center.x - h.x, center.y + h.y}}};
}

// A 4 x 4 m room with two boxes in it: something to see in every direction.
World Room() {
  World world;
  world.AddStatic(Box({2.0, -0.05}, {4.2, 0.1}));
  world.AddStatic(Box({2.0, 4.05}, {4.2, 0.1}));
  world.AddStatic(Box({-0.05, 2.0}, {0.1, 4.2}));
  world.AddStatic(Box({4.05, 2.0}, {0.1, 4.2}));
  world.AddStatic(Box({1.2, 2.6}, {0.6, 0.3}));
  world.AddStatic(Box({3.0, 1.4}, {0.3, 0.8}));
  return world;
}

Problem DriftingProblem(double per_metre) {
  Problem problem;
  problem.chain.rakes = 1;
  problem.chain.odometry.per_metre = per_metre;
  return problem;
}

// The observation a planner is given: the scan from the true pose, the believed pose.
Observation Seen(const World& world, const Problem& problem, double t, const Pose2& truth,
                 const Pose2& believed) {
  Observation observation;
  observation.time = t;
  observation.rakes = {believed};
  observation.scan = Sense(world, t, truth, problem.sensor, nullptr);
  observation.scan.sensor_pose = believed;
  return observation;
}

struct Errors {
  double position = 0.0;  // [m]
  double heading = 0.0;   // [rad]
};

// Drives the head along `waypoints` in 1 cm steps (turning on the spot between legs), the
// odometry believing every metre (1 + k_d) long and drifting by k_h per metre; returns the
// largest error of the corrected (or, without localiser, the believed) head pose.
Errors Drive(const World& world, double k_d, double k_h, bool localize) {
  const Problem problem = DriftingProblem(0.02);
  ScanLocalizer localizer;
  localizer.Reset(problem);
  const std::vector<Vec2> waypoints = {{0.5, 0.5}, {3.4, 0.6}, {3.5, 3.4}, {0.6, 3.3}, {0.7, 1.0}};
  Pose2 truth{waypoints[0], AngleOf(waypoints[1] - waypoints[0])};
  Pose2 believed = truth;
  Errors worst;
  double t = 0.0;
  const auto observe = [&]() {
    Observation observation = Seen(world, problem, t, truth, believed);
    if (localize) localizer.Correct(&observation);
    const Pose2& head = observation.rakes.front();
    worst.position = std::max(worst.position, Distance(head.position, truth.position));
    worst.heading = std::max(worst.heading, std::abs(WrapAngle(head.heading - truth.heading)));
    t += 0.05;
  };
  for (std::size_t leg = 1; leg < waypoints.size(); ++leg) {
    const double direction = AngleOf(waypoints[leg] - truth.position);
    while (std::abs(WrapAngle(direction - truth.heading)) > 1e-9) {
      const double turn = std::clamp(WrapAngle(direction - truth.heading), -0.05, 0.05);
      truth.heading = WrapAngle(truth.heading + turn);
      believed.heading = WrapAngle(believed.heading + turn);
      observe();
    }
    const int steps = static_cast<int>(Distance(truth.position, waypoints[leg]) / 0.01);
    for (int i = 0; i < steps; ++i) {
      truth.position = truth.position + UnitFromAngle(truth.heading) * 0.01;
      const double error = k_h * 0.01;
      believed.position =
          believed.position + UnitFromAngle(believed.heading + 0.5 * error) * (0.01 * (1.0 + k_d));
      believed.heading = WrapAngle(believed.heading + error);
      observe();
    }
  }
  return worst;
}

TEST(ScanLocalizer, OffWithoutDriftLeavesTheObservationAsItIs) {
  const World world = Room();
  ScanLocalizer localizer;
  localizer.Reset(DriftingProblem(0.0));
  EXPECT_FALSE(localizer.active());
  const Pose2 pose{{1.0, 1.0}, 0.3};
  Observation observation = Seen(world, DriftingProblem(0.0), 0.0, pose, pose);
  const Observation before = observation;
  localizer.Correct(&observation);
  EXPECT_EQ(observation.rakes.front().position, before.rakes.front().position);
  EXPECT_EQ(observation.scan.sensor_pose.heading, before.scan.sensor_pose.heading);
}

// 2 % of distance and 0.03 rad per metre: about 13 m driven, the believed head ends tens of
// centimetres off; the corrected one stays within 2 cm and 0.01 rad.
void ExpectLocalised(const World& world) {
  const Errors raw = Drive(world, 0.02, 0.03, false);
  const Errors fixed = Drive(world, 0.02, 0.03, true);
  EXPECT_GT(raw.position, 0.2);
  EXPECT_LT(fixed.position, 0.02) << "raw " << raw.position;
  EXPECT_LT(fixed.heading, 0.01) << "raw " << raw.heading;
}

TEST(ScanLocalizer, KeepsTheHeadWhereItIsWhileOdometryDrifts) { ExpectLocalised(Room()); }

TEST(ScanLocalizer, WalkersDoNotDragThePose) {
  // Two walkers cross the room back and forth through the robot's view all the time.
  World world = Room();
  world.AddMoving(Circle{{0.0, 0.0}, 0.2}, BounceMotion({2.0, 0.4}, {2.0, 3.6}, 0.4));
  world.AddMoving(Circle{{0.0, 0.0}, 0.15}, BounceMotion({0.4, 2.0}, {3.6, 2.0}, 0.3));
  ExpectLocalised(world);
}

TEST(ScanLocalizer, LearnsTheOdometrysErrors) {
  const World world = Room();
  const Problem problem = DriftingProblem(0.02);
  ScanLocalizer localizer;
  localizer.Reset(problem);
  // 3 m straight along the room, the odometry 2 % long and turning 0.03 rad a metre.
  Pose2 truth{{0.5, 0.5}, 0.0};
  Pose2 believed = truth;
  for (int i = 0; i <= 300; ++i) {
    Observation observation = Seen(world, problem, 0.05 * i, truth, believed);
    localizer.Correct(&observation);
    truth.position.x += 0.01;
    believed.position = believed.position + UnitFromAngle(believed.heading + 0.00015) * 0.0102;
    believed.heading += 0.0003;
  }
  EXPECT_NEAR(localizer.drift()[0], 0.03, 0.005);  // k_h [rad/m]
  EXPECT_NEAR(localizer.drift()[1], 0.02, 0.005);  // k_d
  EXPECT_GT(localizer.matches(), 100u);
}

TEST(ScanLocalizer, NoDriftStaysPut) {
  const World world = Room();
  // Exact odometry declared drifting: the matches' own small bias (a few millimetres, the
  // map's 4 cm spacing) is all the error there is.
  const Errors fixed = Drive(world, 0.0, 0.0, true);
  EXPECT_LT(fixed.position, 0.01);
  EXPECT_LT(fixed.heading, 0.005);
}

// A whole run with drift: the planner's reported estimate (PlannerOverlay::estimated_head),
// checked here against the true trace on its own, not through the metric's code.
TEST(ScanLocalizer, TheRunReportsItsEstimateAndItsErrorHonestly) {
  ScenarioDef scenario =
      LoadScenario(std::string(CENTIBUG_SOURCE_DIR) + "/scenarios/long_wall.yaml",
                   centibug_test::SceneLoadOptions());
  scenario.robot.odometry.per_metre = 0.02;
  scenario.sim.seed = 3;
  const centibug_test::SceneRun run = centibug_test::RunScene(scenario);
  EXPECT_EQ(run.metrics.outcome, "reached") << run.metrics.reason;
  double worst = 0.0;
  double worst_raw = 0.0;
  Pose2 before = run.trace.initial_rakes.front();
  for (const Frame& frame : run.trace.frames) {
    ASSERT_TRUE(frame.overlay.estimated_head.has_value());
    worst = std::max(worst, Distance(frame.overlay.estimated_head->position, before.position));
    before = frame.rakes.front();
    ASSERT_TRUE(frame.believed_head.has_value());
    worst_raw = std::max(worst_raw, Distance(frame.believed_head->position, before.position));
  }
  EXPECT_DOUBLE_EQ(run.metrics.localisation_error_max_m, worst);
  EXPECT_LT(worst, 0.02);
  EXPECT_GT(worst_raw, 2.0 * worst);  // what odometry alone believed
}

TEST(ScanLocalizer, NoDriftNoEstimate) {
  ScenarioDef scenario =
      LoadScenario(std::string(CENTIBUG_SOURCE_DIR) + "/scenarios/long_wall.yaml",
                   centibug_test::SceneLoadOptions());
  const centibug_test::SceneRun run = centibug_test::RunScene(scenario);
  for (const Frame& frame : run.trace.frames) ASSERT_FALSE(frame.overlay.estimated_head);
  EXPECT_EQ(run.metrics.localisation_error_max_m, -1.0);
}

}  // namespace
}  // namespace centibug
