// Trailer kinematics (robot.kinematics: trailer): the exact tractrix step against its closed
// form, the chain against an independent fine integration of the N-trailer equations, rigid
// bars, rolling without side slip, the heading-spread joint rule, and jack-knifing when
// backing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "centibug/random.h"
#include "centibug/robot.h"
#include "planners/common/trailer_sweep.h"
#include "robot/trailer.h"

namespace centibug {
namespace {

ChainDef TrailerDef(int rakes = 6) {
  ChainDef def;
  def.rakes = rakes;
  def.kinematics = Kinematics::kTrailer;
  return def;
}

TEST(Tow, MatchesTheClosedFormTractrix) {
  // Leader along +x from the origin; the trailer starts h away at bar angle phi0 to the move.
  const double h = 0.065;
  for (const double phi0 : {0.2, 1.0, 1.5707963267948966, 2.5, -1.2}) {
    SCOPED_TRACE(phi0);
    Pose2 trailer{Vec2{0.0, 0.0} - UnitFromAngle(phi0) * h, phi0};
    Vec2 leader{0.0, 0.0};
    for (int k = 1; k <= 40; ++k) {
      const Vec2 next{0.01 * k, 0.0};
      trailer = robot_detail::Tow(leader, next, trailer, h);
      leader = next;
      const double d = 0.01 * k;
      const double phi = 2.0 * std::atan(std::tan(0.5 * phi0) * std::exp(-d / h));
      EXPECT_NEAR(WrapAngle(trailer.heading - phi), 0.0, 1e-12);
      EXPECT_NEAR(Distance(trailer.position, leader), h, 1e-15);
    }
  }
}

TEST(Tow, PushedStraightBackStaysPutAndReversesExactly) {
  const double h = 0.065;
  // Bar along the move's opposite: a train pushed straight back stays straight.
  const Pose2 behind{{-h, 0.0}, 0.0};
  const Pose2 pushed = robot_detail::Tow({0.0, 0.0}, {-0.01, 0.0}, behind, h);
  EXPECT_NEAR(pushed.heading, 0.0, 1e-15);
  EXPECT_NEAR(pushed.position.x, -h - 0.01, 1e-15);
  // Towing back along the same straight line undoes a tow (the tractrix is reversible).
  const Pose2 start{{-0.05, -0.04}, AngleOf(Vec2{0.05, 0.04})};
  const Pose2 there = robot_detail::Tow({0.0, 0.0}, {0.03, 0.0}, start, Norm(Vec2{0.05, 0.04}));
  const Pose2 back = robot_detail::Tow({0.03, 0.0}, {0.0, 0.0}, there, Norm(Vec2{0.05, 0.04}));
  EXPECT_NEAR(Distance(back.position, start.position), 0.0, 1e-14);
}

// The N-trailer equations integrated independently (explicit Euler on the leader's velocity,
// 10 um steps): trailer i's centre moves along its heading at the speed of its leader's
// centre projected on it, and turns at the leader's normal speed over h.
std::vector<Pose2> IntegrateTrain(std::vector<Pose2> train, double head_heading, double distance,
                                  double h) {
  const double ds = 1e-5;
  const Vec2 u = UnitFromAngle(head_heading);
  for (double s = 0.0; s < distance - 0.5 * ds; s += ds) {
    Vec2 leader_velocity = u;  // the head's, per metre it drives
    train.front().position = train.front().position + u * ds;
    for (std::size_t i = 1; i < train.size(); ++i) {
      const Vec2 along = UnitFromAngle(train[i].heading);
      const Vec2 normal{-along.y, along.x};
      const double speed = Dot(leader_velocity, along);
      const double turn = Dot(leader_velocity, normal) / h;
      train[i].position = train[i].position + along * (speed * ds);
      train[i].heading += turn * ds;
      leader_velocity = along * speed;
    }
  }
  return train;
}

TEST(TrailerChain, AgreesWithAnIndependentIntegrationRoundACorner) {
  const ChainDef def = TrailerDef();
  Chain chain(def, Pose2{{0.0, 0.0}, kPi / 2.0});
  ASSERT_NEAR(chain.Turn(-kPi / 2.0), -kPi / 2.0, 1e-15);  // a straight chain: the whole limit
  const std::vector<Pose2> start = chain.RakePoses();
  for (int k = 0; k < 50; ++k) chain.Forward(0.01);
  const std::vector<Pose2> reference = IntegrateTrain(start, 0.0, 0.5, def.hitch_spacing);
  double worst = 0.0;
  for (int i = 0; i < chain.size(); ++i) {
    worst = std::max(worst, Distance(chain.RakePose(i).position, reference[i].position));
  }
  // Euler at 10 um is itself first order: about 1e-5 m here; the 1 mm sub-steps add less.
  RecordProperty("worst_distance_to_reference_m", std::to_string(worst));
  EXPECT_LT(worst, 1e-4);
  // The tail cut the corner: it left the head's path (the y axis, then the x axis) by
  // several centimetres, as TrailerCornerCut says a planner must allow for.
  const double cut = planners::TrailerCornerCut(def);
  RecordProperty("corner_cut_m", std::to_string(cut));
  EXPECT_GT(cut, 0.05);
  EXPECT_LT(cut, 0.1);
}

TEST(TrailerChain, BarsStayRigidAndTrailersRollWithoutSideSlip) {
  const ChainDef def = TrailerDef();
  Chain chain(def, Pose2{{1.0, 2.0}, 0.3});
  chain.RecordMidMove(true);
  Rng rng(7);
  double worst_bar = 0.0;
  double worst_slip = 0.0;
  for (int k = 0; k < 600; ++k) {
    if (rng.Uniform(0.0, 1.0) < 0.3) {
      chain.Turn(rng.Uniform(-0.05, 0.05));
      continue;
    }
    std::vector<Pose2> before = chain.RakePoses();
    chain.Forward(0.01);
    ASSERT_EQ(chain.MidMove().size(), 3u);  // every 3 of the 10 sub-steps, neither end
    std::vector<std::vector<Pose2>> stages;
    for (const MidMovePoses& mid : chain.MidMove()) stages.push_back(mid.rakes);
    stages.push_back(chain.RakePoses());
    for (const std::vector<Pose2>& after : stages) {
      for (int i = 1; i < chain.size(); ++i) {
        const auto k_i = static_cast<std::size_t>(i);
        worst_bar = std::max(worst_bar, std::abs(Distance(after[k_i].position,
                                                          after[k_i - 1].position) -
                                                 def.hitch_spacing));
        // Side slip: the displacement across the mean heading of the two ends.
        const Vec2 move = after[k_i].position - before[k_i].position;
        const double mean = before[k_i].heading +
                            0.5 * WrapAngle(after[k_i].heading - before[k_i].heading);
        worst_slip = std::max(worst_slip, std::abs(Cross(UnitFromAngle(mean), move)));
      }
      before = after;
    }
  }
  RecordProperty("worst_slip_m", std::to_string(worst_slip));
  EXPECT_LT(worst_bar, 1e-12);
  EXPECT_LT(worst_slip, 1e-6);  // 2.5 mm between the simulator's swept-test poses
}

TEST(TrailerChain, HeadingSpreadNeverPassesTheJointLimitDrivingForward) {
  ChainDef def = TrailerDef();
  def.max_joint_angle = 1.0;
  Chain chain(def, Pose2{{0.0, 0.0}, 0.0});
  Rng rng(11);
  for (int k = 0; k < 2000; ++k) {
    const int sign = rng.Uniform(0.0, 1.0) < 0.5 ? -1 : 1;
    const double allowed = chain.AllowedTurn(sign);
    if (rng.Uniform(0.0, 1.0) < 0.4) {
      chain.Turn(sign * std::min(allowed, 0.05));
    } else {
      chain.Forward(0.01);
    }
    const double spread = robot_detail::HeadingSpread(chain.RakePoses());
    ASSERT_LE(spread, def.max_joint_angle + 1e-12) << "at move " << k;
    for (int i = 1; i < chain.size(); ++i) {
      ASSERT_LE(std::abs(chain.JointAngle(i)), def.max_joint_angle + 1e-12);
    }
  }
  // A straight chain may turn by the whole limit, as under follow_the_leader.
  Chain straight(def, Pose2{{0.0, 0.0}, 0.0});
  EXPECT_NEAR(straight.AllowedTurn(+1), 1.0, 1e-15);
  EXPECT_NEAR(straight.AllowedTurn(-1), 1.0, 1e-15);
}

TEST(TrailerChain, BackingABentTrainJackKnifesWhereTheTractrixSays) {
  // Two rakes, the trailer at joint angle j0 behind a head whose path runs straight back:
  // pushed, tan(j / 2) grows as exp(d / h), so it reaches the limit after
  // d = h ln(tan(limit / 2) / tan(j0 / 2)).
  ChainDef def = TrailerDef(2);
  const double h = def.hitch_spacing;
  const double j0 = 0.3;
  const Pose2 head{{0.0, 0.0}, 0.0};
  const Pose2 trailer{head.position - UnitFromAngle(-j0) * h, -j0};
  Chain chain(def, {head, trailer}, 1.0);
  double backed = 0.0;
  bool jackknifed = false;
  for (int k = 0; k < 100 && !jackknifed; ++k) {
    const ReverseMotion motion = chain.Reverse(0.01, 0.05);
    EXPECT_EQ(motion.turned, 0.0);
    backed += motion.moved;
    jackknifed = motion.jackknife;
  }
  ASSERT_TRUE(jackknifed);
  const double expected = h * std::log(std::tan(def.max_joint_angle / 2.0) / std::tan(j0 / 2.0));
  EXPECT_NEAR(backed, expected, 1e-6);
  EXPECT_NEAR(std::abs(chain.JointAngle(1)), def.max_joint_angle, 1e-6);
  // Once there, it backs no further.
  const ReverseMotion stuck = chain.Reverse(0.01, 0.05);
  EXPECT_TRUE(stuck.jackknife);
  EXPECT_LT(stuck.moved, 1e-9);
}

TEST(TrailerChain, AStraightTrainBacksAlongItsStraightPath) {
  Chain chain(TrailerDef(), Pose2{{0.0, 0.0}, 0.0});
  for (int k = 0; k < 30; ++k) chain.Forward(0.01);
  for (int k = 0; k < 30; ++k) {
    const ReverseMotion motion = chain.Reverse(0.01, 0.05);
    EXPECT_FALSE(motion.jackknife);
    EXPECT_NEAR(motion.moved, 0.01, 1e-12);
  }
  EXPECT_NEAR(chain.Head().position.x, 0.0, 1e-12);
  EXPECT_NEAR(robot_detail::HeadingSpread(chain.RakePoses()), 0.0, 1e-12);
}

TEST(TrailerChain, PosesConstructorNeedsTheTrailerModelAndOnePosePerRake) {
  ChainDef leader;
  EXPECT_THROW(Chain(leader, std::vector<Pose2>(6)), std::invalid_argument);
  EXPECT_THROW(Chain(TrailerDef(), std::vector<Pose2>(5)), std::invalid_argument);
  EXPECT_STREQ(KinematicsName(Kinematics::kTrailer), "trailer");
  EXPECT_STREQ(KinematicsName(Kinematics::kFollowTheLeader), "follow_the_leader");
}

}  // namespace
}  // namespace centibug

namespace centibug {
namespace {

TEST(TrailerChain, BackingAlongItsOwnPathRetracesAShortWayAndJackKnifesALongOne) {
  // The tractrix is reversible: backed along exactly the path its head drove, a train passes
  // back through the poses it had, but unstably: the sub-steps' 1e-5 m error grows as e^(d/h)
  // per link while backing, so a short way is retraced and a long one jack-knifes, as a real
  // train does from its own small deviations.
  const auto drive = [](Chain& chain, Rng& rng, int moves) {
    for (int k = 0; k < moves; ++k) {
      if (rng.Uniform(0.0, 1.0) < 0.3) {
        const int sign = rng.Uniform(0.0, 1.0) < 0.5 ? -1 : 1;
        chain.Turn(sign * std::min(chain.AllowedTurn(sign), 0.05));
      } else {
        chain.Forward(0.01);
      }
    }
  };
  const auto back_to = [](Chain& chain, double odometer) {
    int jackknifes = 0;
    for (int k = 0; k < 5000 && chain.ReversibleDistance() > odometer + 1e-9; ++k) {
      const ReverseMotion motion =
          chain.Reverse(std::min(0.01, chain.ReversibleDistance() - odometer), 0.05);
      if (motion.jackknife) ++jackknifes;
      if (motion.moved == 0.0 && motion.turned == 0.0) break;
    }
    return jackknifes;
  };
  Rng rng(5);
  Chain chain(TrailerDef(), Pose2{{0.0, 0.0}, 0.0});
  drive(chain, rng, 60);
  const double odometer = chain.ReversibleDistance();
  const std::vector<Pose2> start = chain.RakePoses();
  drive(chain, rng, 30);  // about 0.2 m with turns
  EXPECT_EQ(back_to(chain, odometer), 0);
  double worst = 0.0;
  const std::vector<Pose2> back = chain.RakePoses();
  for (std::size_t i = 0; i < back.size(); ++i) {
    worst = std::max(worst, Distance(back[i].position, start[i].position));
  }
  RecordProperty("short_retrace_error_m", std::to_string(worst));
  EXPECT_LT(worst, 1e-3);
  drive(chain, rng, 300);  // about 2 m
  EXPECT_GT(back_to(chain, odometer), 0);
}

}  // namespace
}  // namespace centibug
