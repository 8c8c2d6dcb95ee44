// Back and forth between two points: a triangle wave of the distance along a -> b.
#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/motion_models.h"

namespace centibug {
namespace {

class Bounce final : public ObstacleMotion {
 public:
  Bounce(Vec2 a, Vec2 b, double speed)
      : a_(a), b_(b), speed_(speed), length_(Distance(a, b)), out_heading_(AngleOf(b - a)) {}

  std::optional<Pose2> PoseAt(double t) const override {
    const double travelled = std::max(t, 0.0) * speed_;
    // fmod of a non-negative value: the phase in one round trip [0, 2 * length).
    const double phase = std::fmod(travelled, 2.0 * length_);
    const bool outward = phase < length_;
    const double along = outward ? phase : 2.0 * length_ - phase;
    const Vec2 position = a_ + (b_ - a_) * (along / length_);
    return Pose2{position, outward ? out_heading_ : WrapAngle(out_heading_ + kPi)};
  }

  // Legs of length L / speed, outward on even ones; it turns round (heading + pi) between
  // two legs, which is where PoseAt's fmod wraps.
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    const Pose2 out_pose{a_, out_heading_};
    if (t0 < 0.0) {  // waiting at a
      out->push_back(MotionPiece{t0, std::min(t1, 0.0), true, out_pose, {}, 0.0, 0.0});
      if (t1 <= 0.0) return;
      t0 = 0.0;
    }
    const double leg = length_ / speed_;
    const double first = std::floor(t0 / leg);
    if (std::ceil(t1 / leg) - first > kMaxMotionPieces) {
      // Back and forth many times within the span: anywhere on the segment, any heading.
      out->push_back(
          MotionPiece{t0, t1, true, Pose2{(a_ + b_) * 0.5, out_heading_}, {}, 0.0, 0.5 * length_});
      return;
    }
    const Vec2 velocity = (b_ - a_) * (speed_ / length_);
    // Consecutive pieces share their end times, so they cover [t0, t1] without gaps even
    // where k * leg rounds to either side of t0.
    double piece_start = t0;
    for (double k = first;; k += 1.0) {
      const double start = k * leg;
      const double end = std::max(std::min((k + 1.0) * leg, t1), piece_start);
      const bool outward = std::fmod(k, 2.0) == 0.0;
      const Vec2 from = outward ? a_ : b_;
      const double heading = outward ? out_heading_ : WrapAngle(out_heading_ + kPi);
      const Vec2 v = outward ? velocity : -velocity;
      out->push_back(MotionPiece{piece_start, end, true,
                                 Pose2{from + v * (piece_start - start), heading}, v, 0.0, 0.0});
      if (end >= t1) return;
      piece_start = end;
    }
  }

  double MaxSpeed() const override { return speed_; }
  std::string Name() const override { return "bounce"; }

 private:
  Vec2 a_;
  Vec2 b_;
  double speed_;
  double length_;
  double out_heading_;
};

}  // namespace

std::shared_ptr<const ObstacleMotion> BounceMotion(Vec2 a, Vec2 b, double speed) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) {
    throw std::invalid_argument("bounce motion: a and b must be finite");
  }
  if (!(Distance(a, b) > kGeomEps)) {
    throw std::invalid_argument("bounce motion: a and b must be distinct points");
  }
  if (!(speed > 0.0) || !std::isfinite(speed)) {
    throw std::invalid_argument("bounce motion: speed must be > 0 and finite");
  }
  return std::make_shared<Bounce>(a, b, speed);
}

}  // namespace centibug
