// Motion of an obstacle: a pure function of time. A model that draws randomness does so
// from its own seed at construction, so any time can be queried in any order.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "centibug/geometry.h"

namespace centibug {

/// A stretch of time [t0, t1] over which an obstacle moves uniformly: at t in [t0, t1] its
/// frame is at start.position + velocity * (t - t0) with heading start.heading +
/// turn_rate * (t - t0) (not wrapped), or it is absent throughout (`present` false). Exact
/// swept tests (World::SweptHit) work piece by piece, so a jump of heading or velocity
/// (a bounce turning round, a track sample) falls between two pieces, never inside one.
struct MotionPiece {
  double t0 = 0.0;  ///< [s]
  double t1 = 0.0;  ///< [s], >= t0
  bool present = true;
  Pose2 start;             ///< pose at t0 (unused when absent)
  Vec2 velocity;           ///< [m/s]
  double turn_rate = 0.0;  ///< [rad/s]
  /// 0 for an exact piece. > 0 for an envelope that stands for many short pieces (a model
  /// appends one when more than kMaxMotionPieces fall within the asked span): the frame's
  /// origin stays within `slack` [m] of the uniform motion, at any heading.
  double slack = 0.0;
};

/// The most pieces a model appends for one call before it merges them into an envelope.
inline constexpr int kMaxMotionPieces = 256;

class ObstacleMotion {
 public:
  virtual ~ObstacleMotion() = default;
  /// Pose of the obstacle's local frame at time t [s]; nullopt when the obstacle is absent
  /// (e.g. outside a recorded track).
  virtual std::optional<Pose2> PoseAt(double t) const = 0;
  /// Appends to `out` the pieces that cover [t0, t1] (t0 <= t1) in time order: the first
  /// starts at t0, each starts where the one before ends, the last ends at t1 (one piece of
  /// length 0 when t0 == t1). Within each, PoseAt(t) equals the uniform motion to rounding
  /// (1e-9 m and rad); at a piece's ends PoseAt may give either side of a jump.
  virtual void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const = 0;
  /// An upper bound on the obstacle's speed [m/s].
  virtual double MaxSpeed() const = 0;
  virtual std::string Name() const = 0;
};

}  // namespace centibug
