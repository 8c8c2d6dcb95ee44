// Chain kinematics: follow-the-leader exactness with rigid hitches, joint limits, reversing
// within the turn rate, dimensions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

#include "centibug/random.h"
#include "centibug/robot.h"

namespace centibug {
namespace {

// Closest point of the polyline to p: distance [m] and arc length [m] of that point.
struct Projection {
  double distance = std::numeric_limits<double>::infinity();
  double arc = 0.0;
};

Projection Project(const std::vector<Vec2>& line, Vec2 p) {
  Projection best;
  double arc = 0.0;
  for (std::size_t k = 0; k + 1 < line.size(); ++k) {
    const Vec2 a = line[k];
    const Vec2 d = line[k + 1] - a;
    const double len2 = Dot(d, d);
    const double f = len2 > 0.0 ? std::clamp(Dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
    const double dist = std::hypot(p.x - (a.x + d.x * f), p.y - (a.y + d.y * f));
    if (dist < best.distance) best = {dist, arc + f * std::sqrt(len2)};
    arc += std::sqrt(len2);
  }
  return best;
}

// How far a joint may pass its limit by rounding [rad]. A rigid hitch next to a corner of
// about 90 degrees is a singular place (the follower's place moves with the square root of
// its predecessor's), so rounding errors of 1e-16 m there move joints by about 1e-8 rad.
constexpr double kJointTolerance = 1e-6;

ChainDef SixRakes() {
  ChainDef def;
  def.rakes = 6;
  def.hitch_spacing = 0.065;
  def.max_joint_angle = kPi / 2.0;
  return def;
}

// Head positions as a polyline, starting with the initial straight chain (tail -> head).
struct Recorder {
  std::vector<Vec2> head_path;
  explicit Recorder(const Chain& chain) {
    head_path.push_back(chain.RakePose(chain.size() - 1).position);
    head_path.push_back(chain.Head().position);
  }
  void Record(const Chain& chain) { head_path.push_back(chain.Head().position); }
};

// Drives forward in small steps (as the simulator does), recording head positions.
void DriveForward(Chain& chain, Recorder& recorder, double distance, double step) {
  for (double done = 0.0; done < distance - 1e-15;) {
    done += chain.Forward(std::min(step, distance - done));
    recorder.Record(chain);
  }
}

// Every centre on the recorded head path, behind its predecessor, at a straight distance of
// one hitch spacing (a rigid hitch), and no nearer point of the path between them at that
// distance (the first one walking back).
void ExpectOnPathAndSpaced(const Chain& chain, const Recorder& recorder) {
  const double h = chain.def().hitch_spacing;
  double previous_arc = 0.0;
  for (int i = 0; i < chain.size(); ++i) {
    const Projection p = Project(recorder.head_path, chain.RakePose(i).position);
    EXPECT_LT(p.distance, 1e-9) << "rake " << i;
    if (i > 0) {
      const Vec2 ahead = chain.RakePose(i - 1).position;
      EXPECT_NEAR(Distance(ahead, chain.RakePose(i).position), h, 1e-9) << "rake " << i;
      EXPECT_GE(previous_arc - p.arc, h - 1e-9) << "rake " << i;  // chord <= arc
    }
    previous_arc = p.arc;
  }
}

// Backs up by `distance` as the simulator does (turns of at most 0.05 rad where the head
// must face along its path again); returns the distance made, and the turning it took.
struct Backed {
  double moved = 0.0;
  double turned = 0.0;
  int steps = 0;
};
Backed BackUp(Chain& chain, double distance, double step = 0.01) {
  Backed backed;
  for (int k = 0; k < 100000 && backed.moved < distance - 1e-15; ++k) {
    const ReverseMotion motion = chain.Reverse(std::min(step, distance - backed.moved), 0.05);
    if (motion.moved == 0.0 && motion.turned == 0.0) break;
    EXPECT_LE(std::abs(motion.turned), 0.05);
    backed.moved += motion.moved;
    backed.turned += std::abs(motion.turned);
    ++backed.steps;
  }
  return backed;
}

TEST(RakeTest, Dimensions) {
  RakeDef rake;
  rake.front = 0.03;
  rake.rear = 0.01;
  rake.width = 0.06;
  rake.lambda = 1.2;
  EXPECT_DOUBLE_EQ(RakeLength(rake), 0.04);
  // Half diagonal of a 0.04 x 0.06 rectangle = 0.5 * sqrt(0.0052), times lambda.
  EXPECT_NEAR(VirtualRadius(rake), 1.2 * 0.5 * 0.072111025509279782, 1e-15);
  EXPECT_NEAR(AxleToCenter(rake), 0.01, 1e-15);
  ChainDef def = SixRakes();
  EXPECT_NEAR(ChainLength(def), 5 * 0.065, 1e-15);
  def.rakes = 1;
  EXPECT_EQ(ChainLength(def), 0.0);
}

TEST(PathTest, StraightRunsStaySmallAndTruncate) {
  Path path;
  path.Append({0.0, 0.0});
  for (int k = 1; k <= 100; ++k) path.Append({0.01 * k, 0.0});
  EXPECT_EQ(path.points().size(), 2u);
  EXPECT_NEAR(path.Length(), 1.0, 1e-12);
  path.Append({1.0, 0.0});  // duplicate: dropped
  path.Append({1.0, 1.0});  // a corner: kept
  path.Append({0.5, 1.0});  // another corner
  ASSERT_EQ(path.points().size(), 4u);
  EXPECT_NEAR(path.Length(), 2.5, 1e-12);
  EXPECT_NEAR(path.PointAt(1.5).x, 1.0, 1e-12);
  EXPECT_NEAR(path.PointAt(1.5).y, 0.5, 1e-12);
  EXPECT_NEAR(path.PointAt(-1.0).x, 0.0, 0.0);
  EXPECT_NEAR(path.PointAt(9.0).x, 0.5, 1e-15);
  // At the corner (s = 1) the tangent is that of the segment leaving it.
  EXPECT_NEAR(path.TangentAt(1.0).y, 1.0, 1e-12);
  EXPECT_NEAR(path.TangentAt(0.5).x, 1.0, 1e-12);
  path.TruncateAt(1.25);
  ASSERT_EQ(path.points().size(), 3u);
  EXPECT_NEAR(path.Length(), 1.25, 1e-12);
  EXPECT_NEAR(path.points().back().y, 0.25, 1e-12);
}

TEST(ChainTest, StartsStraight) {
  const Chain chain(SixRakes(), {{1.0, 2.0}, kPi / 2.0});
  for (int i = 0; i < chain.size(); ++i) {
    const Pose2 pose = chain.RakePose(i);
    EXPECT_NEAR(pose.position.x, 1.0, 1e-12);
    EXPECT_NEAR(pose.position.y, 2.0 - 0.065 * i, 1e-12);
    EXPECT_NEAR(pose.heading, kPi / 2.0, 1e-12);
  }
  EXPECT_NEAR(chain.ReversibleDistance(), 0.0, 1e-12);
  EXPECT_NEAR(chain.JointAngle(0), 0.0, 1e-12);
}

TEST(ChainTest, FollowersStayOnTheHeadPath) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.3});
  Recorder recorder(chain);
  const double turns[] = {0.4, -0.9, 1.2, 0.5, -1.5, 0.7};
  const double runs[] = {0.3, 0.05, 0.5, 0.2, 0.12, 0.9};
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(chain.Turn(turns[k]), turns[k], 1e-15) << "turn " << k;
    ExpectOnPathAndSpaced(chain, recorder);
    DriveForward(chain, recorder, runs[k], 0.01);
    ExpectOnPathAndSpaced(chain, recorder);
  }
  EXPECT_NEAR(chain.s(), ChainLength(chain.def()) + 2.07, 1e-9);
}

// Largest |joint angle| over every joint of the chain, the head's included [rad].
double MaxJoint(const Chain& chain) {
  double worst = 0.0;
  for (int i = 0; i < chain.size(); ++i) worst = std::max(worst, std::abs(chain.JointAngle(i)));
  return worst;
}

// Drives forward by `distance` in steps of at most `step`, returning the largest joint seen
// after every step.
double DriveCheckingJoints(Chain& chain, double distance, double step) {
  double worst = MaxJoint(chain);
  for (double done = 0.0; done < distance - 1e-15;) {
    done += chain.Forward(std::min(step, distance - done));
    worst = std::max(worst, MaxJoint(chain));
  }
  return worst;
}

TEST(ChainTest, JointLimitClampsTurns) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  const double omega = chain.def().max_joint_angle;
  EXPECT_NEAR(chain.AllowedTurn(+1), omega, 1e-12);
  EXPECT_NEAR(chain.Turn(3.0), omega, 1e-12);
  EXPECT_NEAR(chain.JointAngle(0), omega, 1e-12);
  EXPECT_NEAR(chain.AllowedTurn(+1), 0.0, 1e-12);
  EXPECT_EQ(chain.Turn(0.2), 0.0);
  EXPECT_NEAR(chain.AllowedTurn(-1), 2.0 * omega, 1e-12);
  EXPECT_NEAR(chain.Turn(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(chain.JointAngle(0), omega - 0.5, 1e-12);
}

// The largest leap [m] of a follower while the head moves from arc a to arc b of the path:
// 0 when every follower slides. Halves the move while some follower moves more than 0.2 mm;
// a follower that slides, even at the square root or a higher root of the head's motion
// (next to a right-angle corner), moves less than that over 1e-15 m, a leap does not.
double LeapBetween(const Chain& chain, double a, double b, const std::vector<Pose2>& at_a,
                   const std::vector<Pose2>& at_b) {
  double worst = 0.0;
  for (std::size_t i = 1; i < at_a.size(); ++i) {
    worst = std::max(worst, Distance(at_a[i].position, at_b[i].position));
  }
  if (worst < 2e-4) return 0.0;
  if (b - a < 1e-15) return worst;
  const double mid = 0.5 * (a + b);
  const std::vector<Pose2> at_mid = chain.RakePosesAt(mid, 0.0);
  return std::max(LeapBetween(chain, a, mid, at_a, at_mid), LeapBetween(chain, mid, b, at_mid, at_b));
}

// The largest follower leap while `chain` drives `distance` [m] straight on in steps of `step`.
double LargestLeap(Chain chain, double distance, double step) {
  double worst = 0.0;
  for (double done = 0.0; done < distance - 1e-15;) {
    const double from = chain.s();
    done += chain.Forward(std::min(step, distance - done));
    worst = std::max(worst, LeapBetween(chain, from, chain.s(), chain.RakePosesAt(from, 0.0),
                                        chain.RakePosesAt(chain.s(), 0.0)));
  }
  return worst;
}

// From one limit of a 90-degree joint to the other is a turn of pi, in turn-rate steps: the
// heading then differs from where the turn began by pi, which wraps to -pi; it must not count
// as no turn at all (pointbug on indoor-1-0 turned 0.022 rad past the limit so).
TEST(ChainTest, AFullRangeTurnOfPiStopsAtTheLimit) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  chain.Turn(kPi / 2.0);
  double made = 0.0;
  for (int k = 0; k < 80; ++k) made += chain.Turn(-0.05);
  EXPECT_NEAR(made, -kPi, 1e-12);
  EXPECT_NEAR(chain.JointAngle(0), -kPi / 2.0, 1e-12);
  EXPECT_EQ(chain.AllowedTurn(-1), 0.0);
  EXPECT_EQ(chain.Turn(-0.05), 0.0);
}

TEST(ChainTest, FollowerJointsLimitTurnsAfterACorner) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  const double omega = chain.def().max_joint_angle;
  const double h = chain.def().hitch_spacing;
  chain.Turn(omega);
  chain.Forward(0.016);
  // The head's joint alone has room left (its chord to rake 1 already leans into the turn),
  // but any further turn that way would, driving on, bend the joint between the chord
  // straddling both corners and the chord behind the first one past the limit.
  EXPECT_LT(chain.JointAngle(0), omega - 0.2);
  EXPECT_NEAR(chain.AllowedTurn(+1), 0.0, kJointTolerance);
  EXPECT_NEAR(chain.Turn(0.1), 0.0, kJointTolerance);
  // Turning back, the head's joint alone would allow more than omega + 0.5; but past a right
  // angle to the 16 mm just driven, rake 1 would leap back along the path once the head is
  // one hitch along (the segment behind the corner heads back into the hitch's circle), so
  // the turn stops at the right angle.
  EXPECT_GT(omega + chain.JointAngle(0), omega + 0.5);
  EXPECT_NEAR(chain.AllowedTurn(-1), kPi / 2.0, 1e-7) << chain.AllowedTurn(-1) - kPi / 2.0;
  ChainDef unlimited = SixRakes();
  unlimited.max_joint_angle = kPi;
  const auto twin_turned = [&](double turn) {  // the same drive without a joint limit
    Chain twin(unlimited, {{0.0, 0.0}, 0.0});
    twin.Turn(omega);
    twin.Forward(0.016);
    twin.Turn(turn);
    return twin;
  };
  EXPECT_GT(LargestLeap(twin_turned(-kPi / 2.0 - 0.05), 1.5 * h, 0.01), 3e-3);
  EXPECT_EQ(LargestLeap(twin_turned(-kPi / 2.0 + 0.01), 1.5 * h, 0.01), 0.0);
  // While rake 1 is still before the corner, no turn that way fits (rake 2 then sits next
  // to the right-angle corner, the singular place: a few microradians are rounding).
  chain.Forward(h - 0.016 - 1e-4);
  EXPECT_NEAR(chain.AllowedTurn(+1), 0.0, 10.0 * kJointTolerance);
  // Once the head and the next two rakes are on the new leg, the head's room decides.
  chain.Forward(h + 2e-4);
  EXPECT_NEAR(chain.AllowedTurn(+1), omega, 1e-12);
}

double HardZigZag(const ChainDef& def, int (*pattern)(int)) {
  Chain chain(def, {{0.0, 0.0}, 0.4});
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    chain.Turn(pattern(k) * 3.0);
    worst = std::max(worst, MaxJoint(chain));
    worst = std::max(worst, DriveCheckingJoints(chain, 0.016, 0.01));
  }
  // Drive the last corners down the whole chain.
  return std::max(worst, DriveCheckingJoints(chain, ChainLength(def) + 0.1, 0.01));
}

TEST(ChainTest, HardZigZagKeepsEveryJointWithinTheLimit) {
  int (*const patterns[])(int) = {
      [](int) { return 1; },                             // always the same way
      [](int k) { return k % 2 == 0 ? 1 : -1; },         // alternating
      [](int k) { return (k / 5) % 2 == 0 ? 1 : -1; },   // blocks of five
      [](int k) { return (k / 3) % 3 == 0 ? -1 : 1; }};  // uneven blocks
  for (const double omega : {kPi / 2.0, kPi / 4.0, DegToRad(80.0)}) {
    for (const int rakes : {2, 3, 6, 12}) {
      ChainDef def = SixRakes();
      def.rakes = rakes;
      def.max_joint_angle = omega;
      for (std::size_t p = 0; p < std::size(patterns); ++p) {
        const double worst = HardZigZag(def, patterns[p]);
        EXPECT_LE(worst, omega + kJointTolerance) << "omega " << omega << " rakes " << rakes << " p " << p;
        // The test did bend the chain hard.
        EXPECT_GT(worst, 0.99 * omega) << "omega " << omega << " rakes " << rakes << " p " << p;
      }
    }
  }
}

TEST(ChainTest, RandomTurnsDrivesAndReversesKeepEveryJointWithinTheLimit) {
  ChainDef def = SixRakes();
  Rng rng(7);
  for (int run = 0; run < 20; ++run) {
    def.rakes = 2 + static_cast<int>(rng.Uniform(0.0, 9.0));
    def.max_joint_angle = rng.Uniform(0.2, kPi / 2.0);  // the range a rigid hitch can pull
    Chain chain(def, {{0.0, 0.0}, rng.Uniform(-kPi, kPi)});
    double worst = 0.0;
    for (int k = 0; k < 150; ++k) {
      const double action = rng.Uniform();
      if (action < 0.5) {
        chain.Turn(rng.Uniform(-3.0, 3.0));
        worst = std::max(worst, MaxJoint(chain));
      } else if (action < 0.9) {
        worst = std::max(worst, DriveCheckingJoints(chain, rng.Uniform(0.0, 0.08), 0.002));
      } else {
        BackUp(chain, rng.Uniform(0.0, 0.1));
        worst = std::max(worst, MaxJoint(chain));
      }
    }
    worst = std::max(worst, DriveCheckingJoints(chain, ChainLength(def) + 0.1, 0.002));
    EXPECT_LE(worst, def.max_joint_angle + kJointTolerance) << "run " << run;
  }
}

// Largest joint seen [rad] while driving `distance` on in steps of `step`, on a copy.
double MaxJointDrivingOn(Chain chain, double distance, double step) {
  return DriveCheckingJoints(chain, distance, step);
}

TEST(ChainTest, AllowedTurnIsTheLargestThatFits) {
  // Two chains driven alike: `limited` by the joint limit, `free` without one, so that
  // `free` can try a turn slightly larger than the allowed one.
  ChainDef def = SixRakes();
  ChainDef unlimited = def;
  unlimited.max_joint_angle = kPi;
  const double omega = def.max_joint_angle;
  const double h = def.hitch_spacing;
  Chain limited(def, {{0.0, 0.0}, 0.0});
  Chain free(unlimited, {{0.0, 0.0}, 0.0});
  Rng rng(11);
  int follower_limited = 0;
  int tried = 0;
  int exceeded = 0;
  for (int k = 0; k < 70; ++k) {
    if (rng.Uniform() < 0.5) {
      free.Turn(limited.Turn(rng.Uniform(-3.0, 3.0)));
    } else {
      const double distance = rng.Uniform(0.0, 0.05);
      limited.Forward(distance);
      free.Forward(distance);
    }
    for (const int sign : {+1, -1}) {
      const double allowed = limited.AllowedTurn(sign);
      const double head_room = omega - sign * limited.JointAngle(1);
      if (allowed < head_room - 1e-6) ++follower_limited;
      // Within 1.1 h of driving, the head's joint and the next one have passed every
      // configuration the new heading can bring (the joints further back repeat them).
      Chain just_fits = free;
      just_fits.Turn(sign * allowed);
      EXPECT_LE(MaxJointDrivingOn(just_fits, 2.1 * h, 1e-4), omega + kJointTolerance)
          << "step " << k << " sign " << sign;
      EXPECT_EQ(LargestLeap(just_fits, 1.1 * h, 0.01), 0.0) << "step " << k << " sign " << sign;
      const double more = allowed + 0.05;
      if (more > 2.0 * omega) continue;
      Chain too_far = free;
      too_far.Turn(sign * more / 2.0);
      too_far.Turn(sign * more / 2.0);
      // The worst moment can be a sharp peak as a rake passes a corner, and a turn can
      // overshoot by a hair only (e.g. when a rake is about to pass a corner that ends a
      // full-limit turn): the sampled drive may come within its resolution (about
      // omega / h * step) of the limit, most of the time it exceeds it.
      // Or, on the way to it, the turn would pass a heading from which a follower would leap
      // along the path instead of sliding (the other reason a turn is refused: the head could
      // stop there).
      const double worst = MaxJointDrivingOn(too_far, 1.1 * h, 2e-5);
      bool leaps = false;
      for (int step = 1; step <= 50 && !leaps; ++step) {
        Chain on_the_way = free;
        on_the_way.Turn(sign * (allowed + 0.001 * step));
        leaps = LargestLeap(on_the_way, 1.1 * h, 0.01) > 0.0;
      }
      EXPECT_TRUE(worst > omega - 1e-3 || leaps) << "step " << k << " sign " << sign;
      ++tried;
      if (worst > omega || leaps) ++exceeded;
    }
  }
  EXPECT_GT(follower_limited, 20);  // the followers, not just the head, set many limits
  EXPECT_GT(exceeded, 0.8 * tried);
}

TEST(ChainTest, PartialTurnsBetweenShortDrivesKeepEveryJointWithinTheLimit) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  const double omega = chain.def().max_joint_angle;
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double want = (k / 7) % 2 == 0 ? 0.3 : -0.45;
    chain.Turn(want);
    worst = std::max(worst, MaxJoint(chain));
    EXPECT_EQ(chain.JointAngle(0), chain.JointAngle(1));
    worst = std::max(worst, DriveCheckingJoints(chain, 0.016, 0.004));
  }
  EXPECT_LE(worst, omega + kJointTolerance);
  EXPECT_GT(worst, 1.0);  // the test did bend the joints hard
}

// Creep-and-turn, as the planners drive round tight places: turns in place in turn-rate
// steps (often stopped part-way), then one or a few 1 cm steps, and now and then a reverse.
// No follower ever leaps along the path (before the leap rule, every one of these runs had
// leaps of up to 5.7 cm where the head's path doubled back within a hitch).
TEST(ChainTest, CreepAndTurnNeverMakesAFollowerLeap) {
  Rng rng(3);
  for (int run = 0; run < 12; ++run) {
    ChainDef def = SixRakes();
    def.max_joint_angle = run % 2 == 0 ? kPi / 2.0 : rng.Uniform(0.3, kPi / 2.0);
    Chain chain(def, {{0.0, 0.0}, 0.0});
    double worst = 0.0;
    for (int leg = 0; leg < 120; ++leg) {
      const double sign = rng.Uniform() < 0.5 ? 1.0 : -1.0;
      const int turns = static_cast<int>(rng.Uniform(0.0, 40.0));
      for (int k = 0; k < turns; ++k) chain.Turn(sign * 0.05);
      if (rng.Uniform() < 0.1) BackUp(chain, rng.Uniform(0.0, 0.05));
      const int steps = 1 + static_cast<int>(rng.Uniform(0.0, rng.Uniform() < 0.7 ? 2.0 : 20.0));
      for (int k = 0; k < steps; ++k) {
        const double from = chain.s();
        chain.Forward(0.01);
        worst = std::max(worst, LeapBetween(chain, from, chain.s(), chain.RakePosesAt(from, 0.0),
                                            chain.RakePosesAt(chain.s(), 0.0)));
      }
    }
    EXPECT_EQ(worst, 0.0) << "run " << run;
  }
}

// A reverse may stop a rounding error past a vertex of the path (5e-17 m on full.yaml's
// random-32-32-10-359 x csb): the walk back from the head then met that vertex at the head's
// own place, a segment of no length, and took its direction as the path's. The turn after
// it was let into headings from which rake 1 leapt 2.8 cm. The same moves as that run: turn
// left until the joint stops it, 4 cm, right again, 3 cm, left, back 3 cm, 3 cm again, back
// 3 cm, then every turn right the rule allows, and drive.
TEST(ChainTest, ATurnAfterBackingToAVertexNeverMakesAFollowerLeap) {
  Chain chain(SixRakes(), {{4.5, 1.5}, 1.8849555921538736});
  const auto turn = [&](double by) {
    while (std::abs(chain.Turn(by)) > 0.0) {
    }
  };
  const auto drive = [&](double distance) {
    double worst = 0.0;
    for (int k = 0; k < static_cast<int>(std::lround(distance / 0.01)); ++k) {
      const double from = chain.s();
      chain.Forward(0.01);
      worst = std::max(worst, LeapBetween(chain, from, chain.s(), chain.RakePosesAt(from, 0.0),
                                          chain.RakePosesAt(chain.s(), 0.0)));
    }
    return worst;
  };
  turn(0.05);
  EXPECT_EQ(drive(0.04), 0.0);
  turn(-0.05);
  EXPECT_EQ(drive(0.03), 0.0);
  const double vertex = chain.path().arcs()[2];
  turn(0.05);
  EXPECT_NEAR(BackUp(chain, 0.03).moved, 0.03, 1e-12);
  EXPECT_EQ(drive(0.03), 0.0);
  EXPECT_NEAR(BackUp(chain, 0.03).moved, 0.03, 1e-12);
  // The case in point: the head a rounding error past the vertex, not at it.
  EXPECT_GT(chain.s(), vertex);
  EXPECT_NEAR(chain.s(), vertex, 1e-15);
  for (int steps = 1; steps <= 12; ++steps) {
    Chain turned = chain;
    for (int k = 0; k < steps; ++k) turned.Turn(-0.05);
    Chain driven = turned;
    EXPECT_EQ(LargestLeap(driven, 0.12, 0.01), 0.0)
        << "after " << steps << " turn steps, turned to " << turned.Head().heading;
  }
}

TEST(ChainTest, ReverseRetracesExactly) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  chain.Forward(0.4);
  chain.Turn(0.8);
  chain.Forward(0.1);
  const std::vector<Pose2> before = chain.RakePoses();
  const double s_before = chain.s();
  for (int k = 0; k < 10; ++k) chain.Forward(0.01);
  chain.Turn(-0.3);
  chain.Forward(0.05);
  // Back along the last 0.05 m, turn back by 0.3 rad at that corner (6 steps of at most
  // 0.05 rad), then on along the straight 0.1 m.
  const Backed backed = BackUp(chain, 0.15);
  EXPECT_NEAR(backed.moved, 0.15, 1e-15);
  EXPECT_NEAR(backed.turned, 0.3, 1e-12);
  EXPECT_EQ(backed.steps, 5 + 6 + 10);
  EXPECT_NEAR(chain.s(), s_before, 1e-12);
  const std::vector<Pose2> after = chain.RakePoses();
  for (int i = 0; i < chain.size(); ++i) {
    EXPECT_NEAR(after[i].position.x, before[i].position.x, 1e-12) << "rake " << i;
    EXPECT_NEAR(after[i].position.y, before[i].position.y, 1e-12) << "rake " << i;
    EXPECT_NEAR(WrapAngle(after[i].heading - before[i].heading), 0.0, 1e-12) << "rake " << i;
  }
  // Cannot back beyond the start of the path: the tail stops at the initial tail position.
  const double reversible = chain.ReversibleDistance();
  EXPECT_NEAR(reversible, 0.5, 1e-12);
  const Backed all = BackUp(chain, 10.0, 0.2);
  EXPECT_NEAR(all.moved, reversible, 1e-12);
  EXPECT_NEAR(all.turned, 0.8, 1e-12);
  EXPECT_NEAR(chain.ReversibleDistance(), 0.0, 1e-12);
  const ReverseMotion none = chain.Reverse(1.0, 0.05);
  EXPECT_EQ(none.moved, 0.0);
  EXPECT_EQ(none.turned, 0.0);
  EXPECT_NEAR(chain.Head().position.x, 0.0, 1e-12);
  EXPECT_NEAR(chain.Head().position.y, 0.0, 1e-12);
  EXPECT_NEAR(chain.RakePose(5).position.x, -0.325, 1e-12);

  // Driving off after a reverse abandons the path ahead.
  chain.Turn(-0.6);
  chain.Forward(0.2);
  EXPECT_NEAR(chain.path().Length(), ChainLength(chain.def()) + 0.2, 1e-12);
  EXPECT_NEAR(chain.Head().position.x, 0.2 * std::cos(-0.6), 1e-12);
  EXPECT_NEAR(chain.Head().position.y, 0.2 * std::sin(-0.6), 1e-12);
}

TEST(ChainTest, ReverseNeverSnapsTheHead) {
  // A turn in place after driving leaves the head off its path: backing first turns it
  // back within the turn rate, and no step turns it by more.
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  chain.Forward(0.3);
  chain.Turn(1.4);
  const double heading_before = chain.Head().heading;
  const ReverseMotion first = chain.Reverse(0.01, 0.05);
  EXPECT_EQ(first.moved, 0.0);
  EXPECT_NEAR(first.turned, -0.05, 1e-15);
  EXPECT_NEAR(chain.Head().heading, heading_before - 0.05, 1e-15);
  const Backed rest = BackUp(chain, 0.1);
  EXPECT_NEAR(rest.turned, 1.35, 1e-12);
  EXPECT_NEAR(rest.moved, 0.1, 1e-15);
  EXPECT_NEAR(chain.Head().heading, 0.0, 1e-12);
}

TEST(ChainTest, RigidHitchAcrossACorner) {
  // Head 0.03 m past a 90-degree corner: rake 1 sits on the first leg where the chord is h,
  // sqrt(h^2 - 0.03^2) before the corner (its arc offset exceeds h).
  ChainDef def = SixRakes();
  Chain chain(def, {{0.0, 0.0}, 0.0});
  chain.Turn(kPi / 2.0);
  chain.Forward(0.03);
  const double h = def.hitch_spacing;
  const Pose2 rake1 = chain.RakePose(1);
  EXPECT_NEAR(rake1.position.x, -std::sqrt(h * h - 0.03 * 0.03), 1e-12);
  EXPECT_NEAR(rake1.position.y, 0.0, 1e-12);
  EXPECT_NEAR(Distance(chain.Head().position, rake1.position), h, 1e-12);
  for (int i = 1; i < chain.size(); ++i) {
    EXPECT_NEAR(Distance(chain.RakePose(i - 1).position, chain.RakePose(i).position), h, 1e-12);
  }
}

TEST(ChainTest, PosesAtAnEarlierArcAreThoseTheChainHadThere) {
  // What the swept test uses to split a step at a corner: the poses at an arc the head has
  // passed are the poses the chain had there (same path, same placement rule).
  Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  chain.Forward(0.2);
  chain.Turn(1.0);
  chain.Forward(0.03);
  const double s_then = chain.s();
  const std::vector<Pose2> then = chain.RakePoses();
  const double heading_then = chain.Head().heading;
  chain.Forward(0.05);
  const std::vector<Pose2> again = chain.RakePosesAt(s_then, heading_then);
  ASSERT_EQ(again.size(), then.size());
  for (std::size_t i = 0; i < then.size(); ++i) {
    EXPECT_NEAR(again[i].position.x, then[i].position.x, 1e-12) << "rake " << i;
    EXPECT_NEAR(again[i].position.y, then[i].position.y, 1e-12) << "rake " << i;
    EXPECT_NEAR(WrapAngle(again[i].heading - then[i].heading), 0.0, 1e-12) << "rake " << i;
  }
  // At the head's own arc they are RakePoses.
  const std::vector<Pose2> now = chain.RakePosesAt(chain.s(), chain.Head().heading);
  for (std::size_t i = 0; i < now.size(); ++i) {
    EXPECT_EQ(now[i].position.x, chain.RakePose(static_cast<int>(i)).position.x);
    EXPECT_EQ(now[i].position.y, chain.RakePose(static_cast<int>(i)).position.y);
  }
}

TEST(ChainTest, SingleRakeTurnsFreely) {
  ChainDef def = SixRakes();
  def.rakes = 1;
  Chain chain(def, {{0.0, 0.0}, 0.0});
  EXPECT_NEAR(chain.AllowedTurn(+1), kPi, 0.0);
  EXPECT_NEAR(chain.Turn(3.0), 3.0, 0.0);
  EXPECT_NEAR(chain.Turn(-3.0), -3.0, 0.0);
  EXPECT_NEAR(chain.Turn(2.5), 2.5, 0.0);
  EXPECT_EQ(chain.JointAngle(0), 0.0);
  chain.Forward(0.5);
  EXPECT_NEAR(chain.Head().position.x, 0.5 * std::cos(2.5), 1e-12);
  EXPECT_NEAR(chain.ReversibleDistance(), 0.5, 1e-12);
  EXPECT_EQ(chain.Reverse(0.0, 0.05).moved, 0.0);
  EXPECT_NEAR(chain.Head().heading, 2.5, 1e-12);
}

TEST(ChainTest, PanIsClamped) {
  Chain chain(SixRakes(), {{0.0, 0.0}, 1.0});
  EXPECT_NEAR(chain.Pan(0.5, 1.0), 0.5, 0.0);
  EXPECT_NEAR(chain.Pan(0.8, 1.0), 0.5, 1e-15);
  EXPECT_NEAR(chain.pan(), 1.0, 0.0);
  EXPECT_NEAR(chain.SensorPose().heading, 2.0, 1e-15);
  EXPECT_NEAR(chain.Pan(-3.0, 1.0), -2.0, 1e-15);
  EXPECT_NEAR(chain.pan(), -1.0, 0.0);
}

TEST(ChainTest, RakePolygonIsTheRectangle) {
  const Chain chain(SixRakes(), {{0.0, 0.0}, 0.0});
  const Polygon p = chain.RakePolygon(0);
  ASSERT_EQ(p.vertices.size(), 4u);
  double min_x = 1.0, max_x = -1.0, min_y = 1.0, max_y = -1.0;
  for (const Vec2& v : p.vertices) {
    min_x = std::min(min_x, v.x);
    max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y);
    max_y = std::max(max_y, v.y);
  }
  EXPECT_NEAR(max_x - min_x, 0.05, 1e-12);
  EXPECT_NEAR(max_y - min_y, 0.06, 1e-12);
}

}  // namespace
}  // namespace centibug
