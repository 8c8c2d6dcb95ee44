// Tests for OccupancyGrid queries and World (static shapes, grids, moving obstacles).
#include "centibug/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/obstacle_motion.h"
#include "centibug/occupancy_grid.h"
#include "centibug/random.h"

namespace centibug {
namespace {

// Builds a grid from rows written top row first, '#' = occupied.
OccupancyGrid GridFromRows(const std::vector<std::string>& rows, double cell_size, Vec2 origin) {
  const int height = static_cast<int>(rows.size());
  const int width = static_cast<int>(rows.front().size());
  std::vector<std::uint8_t> cells;
  for (const std::string& row : rows) {
    for (char c : row) cells.push_back(c == '#' ? 1 : 0);
  }
  return OccupancyGrid(width, height, cell_size, origin, cells);
}

Ray MakeRay(Vec2 origin, double angle, double max_range) {
  return Ray{origin, UnitFromAngle(angle), max_range};
}

Polygon Square(Vec2 center, double side) { return MakeRectangle(Pose2{center, 0.0}, side, side); }

// Constant-velocity motion, test only (real motion models live elsewhere).
class ConstantVelocity : public ObstacleMotion {
 public:
  ConstantVelocity(Vec2 start, Vec2 velocity, double t_begin = -1e9, double t_end = 1e9)
      : start_(start), velocity_(velocity), t_begin_(t_begin), t_end_(t_end) {}
  std::optional<Pose2> PoseAt(double t) const override {
    if (t < t_begin_ || t > t_end_) return std::nullopt;
    return Pose2{start_ + velocity_ * t, 0.0};
  }
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    const double lo = std::max(t0, t_begin_);
    const double hi = std::min(t1, t_end_);
    if (t0 < lo) out->push_back(MotionPiece{t0, lo, false, {}, {}, 0.0, 0.0});
    if (lo <= hi) out->push_back(MotionPiece{lo, hi, true, *PoseAt(lo), velocity_, 0.0, 0.0});
    if (hi < t1) out->push_back(MotionPiece{std::max(hi, t0), t1, false, {}, {}, 0.0, 0.0});
  }
  double MaxSpeed() const override { return Norm(velocity_); }
  std::string Name() const override { return "constant_velocity"; }

 private:
  Vec2 start_;
  Vec2 velocity_;
  double t_begin_;
  double t_end_;
};

// A frame turning in place about the origin, heading = omega * t, test only: a shape set off
// from the origin by r goes round the circle of radius r.
class Spin : public ObstacleMotion {
 public:
  explicit Spin(double omega) : omega_(omega) {}
  std::optional<Pose2> PoseAt(double t) const override { return Pose2{{0.0, 0.0}, omega_ * t}; }
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    out->push_back(MotionPiece{t0, t1, true, *PoseAt(t0), {}, omega_, 0.0});
  }
  double MaxSpeed() const override { return 0.0; }
  std::string Name() const override { return "spin"; }

 private:
  double omega_;
};

// A square of side `side` (its own frame) swept from `from` to `to` without turning.
std::optional<int> SweptSquare(const World& world, double side, Vec2 from, Vec2 to, double t0,
                               double t1) {
  return world.SweptHit(Square({0.0, 0.0}, side), Pose2{from, 0.0}, Pose2{to, 0.0}, t0, t1);
}

TEST(OccupancyGridTest, CellLayoutHasRowZeroAtTheTop) {
  // 3 columns, 2 rows; only the top-right cell is occupied.
  const OccupancyGrid grid = GridFromRows({"..#", "..."}, 0.5, {10.0, -2.0});
  EXPECT_TRUE(grid.Occupied(2, 0));
  EXPECT_FALSE(grid.Occupied(2, 1));
  EXPECT_FALSE(grid.Occupied(-1, 0));  // outside = free
  EXPECT_FALSE(grid.Occupied(3, 0));
  const Vec2 top_right = grid.CellCenter(2, 0);
  EXPECT_DOUBLE_EQ(top_right.x, 11.25);
  EXPECT_DOUBLE_EQ(top_right.y, -1.25);
  const Vec2 bottom_left = grid.CellCenter(0, 1);
  EXPECT_DOUBLE_EQ(bottom_left.x, 10.25);
  EXPECT_DOUBLE_EQ(bottom_left.y, -1.75);
  const Aabb bounds = grid.Bounds();
  EXPECT_DOUBLE_EQ(bounds.min.x, 10.0);
  EXPECT_DOUBLE_EQ(bounds.min.y, -2.0);
  EXPECT_DOUBLE_EQ(bounds.max.x, 11.5);
  EXPECT_DOUBLE_EQ(bounds.max.y, -1.0);
  int col = 0;
  int row = 0;
  grid.CellOf({11.3, -1.1}, &col, &row);
  EXPECT_EQ(col, 2);
  EXPECT_EQ(row, 0);
  grid.CellOf({9.9, -2.1}, &col, &row);
  EXPECT_EQ(col, -1);
  EXPECT_EQ(row, 2);
  EXPECT_TRUE(grid.ContainsPoint({11.3, -1.1}));
  EXPECT_TRUE(grid.ContainsPoint({11.0, -1.5}));  // on the cell's corner
  EXPECT_FALSE(grid.ContainsPoint({10.9, -1.1}));
  const Aabb cell = BoundsOf(grid.CellPolygon(2, 0));
  EXPECT_DOUBLE_EQ(cell.min.x, 11.0);
  EXPECT_DOUBLE_EQ(cell.min.y, -1.5);
  EXPECT_DOUBLE_EQ(cell.max.x, 11.5);
  EXPECT_DOUBLE_EQ(cell.max.y, -1.0);
}

TEST(OccupancyGridTest, RejectsInconsistentConstruction) {
  EXPECT_ANY_THROW(OccupancyGrid(2, 2, 1.0, {}, std::vector<std::uint8_t>(3)));
  EXPECT_ANY_THROW(OccupancyGrid(2, 2, 0.0, {}, std::vector<std::uint8_t>(4)));
  EXPECT_ANY_THROW(OccupancyGrid(0, 2, 1.0, {}, {}));
}

TEST(OccupancyGridTest, RayAlongARowHitsTheWallCellFace) {
  const OccupancyGrid grid = GridFromRows({".....", "....#", "....."}, 1.0, {0.0, 0.0});
  // Row 1 spans y in [1, 2]; the wall cell spans x in [4, 5].
  const std::optional<double> hit = grid.RayCast(MakeRay({0.5, 1.5}, 0.0, 10.0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 3.5, 1e-12);
  EXPECT_FALSE(grid.RayCast(MakeRay({0.5, 1.5}, 0.0, 3.4)).has_value());   // range too short
  EXPECT_FALSE(grid.RayCast(MakeRay({0.5, 1.5}, kPi, 10.0)).has_value());  // away from it
  EXPECT_FALSE(grid.RayCast(MakeRay({0.5, 0.5}, 0.0, 10.0)).has_value());  // other row
}

TEST(OccupancyGridTest, DiagonalRayThroughACellCorner) {
  // Occupied cell with its lower-left corner at (2, 2) (col 2, row 1 of a 4-row grid).
  const OccupancyGrid grid = GridFromRows({"....", "..#.", "....", "...."}, 1.0, {0.0, 0.0});
  const std::optional<double> hit = grid.RayCast(MakeRay({0.5, 0.5}, kPi / 4.0, 10.0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 1.5 * std::sqrt(2.0), 1e-9);

  // Only grazing a corner of a side cell: cell (2, 2) spans [2,3] x [1,2]; its top-left
  // corner (2, 2) lies on the ray. Grazing contact counts as a hit, as in geometry.h.
  const OccupancyGrid side = GridFromRows({"....", "....", "..#.", "...."}, 1.0, {0.0, 0.0});
  const std::optional<double> graze = side.RayCast(MakeRay({0.5, 0.5}, kPi / 4.0, 10.0));
  ASSERT_TRUE(graze.has_value());
  EXPECT_NEAR(*graze, 1.5 * std::sqrt(2.0), 1e-9);
}

TEST(OccupancyGridTest, RayAlongACellEdgeGrazesTheCellsOnBothSides) {
  // Occupied cell (4, 2) spans [4,5] x [0,1]; the ray runs along its top edge y = 1, and
  // cell (1, 0) spans [1,2] x [2,3], touched by a vertical ray along x = 2.
  const OccupancyGrid grid = GridFromRows({".#...", ".....", "....#"}, 1.0, {0.0, 0.0});
  const Ray along_top = MakeRay({0.5, 1.0}, 0.0, 10.0);
  ASSERT_TRUE(grid.RayCast(along_top).has_value());
  EXPECT_NEAR(*grid.RayCast(along_top), 3.5, 1e-12);
  EXPECT_EQ(grid.RayCast(along_top), RayCastPolygon(along_top, grid.CellPolygon(4, 2)));
  const Ray up = Ray{{2.0, 0.0}, {0.0, 1.0}, 10.0};
  ASSERT_TRUE(grid.RayCast(up).has_value());
  EXPECT_NEAR(*grid.RayCast(up), 2.0, 1e-12);
  EXPECT_FALSE(grid.RayCast(Ray{{3.0, 0.0}, {0.0, 1.0}, 10.0}).has_value());
}

TEST(OccupancyGridTest, RayFromOutsideTheGridIsClippedFirst) {
  const OccupancyGrid grid = GridFromRows({".....", "....#", "....."}, 1.0, {0.0, 0.0});
  const std::optional<double> hit = grid.RayCast(MakeRay({-3.0, 1.5}, 0.0, 20.0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit, 7.0, 1e-12);
  // From the far side the wall cell is the first cell entered: distance to the grid edge.
  const std::optional<double> back = grid.RayCast(MakeRay({8.0, 1.5}, kPi, 20.0));
  ASSERT_TRUE(back.has_value());
  EXPECT_NEAR(*back, 3.0, 1e-12);
  // Entering through the top edge at a slant.
  const OccupancyGrid top = GridFromRows({"...#.", ".....", "....."}, 1.0, {0.0, 0.0});
  const std::optional<double> slant = top.RayCast(MakeRay({2.5, 4.0}, -kPi / 4.0, 20.0));
  ASSERT_TRUE(slant.has_value());
  EXPECT_NEAR(*slant, std::sqrt(2.0) * 1.0, 1e-9);  // enters cell (3, 0) at (3.5, 3)
  EXPECT_FALSE(grid.RayCast(MakeRay({-3.0, 5.0}, 0.0, 20.0)).has_value());  // passes above
  EXPECT_FALSE(grid.RayCast(MakeRay({-3.0, 1.5}, 0.0, 6.9)).has_value());   // too short
}

TEST(OccupancyGridTest, RayStartingInsideAnOccupiedCellReturnsZero) {
  const OccupancyGrid grid = GridFromRows({"#.", ".."}, 1.0, {0.0, 0.0});
  const std::optional<double> hit = grid.RayCast(MakeRay({0.3, 1.7}, 1.0, 5.0));
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, 0.0);
}

TEST(OccupancyGridTest, RayCastMatchesBruteForceOverCellPolygons) {
  Rng rng(42);
  const int width = 23;
  const int height = 17;
  std::vector<std::uint8_t> cells(width * height);
  for (auto& c : cells) c = rng.Uniform() < 0.15 ? 1 : 0;
  const OccupancyGrid grid(width, height, 0.37, {-2.0, 1.5}, cells);
  const Aabb b = grid.Bounds();
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    // Origins inside and around the grid, so clipping is exercised too.
    const Vec2 origin{rng.Uniform(b.min.x - 2.0, b.max.x + 2.0),
                      rng.Uniform(b.min.y - 2.0, b.max.y + 2.0)};
    const Ray ray = MakeRay(origin, rng.Uniform(-kPi, kPi), rng.Uniform(0.5, 12.0));
    std::optional<double> expected;
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        if (!grid.Occupied(col, row)) continue;
        const std::optional<double> t = RayCastPolygon(ray, grid.CellPolygon(col, row));
        if (t && (!expected || *t < *expected)) expected = t;
      }
    }
    const std::optional<double> got = grid.RayCast(ray);
    ASSERT_EQ(got.has_value(), expected.has_value()) << "ray " << i;
    if (got) {
      EXPECT_NEAR(*got, *expected, 1e-9) << "ray " << i;
      ++hits;
    }
  }
  EXPECT_GT(hits, 200);  // the comparison covered plenty of hits
}

TEST(OccupancyGridTest, OverlapAndDistanceToCells) {
  const OccupancyGrid grid = GridFromRows({".....", "..#..", "....."}, 1.0, {0.0, 0.0});
  // Occupied cell spans [2,3] x [1,2].
  EXPECT_TRUE(grid.Overlaps(Square({2.5, 1.5}, 0.2)));
  EXPECT_TRUE(grid.Overlaps(Square({1.9, 1.5}, 0.2)));   // touches the left face
  EXPECT_FALSE(grid.Overlaps(Square({1.8, 1.5}, 0.2)));  // 0.1 away
  EXPECT_NEAR(grid.Distance(Square({1.5, 1.5}, 0.2), 5.0), 0.4, 1e-12);
  // Diagonal from the corner (3, 2) to the square's corner (3.4, 2.4).
  EXPECT_NEAR(grid.Distance(Square({3.5, 2.5}, 0.2), 5.0), 0.4 * std::sqrt(2.0), 1e-12);
  EXPECT_EQ(grid.Distance(Square({0.5, 0.5}, 0.2), 0.3), 0.3);  // capped
  EXPECT_EQ(grid.Distance(Square({2.5, 1.5}, 0.2), 5.0), 0.0);
  // A polygon entirely outside the grid still measures to the nearest cell.
  EXPECT_NEAR(grid.Distance(Square({2.5, 5.1}, 0.2), 5.0), 3.0, 1e-12);
}

TEST(OccupancyGridTest, DistanceMatchesBruteForce) {
  Rng rng(7);
  const int width = 30;
  const int height = 20;
  std::vector<std::uint8_t> cells(width * height);
  for (auto& c : cells) c = rng.Uniform() < 0.05 ? 1 : 0;
  const OccupancyGrid grid(width, height, 0.25, {1.0, -3.0}, cells);
  for (int i = 0; i < 200; ++i) {
    const Polygon p = MakeRectangle(
        Pose2{{rng.Uniform(0.0, 9.5), rng.Uniform(-4.0, 3.0)}, rng.Uniform(-kPi, kPi)},
        rng.Uniform(0.05, 0.6), rng.Uniform(0.05, 0.4));
    const double cap = 2.0;
    double expected = cap;
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        if (grid.Occupied(col, row)) {
          expected = std::min(expected, DistancePolygonPolygon(grid.CellPolygon(col, row), p));
        }
      }
    }
    EXPECT_NEAR(grid.Distance(p, cap), expected, 1e-12) << "polygon " << i;
    EXPECT_EQ(grid.Overlaps(p), expected == 0.0) << "polygon " << i;
  }
}

TEST(OccupancyGridTest, SweptTestCatchesAOneCellThinWall) {
  // A vertical wall one cell thick at x in [2, 2.1].
  const OccupancyGrid grid =
      GridFromRows({"..........................#........"}, 0.1, {-0.6, 0.0});
  const Polygon from = Square({1.5, 0.05}, 0.05);
  const Polygon to = Square({2.5, 0.05}, 0.05);
  ASSERT_FALSE(grid.Overlaps(from));
  ASSERT_FALSE(grid.Overlaps(to));
  EXPECT_TRUE(grid.SweptOverlaps(from, to));
  EXPECT_FALSE(grid.SweptOverlaps(from, Square({1.8, 0.05}, 0.05)));

  World world;
  world.AddGrid(grid);
  const std::optional<int> id = SweptSquare(world, 0.05, {1.5, 0.05}, {2.5, 0.05}, 0.0, 1.0);
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(*id, -1);
  EXPECT_FALSE(world.IsMovingId(*id));
  EXPECT_FALSE(SweptSquare(world, 0.05, {1.5, 0.05}, {1.8, 0.05}, 0.0, 1.0).has_value());
}

TEST(WorldTest, IdsAreSharedAndObstaclesAreListedStaticFirst) {
  World world;
  const int a = world.AddStatic(Circle{{5.0, 0.0}, 1.0});
  const int m = world.AddMoving(
      Circle{{0.0, 0.0}, 0.5},
      std::make_shared<ConstantVelocity>(Vec2{0.0, 0.0}, Vec2{1.0, 2.0}, 0.0, 10.0));
  const int b = world.AddStatic(Square({-5.0, 0.0}, 1.0));
  EXPECT_EQ(a, 0);
  EXPECT_EQ(m, 1);
  EXPECT_EQ(b, 2);
  EXPECT_TRUE(world.IsMovingId(m));
  EXPECT_FALSE(world.IsMovingId(a));
  EXPECT_FALSE(world.IsMovingId(b));
  EXPECT_EQ(world.static_count(), 2u);
  EXPECT_EQ(world.moving_count(), 1u);

  const std::vector<PlacedObstacle> at3 = world.ObstaclesAt(3.0);
  ASSERT_EQ(at3.size(), 3u);
  EXPECT_EQ(at3[0].id, a);
  EXPECT_EQ(at3[1].id, b);
  EXPECT_EQ(at3[2].id, m);
  EXPECT_FALSE(at3[0].moving);
  EXPECT_TRUE(at3[2].moving);
  const Circle placed = std::get<Circle>(at3[2].shape);
  EXPECT_DOUBLE_EQ(placed.center.x, 3.0);
  EXPECT_DOUBLE_EQ(placed.center.y, 6.0);
  EXPECT_DOUBLE_EQ(placed.radius, 0.5);
  EXPECT_EQ(world.ObstaclesAt(11.0).size(), 2u);  // the moving one is absent

  EXPECT_TRUE(world.ContainsPoint({3.2, 6.1}, 3.0));
  EXPECT_FALSE(world.ContainsPoint({3.2, 6.1}, 2.0));
  EXPECT_FALSE(world.ContainsPoint({3.2, 6.1}, 11.0));
  EXPECT_TRUE(world.ContainsPoint({5.9, 0.0}, 0.0));

  const std::optional<Aabb> bounds = world.StaticBounds();
  ASSERT_TRUE(bounds.has_value());
  EXPECT_DOUBLE_EQ(bounds->min.x, -5.5);
  EXPECT_DOUBLE_EQ(bounds->max.x, 6.0);
  EXPECT_DOUBLE_EQ(bounds->min.y, -1.0);
  EXPECT_DOUBLE_EQ(bounds->max.y, 1.0);
  EXPECT_FALSE(World().StaticBounds().has_value());
}

TEST(WorldTest, RayCastTakesTheNearestOfShapesGridsAndMovingObstacles) {
  World world;
  world.AddStatic(Circle{{10.0, 0.0}, 1.0});
  world.AddGrid(GridFromRows({"#"}, 1.0, {6.0, -0.5}));  // face at x = 6
  world.AddMoving(Circle{{0.0, 0.0}, 0.5},
                  std::make_shared<ConstantVelocity>(Vec2{3.0, -5.0}, Vec2{0.0, 1.0}));
  const Ray ray = MakeRay({0.0, 0.0}, 0.0, 20.0);
  // At t = 5 the moving disc is centred at (3, 0).
  ASSERT_TRUE(world.RayCast(ray, 5.0).has_value());
  EXPECT_NEAR(*world.RayCast(ray, 5.0), 2.5, 1e-12);
  // At t = 0 it is far below: the grid cell is next.
  EXPECT_NEAR(*world.RayCast(ray, 0.0), 6.0, 1e-12);
  // Aim above the grid cell: only the circle is left.
  const Ray high = MakeRay({0.0, 0.8}, 0.0, 20.0);
  EXPECT_NEAR(*world.RayCast(high, 0.0), 10.0 - std::sqrt(1.0 - 0.64), 1e-12);
  EXPECT_FALSE(world.RayCast(MakeRay({0.0, 0.0}, kPi, 20.0), 0.0).has_value());
}

TEST(WorldTest, OverlapAndClearanceCombineEverything) {
  World world;
  world.AddStatic(Circle{{0.0, 3.0}, 1.0});
  world.AddGrid(GridFromRows({"#"}, 1.0, {3.0, -0.5}));  // cell [3,4] x [-0.5,0.5]
  world.AddMoving(Circle{{0.0, 0.0}, 0.5},
                  std::make_shared<ConstantVelocity>(Vec2{-10.0, 0.0}, Vec2{1.0, 0.0}));
  const Polygon robot = Square({0.0, 0.0}, 1.0);                // [-0.5, 0.5]^2
  EXPECT_NEAR(world.StaticClearance(robot, 10.0), 1.5, 1e-12);  // to the circle
  EXPECT_NEAR(world.MovingClearance(robot, 0.0, 10.0), 9.0, 1e-12);
  EXPECT_NEAR(world.Clearance(robot, 0.0, 10.0), 1.5, 1e-12);
  EXPECT_NEAR(world.Clearance(robot, 9.5, 10.0), 0.0, 1e-12);
  EXPECT_NEAR(world.Clearance(robot, 8.5, 10.0), 0.5, 1e-12);
  EXPECT_EQ(world.Clearance(robot, 0.0, 1.0), 1.0);  // capped
  EXPECT_FALSE(world.Overlaps(robot, 0.0));
  EXPECT_TRUE(world.Overlaps(robot, 9.5));
  EXPECT_TRUE(world.Overlaps(Square({2.6, 0.0}, 1.0), 0.0));  // reaches the grid cell
  EXPECT_TRUE(world.Overlaps(Square({0.0, 1.6}, 1.0), 0.0));  // reaches the circle
}

TEST(WorldTest, SweptHitReportsTheFirstStaticObstacleOnTheWay) {
  World world;
  const int far = world.AddStatic(Square({3.0, 0.0}, 0.02));   // thin post at x = 3
  const int near = world.AddStatic(Square({2.0, 0.0}, 0.02));  // thin post at x = 2
  world.AddStatic(Circle{{0.0, 5.0}, 0.5});                    // off the path
  const std::optional<int> hit = SweptSquare(world, 0.2, {0.0, 0.0}, {4.0, 0.0}, 0.0, 1.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, near);
  const std::optional<int> back = SweptSquare(world, 0.2, {4.0, 0.0}, {0.0, 0.0}, 0.0, 1.0);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(*back, far);
  EXPECT_FALSE(SweptSquare(world, 0.2, {0.0, 0.0}, {1.5, 0.0}, 0.0, 1.0).has_value());
}

TEST(WorldTest, SweptHitCatchesAMovingObstacleCrossingBetweenSamples) {
  // A disc crosses the path of a standing robot within one step: at t0 it is below, at t1
  // above, never overlapping at either end.
  World world;
  const int disc = world.AddMoving(
      Circle{{0.0, 0.0}, 0.1}, std::make_shared<ConstantVelocity>(Vec2{0.0, -2.0}, Vec2{0.0, 4.0}));
  const Polygon robot = Square({0.0, 0.0}, 0.2);
  ASSERT_FALSE(world.Overlaps(robot, 0.0));
  ASSERT_FALSE(world.Overlaps(robot, 1.0));
  const std::optional<int> hit = SweptSquare(world, 0.2, {0.0, 0.0}, {0.0, 0.0}, 0.0, 1.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, disc);
  EXPECT_TRUE(world.IsMovingId(*hit));
  // Over a window before it arrives there is no contact.
  EXPECT_FALSE(SweptSquare(world, 0.2, {0.0, 0.0}, {0.0, 0.0}, 0.0, 0.3).has_value());

  // Robot and obstacle both moving: the robot drives +x, the disc comes down the line x = 1
  // and reaches y = 0 at t = 0.5, when the robot is at x = 1.
  World crossing;
  const int id = crossing.AddMoving(
      Circle{{0.0, 0.0}, 0.1}, std::make_shared<ConstantVelocity>(Vec2{1.0, 1.0}, Vec2{0.0, -2.0}));
  const std::optional<int> crossed = SweptSquare(crossing, 0.2, {0.0, 0.0}, {2.0, 0.0}, 0.0, 1.0);
  ASSERT_TRUE(crossed.has_value());
  EXPECT_EQ(*crossed, id);
  // The same robot path with the disc arriving a step later is clear, even though the
  // disc's track crosses the robot's swept area: only timing separates the two.
  World late;
  late.AddMoving(Circle{{0.0, 0.0}, 0.1},
                 std::make_shared<ConstantVelocity>(Vec2{1.0, 3.0}, Vec2{0.0, -2.0}));
  EXPECT_FALSE(SweptSquare(late, 0.2, {0.0, 0.0}, {2.0, 0.0}, 0.0, 1.0).has_value());
}

TEST(WorldTest, SweptHitFollowsCurvedObstacleMotionWithinAStep) {
  // A disc goes half way round the unit circle in one step, through (0, 1) at t = 0.5.
  // Its start and end placements are (1, 0) and (-1, 0): the chord between them is a bad
  // stand-in for the arc, so the test needs the motion in the obstacle's turning frame.
  World world;
  const int disc = world.AddMoving(Circle{{1.0, 0.0}, 0.1}, std::make_shared<Spin>(kPi));
  const Polygon on_arc = Square({0.0, 1.0}, 0.2);
  ASSERT_FALSE(world.Overlaps(on_arc, 0.0));
  ASSERT_FALSE(world.Overlaps(on_arc, 1.0));
  ASSERT_TRUE(world.Overlaps(on_arc, 0.5));
  const std::optional<int> hit = SweptSquare(world, 0.2, {0.0, 1.0}, {0.0, 1.0}, 0.0, 1.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(*hit, disc);
  // At the centre the chord would pass right through the robot, the arc never comes near.
  EXPECT_FALSE(SweptSquare(world, 0.2, {0.0, 0.0}, {0.0, 0.0}, 0.0, 1.0).has_value());
}

}  // namespace
}  // namespace centibug
