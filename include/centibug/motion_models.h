// Obstacle motion models (each a pure function of time) and the ETH pedestrian-track loader.
// Units: metres, seconds, radians CCW from +x. Every factory checks its arguments and throws
// std::invalid_argument on bad ones (the scenario loader validates first, with file:line).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/obstacle_motion.h"

namespace centibug {

// --- motion models ------------------------------------------------------------

/// Straight line at constant `velocity` [m/s] from `start` (position [m], heading [rad]:
/// the shape's orientation, kept throughout). Before `start_time` [s] the obstacle waits at
/// the start; after `end_time` [s] (if given, must be >= start_time) it stays where it is.
std::shared_ptr<const ObstacleMotion> ConstantVelocityMotion(
    const Pose2& start, Vec2 velocity, double start_time = 0.0,
    std::optional<double> end_time = std::nullopt);

/// Follows `points` (>= 2, consecutive points distinct) at `speed` [m/s] > 0, the paper's
/// stop-turn-go: at each waypoint it stops, waits `dwell[i]` [s] (`dwell` is empty = no
/// waits, or one entry >= 0 per point; dwell[0] is spent at the start at t = 0), then turns
/// in place at `turn_rate` [rad/s] > 0 to the next leg's direction and goes. Heading is
/// along the current leg. Without `loop` it stays at the last point; with `loop` it returns
/// to points[0] along a closing leg and repeats for ever. Before t = 0 it waits at points[0].
std::shared_ptr<const ObstacleMotion> WaypointMotion(std::vector<Vec2> points, double speed,
                                                     std::vector<double> dwell, double turn_rate,
                                                     bool loop);

/// Back and forth between `a` and `b` (distinct) at `speed` [m/s] > 0, leaving `a` at t = 0
/// (before that it waits at `a`). Heading along the motion: a->b out, b->a back (it flips by
/// pi at the ends, which leaves a centred rectangle or disc unchanged).
std::shared_ptr<const ObstacleMotion> BounceMotion(Vec2 a, Vec2 b, double speed);

/// One recorded sample: time [s] and position [m].
struct TrackSample {
  double t = 0.0;
  Vec2 position;
};

/// Replays a recorded track (>= 2 samples, strictly increasing in time), linearly
/// interpolated; heading along the motion (the direction of the current segment; a
/// segment of zero length keeps the previous heading). Absent (nullopt) before the first
/// and after the last sample.
std::shared_ptr<const ObstacleMotion> TrackReplayMotion(std::vector<TrackSample> samples);

/// What `centibug list` prints about a motion model (`motion: {type: <name>, ...}`).
struct MotionModelInfo {
  std::string name;
  std::string summary;
  std::string keys;  ///< YAML keys the model accepts, with units and defaults
};
/// static, constant, waypoints, bounce, track (fixed order).
const std::vector<MotionModelInfo>& MotionModelInfos();

// --- ETH pedestrian tracks ------------------------------------------------------

/// Seconds per frame of the ETH/UCY recordings (25 fps; samples are every 10 frames, 0.4 s).
inline constexpr double kEthFrameSeconds = 0.04;
/// Frames between consecutive samples of one pedestrian; a larger step is a gap.
inline constexpr long kEthSampleFrames = 10;

/// One contiguous piece of one pedestrian's recording.
struct Track {
  int pedestrian_id = 0;
  std::vector<TrackSample> samples;  ///< strictly increasing in time, >= 1 sample
};

/// Reads an ETH BIWI file (rows `frame id x y`, tab or space separated, x/y in metres).
/// Time t = (frame - first frame in the file) * kEthFrameSeconds. Each pedestrian is split
/// into tracks at gaps (a missing sample), so interpolation never bridges a gap. Tracks are
/// ordered by first time, then pedestrian id. Blank lines are skipped; a malformed line, or
/// a pedestrian listed twice in one frame, throws InputError(path, line, field, message)
/// with field "frame", "id", "x", "y" or "" (wrong number of columns).
std::vector<Track> LoadEthTracks(const std::string& path);
/// The same on the text of such a file; errors name `source_name`.
std::vector<Track> ParseEthTracks(std::string_view text, const std::string& source_name);

/// How recorded tracks are laid over an arena.
struct CrowdOptions {
  double radius = 0.25;      ///< disc radius [m], > 0
  double time_offset = 0.0;  ///< track time t appears at simulation time t - time_offset [s]
  /// Optional selection box in the recording's frame: only tracks with a sample inside it
  /// (at a simulation time >= 0) are kept; positions are not clipped.
  std::optional<Aabb> region;
  /// Rotation [rad] about the region's centre (the recording's origin without a region),
  /// applied before `translate`.
  double rotate = 0.0;
  Vec2 translate;  ///< [m], added after the rotation
  /// Keep only the first N tracks by first appearance (then pedestrian id); nullopt = all.
  std::optional<int> max_pedestrians;
  /// With a region: leave out a track that begins during the run (its first sample at a
  /// simulation time > 0) farther than this inside the region's border [m]. A recording's
  /// tracker finds people mid-scene, and a missed sample splits a track, so such a pedestrian
  /// would appear out of nothing, perhaps on top of the robot. nullopt = keep them.
  std::optional<double> entry_margin;
};

struct MovingDisc {
  int pedestrian_id = 0;
  Circle local_shape;  ///< centred on the obstacle frame's origin
  std::shared_ptr<const ObstacleMotion> motion;
};

/// Moving discs replaying `tracks` under `options`. Tracks that end before simulation time
/// 0 are dropped (they never appear); single-sample tracks too (nothing to replay).
std::vector<MovingDisc> MakeCrowd(const std::vector<Track>& tracks, const CrowdOptions& options);

}  // namespace centibug
