// Self-occlusion (issue 10 item 4): beams stop on the robot's own followers, the sensor's
// self_filter reports them as unknown (NaN, Scan::own_body), the planners' own-body filter
// does the same when the sensor's is off, and no planner decides differently either way.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/geometry.h"
#include "centibug/planner.h"
#include "centibug/random.h"
#include "centibug/range_sensor.h"
#include "centibug/robot.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "centibug/world.h"
#include "planners/common/own_body_filter.h"
#include "scene_runner.h"

namespace centibug {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A straight default chain with its head at the origin facing +x and the sensor panned 90
// degrees left (heading +y): beam 0 looks along +x, beam 180 along -x, straight down the tail.
struct PannedChain {
  ChainDef def;
  Chain chain{def, Pose2{{0.0, 0.0}, 0.0}};
  Pose2 sensor{{0.0, 0.0}, kPi / 2.0};
  std::vector<Polygon> Body() const {
    std::vector<Polygon> body;
    for (int i = 1; i < chain.size(); ++i) body.push_back(chain.RakePolygon(i));
    return body;
  }
};

TEST(SelfOcclusionTest, BeamsStopOnTheOwnFollowersAndAreReportedAsOwnBody) {
  const PannedChain robot;
  const World world;  // empty: every return is the body
  RangeSensorDef off;
  off.self_filter = false;
  const Scan raw = Sense(world, 0.0, robot.sensor, off, nullptr, nullptr, robot.Body());
  ASSERT_EQ(raw.size(), 181u);
  EXPECT_TRUE(raw.own_body.empty());  // filter off: ordinary returns, nothing flagged
  // Beam 180 looks straight down the tail: rake 1's front face is h - (F + R) / 2 away.
  const double face = robot.def.hitch_spacing - 0.5 * RakeLength(robot.def.rake);
  EXPECT_NEAR(raw.ranges[180], face, 1e-12);
  // Rake 1's near corners (x = -0.04, y = +-0.03) are 36.87 degrees off the tail: beams
  // 144..180 stop on it (143 is at 37 degrees, 144 at 36), beams 0..142 see nothing.
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (i >= 144) {
      ASSERT_TRUE(raw.HasReturn(i)) << "beam " << i;
      const Vec2 p = *raw.HitPoint(i);
      EXPECT_TRUE(planners::OnRake(p, robot.chain.RakePose(1), robot.def.rake, 1e-9))
          << "beam " << i << " hits (" << p.x << ", " << p.y << ")";
    } else if (i <= 142) {
      EXPECT_EQ(raw.ranges[i], kInf) << "beam " << i;
    }
  }
  const Scan filtered = Sense(world, 0.0, robot.sensor, RangeSensorDef{}, nullptr, nullptr,
                              robot.Body());
  ASSERT_EQ(filtered.own_body.size(), filtered.size());
  for (std::size_t i = 0; i < filtered.size(); ++i) {
    const bool body = raw.HasReturn(i);
    EXPECT_EQ(filtered.OwnBody(i), body) << "beam " << i;
    EXPECT_EQ(std::isnan(filtered.ranges[i]), body) << "beam " << i;
    EXPECT_FALSE(filtered.HasReturn(i)) << "beam " << i;
  }
}

TEST(SelfOcclusionTest, AWorldReturnNearerThanTheBodyWins) {
  const PannedChain robot;
  World world;
  // A thin post between the sensor and rake 1, on the tail's line.
  world.AddStatic(Circle{{-0.02, 0.0}, 0.005});
  const Scan scan = Sense(world, 0.0, robot.sensor, RangeSensorDef{}, nullptr, nullptr,
                          robot.Body());
  EXPECT_NEAR(scan.ranges[180], 0.015, 1e-9);
  EXPECT_FALSE(scan.OwnBody(180));
  EXPECT_TRUE(scan.OwnBody(150));
}

TEST(SelfOcclusionTest, NoBodyGivenMeansTheScanOfOld) {
  const PannedChain robot;
  World world;
  world.AddStatic(Polygon{{{-2.0, -1.0}, {-1.0, -1.0}, {-1.0, 1.0}, {-2.0, 1.0}}});
  const Scan scan = Sense(world, 0.0, robot.sensor, RangeSensorDef{}, nullptr);
  EXPECT_TRUE(scan.own_body.empty());
  EXPECT_NEAR(scan.ranges[180], 1.0, 1e-12);  // through the (absent) body to the box
}

TEST(SelfOcclusionTest, TheFilterChangesNoRandomDraw) {
  // Noise and faults apply to body returns as to any: the same seed gives the same values
  // on every other beam whichever way self_filter is set.
  const PannedChain robot;
  World world;
  world.AddStatic(Polygon{{{1.0, -2.0}, {1.5, -2.0}, {1.5, 2.0}, {1.0, 2.0}}});
  RangeSensorDef on;
  on.noise_stddev = 0.001;
  on.dropout = 0.1;
  on.spurious = 0.1;
  RangeSensorDef off = on;
  off.self_filter = false;
  Rng noise_on(5), faults_on(6), noise_off(5), faults_off(6);
  int body = 0;
  for (int k = 0; k < 20; ++k) {
    const Scan a = Sense(world, 0.0, robot.sensor, on, &noise_on, &faults_on, robot.Body());
    const Scan b = Sense(world, 0.0, robot.sensor, off, &noise_off, &faults_off, robot.Body());
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.OwnBody(i)) {
        ++body;
        EXPECT_TRUE(std::isnan(a.ranges[i]));
        EXPECT_TRUE(b.HasReturn(i));  // the same beam, an ordinary (noisy) return
      } else if (std::isnan(b.ranges[i])) {
        ADD_FAILURE() << "NaN without the filter, beam " << i;
      } else {
        EXPECT_EQ(std::bit_cast<std::uint64_t>(a.ranges[i]),
                  std::bit_cast<std::uint64_t>(b.ranges[i]))
            << "scan " << k << " beam " << i;
      }
    }
  }
  EXPECT_GT(body, 20 * 25);  // about 37 body beams per scan, less the 20 % faulted
}

TEST(SelfOcclusionTest, DroppedAndSpuriousBodyBeamsAreNotOwnBody) {
  const PannedChain robot;
  const World world;
  RangeSensorDef dropped;
  dropped.dropout = 1.0;
  Rng faults(3);
  const Scan none = Sense(world, 0.0, robot.sensor, dropped, nullptr, &faults, robot.Body());
  for (std::size_t i = 0; i < none.size(); ++i) {
    EXPECT_EQ(none.ranges[i], kInf);
    EXPECT_FALSE(none.OwnBody(i));
  }
  RangeSensorDef spurious;
  spurious.spurious = 1.0;
  const Scan echo = Sense(world, 0.0, robot.sensor, spurious, nullptr, &faults, robot.Body());
  for (std::size_t i = 144; i < echo.size(); ++i) {
    EXPECT_TRUE(echo.HasReturn(i)) << "beam " << i;  // a false echo nearer than the body
    EXPECT_FALSE(echo.OwnBody(i));
    EXPECT_LT(echo.ranges[i], 0.04 / std::cos(DegToRad(37.0)) + 1e-9);
  }
}

TEST(SelfOcclusionTest, BeamDirectionsAreWhatSenseCastsAlong) {
  // The table's directions, one call per beam and the hit points agree bit for bit.
  Scan scan;
  scan.sensor_pose = Pose2{{0.3, -0.2}, 2.9};
  scan.angle_min = -kPi / 2.0;
  scan.angle_increment = kPi / 180.0;
  scan.ranges.assign(181, 1.25);
  std::vector<Vec2> all;
  scan.BeamDirections(&all);
  ASSERT_EQ(all.size(), 181u);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Vec2 one = scan.BeamDirection(i);
    EXPECT_EQ(one, all[i]) << "beam " << i;
    EXPECT_NEAR(NormSquared(one), 1.0, 1e-15);
    EXPECT_NEAR(WrapAngle(AngleOf(one) - scan.BeamAngleWorld(i)), 0.0, 1e-15);
    EXPECT_EQ(*scan.HitPoint(i), scan.sensor_pose.position + 1.25 * one);
  }
}

TEST(SelfOcclusionTest, ThePlannerFilterMakesTheUnfilteredScanTheFilteredOne) {
  // Noise-free, the planners' own-body filter turns a self_filter-off scan into exactly the
  // self_filter-on scan: the same NaN beams, the same mask, every other bit the same.
  const PannedChain robot;
  World world;
  world.AddStatic(Polygon{{{-0.5, 0.2}, {0.5, 0.2}, {0.5, 0.3}, {-0.5, 0.3}}});
  world.AddStatic(Polygon{{{-1.0, -0.5}, {-0.8, -0.5}, {-0.8, 0.5}, {-1.0, 0.5}}});
  Problem problem;
  RangeSensorDef off;
  off.self_filter = false;
  Observation observation;
  observation.rakes = robot.chain.RakePoses();
  observation.scan = Sense(world, 0.0, robot.sensor, off, nullptr, nullptr, robot.Body());
  const Scan on = Sense(world, 0.0, robot.sensor, RangeSensorDef{}, nullptr, nullptr,
                        robot.Body());
  planners::OwnBodyFilter filter;
  const Observation& seen = filter.Apply(observation, problem);
  ASSERT_NE(&seen, &observation);  // something was on the body
  int flagged = 0;
  for (std::size_t i = 0; i < on.size(); ++i) {
    EXPECT_EQ(seen.scan.OwnBody(i), on.OwnBody(i)) << "beam " << i;
    EXPECT_EQ(std::bit_cast<std::uint64_t>(seen.scan.ranges[i]),
              std::bit_cast<std::uint64_t>(on.ranges[i]))
        << "beam " << i;
    flagged += on.OwnBody(i) ? 1 : 0;
  }
  EXPECT_GT(flagged, 10);
  // Applied to the filtered scan it changes nothing (and hands back the same object).
  Observation already = observation;
  already.scan = on;
  EXPECT_EQ(&filter.Apply(already, problem), &already);
}

TEST(SelfOcclusionTest, LoaderReadsSelfFilterStrictly) {
  const std::string base =
      "world: {obstacles: []}\n"
      "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n"
      "sensor:\n"
      "  self_filter: ";
  EXPECT_TRUE(ParseScenario(base + "true\n", "s.yaml", ".").sensor.self_filter);
  EXPECT_FALSE(ParseScenario(base + "false\n", "s.yaml", ".").sensor.self_filter);
  EXPECT_TRUE(ParseScenario("world: {obstacles: []}\ntask: {start: {x: 0, y: 0}, goal: [1, 0]}\n",
                            "s.yaml", ".")
                  .sensor.self_filter);  // the default
  for (const std::string bad : {"1", "yes", "[true]", "off"}) {
    try {
      ParseScenario(base + bad + "\n", "s.yaml", ".");
      ADD_FAILURE() << "accepted self_filter: " << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("s.yaml:4"), std::string::npos) << what;
      EXPECT_NE(what.find("sensor.self_filter"), std::string::npos) << what;
    }
  }
}

// Every planner on scenes where the head turns and the sensor pans far enough to see its
// own tail: with self_filter on and off, the same trace in everything but the recorded
// scans (which differ by design: NaN against the body's range).
struct Scene {
  const char* name;
  int max_steps;
};

std::uint64_t HashWithoutScans(Trace trace) {
  for (Frame& frame : trace.frames) frame.scan_ranges.clear();
  return TraceHash(trace);
}

TEST(SelfOcclusionTest, EveryPlannerDecidesTheSameWithTheFilterOnAndOff) {
  for (const Scene scene :
       {Scene{"u_trap_inside", 3000}, Scene{"static_field", 3000}, Scene{"small_maze", 3000}}) {
    std::size_t body_beams = 0;
    for (const PlannerInfo& info : PlannerRegistry()) {
      SCOPED_TRACE(std::string(scene.name) + " x " + info.name);
      ScenarioDef scenario = centibug_test::LoadScene(scene.name, info.name);
      scenario.sim.max_steps = scene.max_steps;
      const World world = BuildWorld(scenario);
      scenario.sensor.self_filter = true;
      const Trace on = RunScenario(scenario, world);
      scenario.sensor.self_filter = false;
      const Trace off = RunScenario(scenario, world);
      EXPECT_EQ(HashWithoutScans(on), HashWithoutScans(off));
      EXPECT_EQ(on.outcome, off.outcome);
      ASSERT_EQ(on.frames.size(), off.frames.size());
      for (std::size_t f = 0; f < on.frames.size(); ++f) {
        for (const double r : on.frames[f].scan_ranges) body_beams += std::isnan(r) ? 1 : 0;
        for (const double r : off.frames[f].scan_ranges) EXPECT_FALSE(std::isnan(r));
      }
    }
    // Not vacuous: the planners did look at their own body on this scene.
    EXPECT_GT(body_beams, 0u) << scene.name;
  }
}

}  // namespace
}  // namespace centibug
