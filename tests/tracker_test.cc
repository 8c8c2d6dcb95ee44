// M8 OBSTACLE_DETECTION and VIRTUALOBSTACLE: moving/static classification from scans alone,
// the eq 9 velocity estimate, and the collision prediction of eq 10-13.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "centibug/motion_models.h"
#include "centibug/random.h"
#include "centibug/range_sensor.h"
#include "centibug/world.h"
#include "planners/common/corridor.h"
#include "planners/common/obstacle_tracker.h"
#include "planners/common/virtual_obstacle.h"

namespace centibug::planners {
namespace {

constexpr double kDt = 0.05;

struct Tracked {
  std::vector<const MovingTrack*> moving;
  int moving_scans = 0;
};

// Scans `world` from a sensor that moves with `sensor_velocity` for `steps` steps (`rng`:
// the range noise of `def`, if it has any).
Tracked Track(const World& world, Pose2 sensor, Vec2 sensor_velocity, int steps,
              ObstacleTracker* tracker, PointMemory* memory, const RangeSensorDef& def = {},
              Rng* rng = nullptr) {
  Tracked result;
  for (int step = 0; step < steps; ++step) {
    const double t = step * kDt;
    Pose2 pose = sensor;
    pose.position = sensor.position + sensor_velocity * t;
    const Scan scan = Sense(world, t, pose, def, rng);
    const TrackerUpdate update = tracker->Update(scan, ExtractFeatures(scan, FeatureParams{}), memory);
    for (const Vec2& p : update.static_points) memory->Insert(p);
    result.moving = update.moving;
    result.moving_scans += update.moving.empty() ? 0 : 1;
  }
  return result;
}

TEST(Tracker, ConstantVelocityObstacleIsMovingWithTheRightVelocity) {
  World world;
  const Vec2 velocity{0.3, 0.0};
  world.AddMoving(Circle{{0.0, 0.0}, 0.15}, ConstantVelocityMotion(Pose2{{0.5, 2.0}, 0.0}, velocity));
  ObstacleTracker tracker;
  PointMemory memory;
  const Tracked tracked = Track(world, Pose2{{1.0, 0.0}, kPi / 2}, {0.0, 0.0}, 12, &tracker, &memory);
  ASSERT_EQ(tracked.moving.size(), 1u) << tracked.moving_scans;
  // Eq 9 over the 0.3 s baseline from two scans: the visible arc's centre moves with the
  // disc, up to the change of viewpoint; stated tolerance 0.03 m/s (10 %).
  EXPECT_NEAR(tracked.moving[0]->velocity.x, velocity.x, 0.03);
  EXPECT_NEAR(tracked.moving[0]->velocity.y, velocity.y, 0.03);
  // The identification time DOT is the time from first sight to classification.
  EXPECT_GT(tracked.moving[0]->classified_at, tracked.moving[0]->first_seen);
  EXPECT_LE(tracked.moving[0]->classified_at - tracked.moving[0]->first_seen, 0.5);
}

TEST(Tracker, StaticWallSeenFromAFastRobotIsNeverMoving) {
  World world;
  world.AddStatic(MakeRectangle(Pose2{{2.0, 2.0}, 0.3}, 3.0, 0.1));
  world.AddStatic(MakeRectangle(Pose2{{0.5, 1.0}, 0.0}, 0.2, 0.2));
  ObstacleTracker tracker;
  PointMemory memory;
  // 1 m/s past the wall, revealing new parts of it at every scan.
  const Tracked tracked = Track(world, Pose2{{-1.0, 0.2}, kPi / 2}, {1.0, 0.1}, 60, &tracker, &memory);
  EXPECT_EQ(tracked.moving_scans, 0);
  EXPECT_GT(memory.size(), 50u);
}

// The end of a wall 9 cm beside a noisy sensor (u_trap_inside, range noise 0.01, seed 2):
// a return pushed along its beam by the noise lies, seen from where the sensor was 0.3 s
// before, past the wall's corner, where that scan's beams went on. Only the allowance that
// asks the old scan to have seen through the return's beam deeper as well keeps the wall
// static; a moving disc is still classed moving with it.
int NoisyWallEndMovingScans(double allowance, std::uint64_t seed, Vec2 disc_velocity) {
  World world;
  world.AddStatic(MakeRectangle(Pose2{{1.7, 2.4}, 0.0}, 0.1, 1.2));  // bottom end at y = 1.8
  if (disc_velocity != Vec2{}) {
    world.AddMoving(Circle{{0.0, 0.0}, 0.15},
                    ConstantVelocityMotion(Pose2{{0.8, 1.0}, 0.0}, disc_velocity));
  }
  RangeSensorDef def;
  def.noise_stddev = 0.01;
  Rng rng(seed);
  TrackerParams params;
  params.free_margin += 3.0 * def.noise_stddev;
  params.range_allowance = allowance;
  ObstacleTracker tracker(params);
  PointMemory memory;
  // Past the wall end along -x at 0.2 m/s.
  return Track(world, Pose2{{1.85, 1.71}, kPi - 0.08}, {-0.2, 0.0}, 40, &tracker, &memory, def,
               &rng)
      .moving_scans;
}

TEST(Tracker, NoisyWallEndBesideTheSensorStaysStatic) {
  int without = 0;
  int with = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    without += NoisyWallEndMovingScans(0.0, seed, {}) > 0 ? 1 : 0;
    with += NoisyWallEndMovingScans(0.02, seed, {}) > 0 ? 1 : 0;
  }
  EXPECT_GT(without, 0) << "the geometry no longer shows the false classification";
  EXPECT_EQ(with, 0);
  EXPECT_GT(NoisyWallEndMovingScans(0.02, 1, {0.0, 0.6}), 0);
}

TEST(Tracker, MovingObstacleLeavesNoTrailInStaticMemory) {
  World world;
  world.AddMoving(Circle{{0.0, 0.0}, 0.15},
                  ConstantVelocityMotion(Pose2{{0.5, 2.0}, 0.0}, {0.3, 0.0}));
  ObstacleTracker tracker;
  PointMemory memory;
  Track(world, Pose2{{1.0, 0.0}, kPi / 2}, {0.0, 0.0}, 40, &tracker, &memory);
  const KnownPoints known{nullptr, &memory};
  // Where the obstacle was during the first scans is free again.
  EXPECT_FALSE(CircleBlocked(known, {0.6, 2.0}, 0.2));
}

TEST(VirtualObstacle, CrossingObstacleThatWouldMeetTheRobot) {
  // Robot from (0,0) up the y axis at 0.2 m/s; obstacle from (-2, 2) moving +x at 0.2 m/s
  // reaches (0, 2) at t = 10 s, when the head does: a virtual obstacle at P_C = (0, 2).
  const RobotMotion robot{{0.0, 0.0}, {0.0, 1.0}, 0.2, 4.0, 0.325, 0.043};
  const auto v = VirtualObstacle(robot, {Circle{{-2.0, 2.0}, 0.15}, {0.2, 0.0}});
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(v->center.x, 0.0, 1e-12);
  EXPECT_NEAR(v->center.y, 2.0, 1e-12);
  // Arriving 5 s early or 5 s late it misses the whole chain: no virtual obstacle.
  EXPECT_FALSE(VirtualObstacle(robot, {Circle{{-1.0, 2.0}, 0.15}, {0.2, 0.0}}).has_value());
  EXPECT_FALSE(VirtualObstacle(robot, {Circle{{-3.0, 2.0}, 0.15}, {0.2, 0.0}}).has_value());
  // Behind the robot, or beyond where it is going: none.
  EXPECT_FALSE(VirtualObstacle(robot, {Circle{{-1.0, -2.0}, 0.15}, {0.2, 0.0}}).has_value());
  EXPECT_FALSE(VirtualObstacle(robot, {Circle{{-1.0, 6.0}, 0.15}, {0.2, 0.0}}).has_value());
}

TEST(VirtualObstacle, TailIsIncludedInTheWindow) {
  // The head passes (0, 2) at t = 10 s; the tail (0.325 m behind) leaves at about 11.6 s.
  // An obstacle arriving at t = 11 s would hit the chain: R_TC1 <= O_TC <= R_TC2 (eq 11-13).
  const RobotMotion robot{{0.0, 0.0}, {0.0, 1.0}, 0.2, 4.0, 0.325, 0.043};
  const auto v = VirtualObstacle(robot, {Circle{{-2.2, 2.0}, 0.1}, {0.2, 0.0}});
  EXPECT_TRUE(v.has_value());
}

TEST(VirtualObstacle, HeadOnUsesClosestApproach) {
  const RobotMotion robot{{0.0, 0.0}, {0.0, 1.0}, 0.2, 4.0, 0.325, 0.043};
  const auto v = VirtualObstacle(robot, {Circle{{0.0, 3.0}, 0.15}, {0.0, -0.2}});
  ASSERT_TRUE(v.has_value());
  EXPECT_GT(v->center.y, 0.0);
  EXPECT_LT(v->center.y, 3.0);
  // Moving the same way, faster than the robot, it never comes back: none.
  EXPECT_FALSE(VirtualObstacle(robot, {Circle{{0.0, 1.0}, 0.15}, {0.0, 0.5}}).has_value());
}

TEST(VirtualObstacle, DiscOpenPointsAreTheTangentPoints) {
  const auto points = DiscOpenPoints(Circle{{0.0, 2.0}, 1.0}, {0.0, 0.0});
  ASSERT_EQ(points.size(), 2u);
  for (const OpenPoint& p : points) {
    EXPECT_NEAR(Distance(p.point, {0.0, 2.0}), 1.0, 1e-12);
    EXPECT_NEAR(Dot(p.point, p.point - Vec2{0.0, 2.0}), 0.0, 1e-12);  // tangent
  }
  EXPECT_EQ(points[0].free_side, -1);
  EXPECT_LT(points[0].point.x, 0.0 + 1e-12 + 1.0);
}

}  // namespace
}  // namespace centibug::planners
