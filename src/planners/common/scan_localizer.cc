// Scan-to-map localisation (see scan_localizer.h; docs/noise.md "Localisation").
#include "planners/common/scan_localizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace centibug::planner_common {
namespace {

using Vec3 = ScanLocalizer::Vec3;
using Mat3 = ScanLocalizer::Mat3;
using Mat6 = ScanLocalizer::Mat6;

/// [m], [rad] driven or turned since the last match before the next one: a match a step
/// would cost more than the planner, and the drift of 2 cm is a fraction of a millimetre.
constexpr double kMatchEveryMetres = 0.02;
constexpr double kMatchEveryRadians = 0.05;
/// Returns beyond this are left out of the match: a heading error moves far returns most.
constexpr double kMatchRange = 2.5;
/// [m] a return is paired with the nearest mapped point within this of it, plus three
/// sigmas of where the pose uncertainty can put it.
constexpr double kGateBase = 0.04;
constexpr double kGateMax = 0.3;
/// Neighbouring returns farther apart than this do not make a wall's direction.
constexpr double kNormalSpan = 0.08;
/// [m^2] a heading error counts as the position error it makes this far away.
constexpr double kLeverSquared = 1.0;
/// [m^2] the pose's variance (position plus heading at kLeverSquared) must have grown by
/// this since the last match for the next.
constexpr double kMinGrowth = 1e-6;
/// sin of the largest bend between a return's two neighbours for them to make one wall.
constexpr double kStraightness = 0.2;
/// cos of the largest angle between a return's wall and the mapped wall it is paired with.
constexpr double kSameFacing = 0.9;
/// A match needs this many pairs; fewer leave the pose to odometry.
constexpr std::size_t kMinPairs = 12;
/// Returns of one scan are not independent (one wall, one range bias): the information of
/// at most this many counts, however many pair.
constexpr double kIndependentPairs = 20.0;
/// Gauss-Newton iterations of one match (the pairs are found again each time).
constexpr int kIterations = 4;
/// The drift model (fixed errors, docs/noise.md) is what the filter assumes; what it
/// leaves out (wheel slip, a model only nearly right) is counted as fresh noise of this
/// fraction of the declared drift, per metre driven and per radian turned.
constexpr double kUnmodelledFraction = 0.2;
/// The estimated errors are kept within this many declared sigmas.
constexpr double kDriftClampSigmas = 5.0;
/// [s] a return joins the map once its cell has been seen this long, with no gap in the
/// sightings longer than kConfirmGap.
constexpr double kConfirmSeconds = 1.0;
constexpr double kConfirmGap = 1.0;
/// [m] a mapped point is seen through when the beams either side of it reach this much
/// farther, plus kSeeThroughSigmas sigmas of the stated range noise (the mapped point and the
/// beam now each carry their own).
constexpr double kSeeThroughMargin = 0.1;
constexpr double kSeeThroughSigmas = 6.0;
/// With the localiser on, the planner is told this fraction of the goal tolerance.
constexpr double kAimedTolerance = 0.7;
/// [m^2], [rad^2] least variance kept, so the prior's information stays finite.
constexpr double kMinVariance = 1e-12;

/// Inverse of a symmetric positive definite 3 x 3 matrix (cofactors); nullopt if singular.
std::optional<Mat3> Inverse(const Mat3& m) {
  const double c00 = m[4] * m[8] - m[5] * m[7];
  const double c01 = m[5] * m[6] - m[3] * m[8];
  const double c02 = m[3] * m[7] - m[4] * m[6];
  const double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
  if (!(std::abs(det) > 0.0) || !std::isfinite(det)) return std::nullopt;
  const double s = 1.0 / det;
  return Mat3{c00 * s, (m[2] * m[7] - m[1] * m[8]) * s, (m[1] * m[5] - m[2] * m[4]) * s,
              c01 * s, (m[0] * m[8] - m[2] * m[6]) * s, (m[2] * m[3] - m[0] * m[5]) * s,
              c02 * s, (m[1] * m[6] - m[0] * m[7]) * s, (m[0] * m[4] - m[1] * m[3]) * s};
}

Vec3 Times(const Mat3& m, const Vec3& v) {
  return {m[0] * v[0] + m[1] * v[1] + m[2] * v[2], m[3] * v[0] + m[4] * v[1] + m[5] * v[2],
          m[6] * v[0] + m[7] * v[1] + m[8] * v[2]};
}

/// F P F^T for 6 x 6 matrices.
Mat6 Propagated(const Mat6& f, const Mat6& p) {
  Mat6 fp{};
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 6; ++k) {
      if (f[6 * i + k] == 0.0) continue;
      for (int j = 0; j < 6; ++j) fp[6 * i + j] += f[6 * i + k] * p[6 * k + j];
    }
  }
  Mat6 out{};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 6; ++k) sum += fp[6 * i + k] * f[6 * j + k];
      out[6 * i + j] = sum;
    }
  }
  return out;
}

/// The pose block (the first three rows and columns) of a 6 x 6 covariance.
Mat3 PoseBlock(const Mat6& p) {
  Mat3 block{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) block[3 * i + j] = p[6 * i + j];
  }
  return block;
}

void KeepPositive(Mat3* m) {
  for (int i = 0; i < 3; ++i) (*m)[4 * i] = std::max((*m)[4 * i], kMinVariance);
}

/// A small rigid motion (rotation `turn` about `centre`, then `move`) applied to p.
Vec2 Moved(Vec2 p, double turn, Vec2 move, Vec2 centre) {
  return Rotated(p - centre, turn) + centre + move;
}

/// The mapped wall near p: the line through the two mapped points nearest p within `gate`,
/// as a point on it and its unit normal; nullopt with fewer than two.
struct MappedWall {
  Vec2 point;
  Vec2 normal;
};
std::optional<MappedWall> NearestWall(const planners::PointMemory& map, Vec2 p, double gate) {
  Vec2 first;
  Vec2 second;
  double first_squared = gate * gate;
  double second_squared = gate * gate;
  int found = 0;
  map.AnyInBox(Aabb{{p.x - gate, p.y - gate}, {p.x + gate, p.y + gate}}, [&](Vec2 q) {
    const double d = NormSquared(q - p);
    if (d < first_squared) {
      second = first;
      second_squared = first_squared;
      first = q;
      first_squared = d;
      ++found;
    } else if (d < second_squared) {
      second = q;
      second_squared = d;
      ++found;
    }
    return false;
  });
  if (found < 2) return std::nullopt;
  return MappedWall{first, Perp(UnitDirection(second - first))};
}

}  // namespace

Vec2 PoseCorrection::Apply(Vec2 believed) const { return Rotated(believed, rotation) + shift; }

Pose2 PoseCorrection::Apply(const Pose2& believed) const {
  return Pose2{Apply(believed.position), WrapAngle(believed.heading + rotation)};
}

void ScanLocalizer::Reset(const Problem& problem) {
  *this = ScanLocalizer();
  active_ = HasOdometryNoise(problem.chain.odometry);
  per_metre_ = problem.chain.odometry.per_metre;
  per_radian_ = problem.chain.odometry.per_radian;
  // A return's distance to the wall mapped from earlier returns: its range noise and the
  // map's own (the earlier returns' noise, the 1 cm merge).
  range_sigma_ = problem.sensor.noise_stddev;
  point_sigma_ = 0.01 + 2.0 * range_sigma_;
  // The pose at the start is known (the problem's start); the odometry's errors are as
  // declared: k_h and k_d ~ N(0, per_metre^2), k_a ~ N(0, per_radian^2).
  for (int i = 0; i < 3; ++i) covariance_[7 * i] = kMinVariance;
  covariance_[7 * 3] = std::max(per_metre_ * per_metre_, kMinVariance);
  covariance_[7 * 4] = std::max(per_metre_ * per_metre_, kMinVariance);
  covariance_[7 * 5] = std::max(per_radian_ * per_radian_, kMinVariance);
}

double ScanLocalizer::WeighedPoseVariance() const {
  return covariance_[0] * kLeverSquared + covariance_[7] + covariance_[14];
}

void ScanLocalizer::Predict(const Pose2& believed_head) {
  if (!last_head_) return;
  const Vec2 step = believed_head.position - last_head_->position;
  const double driven = Norm(step);
  const double turn = WrapAngle(believed_head.heading - last_head_->heading);
  driven_since_match_ += driven;
  turned_since_match_ += std::abs(turn);
  if (driven == 0.0 && turn == 0.0) return;
  // Odometry believes a true drive of s metres and turn a to be (1 + k_d) s long and to
  // turn (1 + k_a) a + k_h s (docs/noise.md); undo that with the estimated errors.
  const double signed_driven =
      Dot(step, UnitFromAngle(last_head_->heading)) >= 0.0 ? driven : -driven;
  const double true_turn = (turn - drift_[0] * signed_driven) / (1.0 + drift_[2]);
  const double heading_error = turn - true_turn;
  const Pose2 before = correction_.Apply(*last_head_);
  const Vec2 true_step =
      Rotated(step, correction_.rotation - 0.5 * heading_error) / (1.0 + drift_[1]);
  correction_.rotation = WrapAngle(correction_.rotation - heading_error);
  correction_.shift =
      before.position + true_step - Rotated(believed_head.position, correction_.rotation);

  // The errors of (heading, x, y, k_h, k_d, k_a): a heading error swings the step, an error
  // of k_h turns the head by it per metre, of k_d stretches the step, of k_a scales the turn.
  Mat6 f{};
  for (int i = 0; i < 6; ++i) f[7 * i] = 1.0;
  f[3] = -signed_driven;
  f[5] = -true_turn;
  f[6] = -true_step.y;
  f[10] = -true_step.x;
  f[12] = true_step.x;
  f[16] = -true_step.y;
  covariance_ = Propagated(f, covariance_);
  const double fresh_metre = kUnmodelledFraction * per_metre_;
  const double fresh_radian = kUnmodelledFraction * per_radian_;
  const double distance_variance = fresh_metre * fresh_metre * driven;
  covariance_[0] += distance_variance + fresh_radian * fresh_radian * std::abs(turn);
  covariance_[7] += distance_variance;
  covariance_[14] += distance_variance;
}

void ScanLocalizer::Correct(Observation* observation) {
  if (!active_ || observation->rakes.empty()) return;
  const Pose2 believed_head = observation->rakes.front();
  Predict(believed_head);
  last_head_ = believed_head;
  const bool match_now = !mapped_any_ || driven_since_match_ >= kMatchEveryMetres ||
                         turned_since_match_ >= kMatchEveryRadians;
  if (match_now) {
    const Scan& scan = observation->scan;
    std::vector<std::optional<Vec2>> hits(scan.size());
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!scan.OwnBody(i)) hits[i] = scan.HitPoint(i);
    }
    std::vector<Vec2> points;
    std::vector<Vec2> normals;
    for (std::size_t i = 1; i + 1 < scan.size(); ++i) {
      if (!hits[i] || !hits[i - 1] || !hits[i + 1]) continue;
      if (Distance(*hits[i], scan.sensor_pose.position) > kMatchRange) continue;
      const Vec2 along = *hits[i + 1] - *hits[i - 1];
      if (Norm(along) > kNormalSpan) continue;
      // A corner between them: no one wall's direction (its normal would pull askew).
      const Vec2 before = *hits[i] - *hits[i - 1];
      const Vec2 after = *hits[i + 1] - *hits[i];
      if (std::abs(Cross(before, after)) > kStraightness * Norm(before) * Norm(after)) continue;
      points.push_back(*hits[i]);
      normals.push_back(Perp(UnitDirection(along)));
    }
    const Vec2 head = correction_.Apply(believed_head.position);
    // Only what odometry has made uncertain since the last match is matched again: the
    // same map seen again is no new evidence, and matching it every few degrees of a turn
    // that odometry knows exactly would pile up the match's own small bias.
    if (mapped_any_ && WeighedPoseVariance() - variance_after_match_ >= kMinGrowth) {
      if (const std::optional<Fix> fix = Match(points, normals, head)) Update(*fix, head);
      variance_after_match_ = WeighedPoseVariance();
    }
    Scan corrected = scan;
    corrected.sensor_pose = correction_.Apply(scan.sensor_pose);
    if (mapped_any_) ClearSeenThrough(corrected);
    std::vector<Vec2> returns;
    for (const std::optional<Vec2>& hit : hits) {
      if (hit) returns.push_back(correction_.Apply(*hit));
    }
    AddToMap(returns, observation->time);
    mapped_any_ = true;
    driven_since_match_ = 0.0;
    turned_since_match_ = 0.0;
  }
  for (Pose2& rake : observation->rakes) rake = correction_.Apply(rake);
  observation->scan.sensor_pose = correction_.Apply(observation->scan.sensor_pose);
}

std::optional<ScanLocalizer::Fix> ScanLocalizer::Match(const std::vector<Vec2>& believed_points,
                                                       const std::vector<Vec2>& believed_normals,
                                                       Vec2 head) const {
  Mat3 pose_covariance = PoseBlock(covariance_);
  KeepPositive(&pose_covariance);
  const std::optional<Mat3> prior = Inverse(pose_covariance);
  if (!prior) return std::nullopt;
  const double position_sigma = std::sqrt(pose_covariance[4] + pose_covariance[8]);
  const double heading_sigma = std::sqrt(pose_covariance[0]);
  std::vector<Vec2> points(believed_points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = correction_.Apply(believed_points[i]);

  Vec3 delta{};  // (turn about head, move x, move y) from the prediction
  Mat3 information = *prior;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    Mat3 measured{};
    Vec3 gradient{};
    std::size_t pairs = 0;
    const Vec2 move{delta[1], delta[2]};
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec2 p = Moved(points[i], delta[0], move, head);
      const double lever = Distance(p, head);
      const double gate =
          std::min(kGateMax, kGateBase + 3.0 * (position_sigma + lever * heading_sigma));
      const std::optional<MappedWall> wall = NearestWall(map_, p, gate);
      if (!wall) continue;
      // The scan's wall and the mapped one must face alike: a return on a face the map has
      // not seen yet, near the corner of one it has, would pull askew.
      const Vec2 seen_normal = Rotated(believed_normals[i], correction_.rotation + delta[0]);
      if (std::abs(Dot(seen_normal, wall->normal)) < kSameFacing) continue;
      const Vec2 normal = wall->normal;
      const double residual = Dot(normal, p - wall->point);
      // Huber: a pair farther off than two sigmas (a corner, a walker) pulls with a bounded force.
      const double huber = 2.0 * point_sigma_;
      const double weight = std::abs(residual) <= huber ? 1.0 : huber / std::abs(residual);
      const Vec3 row{Dot(normal, Perp(p - head)), normal.x, normal.y};
      for (int a = 0; a < 3; ++a) {
        gradient[a] += weight * row[a] * residual;
        for (int b = 0; b < 3; ++b) measured[3 * a + b] += weight * row[a] * row[b];
      }
      ++pairs;
    }
    if (pairs < kMinPairs) return std::nullopt;  // too little seen: the prediction stands
    const double scale = std::min(1.0, kIndependentPairs / static_cast<double>(pairs)) /
                         (point_sigma_ * point_sigma_);
    Mat3 total = *prior;
    Vec3 pull = Times(*prior, delta);
    for (int a = 0; a < 9; ++a) total[a] += scale * measured[a];
    for (int a = 0; a < 3; ++a) pull[a] += scale * gradient[a];
    const std::optional<Mat3> inverse = Inverse(total);
    if (!inverse) return std::nullopt;
    const Vec3 step = Times(*inverse, pull);
    for (int a = 0; a < 3; ++a) delta[a] -= step[a];
    information = total;
    if (std::abs(step[0]) < 1e-6 && std::abs(step[1]) < 1e-6 && std::abs(step[2]) < 1e-6) break;
  }
  const std::optional<Mat3> posterior = Inverse(information);
  if (!posterior) return std::nullopt;
  return Fix{delta, *posterior, pose_covariance, *prior};
}

void ScanLocalizer::Update(const Fix& fix, Vec2 head) {
  // The match observes the pose's error only; the drift's errors follow through their
  // covariance with it: gain G = P[:, pose] P_pose^-1 (Gaussian conditioning).
  const Mat3& pose_covariance = fix.prior;
  const Mat3& pose_information = fix.prior_information;
  std::array<double, 18> gain{};  // 6 x 3
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k)
        gain[3 * i + j] += covariance_[6 * i + k] * pose_information[3 * k + j];
    }
  }
  for (int i = 3; i < 6; ++i) {
    double change = 0.0;
    for (int j = 0; j < 3; ++j) change += gain[3 * i + j] * fix.delta[j];
    drift_[i - 3] += change;
  }
  const double clamp_metre = kDriftClampSigmas * per_metre_;
  const double clamp_radian = kDriftClampSigmas * per_radian_;
  drift_[0] = std::clamp(drift_[0], -clamp_metre, clamp_metre);
  drift_[1] = std::clamp(drift_[1], -clamp_metre, clamp_metre);
  drift_[2] = std::clamp(drift_[2], -clamp_radian, clamp_radian);
  // P -= G (P_pose - P_pose_after) G^T
  Mat3 shrink{};
  for (int a = 0; a < 9; ++a) shrink[a] = pose_covariance[a] - fix.covariance[a];
  Mat6 next = covariance_;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      double sum = 0.0;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) sum += gain[3 * i + a] * shrink[3 * a + b] * gain[3 * j + b];
      }
      next[6 * i + j] -= sum;
    }
  }
  covariance_ = next;
  // Compose: the old correction, then the turn about the head and the move.
  correction_.rotation = WrapAngle(correction_.rotation + fix.delta[0]);
  correction_.shift = Moved(correction_.shift, fix.delta[0], {fix.delta[1], fix.delta[2]}, head);
  ++matches_;
}

void ScanLocalizer::ClearSeenThrough(const Scan& scan) {
  if (scan.size() < 2 || !(scan.angle_increment > 0.0)) return;
  const Vec2 sensor = scan.sensor_pose.position;
  const double reach = scan.range_max;
  const double margin = kSeeThroughMargin + kSeeThroughSigmas * range_sigma_;
  // The beam reaches past `distance`: no return, or one beyond it (not unknown, not the body).
  const auto passes = [&](std::size_t i, double distance) {
    if (scan.OwnBody(i) || std::isnan(scan.ranges[i])) return false;
    return scan.ranges[i] > distance + margin;
  };
  std::vector<Vec2> seen_through;
  map_.AnyInBox(Aabb{{sensor.x - reach, sensor.y - reach}, {sensor.x + reach, sensor.y + reach}},
                [&](Vec2 p) {
                  const double distance = Distance(p, sensor);
                  if (distance + margin >= reach) return false;
                  const double bearing = WrapAngle(AngleOf(p - sensor) - scan.sensor_pose.heading);
                  const double index = (bearing - scan.angle_min) / scan.angle_increment;
                  if (index < 0.0 || index > static_cast<double>(scan.size() - 1)) return false;
                  const auto below = static_cast<std::size_t>(index);
                  const std::size_t above = std::min(below + 1, scan.size() - 1);
                  if (passes(below, distance) && passes(above, distance)) seen_through.push_back(p);
                  return false;
                });
  for (const Vec2& p : seen_through) map_.EraseWithin(p, 1e-9);
}

void ScanLocalizer::AddToMap(const std::vector<Vec2>& returns, double time) {
  for (const Vec2& p : returns) {
    if (!mapped_any_) {
      map_.Insert(p);
      continue;
    }
    const auto cell = [](double v) {
      return static_cast<std::int64_t>(std::floor(v / kMapSpacing));
    };
    const std::uint64_t key =
        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cell(p.x))) << 32) |
        static_cast<std::uint32_t>(cell(p.y));
    const auto [it, fresh] = pending_.try_emplace(key, Pending{time, time});
    Pending& pending = it->second;
    if (fresh) continue;
    if (time - pending.last > kConfirmGap) pending.first = time;
    pending.last = time;
    if (time - pending.first >= kConfirmSeconds) map_.Insert(p);
  }
}

namespace {

class Localized final : public Planner {
 public:
  explicit Localized(std::unique_ptr<Planner> inner) : inner_(std::move(inner)) {}

  void Reset(const Problem& problem) override {
    localizer_.Reset(problem);
    if (!localizer_.active()) return inner_->Reset(problem);
    // The corrected pose is a few millimetres off: aim inside the tolerance, so that
    // "reached" is true of the true pose too.
    Problem aimed = problem;
    aimed.goal_tolerance = kAimedTolerance * problem.goal_tolerance;
    inner_->Reset(aimed);
  }

  Decision Step(const Observation& observation) override {
    if (!localizer_.active()) return inner_->Step(observation);
    Observation corrected = observation;
    localizer_.Correct(&corrected);
    Decision decision = inner_->Step(corrected);
    decision.overlay.estimated_head = corrected.rakes.front();
    return decision;
  }

 private:
  std::unique_ptr<Planner> inner_;
  ScanLocalizer localizer_;
};

}  // namespace

std::unique_ptr<Planner> Localize(std::unique_ptr<Planner> planner) {
  return std::make_unique<Localized>(std::move(planner));
}

}  // namespace centibug::planner_common
