// Scan-to-map localisation for a robot whose odometry drifts: every built-in planner is
// shown its poses corrected against the returns it has seen before. A point-to-line ICP
// (Y. Chen, G. Medioni, "Object modelling by registration of multiple range images", Image
// and Vision Computing 10(3), 1992; Censi's PL-ICP, ICRA 2008, is the 2D form) with the
// odometry as a prior. docs/algorithms/scan-localisation.md.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "centibug/planner.h"
#include "planners/common/point_memory.h"

namespace centibug::planner_common {

/// A rigid map from believed (odometry) poses to corrected ones:
/// corrected = R(rotation) believed + shift.
struct PoseCorrection {
  double rotation = 0.0;  ///< [rad]
  Vec2 shift;             ///< [m]
  Vec2 Apply(Vec2 believed) const;
  Pose2 Apply(const Pose2& believed) const;
};

/// [m] the localiser's map keeps one return in this distance.
inline constexpr double kMapSpacing = 0.04;

/// The localiser of one run. It keeps a map of the returns it has seen (placed with the
/// corrected poses) and, every few centimetres driven or degrees turned, matches the scan
/// against it. The odometry's own error model (ChainDef::odometry: a distance scale, a
/// heading drift per metre and a turn scale, each a fixed error of the run) is the prior:
/// a Kalman filter estimates the corrected pose together with the three errors, so what one
/// scan cannot see (the direction along a lone wall) stays where odometry puts it, a return
/// of a moving obstacle pulls the pose no faster than the drift could, and once the errors
/// are learnt, the stretches with nothing in sight are driven on calibrated odometry.
/// Off (Correct does nothing) unless the robot's odometry is declared to drift.

class ScanLocalizer {
 public:
  using Vec3 = std::array<double, 3>;
  using Mat3 = std::array<double, 9>;
  using Mat6 = std::array<double, 36>;

  void Reset(const Problem& problem);
  bool active() const { return active_; }
  /// Corrects every rake pose and the scan's sensor pose in place and adds the scan's
  /// returns to the map.
  void Correct(Observation* observation);
  /// The odometry's errors as estimated so far: heading drift [rad/m], distance scale, turn
  /// scale (docs/noise.md's k_h, k_d, k_a).
  const Vec3& drift() const { return drift_; }
  /// Scans matched against the map so far.
  std::size_t matches() const { return matches_; }

 private:
  struct Fix {
    Vec3 delta;              ///< (turn about the head, move x, move y) to apply to the correction
    Mat3 covariance;         ///< of the head pose's error after it
    Mat3 prior;              ///< the pose block of the covariance before it (the match's prior)
    Mat3 prior_information;  ///< its inverse
  };
  /// [m^2] the pose's variance: position plus heading at kLeverSquared.
  double WeighedPoseVariance() const;
  /// Compensates the believed motion since the last observation with the estimated drift
  /// and grows the covariance by what is not known of it.
  void Predict(const Pose2& believed_head);
  /// Matches the scan's returns (believed frame) against the map, with the head pose's
  /// covariance as the prior. `head` is the corrected head position (the centre of the turn).
  std::optional<Fix> Match(const std::vector<Vec2>& believed_points,
                           const std::vector<Vec2>& believed_normals, Vec2 head) const;
  /// Applies a match to the correction, the drift estimate and the covariance.
  void Update(const Fix& fix, Vec2 head);
  /// Forgets the mapped points that the scan (corrected pose) sees through: where a walker
  /// stood, or a face that slid along itself long enough to be taken for a wall.
  void ClearSeenThrough(const Scan& scan);
  /// Adds returns (corrected frame) to the map: at once from the first scan (its pose is
  /// the known start), later once confirmed (Pending).
  void AddToMap(const std::vector<Vec2>& returns, double time);

  /// A kMapSpacing cell with returns not in the map yet: first and last seen [s]. It joins
  /// the map once seen for kConfirmSeconds without a gap of more than kConfirmGap (a walker
  /// has moved on by then; a wall has not).
  struct Pending {
    double first = 0.0;
    double last = 0.0;
  };

  bool active_ = false;
  double per_metre_ = 0.0;
  double per_radian_ = 0.0;
  double range_sigma_ = 0.0;  ///< [m] the sensor's stated range noise
  double point_sigma_ = 0.0;  ///< [m] of one return's distance to the mapped wall
  PoseCorrection correction_;
  Vec3 drift_{};  ///< estimated k_h, k_d, k_a
  /// Covariance of the errors of (head heading, head x, head y, k_h, k_d, k_a), row-major.
  Mat6 covariance_{};
  std::optional<Pose2> last_head_;  ///< believed head pose of the last observation
  double driven_since_match_ = 0.0;
  double turned_since_match_ = 0.0;
  bool mapped_any_ = false;
  double variance_after_match_ = 0.0;  ///< [m^2] the pose's, as Correct weighs it
  /// Returns placed with the corrected pose, at most one within kMapSpacing: where the
  /// wall was first seen, not where the last scans (with their errors) put it again.
  planners::PointMemory map_{0.2, kMapSpacing};
  std::unordered_map<std::uint64_t, Pending> pending_;
  std::size_t matches_ = 0;
};

/// Wraps a planner so that it sees the ScanLocalizer's corrected observations (passes them
/// through untouched when the odometry does not drift: the same bits as without it).
std::unique_ptr<Planner> Localize(std::unique_ptr<Planner> planner);

}  // namespace centibug::planner_common
