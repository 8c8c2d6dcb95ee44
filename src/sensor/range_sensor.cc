// The head's range sensor: one fan ray cast per scan against the world and against the
// robot's own followers (self-occlusion), ROS LaserScan layout, then noise, faults and the
// footprint (self) filter.
#include "centibug/range_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "centibug/errors.h"
#include "centibug/world.h"
#include "sensor/beam_faults.h"
#include "sensor/beam_table.h"
#include "sensor/self_occlusion.h"

namespace centibug {
namespace {

constexpr double kNoReturn = std::numeric_limits<double>::infinity();
constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

}  // namespace

bool HasBeamFaults(const RangeSensorDef& def) { return def.dropout > 0.0 || def.spurious > 0.0; }

int BeamCount(const RangeSensorDef& def) {
  if (!(def.angle_increment > 0.0) || !std::isfinite(def.angle_increment)) {
    throw InputError("", 0, "sensor.angle_increment", "must be finite and > 0");
  }
  if (!(def.fov >= 0.0) || !std::isfinite(def.fov)) {
    throw InputError("", 0, "sensor.fov", "must be finite and >= 0");
  }
  const double beams = std::round(def.fov / def.angle_increment) + 1.0;
  if (beams > kMaxBeamsPerScan) {
    throw InputError("", 0, "sensor.angle_increment", "too many beams for the field of view");
  }
  return static_cast<int>(beams);
}

bool Scan::HasReturn(std::size_t i) const { return i < ranges.size() && std::isfinite(ranges[i]); }

double Scan::BeamAngleWorld(std::size_t i) const {
  const double angle = sensor_pose.heading + angle_min + static_cast<double>(i) * angle_increment;
  // WrapAngle returns an angle already in (-pi, pi] unchanged (remainder is then exact);
  // skipping the call saves a remainder() per beam.
  return angle > -kPi && angle <= kPi ? angle : WrapAngle(angle);
}

Vec2 Scan::BeamDirection(std::size_t i) const {
  return sensor_internal::RotateBy(
      UnitFromAngle(angle_min + static_cast<double>(i) * angle_increment),
      UnitFromAngle(sensor_pose.heading));
}

void Scan::BeamDirections(std::vector<Vec2>* directions) const {
  const std::vector<Vec2>& layout =
      sensor_internal::LayoutDirections(angle_min, angle_increment, ranges.size());
  const Vec2 heading = UnitFromAngle(sensor_pose.heading);
  directions->resize(layout.size());
  for (std::size_t i = 0; i < layout.size(); ++i) {
    (*directions)[i] = sensor_internal::RotateBy(layout[i], heading);
  }
}

std::optional<Vec2> Scan::HitPoint(std::size_t i) const {
  if (!HasReturn(i)) return std::nullopt;
  // Eq. 1 of the paper: (x + d cos a, y + d sin a).
  return sensor_pose.position + ranges[i] * BeamDirection(i);
}

Scan Sense(const World& world, double t, const Pose2& sensor_pose, const RangeSensorDef& def,
           Rng* rng, Rng* fault_rng, std::span<const Polygon> own_body) {
  const bool noisy = def.noise_stddev > 0.0;
  if (noisy && rng == nullptr) {
    throw std::invalid_argument("Sense: noise_stddev > 0 needs an Rng");
  }
  const bool faults = HasBeamFaults(def);
  if (faults && fault_rng == nullptr) {
    throw std::invalid_argument("Sense: dropout or spurious > 0 needs a fault Rng");
  }
  const int beams = BeamCount(def);
  Scan scan;
  scan.time = t;
  scan.sensor_pose = sensor_pose;
  scan.angle_min = -0.5 * def.fov;
  scan.angle_increment = def.angle_increment;
  scan.range_min = def.range_min;
  scan.range_max = def.range_max;
  scan.ranges.resize(static_cast<std::size_t>(beams), kNoReturn);
  thread_local std::vector<Vec2> directions;
  scan.BeamDirections(&directions);
  const RayFan fan{sensor_pose.position, sensor_pose.heading, scan.angle_min,
                   scan.angle_increment, def.range_max, directions};
  // Moving obstacles placed once for the whole scan, not once per beam.
  world.At(t).RayCastFan(fan, scan.ranges);
  // The own followers are solid too: a beam stops at whichever it meets first.
  thread_local std::vector<std::uint8_t> on_body;
  const bool body = !own_body.empty();
  sensor_internal::BodyBeams body_beams;
  if (body) {
    on_body.assign(scan.ranges.size(), 0);
    body_beams = sensor_internal::CastOwnBody(fan, own_body, scan.ranges, on_body);
    if (def.self_filter) scan.own_body.assign(scan.ranges.size(), 0);
  }
  const std::vector<std::uint8_t>& hit_body = on_body;
  // Noise-free and fault-free, the cast ranges (within [0, range_max]) are the scan, and the
  // footprint filter only marks the body's beams (all within body_beams).
  if (!noisy && !faults && !(def.range_min > 0.0)) {
    if (body && def.self_filter) {
      for (std::size_t i = body_beams.first; i < body_beams.end; ++i) {
        if (hit_body[i] && scan.ranges[i] != kNoReturn) {
          scan.ranges[i] = kUnknown;
          scan.own_body[i] = 1;
        }
      }
    }
    return scan;
  }
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    double& range = scan.ranges[i];
    const double truth = range;
    if (range != kNoReturn) {
      // Exactly one draw per beam with a return (the own body's included), in beam order,
      // so a seed fixes the scan and self_filter changes no draw.
      if (noisy) range += rng->Gaussian() * def.noise_stddev;
      range = std::max(range, 0.0);
      if (range < def.range_min || range > def.range_max) range = kNoReturn;
    }
    // One draw per beam (two for a spurious one), returns or not, from the fault stream.
    bool faulted = false;
    if (faults) range = sensor_internal::ApplyBeamFault(range, truth, def, *fault_rng, &faulted);
    // The footprint filter: a beam that still reports the own body is unknown, not an
    // obstacle (a dropped beam reports nothing, a spurious one a false echo nearer).
    if (body && def.self_filter && hit_body[i] && !faulted && range != kNoReturn) {
      range = kUnknown;
      scan.own_body[i] = 1;
    }
  }
  return scan;
}

}  // namespace centibug
