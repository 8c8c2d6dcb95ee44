// Metrics from hand-built traces: TC of section 3.2, lengths, clearances, collisions and
// off-tracking, each against a value worked out by hand (or by brute force).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "centibug/metrics.h"

namespace centibug {
namespace {

Frame MakeFrame(std::int64_t step, std::vector<Pose2> rakes) {
  Frame f;
  f.step = step;
  f.time = 0.05 * static_cast<double>(step + 1);
  f.rakes = std::move(rakes);
  f.min_clearance = 1.0;
  f.min_clearance_moving = kClearanceCap;
  return f;
}

// Two rakes 0.1 m apart: turn 0.5 rad, drive 0.1 m, pan 0.3 rad, then a made-up frame in
// which rake 1 sits 0.03 m off the head's path.
Trace HandTrace() {
  Trace trace;
  trace.problem.chain.rakes = 2;
  trace.problem.chain.hitch_spacing = 0.1;
  trace.problem.chain.speed = 0.2;
  trace.problem.chain.turn_rate = 1.0;
  trace.initial_rakes = {{{0.0, 0.0}, 0.0}, {{-0.1, 0.0}, 0.0}};
  const Vec2 head = {0.1 * std::cos(0.5), 0.1 * std::sin(0.5)};

  Frame turn = MakeFrame(0, {{{0.0, 0.0}, 0.5}, {{-0.1, 0.0}, 0.0}});
  turn.turned = 0.5;
  turn.min_clearance = 0.4;
  Frame drive = MakeFrame(1, {{head, 0.5}, {{0.0, 0.0}, 0.5}});
  drive.moved = 0.1;
  drive.identification_time = 0.02;
  drive.min_clearance = 0.25;
  drive.min_clearance_moving = 0.7;
  Frame pan = MakeFrame(2, {{head, 0.5}, {{0.0, 0.0}, 0.5}});
  pan.panned = 0.3;
  pan.sensor_pan = 0.3;
  Frame off = MakeFrame(3, {{head, 0.5}, {{0.0, -0.03}, 0.5}});
  trace.frames = {turn, drive, pan, off};

  trace.collisions = {{0.15, 1, 4, true}, {0.1, 0, 2, false}, {0.2, 1, 2, false}};
  trace.outcome = Outcome::kCollision;
  trace.reason = "test";
  trace.planner_wall_seconds = 0.002;
  return trace;
}

// Collisions by part (head, body, tail) and at rest.
void ExpectCollisionParts(const Metrics& m, const std::array<int, 4>& expected) {
  EXPECT_EQ((std::array<int, 4>{m.collisions_head, m.collisions_body, m.collisions_tail,
                                m.collisions_at_rest}),
            expected);
}

TEST(MetricsTest, HandBuiltTrace) {
  ScenarioDef scenario;
  scenario.planner.type = "bug2";
  scenario.sim.seed = 42;
  const Trace trace = HandTrace();
  const Metrics m = ComputeMetrics(scenario, trace);

  EXPECT_EQ(m.outcome, "collision");
  EXPECT_EQ(m.reason, "test");
  EXPECT_EQ(m.planner, "bug2");
  EXPECT_EQ(m.seed, 42u);
  EXPECT_EQ(m.steps, 4);
  EXPECT_NEAR(m.sim_time_s, 0.2, 1e-15);
  EXPECT_NEAR(m.planner_us_per_step, 500.0, 1e-9);
  EXPECT_NEAR(m.head_path_length_m, 0.1, 1e-15);
  ASSERT_EQ(m.link_path_length_m.size(), 2u);
  EXPECT_NEAR(m.link_path_length_m[0], 0.1, 1e-15);
  EXPECT_NEAR(m.link_path_length_m[1], 0.13, 1e-15);
  // Head: 0.1 / 0.2 + (0.5 turn + 0.3 pan) / 1 + DOT 0.02 = 1.32.
  // Rake 1: 0.13 / 0.2 + 0.5 / 1 + DOT 0.02 = 1.17.
  EXPECT_NEAR(m.time_cost_tc_s, 1.32 + 1.17, 1e-12);
  EXPECT_NEAR(m.min_clearance_m, 0.25, 0.0);
  EXPECT_FALSE(m.clearance_capped);
  EXPECT_NEAR(m.min_clearance_moving_m, 0.7, 0.0);
  EXPECT_FALSE(m.moving_clearance_capped);
  EXPECT_EQ(m.collisions, 3);
  EXPECT_EQ(m.collisions_static, 2);
  EXPECT_EQ(m.collisions_moving, 1);
  EXPECT_NEAR(m.first_collision_time_s, 0.1, 0.0);
  // Rake 1 is the tail of two; the events at 0.15 s (the pan) and 0.2 s come in steps
  // without a drive, the one at 0.1 s in the drive.
  ExpectCollisionParts(m, {1, 0, 2, 2});
  EXPECT_EQ(m.discomfort, 0.0);
  EXPECT_EQ(m.still_while_approached_s, 0.0);
  EXPECT_NEAR(m.max_off_tracking_m, 0.03, 1e-12);
  EXPECT_EQ(m.trace_hash, TraceHash(trace));
}

// The crowd metrics on a four-rake chain standing in a pedestrian's way: clearances to the
// moving obstacle 2.0, 0.9, 0.5 (while driving), 0.15, 0.1, 0.3 m, one frame every 0.05 s.
TEST(MetricsTest, CrowdExposureAndCollisionsByPart) {
  Trace trace;
  trace.problem.chain.rakes = 4;
  trace.initial_rakes.assign(4, Pose2{});
  const double clearances[] = {2.0, 0.9, 0.5, 0.15, 0.1, 0.3};
  for (int k = 0; k < 6; ++k) {
    Frame frame = MakeFrame(k, trace.initial_rakes);
    frame.min_clearance_moving = clearances[k];
    frame.moved = k == 2 ? 0.01 : 0.0;
    trace.frames.push_back(frame);
  }
  // Head and tail hit the pedestrian at rest, rake 2 while driving, rake 1 its own rake 3.
  trace.collisions = {{0.15, 2, 7, true}, {0.2, 0, 7, true}, {0.25, 3, 7, true},
                      {0.3, 1, -1, false, true, 3}};
  const Metrics m = ComputeMetrics(ScenarioDef{}, trace);
  ExpectCollisionParts(m, {1, 2, 1, 3});
  EXPECT_EQ(m.collisions_moving, 3);
  EXPECT_EQ(m.collisions_self, 1);
  // 0.15 and 0.1 m are within 0.2 m: 2 of 6 frames.
  EXPECT_NEAR(m.discomfort, 1.0 / 3.0, 1e-12);
  // Standing, within 1 m and closer than the frame before: 0.9, 0.15 and 0.1 m (not 2.0 m,
  // too far; not 0.5 m, driving; not 0.3 m, farther again).
  EXPECT_NEAR(m.still_while_approached_s, 0.15, 1e-12);
}

TEST(MetricsTest, EmptyTrace) {
  Trace trace;
  trace.initial_rakes = {{{0.0, 0.0}, 0.0}};
  const Metrics m = ComputeMetrics(ScenarioDef{}, trace);
  EXPECT_EQ(m.steps, 0);
  EXPECT_EQ(m.sim_time_s, 0.0);
  EXPECT_EQ(m.time_cost_tc_s, 0.0);
  EXPECT_EQ(m.planner_us_per_step, 0.0);
  EXPECT_EQ(m.min_clearance_m, kClearanceCap);
  EXPECT_TRUE(m.clearance_capped);
  EXPECT_TRUE(m.moving_clearance_capped);
  EXPECT_EQ(m.first_collision_time_s, -1.0);
  EXPECT_EQ(m.discomfort, 0.0);
  EXPECT_EQ(m.still_while_approached_s, 0.0);
  EXPECT_EQ(m.max_off_tracking_m, 0.0);
}

// Frames carry clearances capped at kClearanceCap; the flags say whether any frame saw
// something nearer, separately for all obstacles and for moving ones.
TEST(MetricsTest, ClearanceCappedOnlyWhenNothingCameWithinTheCap) {
  Trace trace;
  trace.initial_rakes = {{{0.0, 0.0}, 0.0}};
  for (std::int64_t step = 0; step < 3; ++step) {
    Frame frame = MakeFrame(step, {{{0.0, 0.0}, 0.0}});
    frame.min_clearance = kClearanceCap;
    trace.frames.push_back(frame);
  }
  Metrics m = ComputeMetrics(ScenarioDef{}, trace);
  EXPECT_TRUE(m.clearance_capped);
  EXPECT_TRUE(m.moving_clearance_capped);
  EXPECT_EQ(m.min_clearance_m, kClearanceCap);
  EXPECT_EQ(m.min_clearance_moving_m, kClearanceCap);

  // A static obstacle just inside the cap in one frame: measured; still no moving one.
  trace.frames[1].min_clearance = kClearanceCap - 0.001;
  m = ComputeMetrics(ScenarioDef{}, trace);
  EXPECT_FALSE(m.clearance_capped);
  EXPECT_NEAR(m.min_clearance_m, kClearanceCap - 0.001, 0.0);
  EXPECT_TRUE(m.moving_clearance_capped);

  // A moving obstacle within the cap in the last frame only.
  trace.frames[2].min_clearance_moving = 3.5;
  trace.frames[2].min_clearance = 3.5;
  m = ComputeMetrics(ScenarioDef{}, trace);
  EXPECT_FALSE(m.moving_clearance_capped);
  EXPECT_NEAR(m.min_clearance_moving_m, 3.5, 0.0);
  EXPECT_NEAR(m.min_clearance_m, 3.5, 0.0);
}

double BruteForceDistance(const std::vector<Vec2>& line, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    best = std::min(best, DistancePointSegment(p, {line[k], line[k + 1]}));
  }
  return best;
}

TEST(MetricsTest, OffTrackingOfAChainRunMatchesBruteForce) {
  ChainDef def;
  def.rakes = 4;
  Chain chain(def, {{0.0, 0.0}, 0.0});
  Trace trace;
  trace.problem.chain = def;
  trace.initial_rakes = chain.RakePoses();
  std::vector<Vec2> head_path = {chain.RakePose(3).position, chain.Head().position};
  for (std::int64_t step = 0; step < 1500; ++step) {
    if (step % 40 == 0) chain.Turn(step % 80 == 0 ? 0.9 : -1.2);
    chain.Forward(0.01);
    trace.frames.push_back(MakeFrame(step, chain.RakePoses()));
    head_path.push_back(chain.Head().position);
  }
  EXPECT_LT(ComputeMetrics(ScenarioDef{}, trace).max_off_tracking_m, 1e-9);

  // Push rakes off the path, one frame at a time, by growing amounts (the last far outside
  // the path's bounds); the metric is the worst displacement so far.
  double expected = 0.0;
  const Vec2 shifts[] = {{0.004, -0.011}, {-0.02, 0.013}, {0.31, -0.45}, {-3.0, 2.0}};
  const std::size_t frames[] = {100, 777, 1400, 20};
  for (int k = 0; k < 4; ++k) {
    Pose2& rake = trace.frames[frames[k]].rakes[static_cast<std::size_t>(k % 3 + 1)];
    rake.position = rake.position + shifts[k];
    const double distance = BruteForceDistance(head_path, rake.position);
    EXPECT_GT(distance, expected) << "shift " << k;
    expected = distance;
    EXPECT_NEAR(ComputeMetrics(ScenarioDef{}, trace).max_off_tracking_m, expected, 1e-12)
        << "shift " << k;
  }
}

}  // namespace
}  // namespace centibug
