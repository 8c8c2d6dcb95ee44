// Waypoint path, stop-turn-go: a precomputed timeline of move, dwell and turn phases,
// looked up by time (periodic when looping), so PoseAt is a pure function.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/motion_models.h"

namespace centibug {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One piece of the timeline over [t0, t1): position from `from` to `to` and heading from
// `heading0` turning by `turn` (both linear in time). A dwell has from == to and turn 0.
struct Phase {
  double t0 = 0.0;
  double t1 = 0.0;
  Vec2 from;
  Vec2 to;
  double heading0 = 0.0;
  double turn = 0.0;
};

class Waypoints final : public ObstacleMotion {
 public:
  Waypoints(const std::vector<Vec2>& points, double speed, const std::vector<double>& dwell,
            double turn_rate, bool loop)
      : speed_(speed), loop_(loop) {
    const std::size_t n = points.size();
    const std::size_t legs = loop ? n : n - 1;
    const auto leg_heading = [&](std::size_t k) {
      return AngleOf(points[(k + 1) % n] - points[k]);
    };
    const auto dwell_at = [&](std::size_t i) { return dwell.empty() ? 0.0 : dwell[i]; };
    double t = 0.0;
    const auto add = [&](double duration, Vec2 from, Vec2 to, double heading0, double turn) {
      if (!(duration > 0.0)) return;
      phases_.push_back(Phase{t, t + duration, from, to, heading0, turn});
      t += duration;
    };
    start_ = Pose2{points[0], leg_heading(0)};
    add(dwell_at(0), points[0], points[0], start_.heading, 0.0);
    cycle_start_ = t;
    for (std::size_t k = 0; k < legs; ++k) {
      const Vec2 from = points[k];
      const std::size_t j = (k + 1) % n;
      const Vec2 to = points[j];
      const double heading = leg_heading(k);
      add(Distance(from, to) / speed, from, to, heading, 0.0);
      end_ = Pose2{to, heading};
      const bool last = !loop && j == n - 1;
      if (last) {
        add(dwell_at(j), to, to, heading, 0.0);
        break;
      }
      add(dwell_at(j), to, to, heading, 0.0);
      // Turn the short way to the next leg (back to leg 0 after the closing leg).
      const double turn = WrapAngle(leg_heading((k + 1) % legs) - heading);
      add(std::abs(turn) / turn_rate, to, to, heading, turn);
      end_ = Pose2{to, WrapAngle(heading + turn)};
    }
    end_time_ = t;
  }

  std::optional<Pose2> PoseAt(double t) const override {
    if (!(t > 0.0)) return start_;
    double tau = t;
    if (loop_ && t >= cycle_start_) {
      tau = cycle_start_ + std::fmod(t - cycle_start_, end_time_ - cycle_start_);
    } else if (t >= end_time_) {
      return end_;
    }
    const auto phase = std::upper_bound(phases_.begin(), phases_.end(), tau,
                                        [](double time, const Phase& p) { return time < p.t1; });
    if (phase == phases_.end()) return end_;  // rounding at the very end of a cycle
    const double s = std::clamp((tau - phase->t0) / (phase->t1 - phase->t0), 0.0, 1.0);
    return Pose2{phase->from + (phase->to - phase->from) * s,
                 WrapAngle(phase->heading0 + phase->turn * s)};
  }

  // One piece per phase (move, dwell or turn, each uniform), looked up as PoseAt looks up
  // its phase, so the cuts fall where PoseAt changes phase.
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    const std::size_t first_piece = out->size();
    double from = t0;
    if (from < 0.0) {  // waiting at points[0]
      out->push_back(MotionPiece{from, std::min(t1, 0.0), true, start_, {}, 0.0, 0.0});
      if (t1 <= 0.0) return;
      from = 0.0;
    }
    for (;;) {
      if (out->size() - first_piece > static_cast<std::size_t>(kMaxMotionPieces)) {
        // Many phases within the span: within the farthest waypoint of where it starts.
        out->resize(first_piece);
        const Pose2 start = *PoseAt(t0);
        double slack = 0.0;
        for (const Phase& phase : phases_) {
          slack = std::max(
              {slack, Distance(phase.from, start.position), Distance(phase.to, start.position)});
        }
        out->push_back(MotionPiece{t0, t1, true, start, {}, 0.0, slack});
        return;
      }
      const Pose2 pose = *PoseAt(from);
      double tau = from;
      if (loop_ && from >= cycle_start_) {
        tau = cycle_start_ + std::fmod(from - cycle_start_, end_time_ - cycle_start_);
      } else if (from >= end_time_) {
        out->push_back(MotionPiece{from, t1, true, pose, {}, 0.0, 0.0});  // stopped at the end
        return;
      }
      const auto phase = std::upper_bound(phases_.begin(), phases_.end(), tau,
                                          [](double time, const Phase& p) { return time < p.t1; });
      Vec2 velocity;
      double turn_rate = 0.0;
      double remaining = 0.0;  // rounding at the very end of a cycle: PoseAt gives end_
      if (phase != phases_.end()) {
        const double duration = phase->t1 - phase->t0;
        velocity = (phase->to - phase->from) / duration;
        turn_rate = phase->turn / duration;
        remaining = phase->t1 - tau;
      }
      // At least one representable step, so the walk always advances.
      const double end = std::min(std::max(from + remaining, std::nextafter(from, kInfinity)), t1);
      out->push_back(MotionPiece{from, end, true, pose, velocity, turn_rate, 0.0});
      if (end >= t1) return;
      from = end;
    }
  }

  double MaxSpeed() const override { return speed_; }
  std::string Name() const override { return "waypoints"; }

 private:
  double speed_;
  bool loop_;
  std::vector<Phase> phases_;
  Pose2 start_;
  Pose2 end_;  // where the timeline ends (the last point, or back at the start when looping)
  double cycle_start_ = 0.0;
  double end_time_ = 0.0;
};

}  // namespace

std::shared_ptr<const ObstacleMotion> WaypointMotion(std::vector<Vec2> points, double speed,
                                                     std::vector<double> dwell, double turn_rate,
                                                     bool loop) {
  if (points.size() < 2) {
    throw std::invalid_argument("waypoint motion: needs at least 2 points, got " +
                                std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y)) {
      throw std::invalid_argument("waypoint motion: point " + std::to_string(i) + " is not finite");
    }
    const Vec2 next = points[(i + 1) % points.size()];
    const bool leg = loop || i + 1 < points.size();
    if (leg && !(Distance(points[i], next) > kGeomEps)) {
      throw std::invalid_argument("waypoint motion: point " + std::to_string(i) +
                                  " repeats the next one (a leg of zero length)");
    }
  }
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    throw std::invalid_argument("waypoint motion: speed must be > 0 and finite");
  }
  if (!(turn_rate > 0.0)) throw std::invalid_argument("waypoint motion: turn_rate must be > 0");
  if (!dwell.empty() && dwell.size() != points.size()) {
    throw std::invalid_argument("waypoint motion: dwell needs one entry per point (" +
                                std::to_string(points.size()) + "), got " +
                                std::to_string(dwell.size()));
  }
  for (const double d : dwell) {
    if (!(d >= 0.0) || !std::isfinite(d)) {
      throw std::invalid_argument("waypoint motion: dwell times must be >= 0 and finite");
    }
  }
  return std::make_shared<Waypoints>(points, speed, dwell, turn_rate, loop);
}

}  // namespace centibug
