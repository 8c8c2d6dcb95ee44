// The straight-leg mover's tolerances with drifting odometry (src/planners/common/steering.h:
// SteerTolerances, FacesTarget, SteerTo): off without drift, so noise-free traces keep their bits.
#include <gtest/gtest.h>

#include <vector>

#include "centibug/geometry.h"
#include "centibug/planner.h"
#include "planners/common/steering.h"

namespace centibug::planners {
namespace {

Problem WithDrift(double per_metre) {
  Problem problem;
  problem.chain.odometry.per_metre = per_metre;
  return problem;
}

// The head at the origin facing +x, any turn allowed.
Observation HeadAtOrigin(double heading) {
  Observation observation;
  observation.rakes = {Pose2{{0.0, 0.0}, heading}};
  observation.allowed_turn = TurnLimits(kPi, kPi);
  return observation;
}

TEST(SteerTolerances, OffWithoutDrift) {
  SteerParams params;
  params.arrive_tolerance = 1e-6;
  SteerTolerances(WithDrift(0.0), &params);
  EXPECT_EQ(params.arrive_tolerance, 1e-6);
  EXPECT_EQ(params.lateral_tolerance, 0.0);
}

TEST(SteerTolerances, DriftWidensArrivalAndLetsTinyTurnsBe) {
  SteerParams params;
  params.arrive_tolerance = 1e-6;
  SteerTolerances(WithDrift(0.02), &params);
  EXPECT_EQ(params.arrive_tolerance, kDriftArriveTolerance);
  EXPECT_EQ(params.lateral_tolerance, 0.5 * kDriftArriveTolerance);
  // A wider arrival of the planner's own is kept.
  SteerParams wide;
  wide.arrive_tolerance = 0.02;
  SteerTolerances(WithDrift(0.02), &wide);
  EXPECT_EQ(wide.arrive_tolerance, 0.02);
}

TEST(FacesTarget, ATinyMisalignmentCountsOnlyWithALateralTolerance) {
  const Vec2 target{2.0, 0.0};
  const Observation off = HeadAtOrigin(1e-4);  // 0.2 mm sideways at 2 m
  SteerParams exact;
  SteerParams drifting;
  SteerTolerances(WithDrift(0.02), &drifting);
  EXPECT_FALSE(FacesTarget(off, target, exact));
  EXPECT_TRUE(FacesTarget(off, target, drifting));
  // Sideways by more than the tolerance: turn.
  EXPECT_FALSE(FacesTarget(HeadAtOrigin(0.002), target, drifting));  // 4 mm at 2 m
  // Never a turn of kSmallTurn or more, however close the target.
  EXPECT_FALSE(FacesTarget(HeadAtOrigin(kSmallTurn), Vec2{0.01, 0.0}, drifting));
}

TEST(SteerTo, DrivesOnPastATinyMisalignmentOnlyWithDrift) {
  const std::vector<Vec2> none;
  const KnownPoints known{&none, nullptr, nullptr};
  const Observation off = HeadAtOrigin(1e-4);
  SteerParams exact;
  SteerParams drifting;
  SteerTolerances(WithDrift(0.02), &drifting);
  EXPECT_EQ(SteerTo(off, {2.0, 0.0}, known, exact).command.type, CommandType::kTurn);
  const MoveResult on = SteerTo(off, {2.0, 0.0}, known, drifting);
  EXPECT_EQ(on.state, MoveState::kMoving);
  EXPECT_EQ(on.command.type, CommandType::kForward);
  // Within the drift's arrival: arrived.
  EXPECT_EQ(SteerTo(off, {0.004, 0.0}, known, drifting).state, MoveState::kArrived);
}

}  // namespace
}  // namespace centibug::planners
