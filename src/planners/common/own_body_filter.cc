#include "planners/common/own_body_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centibug::planners {
namespace {

// A body return lies on the rectangle's boundary up to rounding (1e-16 m); the sensor's
// noise moves it off by a few standard deviations.
constexpr double kRoundingMargin = 1e-6;  // [m]
constexpr double kNoiseSigmas = 3.0;

}  // namespace

bool OnRake(Vec2 p, const Pose2& rake, const RakeDef& def, double margin) {
  const Vec2 d = p - rake.position;
  const double c = std::cos(rake.heading);
  const double s = std::sin(rake.heading);
  const double along = c * d.x + s * d.y;
  const double across = -s * d.x + c * d.y;
  return std::abs(along) <= 0.5 * RakeLength(def) + margin &&
         std::abs(across) <= 0.5 * def.width + margin;
}

const Observation& OwnBodyFilter::Apply(const Observation& observation, const Problem& problem) {
  const Scan& scan = observation.scan;
  if (observation.rakes.size() < 2 || scan.size() == 0) return observation;
  const RakeDef& rake = problem.chain.rake;
  const double margin = kRoundingMargin + kNoiseSigmas * problem.sensor.noise_stddev;
  // No follower point lies farther from the sensor (at the head's centre) than this.
  const double half_diagonal = 0.5 * std::hypot(RakeLength(rake), rake.width);
  double reach = 0.0;
  const Vec2 origin = scan.sensor_pose.position;
  for (std::size_t k = 1; k < observation.rakes.size(); ++k) {
    reach = std::max(reach, Distance(observation.rakes[k].position, origin));
  }
  reach += half_diagonal + margin;
  bool changed = false;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (!scan.HasReturn(i) || scan.ranges[i] > reach) continue;
    const Vec2 p = *scan.HitPoint(i);
    for (std::size_t k = 1; k < observation.rakes.size(); ++k) {
      if (!OnRake(p, observation.rakes[k], rake, margin)) continue;
      if (!changed) {
        filtered_ = observation;
        filtered_.scan.own_body.resize(scan.size(), 0);
        changed = true;
      }
      filtered_.scan.ranges[i] = std::numeric_limits<double>::quiet_NaN();
      filtered_.scan.own_body[i] = 1;
      break;
    }
  }
  return changed ? filtered_ : observation;
}

}  // namespace centibug::planners
