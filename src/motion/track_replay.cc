// Replay of a recorded track: linear interpolation between samples, absent outside it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/motion_models.h"

namespace centibug {
namespace {

class TrackReplay final : public ObstacleMotion {
 public:
  explicit TrackReplay(std::vector<TrackSample> samples) : samples_(std::move(samples)) {
    const std::size_t segments = samples_.size() - 1;
    headings_.assign(segments, 0.0);
    std::vector<bool> known(segments, false);
    for (std::size_t i = 0; i < segments; ++i) {
      const Vec2 step = samples_[i + 1].position - samples_[i].position;
      const double duration = samples_[i + 1].t - samples_[i].t;
      max_speed_ = std::max(max_speed_, Norm(step) / duration);
      if (Norm(step) > kGeomEps) {
        headings_[i] = AngleOf(step);
        known[i] = true;
      }
    }
    // A standing segment keeps the previous heading; leading ones take the first known.
    std::optional<double> last;
    for (std::size_t i = 0; i < segments; ++i) {
      if (known[i]) {
        last = headings_[i];
      } else if (last) {
        headings_[i] = *last;
      }
    }
    const auto first_known = std::find(known.begin(), known.end(), true);
    if (first_known != known.end()) {
      const double first = headings_[static_cast<std::size_t>(first_known - known.begin())];
      for (auto it = known.begin(); it != first_known; ++it) {
        headings_[static_cast<std::size_t>(it - known.begin())] = first;
      }
    }
  }

  std::optional<Pose2> PoseAt(double t) const override {
    if (!(t >= samples_.front().t) || !(t <= samples_.back().t)) return std::nullopt;
    return PoseOnSegment(SegmentAt(t), t);
  }

  // Absent before the first sample and after the last; one piece per segment in between
  // (the heading jumps at every sample).
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    const double first = samples_.front().t;
    const double last = samples_.back().t;
    if (t0 < first) out->push_back(MotionPiece{t0, std::min(t1, first), false, {}, {}, 0.0, 0.0});
    const double lo = std::max(t0, first);
    const double hi = std::min(t1, last);
    if (lo < hi || (t0 == t1 && lo == hi)) AppendPresent(lo, hi, out);
    if (t1 > last) out->push_back(MotionPiece{std::max(t0, last), t1, false, {}, {}, 0.0, 0.0});
  }

  double MaxSpeed() const override { return max_speed_; }
  std::string Name() const override { return "track"; }

 private:
  // Index of the segment holding t (first sample <= t <= last sample): the one before the
  // first sample later than t, the last segment at t_last.
  std::size_t SegmentAt(double t) const {
    const auto later =
        std::upper_bound(samples_.begin(), samples_.end(), t,
                         [](double time, const TrackSample& s) { return time < s.t; });
    const std::size_t i = static_cast<std::size_t>(later - samples_.begin());
    return std::min(i, samples_.size() - 1) - 1;
  }

  Pose2 PoseOnSegment(std::size_t i, double t) const {
    const TrackSample& a = samples_[i];
    const TrackSample& b = samples_[i + 1];
    const double s = (t - a.t) / (b.t - a.t);
    return Pose2{a.position + (b.position - a.position) * s, headings_[i]};
  }

  // Pieces over [lo, hi] within the track.
  void AppendPresent(double lo, double hi, std::vector<MotionPiece>* out) const {
    const std::size_t begin = SegmentAt(lo);
    std::size_t end = lo < hi ? SegmentAt(hi) + 1 : begin + 1;  // one past the last
    if (end - 1 > begin && samples_[end - 1].t >= hi) --end;    // no piece of length 0 at hi
    if (end - begin > static_cast<std::size_t>(kMaxMotionPieces)) {
      // Many samples within the span: within the farthest sample of where it starts.
      const Pose2 start = PoseOnSegment(begin, lo);
      double slack = Distance(PoseOnSegment(end - 1, hi).position, start.position);
      for (std::size_t k = begin + 1; k < end; ++k) {
        slack = std::max(slack, Distance(samples_[k].position, start.position));
      }
      out->push_back(MotionPiece{lo, hi, true, start, {}, 0.0, slack});
      return;
    }
    double from = lo;
    for (std::size_t i = begin; i < end; ++i) {
      const TrackSample& a = samples_[i];
      const TrackSample& b = samples_[i + 1];
      const double to = i + 1 == end ? hi : b.t;
      const Vec2 velocity = (b.position - a.position) / (b.t - a.t);
      out->push_back(MotionPiece{from, to, true, PoseOnSegment(i, from), velocity, 0.0, 0.0});
      from = to;
    }
  }

  std::vector<TrackSample> samples_;
  std::vector<double> headings_;  // per segment
  double max_speed_ = 0.0;
};

}  // namespace

std::shared_ptr<const ObstacleMotion> TrackReplayMotion(std::vector<TrackSample> samples) {
  if (samples.size() < 2) {
    throw std::invalid_argument("track motion: needs at least 2 samples, got " +
                                std::to_string(samples.size()));
  }
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrackSample& s = samples[i];
    if (!std::isfinite(s.t) || !std::isfinite(s.position.x) || !std::isfinite(s.position.y)) {
      throw std::invalid_argument("track motion: sample " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(s.t > samples[i - 1].t)) {
      throw std::invalid_argument("track motion: sample times must increase strictly (sample " +
                                  std::to_string(i) + ")");
    }
  }
  return std::make_shared<TrackReplay>(std::move(samples));
}

}  // namespace centibug
