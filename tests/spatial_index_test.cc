// The World's spatial index must give exactly the answers of a test of every shape.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/obstacle_motion.h"
#include "centibug/occupancy_grid.h"
#include "centibug/random.h"
#include "centibug/range_sensor.h"
#include "centibug/world.h"

namespace centibug {
namespace {

struct RandomWorld {
  World world;
  std::vector<Shape> shapes;
};

// `count` rotated rectangles and discs in a square of side `side` [m], some of them long walls.
RandomWorld MakeRandomWorld(std::uint64_t seed, int count, double side) {
  RandomWorld out;
  Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    const Vec2 c{rng.Uniform(0.0, side), rng.Uniform(0.0, side)};
    Shape shape;
    if (i % 7 == 3) {
      shape = Circle{c, rng.Uniform(0.05, 0.6)};
    } else {
      const double length = i % 11 == 0 ? rng.Uniform(2.0, 0.5 * side) : rng.Uniform(0.1, 1.2);
      shape = MakeRectangle(Pose2{c, rng.Uniform(-kPi, kPi)}, length, rng.Uniform(0.05, 0.8));
    }
    out.world.AddStatic(shape);
    out.shapes.push_back(shape);
  }
  return out;
}

std::optional<double> BruteRayCast(const std::vector<Shape>& shapes, const Ray& ray) {
  std::optional<double> best;
  Ray limited = ray;
  for (const Shape& shape : shapes) {
    const std::optional<double> hit = RayCastShape(limited, shape);
    if (hit && (!best || *hit < *best)) {
      best = hit;
      limited.max_range = *hit;
    }
  }
  return best;
}

double BruteClearance(const std::vector<Shape>& shapes, const Polygon& polygon, double cap) {
  double best = cap;
  for (const Shape& shape : shapes) best = std::min(best, DistanceShapePolygon(shape, polygon));
  return std::max(best, 0.0);
}

// A moving obstacle for the fan test: drifts from (25, 25) at (0.5, 0.2) m/s, turning.
class Drift : public ObstacleMotion {
 public:
  std::optional<Pose2> PoseAt(double t) const override {
    return Pose2{{25.0 + 0.5 * t, 25.0 + 0.2 * t}, 0.3 * t};
  }
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    out->push_back(MotionPiece{t0, t1, true, *PoseAt(t0), {0.5, 0.2}, 0.3, 0.0});
  }
  double MaxSpeed() const override { return 1.0; }
  std::string Name() const override { return "drift"; }
};

class SpatialIndexTest : public ::testing::TestWithParam<int> {};

TEST_P(SpatialIndexTest, RayCastsEqualBruteForce) {
  const int count = GetParam();
  const double side = 4.0 * std::sqrt(static_cast<double>(count));
  RandomWorld w = MakeRandomWorld(1000 + static_cast<std::uint64_t>(count), count, side);
  Rng rng(7);
  int hits = 0;
  for (int k = 0; k < 3000; ++k) {
    // Origins also outside the populated square, ranges short and long.
    const Vec2 origin{rng.Uniform(-2.0, side + 2.0), rng.Uniform(-2.0, side + 2.0)};
    const Ray ray{origin, UnitFromAngle(rng.Uniform(-kPi, kPi)),
                  k % 3 == 0 ? rng.Uniform(0.1, 3.0) : rng.Uniform(1.0, 2.0 * side)};
    const std::optional<double> expected = BruteRayCast(w.shapes, ray);
    const std::optional<double> got = w.world.RayCast(ray, 0.0);
    ASSERT_EQ(got.has_value(), expected.has_value()) << "ray " << k;
    if (expected) {
      ++hits;
      ASSERT_EQ(*got, *expected) << "ray " << k;  // bit-identical, not merely close
    }
  }
  EXPECT_GT(hits, 150);  // the worlds are dense enough for the comparison to mean something
}

TEST_P(SpatialIndexTest, AxisParallelAndGrazingRaysEqualBruteForce) {
  const int count = GetParam();
  const double side = 4.0 * std::sqrt(static_cast<double>(count));
  RandomWorld w = MakeRandomWorld(2000 + static_cast<std::uint64_t>(count), count, side);
  Rng rng(8);
  for (int k = 0; k < 1000; ++k) {
    // Along the axes (the grid walk's degenerate directions) and through shape vertices.
    Vec2 origin{rng.Uniform(0.0, side), rng.Uniform(0.0, side)};
    Vec2 direction = UnitFromAngle(static_cast<double>(k % 4) * 0.5 * kPi);
    if (k % 2 == 1) {
      const Shape& target = w.shapes[static_cast<std::size_t>(k) % w.shapes.size()];
      if (const auto* polygon = std::get_if<Polygon>(&target)) {
        direction = Normalized(polygon->vertices[0] - origin);
      }
    }
    const Ray ray{origin, direction, 2.0 * side};
    ASSERT_EQ(w.world.RayCast(ray, 0.0), BruteRayCast(w.shapes, ray)) << "ray " << k;
  }
}

TEST_P(SpatialIndexTest, OverlapContainmentAndClearanceEqualBruteForce) {
  const int count = GetParam();
  const double side = 4.0 * std::sqrt(static_cast<double>(count));
  RandomWorld w = MakeRandomWorld(3000 + static_cast<std::uint64_t>(count), count, side);
  Rng rng(9);
  int overlapping = 0;
  for (int k = 0; k < 1500; ++k) {
    const Pose2 pose{{rng.Uniform(-1.0, side + 1.0), rng.Uniform(-1.0, side + 1.0)},
                     rng.Uniform(-kPi, kPi)};
    const Polygon robot = MakeRectangle(pose, rng.Uniform(0.05, 0.5), rng.Uniform(0.05, 0.5));
    bool expected_overlap = false;
    bool expected_contains = false;
    for (const Shape& shape : w.shapes) {
      expected_overlap = expected_overlap || ShapeOverlapsPolygon(shape, robot);
      const auto* circle = std::get_if<Circle>(&shape);
      expected_contains =
          expected_contains ||
          (circle ? Distance(pose.position, circle->center) <= circle->radius + kGeomEps
                  : PointInPolygon(pose.position, std::get<Polygon>(shape)));
    }
    overlapping += expected_overlap ? 1 : 0;
    ASSERT_EQ(w.world.Overlaps(robot, 0.0), expected_overlap) << "query " << k;
    ASSERT_EQ(w.world.ContainsPoint(pose.position, 0.0), expected_contains) << "query " << k;
    const double cap = k % 2 == 0 ? 10.0 : 0.7;
    ASSERT_EQ(w.world.StaticClearance(robot, cap), BruteClearance(w.shapes, robot, cap))
        << "query " << k;

    // Continuous collision: a hit exactly when some shape, alone in a world, is hit (shapes
    // whose boxes are far from the sweep cannot be), and the one reported is among them.
    const Polygon rake = MakeRectangle(Pose2{}, 0.3, 0.2);
    const Pose2 moved{pose.position + UnitFromAngle(pose.heading) * 0.4, pose.heading + 0.05};
    const Aabb near_sweep = Expanded(
        Union(BoundsOf(TransformPolygon(rake, pose)), BoundsOf(TransformPolygon(rake, moved))),
        0.1);
    std::vector<std::size_t> hit_alone;
    for (std::size_t i = 0; i < w.shapes.size(); ++i) {
      if (!Overlaps(near_sweep, BoundsOf(w.shapes[i]))) continue;
      World alone;
      alone.AddStatic(w.shapes[i]);
      if (alone.SweptHit(rake, pose, moved, 0.0, 0.05)) hit_alone.push_back(i);
    }
    const std::optional<int> swept = w.world.SweptHit(rake, pose, moved, 0.0, 0.05);
    ASSERT_EQ(swept.has_value(), !hit_alone.empty()) << "query " << k;
    if (swept) {
      ASSERT_NE(std::find(hit_alone.begin(), hit_alone.end(), static_cast<std::size_t>(*swept)),
                hit_alone.end())
          << "query " << k;
    }
  }
  EXPECT_GT(overlapping, 50);
}

INSTANTIATE_TEST_SUITE_P(Sizes, SpatialIndexTest, ::testing::Values(1, 10, 200, 2000));

TEST(SpatialIndexTest, ShapesAddedAfterAQueryAreSeen) {
  World world;
  world.AddStatic(MakeRectangle(Pose2{{5.0, 0.0}, 0.0}, 1.0, 1.0));
  const Ray ray{{0.0, 0.0}, {1.0, 0.0}, 20.0};
  ASSERT_TRUE(world.RayCast(ray, 0.0).has_value());
  EXPECT_DOUBLE_EQ(*world.RayCast(ray, 0.0), 4.5);
  // Far outside the bounds the index was first built over.
  world.AddStatic(MakeRectangle(Pose2{{-50.0, 0.0}, 0.0}, 1.0, 1.0));
  world.AddStatic(MakeRectangle(Pose2{{2.0, 0.0}, 0.0}, 1.0, 1.0));
  EXPECT_DOUBLE_EQ(*world.RayCast(ray, 0.0), 1.5);
  const Ray back{{0.0, 0.0}, {-1.0, 0.0}, 100.0};
  ASSERT_TRUE(world.RayCast(back, 0.0).has_value());
  EXPECT_DOUBLE_EQ(*world.RayCast(back, 0.0), 49.5);
}

TEST(SpatialIndexTest, ScanAtOneTimeEqualsPerBeamWorldQueries) {
  RandomWorld w = MakeRandomWorld(44, 300, 60.0);
  RangeSensorDef def;
  def.range_max = 8.0;
  Rng rng(3);
  for (int k = 0; k < 50; ++k) {
    const Pose2 pose{{rng.Uniform(0.0, 60.0), rng.Uniform(0.0, 60.0)}, rng.Uniform(-kPi, kPi)};
    const Scan scan = Sense(w.world, 0.0, pose, def, nullptr);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const Ray ray{pose.position, scan.BeamDirection(i), def.range_max};
      const std::optional<double> hit = BruteRayCast(w.shapes, ray);
      ASSERT_EQ(scan.ranges[i], hit ? *hit : std::numeric_limits<double>::infinity());
    }
  }
}

// The fan cast (one scan's beams at once) must equal one World::RayCast per beam, bit for
// bit, including full turns (beams that wrap), unwrapped headings, origins inside shapes, a
// grid and a moving obstacle, and long ranges (the per-beam fallback).
TEST(SpatialIndexTest, RayFanEqualsOneRayCastPerBeam) {
  RandomWorld w = MakeRandomWorld(45, 300, 60.0);
  std::vector<std::uint8_t> cells(40 * 40, 0);
  for (std::size_t k = 0; k < 40; ++k) cells[k * 40 + (3 * k) % 40] = 1;
  w.world.AddGrid(OccupancyGrid(40, 40, 0.25, Vec2{20.0, 20.0}, std::move(cells)));
  w.world.AddMoving(MakeRectangle(Pose2{}, 1.4, 0.5), std::make_shared<Drift>());
  Rng rng(5);
  int hits = 0;
  for (int k = 0; k < 120; ++k) {
    const double fov = k % 3 == 0 ? 2.0 * kPi : rng.Uniform(0.1, 2.0 * kPi);
    const int beams = 1 + static_cast<int>(rng.Uniform(0.0, 400.0));
    const double increment = beams > 1 ? fov / (beams - 1) : 0.1;
    RayFan fan;
    fan.origin = k % 5 == 0 ? std::get<Polygon>(w.shapes[0]).vertices[0] * 0.999 +
                                  std::get<Polygon>(w.shapes[0]).vertices[2] * 0.001
                            : Vec2{rng.Uniform(-2.0, 62.0), rng.Uniform(-2.0, 62.0)};
    fan.heading = rng.Uniform(-3.0 * kPi, 3.0 * kPi);
    fan.angle_min = -0.5 * fov;
    fan.angle_increment = increment;
    fan.max_range = k % 4 == 0 ? rng.Uniform(20.0, 80.0) : rng.Uniform(0.5, 8.0);
    const double time = rng.Uniform(0.0, 10.0);
    std::vector<Vec2> directions;
    const double c = std::cos(fan.heading);
    const double s = std::sin(fan.heading);
    for (int i = 0; i < beams; ++i) {
      const Vec2 u = UnitFromAngle(fan.angle_min + i * increment);
      directions.push_back(Vec2{c * u.x - s * u.y, s * u.x + c * u.y});
    }
    fan.directions = directions;
    std::vector<double> ranges(directions.size());
    const World::AtTime at = w.world.At(time);
    at.RayCastFan(fan, ranges);
    for (std::size_t i = 0; i < directions.size(); ++i) {
      const std::optional<double> hit =
          w.world.RayCast(Ray{fan.origin, directions[i], fan.max_range}, time);
      ASSERT_EQ(ranges[i], hit ? *hit : std::numeric_limits<double>::infinity())
          << "fan " << k << " beam " << i;
      hits += hit ? 1 : 0;
    }
  }
  EXPECT_GT(hits, 1000);
}

}  // namespace
}  // namespace centibug
