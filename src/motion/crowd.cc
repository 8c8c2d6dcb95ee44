// Recorded pedestrian tracks as moving discs laid over an arena.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/motion_models.h"

namespace centibug {
namespace {

bool Inside(Vec2 p, const Aabb& box) {
  return p.x >= box.min.x && p.x <= box.max.x && p.y >= box.min.y && p.y <= box.max.y;
}

// Whether the track begins during the run deeper than options.entry_margin inside the region.
bool PopsUpInside(const Track& track, const CrowdOptions& options) {
  if (!options.entry_margin || !options.region) return false;
  const TrackSample& first = track.samples.front();
  if (first.t - options.time_offset <= 0.0) return false;  // already there at t = 0
  const double m = *options.entry_margin;
  const Aabb inner{options.region->min + Vec2{m, m}, options.region->max - Vec2{m, m}};
  return inner.min.x < inner.max.x && inner.min.y < inner.max.y && Inside(first.position, inner);
}

// Whether the track is in the run at all and, with a region, enters it during the run.
bool Selected(const Track& track, const CrowdOptions& options) {
  if (PopsUpInside(track, options)) return false;
  for (const TrackSample& s : track.samples) {
    if (s.t - options.time_offset < 0.0) continue;
    if (!options.region || Inside(s.position, *options.region)) return true;
  }
  return false;
}

}  // namespace

std::vector<MovingDisc> MakeCrowd(const std::vector<Track>& tracks, const CrowdOptions& options) {
  if (!(options.radius > 0.0) || !std::isfinite(options.radius)) {
    throw std::invalid_argument("crowd: radius must be > 0 and finite");
  }
  if (!std::isfinite(options.time_offset) || !std::isfinite(options.rotate) ||
      !std::isfinite(options.translate.x) || !std::isfinite(options.translate.y)) {
    throw std::invalid_argument("crowd: time_offset, rotate and translate must be finite");
  }
  if (options.region && !(options.region->min.x < options.region->max.x &&
                          options.region->min.y < options.region->max.y)) {
    throw std::invalid_argument("crowd: region needs xmin < xmax and ymin < ymax");
  }
  if (options.max_pedestrians && *options.max_pedestrians < 0) {
    throw std::invalid_argument("crowd: max_pedestrians must be >= 0");
  }
  if (options.entry_margin &&
      !(*options.entry_margin >= 0.0 && std::isfinite(*options.entry_margin))) {
    throw std::invalid_argument("crowd: entry_margin must be >= 0 and finite");
  }
  std::vector<const Track*> kept;
  for (const Track& track : tracks) {
    if (track.samples.size() >= 2 && Selected(track, options)) kept.push_back(&track);
  }
  // First appearance, then pedestrian id: independent of the input order.
  std::stable_sort(kept.begin(), kept.end(), [](const Track* a, const Track* b) {
    if (a->samples.front().t != b->samples.front().t) {
      return a->samples.front().t < b->samples.front().t;
    }
    return a->pedestrian_id < b->pedestrian_id;
  });
  if (options.max_pedestrians && kept.size() > static_cast<std::size_t>(*options.max_pedestrians)) {
    kept.resize(static_cast<std::size_t>(*options.max_pedestrians));
  }
  const Vec2 pivot =
      options.region ? (options.region->min + options.region->max) * 0.5 : Vec2{0.0, 0.0};
  std::vector<MovingDisc> discs;
  discs.reserve(kept.size());
  for (const Track* track : kept) {
    std::vector<TrackSample> samples;
    samples.reserve(track->samples.size());
    for (const TrackSample& s : track->samples) {
      const Vec2 placed = pivot + Rotated(s.position - pivot, options.rotate) + options.translate;
      samples.push_back(TrackSample{s.t - options.time_offset, placed});
    }
    discs.push_back(MovingDisc{track->pedestrian_id, Circle{{0.0, 0.0}, options.radius},
                               TrackReplayMotion(std::move(samples))});
  }
  return discs;
}

}  // namespace centibug
