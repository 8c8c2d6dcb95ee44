// Motion models against hand-computed poses, honest MaxSpeed bounds, and the ETH loader on
// a small in-test file and on the real BIWI ETH recording.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/motion_models.h"

namespace centibug {
namespace {

namespace fs = std::filesystem;

constexpr double kTol = 1e-9;

void ExpectPose(const std::optional<Pose2>& pose, double x, double y, double heading) {
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x, x, kTol);
  EXPECT_NEAR(pose->position.y, y, kTol);
  EXPECT_NEAR(WrapAngle(pose->heading - heading), 0.0, 1e-9) << pose->heading << " vs " << heading;
}

// Largest speed of the frame origin over [t0, t1], from fine finite differences.
double MeasuredSpeed(const ObstacleMotion& motion, double t0, double t1) {
  constexpr double kStep = 1e-3;
  double fastest = 0.0;
  for (double t = t0; t + kStep <= t1; t += kStep) {
    const std::optional<Pose2> a = motion.PoseAt(t);
    const std::optional<Pose2> b = motion.PoseAt(t + kStep);
    if (a && b) fastest = std::max(fastest, Distance(a->position, b->position) / kStep);
  }
  return fastest;
}

// --- constant velocity ----------------------------------------------------------

TEST(ConstantVelocity, WaitsMovesAndStops) {
  const auto motion = ConstantVelocityMotion(Pose2{{1.0, 2.0}, 0.5}, Vec2{0.3, -0.4}, 2.0, 7.0);
  ExpectPose(motion->PoseAt(-5.0), 1.0, 2.0, 0.5);
  ExpectPose(motion->PoseAt(2.0), 1.0, 2.0, 0.5);
  ExpectPose(motion->PoseAt(4.0), 1.6, 1.2, 0.5);
  ExpectPose(motion->PoseAt(7.0), 2.5, 0.0, 0.5);
  ExpectPose(motion->PoseAt(100.0), 2.5, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(motion->MaxSpeed(), 0.5);
  EXPECT_LE(MeasuredSpeed(*motion, -1.0, 9.0), motion->MaxSpeed() + 1e-9);
  EXPECT_GT(MeasuredSpeed(*motion, -1.0, 9.0), 0.49);
  EXPECT_EQ(motion->Name(), "constant");
}

TEST(ConstantVelocity, WithoutEndTimeKeepsGoing) {
  const auto motion = ConstantVelocityMotion(Pose2{{0.0, 0.0}, 0.0}, Vec2{1.0, 0.0});
  ExpectPose(motion->PoseAt(50.0), 50.0, 0.0, 0.0);
  EXPECT_THROW(ConstantVelocityMotion(Pose2{}, Vec2{1, 0}, 3.0, 2.0), std::invalid_argument);
  EXPECT_THROW(ConstantVelocityMotion(Pose2{}, Vec2{NAN, 0}), std::invalid_argument);
}

// --- waypoints ------------------------------------------------------------------

TEST(Waypoints, StopsDwellsTurnsAndGoes) {
  // (0,0) -> (2,0) -> (2,1) at 0.5 m/s, dwell [1, 2, 0], turn 90 deg/s.
  // t in [0, 1]: dwell at (0,0), heading 0. [1, 5]: leg 0 (2 m). [5, 7]: dwell at (2,0).
  // [7, 8]: turn from 0 to pi/2. [8, 10]: leg 1 (1 m). Then stays at (2,1) heading pi/2.
  const auto motion =
      WaypointMotion({{0, 0}, {2, 0}, {2, 1}}, 0.5, {1.0, 2.0, 0.0}, DegToRad(90.0), false);
  ExpectPose(motion->PoseAt(-1.0), 0.0, 0.0, 0.0);
  ExpectPose(motion->PoseAt(0.5), 0.0, 0.0, 0.0);
  ExpectPose(motion->PoseAt(3.0), 1.0, 0.0, 0.0);
  ExpectPose(motion->PoseAt(5.0), 2.0, 0.0, 0.0);        // at the waypoint
  ExpectPose(motion->PoseAt(6.0), 2.0, 0.0, 0.0);        // dwelling
  ExpectPose(motion->PoseAt(7.5), 2.0, 0.0, kPi / 4.0);  // half way through the turn
  ExpectPose(motion->PoseAt(8.0), 2.0, 0.0, kPi / 2.0);
  ExpectPose(motion->PoseAt(9.0), 2.0, 0.5, kPi / 2.0);
  ExpectPose(motion->PoseAt(10.0), 2.0, 1.0, kPi / 2.0);
  ExpectPose(motion->PoseAt(1000.0), 2.0, 1.0, kPi / 2.0);
  EXPECT_DOUBLE_EQ(motion->MaxSpeed(), 0.5);
  const double measured = MeasuredSpeed(*motion, -1.0, 12.0);
  EXPECT_LE(measured, motion->MaxSpeed() + 1e-9);
  EXPECT_GT(measured, 0.49);
}

TEST(Waypoints, TurnsTheShortWay) {
  // Leg 0 heads +x, leg 1 heads -pi/2 (down): a right turn of 90 deg, not 270.
  const auto motion = WaypointMotion({{0, 0}, {1, 0}, {1, -1}}, 1.0, {}, DegToRad(90.0), false);
  ExpectPose(motion->PoseAt(1.5), 1.0, 0.0, -kPi / 4.0);
  ExpectPose(motion->PoseAt(2.5), 1.0, -0.5, -kPi / 2.0);
}

TEST(Waypoints, LoopReturnsToTheStartAndRepeats) {
  // Square of side 1 at 1 m/s, no dwell, instant-ish turns of 90 deg at 90 deg/s (1 s each):
  // one cycle = 4 legs + 4 turns = 8 s.
  const auto motion =
      WaypointMotion({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1.0, {}, DegToRad(90.0), true);
  ExpectPose(motion->PoseAt(0.5), 0.5, 0.0, 0.0);
  ExpectPose(motion->PoseAt(6.5), 0.0, 0.5, -kPi / 2.0);  // closing leg (0,1) -> (0,0)
  ExpectPose(motion->PoseAt(7.5), 0.0, 0.0, -kPi / 4.0);  // turning back to leg 0
  ExpectPose(motion->PoseAt(8.5), 0.5, 0.0, 0.0);
  ExpectPose(motion->PoseAt(80.5), 0.5, 0.0, 0.0);
  EXPECT_LE(MeasuredSpeed(*motion, 0.0, 20.0), motion->MaxSpeed() + 1e-9);
}

TEST(Waypoints, RejectsBadArguments) {
  EXPECT_THROW(WaypointMotion({{0, 0}}, 1.0, {}, 1.0, false), std::invalid_argument);
  EXPECT_THROW(WaypointMotion({{0, 0}, {0, 0}}, 1.0, {}, 1.0, false), std::invalid_argument);
  EXPECT_THROW(WaypointMotion({{0, 0}, {1, 0}}, 0.0, {}, 1.0, false), std::invalid_argument);
  EXPECT_THROW(WaypointMotion({{0, 0}, {1, 0}}, 1.0, {1.0}, 1.0, false), std::invalid_argument);
  EXPECT_THROW(WaypointMotion({{0, 0}, {1, 0}}, 1.0, {-1.0, 0.0}, 1.0, false),
               std::invalid_argument);
  EXPECT_THROW(WaypointMotion({{0, 0}, {1, 0}}, 1.0, {}, 0.0, false), std::invalid_argument);
  // A loop whose last point equals the first has a zero-length closing leg.
  EXPECT_THROW(WaypointMotion({{0, 0}, {1, 0}, {0, 0}}, 1.0, {}, 1.0, true), std::invalid_argument);
}

// --- bounce ---------------------------------------------------------------------

TEST(Bounce, GoesBackAndForth) {
  const auto motion = BounceMotion({0, 0}, {0, 2}, 0.5);  // 4 s out, 4 s back
  ExpectPose(motion->PoseAt(-3.0), 0.0, 0.0, kPi / 2.0);
  ExpectPose(motion->PoseAt(2.0), 0.0, 1.0, kPi / 2.0);
  ExpectPose(motion->PoseAt(6.0), 0.0, 1.0, -kPi / 2.0);
  ExpectPose(motion->PoseAt(7.0), 0.0, 0.5, -kPi / 2.0);
  ExpectPose(motion->PoseAt(8.0), 0.0, 0.0, kPi / 2.0);
  ExpectPose(motion->PoseAt(17.0), 0.0, 0.5, kPi / 2.0);
  const double measured = MeasuredSpeed(*motion, -1.0, 20.0);
  EXPECT_LE(measured, motion->MaxSpeed() + 1e-9);
  EXPECT_GT(measured, 0.49);
  EXPECT_THROW(BounceMotion({1, 1}, {1, 1}, 1.0), std::invalid_argument);
  EXPECT_THROW(BounceMotion({0, 0}, {1, 1}, -1.0), std::invalid_argument);
}

// --- track replay ---------------------------------------------------------------

TEST(TrackReplay, InterpolatesInsideAndIsAbsentOutside) {
  const auto motion =
      TrackReplayMotion({{1.0, {0, 0}}, {2.0, {1, 0}}, {4.0, {1, 0}}, {5.0, {1, 2}}});
  EXPECT_FALSE(motion->PoseAt(0.999).has_value());
  EXPECT_FALSE(motion->PoseAt(5.001).has_value());
  ExpectPose(motion->PoseAt(1.0), 0.0, 0.0, 0.0);  // first sample
  ExpectPose(motion->PoseAt(1.5), 0.5, 0.0, 0.0);
  ExpectPose(motion->PoseAt(3.0), 1.0, 0.0, 0.0);  // standing: keeps the previous heading
  ExpectPose(motion->PoseAt(4.5), 1.0, 1.0, kPi / 2.0);
  ExpectPose(motion->PoseAt(5.0), 1.0, 2.0, kPi / 2.0);  // last sample
  EXPECT_DOUBLE_EQ(motion->MaxSpeed(), 2.0);
  const double measured = MeasuredSpeed(*motion, 0.0, 6.0);
  EXPECT_LE(measured, motion->MaxSpeed() + 1e-9);
  EXPECT_GT(measured, 1.99);
}

TEST(TrackReplay, LeadingStandStillTakesTheFirstHeading) {
  const auto motion = TrackReplayMotion({{0.0, {0, 0}}, {1.0, {0, 0}}, {2.0, {-1, 0}}});
  ExpectPose(motion->PoseAt(0.5), 0.0, 0.0, kPi);
}

TEST(TrackReplay, RejectsBadSamples) {
  EXPECT_THROW(TrackReplayMotion({{0.0, {0, 0}}}), std::invalid_argument);
  EXPECT_THROW(TrackReplayMotion({{0.0, {0, 0}}, {0.0, {1, 0}}}), std::invalid_argument);
  EXPECT_THROW(TrackReplayMotion({{1.0, {0, 0}}, {0.5, {1, 0}}}), std::invalid_argument);
}

TEST(MotionModelInfos, ListsEveryModelOnce) {
  std::vector<std::string> names;
  for (const MotionModelInfo& info : MotionModelInfos()) {
    names.push_back(info.name);
    EXPECT_FALSE(info.summary.empty());
    EXPECT_FALSE(info.keys.empty());
  }
  EXPECT_EQ(names,
            (std::vector<std::string>{"static", "constant", "waypoints", "bounce", "track"}));
}

// --- ETH tracks -----------------------------------------------------------------

fs::path WriteFile(const std::string& name, const std::string& text) {
  const fs::path path = fs::temp_directory_path() / ("centibug_motion_test_" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(EthTracks, SplitsAtGapsAndTimesFromTheFirstFrame) {
  // Pedestrian 1: frames 100, 110, 120, then 150, 160 (a gap). Pedestrian 2: 110, 120.
  const fs::path path = WriteFile("small.txt",
                                  "100\t1.0\t0.0\t0.0\n"
                                  "110\t1.0\t0.4\t0.0\n"
                                  "110\t2.0\t5.0\t5.0\n"
                                  "120 1.0 0.8 0.0\n"
                                  "120\t2.0\t5.0\t4.0\n"
                                  "\n"
                                  "150\t1.0\t2.0\t0.0\n"
                                  "160\t1.0\t2.4\t0.0\n");
  const std::vector<Track> tracks = LoadEthTracks(path.string());
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_EQ(tracks[0].pedestrian_id, 1);
  ASSERT_EQ(tracks[0].samples.size(), 3u);
  EXPECT_NEAR(tracks[0].samples[0].t, 0.0, kTol);
  EXPECT_NEAR(tracks[0].samples[2].t, 0.8, kTol);
  EXPECT_EQ(tracks[1].pedestrian_id, 2);
  EXPECT_NEAR(tracks[1].samples[0].t, 0.4, kTol);
  EXPECT_EQ(tracks[2].pedestrian_id, 1);
  ASSERT_EQ(tracks[2].samples.size(), 2u);
  EXPECT_NEAR(tracks[2].samples[0].t, 2.0, kTol);
  EXPECT_NEAR(tracks[2].samples[0].position.x, 2.0, kTol);

  // As discs: absent inside the gap (no interpolation across it).
  const std::vector<MovingDisc> discs = MakeCrowd(tracks, CrowdOptions{});
  ASSERT_EQ(discs.size(), 3u);
  EXPECT_TRUE(discs[0].motion->PoseAt(0.6).has_value());
  EXPECT_FALSE(discs[0].motion->PoseAt(1.4).has_value());
  EXPECT_FALSE(discs[2].motion->PoseAt(1.4).has_value());
  ExpectPose(discs[0].motion->PoseAt(0.2), 0.2, 0.0, 0.0);
  fs::remove(path);
}

TEST(EthTracks, MalformedLinesNameLineAndField) {
  struct Case {
    std::string text;
    int line;
    std::string field;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"100\t1.0\t0\t0\n110\t1.0\t0.4\n", 2, "", "expected 4 columns"},
      {"100\t1.0\t0\t0\n\n110\t1.0\tabc\t0\n", 3, "x", "expected a finite number, got 'abc'"},
      {"100\t1.0\t0\tnan\n", 1, "y", "finite number"},
      {"100.5\t1.0\t0\t0\n", 1, "frame", "whole number"},
      {"100\t-1\t0\t0\n", 1, "id", "whole number"},
      {"100\t1.0\t0\t0\n110\t2.0\t0\t0\n100\t1.0\t1\t1\n", 3, "frame", "appears twice"},
      {"\n\n", 1, "", "no samples"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.text);
    const fs::path path = WriteFile("bad.txt", c.text);
    try {
      LoadEthTracks(path.string());
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), path.string());
      EXPECT_EQ(error.line(), c.line) << error.what();
      EXPECT_EQ(error.field(), c.field) << error.what();
      EXPECT_NE(error.message().find(c.message), std::string::npos) << error.what();
    }
    fs::remove(path);
  }
  EXPECT_THROW(LoadEthTracks("/nonexistent/eth.txt"), InputError);
}

std::string DataDir() {
  const char* data = std::getenv("CENTIBUG_DATA");
  return data ? data : "";
}

TEST(EthTracks, RealBiwiEthFile) {
  const std::string data = DataDir();
  ASSERT_FALSE(data.empty()) << "CENTIBUG_DATA is not set (ctest sets it)";
  const std::string path = (fs::path(data) / "pedestrians/biwi_eth.txt").string();
  const std::vector<Track> tracks = LoadEthTracks(path);
  std::set<int> pedestrians;
  std::size_t samples = 0;
  Aabb box{{1e9, 1e9}, {-1e9, -1e9}};
  for (const Track& track : tracks) {
    pedestrians.insert(track.pedestrian_id);
    samples += track.samples.size();
    for (std::size_t i = 0; i < track.samples.size(); ++i) {
      const TrackSample& s = track.samples[i];
      box = Union(box, Aabb{s.position, s.position});
      if (i > 0) {
        EXPECT_NEAR(s.t - track.samples[i - 1].t, 0.4, 1e-9);
      }
    }
  }
  // 5492 rows, 360 pedestrians (ids 1 .. 367), frames 780 .. 12380.
  EXPECT_EQ(pedestrians.size(), 360u);
  EXPECT_EQ(samples, 5492u);
  EXPECT_GE(tracks.size(), pedestrians.size());
  EXPECT_NEAR(tracks.front().samples.front().t, 0.0, kTol);
  double last = 0.0;
  for (const Track& track : tracks) last = std::max(last, track.samples.back().t);
  EXPECT_NEAR(last, (12380 - 780) * 0.04, 1e-9);
  // About 22 x 16 m, as the data README says.
  EXPECT_NEAR(box.min.x, -7.69, 1e-9);
  EXPECT_NEAR(box.max.x, 14.42, 1e-9);
  EXPECT_NEAR(box.min.y, -3.17, 1e-9);
  EXPECT_NEAR(box.max.y, 13.21, 1e-9);
}

// --- crowds ---------------------------------------------------------------------

TEST(Crowd, SelectsTransformsAndLimits) {
  const std::vector<Track> tracks = {
      Track{7, {{0.0, {0, 0}}, {1.0, {1, 0}}}},    // enters the region [0.5, 1.5] x [-1, 1]
      Track{3, {{0.5, {5, 5}}, {1.5, {6, 5}}}},    // never in the region
      Track{4, {{2.0, {1, 0}}, {3.0, {1, 1}}}},    // in the region, later
      Track{9, {{-3.0, {1, 0}}, {-2.0, {1, 1}}}},  // in the region, but before the run
      Track{5, {{0.0, {1, 0}}}},                   // a single sample: nothing to replay
  };
  CrowdOptions options;
  options.radius = 0.2;
  options.region = Aabb{{0.5, -1.0}, {1.5, 1.0}};
  options.rotate = kPi / 2.0;  // about the region centre (1, 0)
  options.translate = {10.0, 0.0};
  std::vector<MovingDisc> discs = MakeCrowd(tracks, options);
  ASSERT_EQ(discs.size(), 2u);
  EXPECT_EQ(discs[0].pedestrian_id, 7);
  EXPECT_EQ(discs[1].pedestrian_id, 4);
  EXPECT_DOUBLE_EQ(discs[0].local_shape.radius, 0.2);
  // (0,0) -> rotated about (1,0) by 90 deg -> (1,-1) -> translated (11,-1); moves +y.
  ExpectPose(discs[0].motion->PoseAt(0.0), 11.0, -1.0, kPi / 2.0);
  ExpectPose(discs[0].motion->PoseAt(1.0), 11.0, 0.0, kPi / 2.0);

  options.max_pedestrians = 1;
  options.time_offset = 1.0;  // track time 2 -> sim time 1; track 7 now starts at -1
  discs = MakeCrowd(tracks, options);
  ASSERT_EQ(discs.size(), 1u);
  EXPECT_EQ(discs[0].pedestrian_id, 7);
  EXPECT_TRUE(discs[0].motion->PoseAt(0.0).has_value());
  EXPECT_FALSE(discs[0].motion->PoseAt(0.01).has_value());

  options.radius = 0.0;
  EXPECT_THROW(MakeCrowd(tracks, options), std::invalid_argument);
}

TEST(Crowd, EntryMarginLeavesOutPedestriansThatAppearInside) {
  const std::vector<Track> tracks = {
      Track{1, {{2.0, {5, 5}}, {3.0, {6, 5}}}},    // appears mid-region during the run
      Track{2, {{2.0, {0.5, 5}}, {3.0, {1, 5}}}},  // appears within 1 m of the border
      Track{3, {{-1.0, {5, 5}}, {3.0, {6, 5}}}},   // already there at t = 0
      Track{4, {{2.0, {-2, 5}}, {6.0, {2, 5}}}},   // walks in from outside
  };
  CrowdOptions options;
  options.region = Aabb{{0, 0}, {10, 10}};
  EXPECT_EQ(MakeCrowd(tracks, options).size(), 4u);
  options.entry_margin = 1.0;
  const std::vector<MovingDisc> discs = MakeCrowd(tracks, options);
  ASSERT_EQ(discs.size(), 3u);
  for (const MovingDisc& disc : discs) EXPECT_NE(disc.pedestrian_id, 1);
  options.entry_margin = 6.0;  // no inner box left: nothing is left out
  EXPECT_EQ(MakeCrowd(tracks, options).size(), 4u);
  options.entry_margin = -1.0;
  EXPECT_THROW(MakeCrowd(tracks, options), std::invalid_argument);
}

}  // namespace
}  // namespace centibug
