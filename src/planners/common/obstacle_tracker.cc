#include "planners/common/obstacle_tracker.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace centibug::planners {

namespace {

Vec2 CentreSlope(const std::deque<std::pair<double, Vec2>>& centres) {
  if (centres.size() < 2) return {};
  double mean_t = 0.0;
  Vec2 mean_c;
  for (const auto& [t, c] : centres) {
    mean_t += t;
    mean_c = mean_c + c;
  }
  const double n = static_cast<double>(centres.size());
  mean_t /= n;
  mean_c = mean_c / n;
  double stt = 0.0;
  Vec2 stc;
  for (const auto& [t, c] : centres) {
    stt += (t - mean_t) * (t - mean_t);
    stc = stc + (c - mean_c) * (t - mean_t);
  }
  return stt > 0.0 ? stc / stt : Vec2{};
}

}  // namespace

ObstacleTracker::ObstacleTracker(TrackerParams params) : params_(params) {}

bool ObstacleTracker::SeenThrough(const Scan& reference, Vec2 sensor, Vec2 point) const {
  if (!ScanSeesThrough(reference, point, params_.free_margin)) return false;
  if (params_.range_allowance <= 0.0) return true;
  const Vec2 deeper = point + Normalized(point - sensor) * params_.range_allowance;
  // The old beam's own noise is allowed for once: the margin without the allowance.
  return ScanSeesThrough(reference, deeper,
                         std::max(0.0, params_.free_margin - params_.range_allowance));
}

const Scan* ObstacleTracker::Reference(double now) const {
  for (auto it = past_.rbegin(); it != past_.rend(); ++it) {
    if (it->time <= now - params_.baseline) return &*it;
  }
  return nullptr;
}

TrackerUpdate ObstacleTracker::Update(const Scan& scan, const ScanFeatures& features,
                                      PointMemory* memory) {
  TrackerUpdate update;
  const double now = scan.time;
  const Scan* reference = Reference(now);
  std::vector<bool> taken(tracks_.size(), false);
  // Scan::HitPoint of every return, bit for bit (with the sines and cosines of the last scan
  // layout kept).
  std::vector<Vec2> hits;
  HitPoints(scan, &hits);
  std::vector<Vec2> points;
  for (const ScanCluster& cluster : features.clusters) {
    points.clear();
    Vec2 centre;
    for (std::size_t beam = cluster.first; beam <= cluster.last; ++beam) {
      points.push_back(hits[beam]);
      centre = centre + points.back();
    }
    centre = centre / static_cast<double>(points.size());
    // Only the near side is seen: push the centre back by half the visible half-width, so
    // that it stays near the obstacle's middle as the viewpoint turns (a disc's visible arc
    // has its centroid about 0.6 R in front of the disc's centre).
    const double half_width = 0.5 * Distance(points.front(), points.back());
    centre = centre + Normalized(centre - scan.sensor_pose.position) * (0.5 * half_width);
    // The extent's radius matters only for an obstacle classed moving (its extent, and the
    // trail it erases from memory): computed below for those alone.
    const auto extent_radius = [&] {
      double radius = 0.0;
      for (const Vec2& p : points) radius = std::max(radius, Distance(p, centre));
      return radius + params_.depth_margin;
    };
    // Moved in: at least min_violating returns, and violating_fraction of them, where the
    // reference scan saw through. The count stops once the returns left cannot reach that.
    const double count = static_cast<double>(points.size());
    const auto moves_in = [&](int violating) {
      return violating >= params_.min_violating &&
             violating >= params_.violating_fraction * count;
    };
    int violating = 0;
    if (reference != nullptr) {
      for (std::size_t k = 0; k < points.size(); ++k) {
        const int rest = static_cast<int>(points.size() - k);
        if (!moves_in(violating + rest)) break;
        violating += SeenThrough(*reference, scan.sensor_pose.position, points[k]) ? 1 : 0;
      }
    }
    const bool moved_in = moves_in(violating);

    // Associate with the nearest free track within the gate.
    std::size_t best = tracks_.size();
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < tracks_.size(); ++i) {
      if (i < taken.size() && taken[i]) continue;
      const double gate = params_.gate + 2.0 * (now - tracks_[i].last_seen);
      const double d = Distance(tracks_[i].extent.center, centre);
      if (d < gate && d < best_distance) {
        best = i;
        best_distance = d;
      }
    }
    if (best == tracks_.size()) {
      MovingTrack track;
      track.id = next_id_++;
      track.first_seen = now;
      tracks_.push_back(track);
      taken.push_back(true);
    } else {
      taken[best] = true;
    }
    MovingTrack& track = tracks_[best];
    const double radius = moved_in || track.moving ? extent_radius() : 0.0;
    track.extent = Circle{centre, radius};
    track.last_seen = now;
    track.centres.emplace_back(now, centre);
    while (!track.centres.empty() && track.centres.front().first < now - params_.history) {
      track.centres.pop_front();
    }
    if (moved_in && !track.moving) {
      track.moving = true;
      track.classified_at = now;
      update.identification_time += now - track.first_seen;
      // While it was still unknown its returns went into S_obs: take that trail out again.
      if (memory != nullptr) {
        for (const auto& [time, c] : track.centres) memory->EraseWithin(c, radius);
      }
    }
    if (track.moving) {
      // Eq 9, V = (O_t+1 - O_t) / dt, taken as the least-squares slope of the centre over
      // the history window: a single pair of scans is off by the beam quantisation of the
      // visible extent (about d * dtheta / 2 per scan).
      track.velocity = CentreSlope(track.centres);
      if (memory != nullptr) memory->EraseWithin(centre, radius);
    } else if (now - track.first_seen >= params_.confirm) {
      // Only an obstacle that has had time to show it moves is remembered as static, so a
      // moving one leaves no trail in S_obs before it is recognised.
      update.static_points.insert(update.static_points.end(), points.begin(), points.end());
    }
  }
  // Drop tracks not seen for a while (erase_if keeps the order of the others).
  std::erase_if(tracks_,
                [&](const MovingTrack& track) { return !(now - track.last_seen <= params_.forget); });
  for (const MovingTrack& track : tracks_) {
    if (track.moving && track.last_seen == now) update.moving.push_back(&track);
  }
  // Keep this scan and drop those older than the history. The last one dropped lends its
  // buffers to the copy; the second loop drops the new one too if it is already too old
  // (history < 0), as pushing first and dropping after did.
  const auto too_old = [&] { return past_.front().time < now - params_.history; };
  Scan recycled;
  while (!past_.empty() && too_old()) {
    recycled = std::move(past_.front());
    past_.pop_front();
  }
  recycled = scan;
  past_.push_back(std::move(recycled));
  while (!past_.empty() && too_old()) past_.pop_front();
  return update;
}

}  // namespace centibug::planners
