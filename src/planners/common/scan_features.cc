#include "planners/common/scan_features.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace centibug::planners {

namespace {

// WrapAngle(angle), bit for bit, without remainder() for |angle| < 2 pi. WrapAngle leaves an
// angle in (-pi, pi] unchanged (remainder is exact there). In (pi, 2 pi) remainder takes
// 2 pi off once and in (-2 pi, -pi] it adds it once (-pi: remainder leaves it, and WrapAngle
// folds it onto +pi, the same sum); both subtractions are exact (Sterbenz), as remainder is.
double Wrapped(double angle) {
  constexpr double kTwoPi = 2.0 * kPi;
  if (angle > -kPi && angle <= kPi) return angle;
  if (angle > kPi && angle < kTwoPi) return angle - kTwoPi;
  if (angle > -kTwoPi && angle <= -kPi) return angle + kTwoPi;
  return WrapAngle(angle);
}

}  // namespace

bool ScanSeesThrough(const Scan& scan, Vec2 p, double margin) {
  const Vec2 from = scan.sensor_pose.position;
  const Vec2 d = p - from;
  // The same answers as with distance = Distance(from, p) (a hypot) throughout, without the
  // hypot where it cannot change them: sqrt of the squared norm lies within a few ulps of it,
  // so the sums below bracket distance + margin (rounding is monotone), and only a range that
  // falls inside the bracket needs the exact distance.
  const double approx = std::sqrt(d.x * d.x + d.y * d.y);
  double reach_low = (approx - 1e-12 * approx) + margin;   // <= distance + margin
  double reach_high = (approx + 1e-12 * approx) + margin;  // >= distance + margin
  bool exact = false;
  double reach = 0.0;  // distance + margin, once needed
  const auto exact_reach = [&] {
    if (!exact) reach = Norm(d) + margin;
    exact = true;
    return reach;
  };
  // Squares that under- or overflow (and NaN): the exact distance only.
  if (!(approx > 1e-150 && approx < 1e150)) reach_low = reach_high = exact_reach();
  // true when `range` <= distance + margin.
  const auto within = [&](double range) {
    if (std::isnan(range)) return true;  // unknown (a filtered beam): it sees through nothing
    if (range <= reach_low) return true;
    if (range > reach_high) return false;
    return range <= exact_reach();
  };
  if (within(scan.range_max) || scan.size() == 0) return false;
  const double angle = AngleOf(d) - scan.sensor_pose.heading;
  const double wrapped = Wrapped(angle);
  const double relative = wrapped - scan.angle_min;
  const long beam = std::lround(relative / scan.angle_increment);
  // All three beams: a return beside a corner must not count because one beam grazed past.
  for (long i = beam - 1; i <= beam + 1; ++i) {
    if (i < 0 || i >= static_cast<long>(scan.size())) return false;
    if (within(scan.ranges[static_cast<std::size_t>(i)])) return false;
  }
  return true;
}

double DeltaD(double range, double angle_increment, const FeatureParams& params) {
  return std::max(params.delta_d_min, range * angle_increment * std::tan(params.max_incidence));
}

namespace {

constexpr double kLineTolerance = 0.005;         // [m]
constexpr double kLineTolerancePerMetre = 0.005;  // [m/m] range noise and rounding

// The world unit vector of every beam of the last scan seen on this thread (Scan::
// BeamDirections: the layout's table rotated by the heading, the bits of Scan::BeamDirection).
// A chain that drives straight keeps its heading for many scans, so most scans reuse them.
class BeamDirections {
 public:
  const Vec2& operator()(const Scan& scan, std::size_t i) {
    if (!Same(scan)) {
      heading_ = Bits(scan.sensor_pose.heading);
      angle_min_ = Bits(scan.angle_min);
      increment_ = Bits(scan.angle_increment);
      scan.BeamDirections(&directions_);
    }
    return directions_[i];
  }

 private:
  static std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }
  bool Same(const Scan& scan) const {
    return directions_.size() == scan.size() && heading_ == Bits(scan.sensor_pose.heading) &&
           angle_min_ == Bits(scan.angle_min) && increment_ == Bits(scan.angle_increment);
  }

  std::uint64_t heading_ = 0;
  std::uint64_t angle_min_ = 0;
  std::uint64_t increment_ = 0;
  std::vector<Vec2> directions_;
};

// Per thread: the beam directions, and the hit-point cache of the scan being read (kept to
// keep its memory).
struct ThreadCache {
  BeamDirections directions;
  std::vector<Vec2> points;
  std::vector<unsigned char> known;
};

ThreadCache& Cache() {
  thread_local ThreadCache cache;
  return cache;
}

BeamDirections& ThreadBeamDirections() { return Cache().directions; }

// One scan's features: its hit points (each computed once, when first needed) and
// tan(max_incidence) (once).
class FeatureReader {
 public:
  FeatureReader(const Scan& scan, const FeatureParams& params)
      : scan_(scan),
        params_(params),
        tan_incidence_(std::tan(params.max_incidence)),
        cos_incidence_(std::cos(params.max_incidence)),
        directions_(Cache().directions),
        points_(Cache().points),
        known_(Cache().known) {
    points_.resize(scan.size());
    known_.assign(scan.size(), 0);
  }

  // Scan::HitPoint(i), bit for bit: position + range * BeamDirection(i).
  Vec2 Point(std::size_t i) const {
    if (!known_[i]) {
      points_[i] = scan_.sensor_pose.position + scan_.ranges[i] * directions_(scan_, i);
      known_[i] = 1;
    }
    return points_[i];
  }

  // DeltaD with tan(max_incidence) computed once.
  double Delta(double range) const {
    return std::max(params_.delta_d_min, range * scan_.angle_increment * tan_incidence_);
  }

  bool RangeJump(std::size_t i, std::size_t j) const {
    const double near = std::min(scan_.ranges[i], scan_.ranges[j]);
    return std::abs(scan_.ranges[i] - scan_.ranges[j]) > Delta(near);
  }

  // Whether return c continues the straight surface through returns a and b (in that
  // order): a flat wall seen at grazing incidence jumps in range between beams but its
  // returns stay on one line, so it is one obstacle, not a row of fragments with false open
  // points.
  bool ContinuesLine(std::size_t a, std::size_t b, std::size_t c) const {
    if (!scan_.HasReturn(a)) return false;
    const Vec2 pa = Point(a);
    const Vec2 pb = Point(b);
    const Vec2 pc = Point(c);
    const Vec2 along = pb - pa;
    const double length = Norm(along);
    if (length <= 0.0 || Dot(pc - pb, along) <= 0.0) return false;
    const double off_line = std::abs(Cross(along, pc - pb)) / length;
    return off_line <= kLineTolerance + kLineTolerancePerMetre * scan_.ranges[c];
  }

  // Beams i and j = i + 1 (both with returns) see different obstacles.
  bool Jump(std::size_t i, std::size_t j) const {
    if (!RangeJump(i, j)) return false;
    if (i > 0 && ContinuesLine(i - 1, i, j)) return false;
    if (j + 1 < scan_.size() && ContinuesLine(j + 1, j, i)) return false;
    return true;
  }

  // Whether the beam next to a cluster end (index `outside`) leaves that end open: it
  // returns nothing, or something farther by more than delta_d. Beams on the own body say
  // nothing about what lies behind it, so they are looked past, to the first beam beyond
  // them (none before the edge of the view: no open end, as at the edge itself). Other
  // unknown beams (NaN from the scan filter) count as no return, as before.
  bool OpensAt(std::size_t end, std::size_t outside) const {
    const std::size_t beyond = PastOwnBody(end, outside);
    if (beyond == kNone) return false;
    if (!scan_.HasReturn(beyond)) return true;
    return scan_.ranges[beyond] > scan_.ranges[end] && Jump(end, beyond);
  }

  // The first beam from `outside` on, away from `end`, that is not the own body; kNone if
  // the view ends first.
  std::size_t PastOwnBody(std::size_t end, std::size_t outside) const {
    std::size_t k = outside;
    while (scan_.OwnBody(k)) {
      if (outside > end) {
        if (k + 1 >= scan_.size()) return kNone;
        ++k;
      } else {
        if (k == 0) return kNone;
        --k;
      }
    }
    return k;
  }
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);

  // Whether a cluster end is only where the sensor stops resolving a wall seen at grazing
  // incidence, not an end of the obstacle: the surface through the end's last two returns,
  // carried on, would cross the next beam beyond range_max (or never), so that beam's lack
  // of a return says nothing. Where the wall's continuation would have been within range,
  // the empty beam proves the wall ends there; where the next beam turns away from the
  // wall's line, it shows free space beside the end.
  bool GrazingEnd(std::size_t end, std::size_t inner, std::size_t outside) const {
    // Past the own body only (OpensAt looked there); the view ends first: no grazing end.
    outside = PastOwnBody(end, outside);
    if (outside == kNone) return false;
    if (scan_.HasReturn(outside) || end == inner) return false;
    // Near ends are kept: their sub-goal is close, and from there the rest of the wall (if
    // any) is seen; only far grazing ends would lead the robot along a wall for nothing.
    if (scan_.ranges[end] < 0.5 * scan_.range_max) return false;
    const Vec2 p_end = Point(end);
    const Vec2 surface = Normalized(p_end - Point(inner));
    const Vec2 sensor = scan_.sensor_pose.position;
    const Vec2 beam = Normalized(p_end - sensor);
    // |sin| of the angle between beam and surface = cos of the incidence angle.
    if (std::abs(Cross(surface, beam)) >= cos_incidence_) return false;
    const Vec2 next = directions_(scan_, outside);
    const double denominator = Cross(next, surface);
    if (std::abs(denominator) < 1e-12) return true;
    const double t = Cross(p_end - sensor, surface) / denominator;  // along the next beam
    // t <= 0: the next beam turns away from the wall's line, and the empty beam shows free
    // space beside the end: a real way round.
    return t > scan_.range_max;
  }

 private:
  const Scan& scan_;
  const FeatureParams& params_;
  double tan_incidence_;
  double cos_incidence_;
  BeamDirections& directions_;
  std::vector<Vec2>& points_;
  std::vector<unsigned char>& known_;
};

}  // namespace

void HitPoints(const Scan& scan, std::vector<Vec2>* points) {
  BeamDirections& directions = ThreadBeamDirections();
  points->resize(scan.size());
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.HasReturn(i)) {
      (*points)[i] = scan.sensor_pose.position + scan.ranges[i] * directions(scan, i);
    }
  }
}

ScanFeatures ExtractFeatures(const Scan& scan, const FeatureParams& params) {
  ScanFeatures features;
  const FeatureReader reader(scan, params);
  const std::size_t n = scan.size();
  std::size_t i = 0;
  while (i < n) {
    if (!scan.HasReturn(i)) {
      ++i;
      continue;
    }
    ScanCluster cluster{i, i};
    while (cluster.last + 1 < n && scan.HasReturn(cluster.last + 1) &&
           !reader.Jump(cluster.last, cluster.last + 1)) {
      ++cluster.last;
    }
    features.clusters.push_back(cluster);
    i = cluster.last + 1;
  }
  for (std::size_t c = 0; c < features.clusters.size(); ++c) {
    const ScanCluster& cluster = features.clusters[c];
    auto add = [&](std::size_t beam, int side) {
      features.open_points.push_back(
          OpenPoint{beam, reader.Point(beam), scan.ranges[beam], side, c});
    };
    const std::size_t first_inner = std::min(cluster.first + 1, cluster.last);
    const std::size_t last_inner = cluster.last > cluster.first ? cluster.last - 1 : cluster.last;
    if (cluster.first > 0 && reader.OpensAt(cluster.first, cluster.first - 1) &&
        !reader.GrazingEnd(cluster.first, first_inner, cluster.first - 1)) {
      add(cluster.first, -1);
    }
    if (cluster.last + 1 < n && reader.OpensAt(cluster.last, cluster.last + 1) &&
        !reader.GrazingEnd(cluster.last, last_inner, cluster.last + 1)) {
      add(cluster.last, +1);
    }
  }
  return features;
}

}  // namespace centibug::planners
