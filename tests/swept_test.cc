// Exact swept collision tests (issue 10): obstacles whose heading jumps within a step
// (bounce, track, crowd) graze a passing chain at 1-40 mm without a false collision, real
// 1 mm contacts are still caught, and a rake turning in place hits what lies in the arc its
// corners sweep. Every verdict is checked against an independent clearance: the obstacles'
// true poses (ObstacleMotion::PoseAt through World::ObstaclesAt) sampled finely over each
// step, against the rakes interpolated between frames, with a Lipschitz bound on what the
// sampling can miss.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/motion_models.h"
#include "centibug/planner.h"
#include "centibug/robot.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "centibug/world.h"
#include "scene_runner.h"

namespace centibug {
namespace {

const std::string kData = std::string(CENTIBUG_SOURCE_DIR) + "/tests/data/swept/";
constexpr double kInf = std::numeric_limits<double>::infinity();

// Samples per simulation step for the independent clearance.
constexpr int kSamplesPerStep = 40;

Polygon RakeOutline(const ChainDef& chain) {
  return MakeRectangle(Pose2{}, RakeLength(chain.rake), chain.rake.width);
}

// The rake between two frames: centre linear, heading the short way (the motion model of
// World::SweptHit, docs/architecture.md).
Pose2 Between(const Pose2& a, const Pose2& b, double s) {
  return Pose2{a.position + (b.position - a.position) * s,
               a.heading + WrapAngle(b.heading - a.heading) * s};
}

// Independent clearance of one run: per step, per (rake, moving obstacle), the smallest
// sampled distance, and per step how much lower the true minimum can be (Lipschitz).
struct StepGaps {
  std::map<std::pair<int, int>, double> gap;  // (rake, obstacle id) -> sampled min [m]
  double slack = 0.0;                         // true min >= sampled min - slack [m]
  double min = kInf;
};

std::vector<StepGaps> SampledGaps(const ScenarioDef& scenario, const World& world,
                                  const Trace& trace) {
  const Polygon outline = RakeOutline(scenario.robot);
  const double rake_reach =
      0.5 * std::hypot(RakeLength(scenario.robot.rake), scenario.robot.rake.width);
  double obstacle_speed = 0.0;
  for (const MovingObstacleDef& m : scenario.moving) {
    obstacle_speed = std::max(obstacle_speed, m.motion->MaxSpeed());
  }
  // Fastest a point of an obstacle moves by turning (waypoint turns) [m/s].
  const auto turning_speed = [&](double t0, double t1) {
    double fastest = 0.0;
    std::vector<MotionPiece> pieces;
    for (const MovingObstacleDef& m : scenario.moving) {
      pieces.clear();
      m.motion->AppendPieces(t0, t1, &pieces);
      double reach = 0.0;
      if (const auto* circle = std::get_if<Circle>(&m.local_shape)) {
        reach = Norm(circle->center) + circle->radius;
      } else {
        for (const Vec2& v : std::get<Polygon>(m.local_shape).vertices) {
          reach = std::max(reach, Norm(v));
        }
      }
      for (const MotionPiece& piece : pieces) {
        fastest = std::max(fastest, std::abs(piece.turn_rate) * reach);
      }
    }
    return fastest;
  };
  std::vector<StepGaps> steps;
  std::vector<Pose2> before = trace.initial_rakes;
  double t_before = 0.0;
  for (const Frame& frame : trace.frames) {
    StepGaps step;
    const double dt = frame.time - t_before;
    double rake_speed = 0.0;  // fastest any rake point moves during the step [m/s]
    for (std::size_t k = 0; k < before.size(); ++k) {
      const Pose2& a = before[k];
      const Pose2& b = frame.rakes[k];
      rake_speed = std::max(rake_speed, (Distance(a.position, b.position) +
                                         std::abs(WrapAngle(b.heading - a.heading)) * rake_reach) /
                                            dt);
    }
    // Within a motion piece an obstacle point moves at most at its speed plus its turn; at a
    // heading jump (bounce, track) the samples see either side of it.
    const double travel = (rake_speed + obstacle_speed + turning_speed(t_before, frame.time)) * dt;
    step.slack = travel / kSamplesPerStep / 2.0;
    // Pairs that cannot come within 0.2 m during the step keep their distance at an end of
    // it (whichever end the obstacle is present at); the others are sampled.
    std::map<std::pair<int, int>, double> at_ends;
    for (const double s : {0.0, 1.0}) {
      for (const PlacedObstacle& obstacle : world.ObstaclesAt(t_before + dt * s)) {
        if (!obstacle.moving) continue;
        for (std::size_t k = 0; k < before.size(); ++k) {
          const Polygon rake = TransformPolygon(outline, s == 0.0 ? before[k] : frame.rakes[k]);
          double& d = at_ends.try_emplace({static_cast<int>(k), obstacle.id}, kInf).first->second;
          d = std::min(d, DistanceShapePolygon(obstacle.shape, rake));
        }
      }
    }
    std::vector<std::pair<std::size_t, int>> near;  // (rake, obstacle id)
    for (const auto& [key, d] : at_ends) {
      if (d - travel > 0.2) {
        step.gap[key] = d;
      } else {
        near.emplace_back(static_cast<std::size_t>(key.first), key.second);
      }
    }
    for (int j = 0; j <= kSamplesPerStep && !near.empty(); ++j) {
      const double s = static_cast<double>(j) / kSamplesPerStep;
      const double t = t_before + dt * s;
      const std::vector<PlacedObstacle> placed = world.ObstaclesAt(t);
      for (const auto& [k, id] : near) {
        const auto obstacle = std::find_if(placed.begin(), placed.end(),
                                           [&](const PlacedObstacle& p) { return p.id == id; });
        if (obstacle == placed.end()) continue;  // absent (a track outside its samples)
        const Polygon rake = TransformPolygon(outline, Between(before[k], frame.rakes[k], s));
        const double d = DistanceShapePolygon(obstacle->shape, rake);
        double& best = step.gap.try_emplace({static_cast<int>(k), id}, kInf).first->second;
        best = std::min(best, d);
      }
    }
    for (const auto& [key, gap] : step.gap) step.min = std::min(step.min, gap);
    steps.push_back(std::move(step));
    before = frame.rakes;
    t_before = frame.time;
  }
  return steps;
}

// Smallest sampled gap per moving obstacle id over the run.
std::map<int, double> GapPerObstacle(const std::vector<StepGaps>& steps) {
  std::map<int, double> out;
  for (const StepGaps& step : steps) {
    for (const auto& [key, gap] : step.gap) {
      double& best = out.try_emplace(key.second, kInf).first->second;
      best = std::min(best, gap);
    }
  }
  return out;
}

double LargestSlack(const std::vector<StepGaps>& steps) {
  double slack = 0.0;
  for (const StepGaps& step : steps) slack = std::max(slack, step.slack);
  return slack;
}

ScenarioDef Load(const std::string& path) { return LoadScenario(path); }

// The chain driven straight ahead every step, whatever it sees.
Trace DriveStraight(const ScenarioDef& scenario, const World& world) {
  Simulator simulator(world, BuildProblem(scenario), scenario.sim, MakePlanner("mcsb", {}));
  simulator.Reset();
  while (!simulator.Done()) {
    Decision forward;
    forward.command = MotionCommand{CommandType::kForward, 1.0};
    simulator.Step(forward);
  }
  return simulator.TakeTrace();
}

// Every reported moving collision is real: the sampled distance of that rake to that
// obstacle over that step is within the sampling's slack of contact. And nothing real is
// missed: no step before the first report (all steps without one) samples an overlap.
void ExpectCollisionsAreReal(const ScenarioDef& scenario, const World& world, const Trace& trace,
                             const std::string& label) {
  const std::vector<StepGaps> steps = SampledGaps(scenario, world, trace);
  ASSERT_EQ(steps.size(), trace.frames.size());
  double first_report = kInf;
  for (const CollisionEvent& hit : trace.collisions) {
    first_report = std::min(first_report, hit.time);
    if (!hit.moving) continue;
    const auto frame = std::find_if(trace.frames.begin(), trace.frames.end(),
                                    [&](const Frame& f) { return f.time == hit.time; });
    ASSERT_NE(frame, trace.frames.end()) << label;
    const StepGaps& step = steps[static_cast<std::size_t>(frame - trace.frames.begin())];
    const auto gap = step.gap.find({hit.rake, hit.obstacle_id});
    ASSERT_NE(gap, step.gap.end()) << label << ": rake " << hit.rake << " obstacle "
                                   << hit.obstacle_id << " never near at t = " << hit.time;
    EXPECT_LE(gap->second, step.slack + 1e-9)
        << label << ": false collision of rake " << hit.rake << " with obstacle " << hit.obstacle_id
        << " at t = " << hit.time << " (sampled gap " << gap->second << ")";
  }
  for (std::size_t k = 0; k < trace.frames.size(); ++k) {
    if (trace.frames[k].time >= first_report) break;
    EXPECT_GT(steps[k].min, 0.0) << label << ": an unreported contact in the step ending at t = "
                                 << trace.frames[k].time;
  }
}

struct GrazeCase {
  std::string file;
  std::vector<double> gaps;  // design gap per moving obstacle, in moving order [m]
};

class GrazeTest : public ::testing::TestWithParam<GrazeCase> {};

// Driven straight past every obstacle: no collision at all, the true gap stays positive,
// and each obstacle really comes within a few mm of its design gap.
TEST_P(GrazeTest, NoFalseCollisionWhenDrivenStraightPast) {
  const GrazeCase& c = GetParam();
  const ScenarioDef scenario = Load(kData + c.file);
  const World world = BuildWorld(scenario);
  const Trace trace = DriveStraight(scenario, world);
  EXPECT_EQ(trace.outcome, Outcome::kReached) << trace.reason;
  EXPECT_TRUE(trace.collisions.empty())
      << c.file << ": " << trace.collisions.size()
      << " collisions, first at t = " << trace.collisions.front().time << " with obstacle "
      << trace.collisions.front().obstacle_id;

  const std::vector<StepGaps> steps = SampledGaps(scenario, world, trace);
  const double slack = LargestSlack(steps);
  ASSERT_LT(slack, 5e-4);
  const std::map<int, double> per_obstacle = GapPerObstacle(steps);
  std::vector<double> near;  // sampled gaps of the obstacles that came within 0.1 m
  for (const auto& [id, gap] : per_obstacle) {
    if (gap < 0.1) near.push_back(gap);
  }
  ASSERT_EQ(near.size(), c.gaps.size()) << c.file;
  for (std::size_t i = 0; i < near.size(); ++i) {
    EXPECT_GT(near[i] - slack, 0.0) << c.file << " obstacle " << i << ": a real contact";
    EXPECT_GE(near[i], c.gaps[i] - 1e-9) << c.file << " obstacle " << i;
    EXPECT_LE(near[i], c.gaps[i] + 3e-3) << c.file << " obstacle " << i << " does not graze";
  }
}

// Every planner on the same scenes: whatever it does, every collision it is charged with is
// real and none is missed.
TEST_P(GrazeTest, EveryPlannersCollisionsAreReal) {
  const GrazeCase& c = GetParam();
  for (const PlannerInfo& info : PlannerRegistry()) {
    ScenarioDef scenario = Load(kData + c.file);
    scenario.planner.type = info.name;
    scenario.planner.params = ResolveParams(info, {});
    const World world = BuildWorld(scenario);
    const Trace trace = RunScenario(scenario, world);
    ExpectCollisionsAreReal(scenario, world, trace, c.file + " x " + info.name);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, GrazeTest,
    ::testing::Values(GrazeCase{"graze_bounce.yaml", {0.001, 0.005, 0.01, 0.02, 0.04}},
                      GrazeCase{"box_above_chain.yaml", {0.04}},
                      GrazeCase{"graze_track.yaml", {0.001, 0.005, 0.01, 0.02, 0.04, 0.01}},
                      GrazeCase{"graze_crowd.yaml", {0.001, 0.005, 0.01, 0.02, 0.04}}),
    [](const ::testing::TestParamInfo<GrazeCase>& param_info) {
      return param_info.param.file.substr(0, param_info.param.file.find('.'));
    });

TEST(SweptTest, RealOneMillimetreContactsAreCaught) {
  const ScenarioDef scenario = Load(kData + "cross_1mm.yaml");
  const World world = BuildWorld(scenario);
  const Trace trace = DriveStraight(scenario, world);
  std::vector<int> hit_ids;
  for (const CollisionEvent& hit : trace.collisions) {
    EXPECT_TRUE(hit.moving);
    hit_ids.push_back(hit.obstacle_id);
  }
  ASSERT_EQ(scenario.moving.size(), 2u);
  const std::vector<PlacedObstacle> placed = world.ObstaclesAt(0.0);
  // Both obstacles (ids after the static ones, of which there are none) are hit.
  EXPECT_NE(std::find(hit_ids.begin(), hit_ids.end(), 0), hit_ids.end());
  EXPECT_NE(std::find(hit_ids.begin(), hit_ids.end(), 1), hit_ids.end());
  // And the sampling agrees that both contacts are real: 1 mm deep.
  const std::map<int, double> per_obstacle = GapPerObstacle(SampledGaps(scenario, world, trace));
  EXPECT_EQ(per_obstacle.at(0), 0.0);
  EXPECT_EQ(per_obstacle.at(1), 0.0);
  ExpectCollisionsAreReal(scenario, world, trace, "cross_1mm");
}

// figure12 x csb used to end "collision" with the bouncing box (6 moving collisions at
// 70.5 s) while the true clearance stayed >= 0.0127 m.
TEST(SweptTest, Figure12WithCsbHasNoFalseCollision) {
  const ScenarioDef scenario = centibug_test::LoadScene("figure12", "csb");
  const World world = BuildWorld(scenario);
  const Trace trace = RunScenario(scenario, world);
  ExpectCollisionsAreReal(scenario, world, trace, "figure12 x csb");
  const std::vector<StepGaps> steps = SampledGaps(scenario, world, trace);
  double true_min = kInf;
  for (const StepGaps& step : steps) true_min = std::min(true_min, step.min - step.slack);
  // The sampled truth: if nothing was reported, nothing touched.
  if (trace.collisions.empty()) {
    EXPECT_GT(true_min, 0.0);
  }
}

// The shipped scenes with moving obstacles, every planner: each collision charged is real.
TEST(SweptTest, EveryCollisionInTheShippedMovingScenesIsReal) {
  for (const std::string scene :
       {"figure12", "moving_cross", "moving_head_on", "moving_overtake", "moving_several",
        "moving_tail", "moving_stop_turn_go", "crowd_eth"}) {
    for (const PlannerInfo& info : PlannerRegistry()) {
      const ScenarioDef scenario = centibug_test::LoadScene(scene, info.name);
      const World world = BuildWorld(scenario);
      const Trace trace = RunScenario(scenario, world);
      ExpectCollisionsAreReal(scenario, world, trace, scene + " x " + info.name);
    }
  }
}

// --- rotating rakes --------------------------------------------------------------

// A thin triangle pointing at the origin, tip at `tip_radius` in direction `angle`.
Polygon Spike(double angle, double tip_radius) {
  const Vec2 u = UnitFromAngle(angle);
  const Vec2 n = Perp(u);
  const Vec2 tip = u * tip_radius;
  const Vec2 base = u * (tip_radius + 0.01);
  return Polygon{{tip, base + n * 5e-4, base - n * 5e-4}};
}

struct TurningRake {
  Polygon outline = MakeRectangle(Pose2{}, 0.05, 0.06);  // the default rake
  double corner_radius = std::hypot(0.025, 0.03);
  double corner_angle = std::atan2(0.03, 0.025);
  double turn = 0.05;  // omega * dt
};

TEST(SweptTest, ARakeTurningInPlaceHitsASpikeInsideTheArcItsCornerSweeps) {
  const TurningRake r;
  const Pose2 from{{0.0, 0.0}, 0.0};
  const Pose2 to{{0.0, 0.0}, r.turn};
  const double mid = r.corner_angle + 0.5 * r.turn;
  // The corner's arc bulges corner_radius * (1 - cos(turn / 2)) = 1.2e-5 m beyond the chord.
  const double sagitta = r.corner_radius * (1.0 - std::cos(0.5 * r.turn));
  ASSERT_GT(sagitta, 1.1e-5);
  const Polygon inside = Spike(mid, r.corner_radius - 5e-6);
  // Neither placement nor their convex hull (the old test) touches it.
  ASSERT_FALSE(PolygonsOverlap(inside, TransformPolygon(r.outline, from)));
  ASSERT_FALSE(PolygonsOverlap(inside, TransformPolygon(r.outline, to)));
  ASSERT_FALSE(SweptConvexOverlaps(TransformPolygon(r.outline, from),
                                   TransformPolygon(r.outline, to), inside));
  // Half way through the turn the rake holds the tip.
  ASSERT_TRUE(
      PolygonsOverlap(inside, TransformPolygon(r.outline, Pose2{{0.0, 0.0}, 0.5 * r.turn})));
  World world;
  const int spike = world.AddStatic(inside);
  const std::optional<int> hit = world.SweptHit(r.outline, from, to, 0.0, 0.05);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, spike);
  // The same arc swept backwards holds it too.
  EXPECT_TRUE(world.SweptHit(r.outline, to, from, 0.0, 0.05).has_value());

  // A spike whose tip stays 10 nm outside the arc is not hit.
  World outside;
  outside.AddStatic(Spike(mid, r.corner_radius + 1e-8));
  EXPECT_FALSE(outside.SweptHit(r.outline, from, to, 0.0, 0.05).has_value());
}

TEST(SweptTest, AFollowerTurningWhileItDrivesHitsWhatItsCornerPathHolds) {
  // Driving 0.01 m along +x while turning by 0.05 rad (a follower round a corner). The
  // front-right corner c = (0.025, -0.03) moves along p(s) = (0.01 s, 0) + R(0.05 s) c, on the
  // outside of the sweep (its velocity keeps the rake on its left), and that path bulges
  // beyond its chord. A spike 3 um inside the path's mid point is hit, one 10 nm outside is
  // not.
  const TurningRake r;
  const Pose2 from{{0.0, 0.0}, 0.0};
  const Pose2 to{{0.01, 0.0}, r.turn};
  const Vec2 corner{0.025, -0.03};
  const Vec2 corner_mid = Vec2{0.005, 0.0} + Rotated(corner, 0.5 * r.turn);
  const Vec2 velocity = Vec2{0.01, 0.0} + Perp(Rotated(corner, 0.5 * r.turn)) * r.turn;
  const Vec2 out = Normalized(Vec2{velocity.y, -velocity.x});  // right of the velocity
  const auto spike_at = [&](double depth) {  // tip `depth` inside the corner's path
    const Vec2 tip = corner_mid - out * depth;
    const Vec2 base = tip + out * 0.01;
    const Vec2 n = Perp(out);
    Polygon p{{tip, base + n * 5e-4, base - n * 5e-4}};
    if (SignedArea(p) < 0.0) std::reverse(p.vertices.begin(), p.vertices.end());
    return p;
  };
  const Polygon inside = spike_at(3e-6);
  ASSERT_FALSE(PolygonsOverlap(inside, TransformPolygon(r.outline, from)));
  ASSERT_FALSE(PolygonsOverlap(inside, TransformPolygon(r.outline, to)));
  ASSERT_FALSE(SweptConvexOverlaps(TransformPolygon(r.outline, from),
                                   TransformPolygon(r.outline, to), inside));
  ASSERT_TRUE(
      PolygonsOverlap(inside, TransformPolygon(r.outline, Pose2{{0.005, 0.0}, 0.5 * r.turn})));
  World world;
  world.AddStatic(inside);
  EXPECT_TRUE(world.SweptHit(r.outline, from, to, 0.0, 0.05).has_value());
  World clear;
  clear.AddStatic(spike_at(-1e-8));
  EXPECT_FALSE(clear.SweptHit(r.outline, from, to, 0.0, 0.05).has_value());
}

TEST(SweptTest, ASpikeCarriedAlongWithATurningRakeIsHitInTheirCommonFrame) {
  // Rake and spike both drift at (0.3, -0.2) m/s; relative to the spike the rake only turns
  // in place, so the spike inside the corner's arc is hit and the one outside is not.
  const TurningRake r;
  const Vec2 drift{0.3, -0.2};
  const Pose2 from{{1.0, 2.0}, 0.0};
  const Pose2 to{from.position + drift * 0.05, r.turn};
  const double mid = r.corner_angle + 0.5 * r.turn;
  const auto carried = [&](double tip_radius) {
    World world;
    world.AddMoving(Spike(mid, tip_radius),
                    ConstantVelocityMotion(Pose2{from.position, 0.0}, drift));
    return world.SweptHit(r.outline, from, to, 0.0, 0.05).has_value();
  };
  EXPECT_TRUE(carried(r.corner_radius - 5e-6));
  EXPECT_FALSE(carried(r.corner_radius + 1e-8));
}

}  // namespace
}  // namespace centibug
