// The head's 2D range sensor (M3). Layout follows ROS sensor_msgs/LaserScan.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/random.h"

namespace centibug {

class World;

struct RangeSensorDef {
  /// Field of view [rad], centred on the sensor heading. The paper's 0..180 degrees.
  double fov = kPi;
  /// Angle between beams [rad] (1 degree: 181 beams over 180 degrees).
  double angle_increment = kPi / 180.0;
  double range_min = 0.0;  ///< [m] returns nearer than this are dropped (+inf)
  double range_max = 3.0;  ///< [m] no return beyond this (+inf)
  double noise_stddev = 0.0;  ///< [m] Gaussian range noise, drawn from the simulator's seed
  /// Beam faults after McGuire, de Croon and Tuyls (RAS 121, 2019), docs/noise.md; both 0 =
  /// off, dropout + spurious <= 1. Fraction of beams that return nothing (+inf).
  double dropout = 0.0;
  /// Fraction of beams that return a false short range, uniform in [range_min, min(true
  /// range, range_max)).
  double spurious = 0.0;
  /// How far the sensor may pan left or right of the head's heading [rad] (the paper: 90 deg).
  double pan_limit = kPi / 2.0;
  /// Beams stop on the robot's own rakes (self-occlusion). On (the default, as a ROS
  /// laser_filters footprint filter): a beam whose return is the own body is reported as
  /// unknown (NaN) and flagged in Scan::own_body. Off: it is an ordinary return.
  bool self_filter = true;
};

/// The most beams one scan may have (0.01 degree over 360 degrees is 36,001): bounds the
/// work of every step. The loader rejects a sensor with more at its line.
inline constexpr double kMaxBeamsPerScan = 100'000;

/// round(fov / angle_increment) + 1; throws InputError beyond kMaxBeamsPerScan.
int BeamCount(const RangeSensorDef& def);

/// One scan. Beam i points at angle_min + i * angle_increment relative to the sensor
/// heading: beam 0 looks right (the paper's 0 degrees), the middle beam ahead, the last left.
/// ranges[i]: +inf = no return (nothing within range, or a dropout); NaN = unknown (the own
/// body, own_body[i] = 1, or a planner's scan filter); otherwise the range [m].
struct Scan {
  double time = 0.0;            ///< [s]
  Pose2 sensor_pose;            ///< world frame; heading = head heading + pan
  double angle_min = 0.0;       ///< [rad], -fov/2
  double angle_increment = 0.0; ///< [rad]
  double range_min = 0.0;       ///< [m]
  double range_max = 0.0;       ///< [m]
  std::vector<double> ranges;   ///< [m]; +inf = no return, NaN = unknown
  /// 1 where the beam's return was the robot's own body and is reported as NaN (the
  /// sensor's self_filter, or a planner's own-body filter); empty = no beam flagged.
  std::vector<std::uint8_t> own_body;

  std::size_t size() const { return ranges.size(); }
  /// A finite range (not +inf, not NaN).
  bool HasReturn(std::size_t i) const;
  /// Beam i was reported as the own body.
  bool OwnBody(std::size_t i) const { return i < own_body.size() && own_body[i] != 0; }
  /// World-frame angle of beam i [rad], in (-pi, pi].
  double BeamAngleWorld(std::size_t i) const;
  /// World-frame unit direction that Sense casts beam i along, bit for bit: the layout's
  /// UnitFromAngle(angle_min + i * angle_increment) rotated by UnitFromAngle(heading).
  Vec2 BeamDirection(std::size_t i) const;
  /// BeamDirection(i) for every beam, with one cos/sin for the heading and the layout's
  /// table (the same bits, much cheaper than one call per beam).
  void BeamDirections(std::vector<Vec2>* directions) const;
  /// World point of beam i's return (eq 1: position + range * BeamDirection(i)), or nullopt.
  std::optional<Vec2> HitPoint(std::size_t i) const;
};

/// True when the sensor has dropout or spurious returns (they draw from their own Rng).
bool HasBeamFaults(const RangeSensorDef& def);

/// Senses the world at time t from `sensor_pose`. `rng` draws the range noise; it may be
/// null only when def.noise_stddev == 0. `fault_rng` draws dropout and spurious returns (a
/// stream of its own, so that turning them on leaves the range noise's draws as they were);
/// it may be null only when !HasBeamFaults(def). `own_body`: the true rectangles (world
/// frame) of the robot's rakes that beams can stop on (rakes 1..N-1, not the head that
/// carries the sensor); a beam that meets one before the world returns its range, and
/// def.self_filter then reports it as NaN with own_body[i] = 1. Noise and faults apply to
/// body returns as to any return (docs/noise.md), so self_filter changes no random draw.
Scan Sense(const World& world, double t, const Pose2& sensor_pose, const RangeSensorDef& def,
           Rng* rng, Rng* fault_rng = nullptr, std::span<const Polygon> own_body = {});

}  // namespace centibug
