// ObstacleMotion::AppendPieces, on which the exact swept test relies: the pieces cover the
// asked span without gaps, each is uniform and agrees with PoseAt inside it (so every jump of
// heading or velocity falls between pieces), and a span with too many pieces gives one
// envelope that really holds the obstacle.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "centibug/motion_models.h"
#include "centibug/random.h"

namespace centibug {
namespace {

struct NamedMotion {
  std::string name;
  std::shared_ptr<const ObstacleMotion> motion;
};

std::vector<NamedMotion> Models() {
  return {
      {"constant", ConstantVelocityMotion(Pose2{{1.0, 2.0}, 0.4}, {0.3, -0.1}, 1.0, 3.0)},
      {"constant_open", ConstantVelocityMotion(Pose2{{0.0, 0.0}, 0.0}, {0.5, 0.0})},
      {"waypoints",
       WaypointMotion({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, 0.5, {0.5, 0.2, 0.3}, 2.0, false)},
      {"waypoints_loop",
       WaypointMotion({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}, 0.7, {}, 1.5, true)},
      {"bounce", BounceMotion({0.0, 0.0}, {1.0, 0.5}, 0.8)},
      {"track", TrackReplayMotion({{1.0, {0.0, 0.0}},
                                   {1.4, {0.1, 0.05}},
                                   {1.8, {0.1, 0.05}},  // standing: keeps the heading
                                   {2.2, {0.2, 0.0}},
                                   {2.6, {0.3, 0.05}}})},
  };
}

// Pose of the uniform motion of `piece` at t.
Pose2 Evaluate(const MotionPiece& piece, double t) {
  const double dt = t - piece.t0;
  return Pose2{piece.start.position + piece.velocity * dt,
               piece.start.heading + piece.turn_rate * dt};
}

void ExpectCovers(const std::vector<MotionPiece>& pieces, double t0, double t1,
                  const std::string& label) {
  ASSERT_FALSE(pieces.empty()) << label;
  EXPECT_EQ(pieces.front().t0, t0) << label;
  EXPECT_EQ(pieces.back().t1, t1) << label;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    EXPECT_LE(pieces[i].t0, pieces[i].t1) << label << " piece " << i;
    if (i > 0) {
      EXPECT_EQ(pieces[i].t0, pieces[i - 1].t1) << label << " piece " << i;
    }
  }
}

TEST(MotionPieces, CoverTheSpanAndAgreeWithPoseAtInside) {
  Rng rng(11);
  for (const NamedMotion& m : Models()) {
    for (int k = 0; k < 400; ++k) {
      const double t0 = rng.Uniform(-1.0, 12.0);
      const double t1 = k % 10 == 0 ? t0 : t0 + rng.Uniform(0.0, k % 3 == 0 ? 3.0 : 0.1);
      std::vector<MotionPiece> pieces;
      m.motion->AppendPieces(t0, t1, &pieces);
      const std::string label =
          m.name + " [" + std::to_string(t0) + ", " + std::to_string(t1) + "]";
      ExpectCovers(pieces, t0, t1, label);
      for (const MotionPiece& piece : pieces) {
        EXPECT_EQ(piece.slack, 0.0) << label;
        for (int j = 1; j < 8; ++j) {  // strictly inside: either side of a jump is at an end
          const double t = piece.t0 + (piece.t1 - piece.t0) * j / 8.0;
          if (!(t > piece.t0 && t < piece.t1)) continue;
          const std::optional<Pose2> truth = m.motion->PoseAt(t);
          ASSERT_EQ(truth.has_value(), piece.present) << label << " t = " << t;
          if (!truth) continue;
          const Pose2 uniform = Evaluate(piece, t);
          EXPECT_NEAR(Distance(uniform.position, truth->position), 0.0, 1e-9) << label;
          EXPECT_NEAR(WrapAngle(uniform.heading - truth->heading), 0.0, 1e-9) << label;
        }
      }
    }
  }
}

TEST(MotionPieces, ABounceIsCutWhereItTurnsRound) {
  // Legs of 1 s (length 1 m at 1 m/s): turns round at t = 1 and 2.
  const auto bounce = BounceMotion({0.0, 0.0}, {1.0, 0.0}, 1.0);
  std::vector<MotionPiece> pieces;
  bounce->AppendPieces(0.5, 2.5, &pieces);
  ASSERT_EQ(pieces.size(), 3u);
  EXPECT_DOUBLE_EQ(pieces[0].t1, 1.0);
  EXPECT_DOUBLE_EQ(pieces[1].t1, 2.0);
  EXPECT_DOUBLE_EQ(pieces[0].velocity.x, 1.0);
  EXPECT_DOUBLE_EQ(pieces[1].velocity.x, -1.0);
  EXPECT_NEAR(WrapAngle(pieces[1].start.heading - pieces[0].start.heading), kPi, 1e-12);
}

TEST(MotionPieces, ATrackIsCutAtEverySampleAndAbsentOutside) {
  const auto track = TrackReplayMotion({{1.0, {0.0, 0.0}}, {1.4, {0.1, 0.05}}, {1.8, {0.2, 0.0}}});
  std::vector<MotionPiece> pieces;
  track->AppendPieces(0.5, 2.0, &pieces);
  ASSERT_EQ(pieces.size(), 4u);  // absent, two segments, absent
  EXPECT_FALSE(pieces[0].present);
  EXPECT_TRUE(pieces[1].present);
  EXPECT_TRUE(pieces[2].present);
  EXPECT_FALSE(pieces[3].present);
  EXPECT_DOUBLE_EQ(pieces[1].t1, 1.4);
  EXPECT_DOUBLE_EQ(pieces[2].t1, 1.8);
}

TEST(MotionPieces, TooManyPiecesGiveOneEnvelopeThatHoldsTheObstacle) {
  // 100 m/s along 0.01 m: 10,000 turnarounds per second, so a 0.25 s step has 2,500 legs.
  const auto fast = BounceMotion({2.0, 1.0}, {2.01, 1.0}, 100.0);
  std::vector<MotionPiece> pieces;
  fast->AppendPieces(3.0, 3.25, &pieces);
  ASSERT_EQ(pieces.size(), 1u);
  const MotionPiece& envelope = pieces.front();
  EXPECT_GT(envelope.slack, 0.0);
  for (int j = 0; j <= 1000; ++j) {
    const double t = 3.0 + 0.25 * j / 1000.0;
    EXPECT_LE(Distance(fast->PoseAt(t)->position, Evaluate(envelope, t).position),
              envelope.slack + 1e-12);
  }
  // The same for a track sampled every millisecond and a looping waypoint square.
  std::vector<TrackSample> samples;
  for (int i = 0; i <= 1000; ++i) {
    samples.push_back({i * 1e-3, {std::cos(i * 0.1), std::sin(i * 0.1)}});
  }
  const auto dense = TrackReplayMotion(samples);
  const auto square =
      WaypointMotion({{0.0, 0.0}, {0.01, 0.0}, {0.01, 0.01}, {0.0, 0.01}}, 50.0, {}, 1e4, true);
  for (const auto& motion : {dense, square}) {
    pieces.clear();
    motion->AppendPieces(0.2, 0.7, &pieces);
    ExpectCovers(pieces, 0.2, 0.7, motion->Name());
    ASSERT_EQ(pieces.size(), 1u) << motion->Name();
    for (int j = 0; j <= 1000; ++j) {
      const double t = 0.2 + 0.5 * j / 1000.0;
      EXPECT_LE(Distance(motion->PoseAt(t)->position, Evaluate(pieces[0], t).position),
                pieces[0].slack + 1e-12)
          << motion->Name();
    }
  }
}

}  // namespace
}  // namespace centibug
