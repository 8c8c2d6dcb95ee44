// Constant velocity on a straight line, with a wait before start_time and a stop after
// end_time.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/motion_models.h"

namespace centibug {
namespace {

class ConstantVelocity final : public ObstacleMotion {
 public:
  ConstantVelocity(const Pose2& start, Vec2 velocity, double start_time,
                   std::optional<double> end_time)
      : start_(start), velocity_(velocity), start_time_(start_time), end_time_(end_time) {}

  std::optional<Pose2> PoseAt(double t) const override {
    double elapsed = std::max(t - start_time_, 0.0);
    if (end_time_) elapsed = std::min(elapsed, *end_time_ - start_time_);
    return Pose2{start_.position + velocity_ * elapsed, start_.heading};
  }

  // Up to three pieces, cut where the velocity jumps: it sets off at start_time and stops
  // at end_time.
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    const double stop = end_time_.value_or(std::numeric_limits<double>::infinity());
    const auto push = [&](double from, double to) {
      const double mid = 0.5 * (from + to);
      const Vec2 velocity = mid > start_time_ && mid < stop ? velocity_ : Vec2{};
      out->push_back(MotionPiece{from, to, true, *PoseAt(from), velocity, 0.0, 0.0});
    };
    double from = t0;
    for (const double cut : {start_time_, stop}) {
      if (cut > from && cut < t1) {
        push(from, cut);
        from = cut;
      }
    }
    push(from, t1);
  }

  double MaxSpeed() const override { return Norm(velocity_); }
  std::string Name() const override { return "constant"; }

 private:
  Pose2 start_;
  Vec2 velocity_;
  double start_time_;
  std::optional<double> end_time_;
};

bool Finite(Vec2 v) { return std::isfinite(v.x) && std::isfinite(v.y); }

}  // namespace

std::shared_ptr<const ObstacleMotion> ConstantVelocityMotion(const Pose2& start, Vec2 velocity,
                                                             double start_time,
                                                             std::optional<double> end_time) {
  if (!Finite(start.position) || !std::isfinite(start.heading) || !Finite(velocity) ||
      !std::isfinite(start_time)) {
    throw std::invalid_argument("constant motion: start, velocity and start_time must be finite");
  }
  if (end_time && !(std::isfinite(*end_time) && *end_time >= start_time)) {
    throw std::invalid_argument("constant motion: end_time must be finite and >= start_time");
  }
  return std::make_shared<ConstantVelocity>(start, velocity, start_time, end_time);
}

}  // namespace centibug
