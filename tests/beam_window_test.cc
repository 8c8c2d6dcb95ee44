// The beam window of the ray fans (src/world/beam_window.h): its polynomial atan2 stays
// within the stated error bound, and its window holds every beam that the exact angles
// (libm's atan2 and asin) would pick, so the casts see every beam that can touch the disc.
#include "world/beam_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "centibug/random.h"

namespace centibug::internal {
namespace {

TEST(BeamWindowTest, CoarseAtan2IsWithinItsErrorBound) {
  Rng rng(77);
  double worst = 0.0;
  for (int trial = 0; trial < 1000000; ++trial) {
    const double angle = rng.Uniform(-kPi, kPi);
    const double scale = std::pow(10.0, rng.Uniform(-6.0, 6.0));
    const double x = scale * std::cos(angle);
    const double y = scale * std::sin(angle);
    worst = std::max(worst, std::abs(CoarseAtan2(y, x) - std::atan2(y, x)));
  }
  // The axes, the diagonals and the octant boundaries exactly.
  for (int k = 0; k < 8; ++k) {
    const Vec2 u = UnitFromAngle(k * kPi / 4.0);
    for (const double x : {u.x, 0.0 * u.x}) {
      worst = std::max(worst, std::abs(CoarseAtan2(u.y, x) - std::atan2(u.y, x)));
    }
  }
  EXPECT_LT(worst, kCoarseAtanError);
  EXPECT_GT(worst, 0.5 * kCoarseAtanError);  // the bound is the polynomial's, not loose
}

// The beams the exact window picks: asin(radius / dist) either side of atan2(v).
std::vector<bool> ExactWindow(Vec2 v, double radius, double heading, double angle_min,
                              double increment, int last_beam) {
  std::vector<bool> in(static_cast<std::size_t>(last_beam + 1), false);
  const double dist = std::sqrt(NormSquared(v));
  const double half = std::asin(radius / dist);
  const double rel = std::atan2(v.y, v.x) - heading - angle_min;
  ForBeamsCovering(rel, half, increment, last_beam, [&](int first, int final_beam) {
    for (int b = first; b <= final_beam; ++b) in[static_cast<std::size_t>(b)] = true;
  });
  return in;
}

TEST(BeamWindowTest, TheCoarseWindowHoldsTheExactOne) {
  Rng rng(78);
  int picked = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    const int beams = trial % 3 == 0 ? 181 : trial % 3 == 1 ? 360 : 7;
    const double fov = trial % 5 == 0 ? 2.0 * kPi : rng.Uniform(0.1, 2.0 * kPi);
    const double increment = fov / (beams - 1);
    const double angle_min = -0.5 * fov;
    const double heading = rng.Uniform(-kPi, kPi);
    const double dist = rng.Uniform(0.01, 10.0);
    const double radius = dist * rng.Uniform(1e-6, 0.999999);
    const Vec2 v = dist * UnitFromAngle(rng.Uniform(-kPi, kPi));
    const int last = beams - 1;
    const std::vector<bool> exact = ExactWindow(v, radius, heading, angle_min, increment, last);
    std::vector<bool> coarse(exact.size(), false);
    ForBeamsReachingDisc(v, std::sqrt(NormSquared(v)), radius, heading, angle_min, increment,
                         last, [&](int first, int final_beam) {
                           for (int b = first; b <= final_beam; ++b) {
                             coarse[static_cast<std::size_t>(b)] = true;
                           }
                         });
    for (std::size_t b = 0; b < exact.size(); ++b) {
      if (exact[b]) ++picked;
      ASSERT_TRUE(!exact[b] || coarse[b]) << "trial " << trial << " beam " << b;
    }
  }
  EXPECT_GT(picked, 100000);
}

// A heading any number of turns off (never wrapped) picks the same beams: before, only two
// turns either way were tried, so five turns off a disc right ahead was missed.
TEST(BeamWindowTest, AnyNumberOfTurnsOffPicksTheSameBeams) {
  Rng rng(5);
  const double increment = 2.0 * kPi / 359.0;
  const auto window = [&](double rel, double half) {
    std::vector<int> runs;
    ForBeamsCovering(rel, half, increment, 359, [&](int first, int final_beam) {
      runs.push_back(first);
      runs.push_back(final_beam);
    });
    return runs;
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const double rel = rng.Uniform(-kPi, kPi);
    const double half = rng.Uniform(1e-4, 1.0);
    const std::vector<int> wrapped = window(rel, half);
    ASSERT_FALSE(wrapped.empty());
    for (const int turns : {-7, -3, 3, 5, 40}) {
      EXPECT_EQ(window(rel + turns * 2.0 * kPi, half), wrapped) << trial << " " << turns;
    }
  }
}

}  // namespace
}  // namespace centibug::internal
