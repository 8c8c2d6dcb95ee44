// Kernels rewritten for speed must give the bits of their plain definitions: the golden trace
// hashes depend on it. DistancePolygonPolygon against "overlap ? 0 : least edge-pair
// distance", WrapAngle against remainder().
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/random.h"

namespace centibug {
namespace {

std::uint64_t Bits(double x) { return std::bit_cast<std::uint64_t>(x); }

double DefinitionDistance(const Polygon& a, const Polygon& b) {
  if (PolygonsOverlap(a, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const auto edge = [](const Polygon& p, std::size_t i) {
    return Segment{p.vertices[i], p.vertices[(i + 1) % p.vertices.size()]};
  };
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    for (std::size_t j = 0; j < b.vertices.size(); ++j) {
      best = std::min(best, DistanceSegmentSegment(edge(a, i), edge(b, j)));
    }
  }
  return best;
}

// A grid cell and a rake as the clearance search meets them: the rake anywhere near the
// cell, at any heading or axis-aligned (edges parallel to the cell's, exact ties), touching,
// overlapping, inside.
TEST(FastKernels, PolygonDistanceHasTheBitsOfItsDefinition) {
  Rng rng(5);
  int apart = 0;
  int touching_or_overlapping = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    const double cell = 0.2;
    const Vec2 low{rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0)};
    const Polygon box{{low, {low.x + cell, low.y}, {low.x + cell, low.y + cell},
                       {low.x, low.y + cell}}};
    const double heading = trial % 3 == 0 ? kPi / 2.0 * static_cast<double>(trial % 4)
                                          : rng.Uniform(-kPi, kPi);
    const Pose2 pose{{low.x + rng.Uniform(-0.3, 0.5), low.y + rng.Uniform(-0.3, 0.5)}, heading};
    const Polygon rake = MakeRectangle(pose, rng.Uniform(0.01, 0.12), rng.Uniform(0.01, 0.08));
    const double fast = DistancePolygonPolygon(box, rake);
    ASSERT_EQ(Bits(fast), Bits(DefinitionDistance(box, rake))) << "trial " << trial;
    ASSERT_EQ(Bits(DistancePolygonPolygon(rake, box)), Bits(DefinitionDistance(rake, box)));
    (fast > 0.0 ? apart : touching_or_overlapping) += 1;
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(touching_or_overlapping, 1000);
  // A rake whose edge lies exactly on the cell's (touching) and one wholly inside.
  const Polygon box{{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}};
  const Polygon on_edge = MakeRectangle({{1.05, 0.5}, 0.0}, 0.1, 0.1);
  const Polygon inside = MakeRectangle({{0.5, 0.5}, 0.3}, 0.1, 0.1);
  EXPECT_EQ(DistancePolygonPolygon(box, on_edge), 0.0);
  EXPECT_EQ(DistancePolygonPolygon(box, inside), 0.0);
  EXPECT_EQ(DistancePolygonPolygon(inside, box), 0.0);
}

double DefinitionWrap(double angle) {
  if (!std::isfinite(angle)) return angle;
  double wrapped = std::remainder(angle, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  if (wrapped > kPi) wrapped -= 2.0 * kPi;
  return wrapped;
}

TEST(FastKernels, WrapAngleHasTheBitsOfRemainder) {
  std::vector<double> angles = {0.0, -0.0, kPi, -kPi, 2.0 * kPi, -2.0 * kPi, 3.0 * kPi};
  for (const double a : {kPi, -kPi}) {
    angles.push_back(std::nextafter(a, 0.0));
    angles.push_back(std::nextafter(a, 10.0 * a));
  }
  Rng rng(9);
  for (int i = 0; i < 20000; ++i) angles.push_back(rng.Uniform(-4.0 * kPi, 4.0 * kPi));
  for (const double a : angles) {
    ASSERT_EQ(Bits(WrapAngle(a)), Bits(DefinitionWrap(a))) << a;
  }
  EXPECT_TRUE(std::isnan(WrapAngle(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace centibug
