// The centipede: a chain of rakes with exact follow-the-leader kinematics (M2, M7), or with
// passive trailer hitches (docs/robot.md, "Trailer kinematics").
#pragma once

#include <functional>
#include <vector>

#include "centibug/geometry.h"

namespace centibug {

/// One rake (link): a rectangle with an axle. Symbols as in the paper's Figure 4.
struct RakeDef {
  double front = 0.025;      ///< F [m]: axle centre to front end
  double rear = 0.025;       ///< R [m]: axle centre to rear end
  double half_track = 0.03;  ///< w [m]: axle centre to wheel centre
  double width = 0.06;       ///< [m] body width across (>= 2 w)
  double lambda = 1.1;       ///< safety constant (>= 1) on the virtual circle
};

double RakeLength(const RakeDef& rake);  ///< F + R
/// r = lambda * half the distance between the rake's two extreme (diagonal) points.
double VirtualRadius(const RakeDef& rake);
/// |AC|: the axle centre A lies (F - R) / 2 behind the rectangle centre C.
double AxleToCenter(const RakeDef& rake);

/// Odometry drift (docs/noise.md): the calibration errors of the head's wheel odometry,
/// drawn once per run from sim.seed. Both 0 = off: the planner sees the true poses.
struct OdometryNoiseDef {
  /// Standard deviation of the distance scale error [m per m driven] and of the heading
  /// drift while driving [rad per m driven]: after L metres straight the along-track error
  /// has std per_metre * L and the heading error per_metre * L.
  double per_metre = 0.0;
  /// Standard deviation of the turn scale error [rad per rad turned].
  double per_radian = 0.0;
};

/// True when either drift is on.
inline bool HasOdometryNoise(const OdometryNoiseDef& def) {
  return def.per_metre > 0.0 || def.per_radian > 0.0;
}

/// How the followers move (docs/robot.md).
enum class Kinematics {
  /// The paper's model (M2): every follower's centre rides on the head's path, one straight
  /// hitch spacing behind its predecessor; no off-tracking.
  kFollowTheLeader,
  /// Passive on-axle trailers: each follower is pulled by its predecessor's centre through a
  /// rigid bar of hitch_spacing and rolls only along its own heading (the N-trailer system,
  /// Altafini 2001; each follower's centre traces a tractrix): the tail cuts corners.
  kTrailer,
};

/// "follow_the_leader" / "trailer" (the scenario's robot.kinematics).
const char* KinematicsName(Kinematics kinematics);

/// The whole robot. Defaults approximate the Tamiya 70230 centipede kit (about 0.4 m long);
/// see docs/robot.md.
struct ChainDef {
  int rakes = 6;                 ///< N >= 1; rake 0 is the head and carries the sensor
  RakeDef rake;
  double hitch_spacing = 0.065;  ///< h [m]: straight distance between consecutive rake centres
  double speed = 0.2;            ///< v [m/s], constant
  double turn_rate = 1.0;        ///< omega [rad/s], constant, for turns and sensor pans
  /// Omega [rad]: largest angle between a rake and the chord to its predecessor (eq 6-7).
  double max_joint_angle = kPi / 2.0;
  /// What the planner's observed poses drift by; the simulator moves and judges the true chain.
  OdometryNoiseDef odometry;
  Kinematics kinematics = Kinematics::kFollowTheLeader;
};

/// The largest joint limit Omega [rad] a chain of these rakes can use: at most pi/2 (beyond
/// it a rigid hitch pulled along the head's path would push its follower back instead), and
/// no larger than keeps neighbouring rakes, and rakes one apart, from overlapping at any
/// joint angles up to it (checked on a half-degree grid). 0 if neighbours overlap even with
/// the chain straight (hitch_spacing <= front + rear). The loader rejects larger limits.
double LargestUsableJointAngle(const ChainDef& def);

/// (N - 1) * h [m]: head centre to tail centre when the chain is straight (along a bent path
/// the rigid hitches make it shorter end to end).
double ChainLength(const ChainDef& def);

/// A polyline with cumulative arc length.
class Path {
 public:
  void Clear();
  /// Adds p [m]. Drops points closer than 1e-12 m to the last one; a point that continues
  /// the last segment straight on (collinear, same direction) moves its end instead.
  void Append(Vec2 p);
  /// Removes everything beyond arc length s (adding the point at s as the new end).
  void TruncateAt(double s);
  double Length() const;
  bool empty() const { return points_.empty(); }
  const std::vector<Vec2>& points() const { return points_; }
  /// Arc length [m] of each of points(), from 0 (non-decreasing).
  const std::vector<double>& arcs() const { return cumulative_; }
  /// Point at arc length s, clamped to [0, Length()].
  Vec2 PointAt(double s) const;
  /// Unit tangent at arc length s (of the segment containing s; the first or last outside).
  /// At a vertex (within 1e-12 m) the segment leaving it; +x for fewer than two points.
  Vec2 TangentAt(double s) const;
  /// The segment a point at arc s backs along: the one with start_arc < s <= its end (the
  /// first for s <= 0), its start's arc length [m] and unit direction (+x for fewer than two
  /// points).
  struct Segment {
    double start_arc = 0.0;
    Vec2 direction{1.0, 0.0};
  };
  Segment SegmentBehind(double s) const;

 private:
  std::vector<Vec2> points_;
  std::vector<double> cumulative_;
};

/// One step of backing (Chain::Reverse): a turn in place toward the path, or a move along it.
struct ReverseMotion {
  double moved = 0.0;   ///< [m] >= 0, backed along the path
  double turned = 0.0;  ///< [rad] signed head turn made to face along the path
  /// Passive trailers only: the chain could not back (or turn to back) as far as asked,
  /// because its trailers would have jack-knifed past the joint limit.
  bool jackknife = false;
};

/// A pose of every rake part-way through the last move, and how far through it [0, 1].
struct MidMovePoses {
  double fraction = 0.0;
  std::vector<Pose2> rakes;
};

/// Chain state. The head's centre moves along a path (stop-turn-go: straight segments,
/// turns in place). A follower's heading points from its centre to its predecessor's, which
/// is always a straight hitch_spacing away.
/// - follow_the_leader: rake i's centre sits exactly on that path (zero off-tracking), the
///   first point behind its predecessor's centre at that straight distance (a rigid hitch).
/// - trailer: each follower is towed by its predecessor (robot_detail::Tow, integrated in
///   sub-steps of at most 1 mm): followers leave the path and the tail cuts corners.
/// The path starts with a straight stretch behind the head, so the chain starts straight.
class Chain {
 public:
  /// Straight chain behind `head_start` (centre [m], heading [rad]). Throws
  /// std::invalid_argument for rakes < 1 or hitch_spacing <= 0 (validated input never has them).
  Chain(const ChainDef& def, const Pose2& head_start);
  /// A trailer chain at `rakes` (every rake's centre pose, head first, as observed): what a
  /// planner predicts its own train with. The head's path behind it is a straight stretch,
  /// `reversible` [m] >= 0 longer than the chain, so the head can back that far along its
  /// heading. Throws std::invalid_argument unless def.kinematics is kTrailer and there is one
  /// pose per rake.
  Chain(const ChainDef& def, const std::vector<Pose2>& rakes, double reversible = 0.0);

  const ChainDef& def() const { return def_; }
  int size() const { return def_.rakes; }
  /// Centre pose of rake i (0 = head).
  Pose2 RakePose(int i) const;
  std::vector<Pose2> RakePoses() const;
  /// Arc length [m] along path() of every rake's centre, head first (follow_the_leader;
  /// under trailer only the head's, the others are off the path).
  const std::vector<double>& RakeArcs() const { return rake_arcs_; }
  /// The poses the rakes would have with the head at arc `head_arc` of the path as it is
  /// (between the tail's start and the path's end), heading `head_heading`: where the chain
  /// was or is during a move along it (the simulator's swept test splits steps with them).
  /// follow_the_leader only (a trailer's followers depend on how the head got there).
  std::vector<Pose2> RakePosesAt(double head_arc, double head_heading) const;
  /// Trailer only, once RecordMidMove(true): the poses every 2.5 mm or so of the head's last
  /// Forward or Reverse (neither end), for the simulator's swept test; empty after a turn,
  /// under follow_the_leader, or when not recording (a planner's predictions need none).
  const std::vector<MidMovePoses>& MidMove() const { return mid_move_; }
  void RecordMidMove(bool on) { record_mid_move_ = on; }
  Polygon RakePolygon(int i) const;
  Pose2 Head() const { return RakePose(0); }
  /// Sensor pan relative to the head's heading [rad].
  double pan() const { return pan_; }
  /// The sensor sits at the head's centre [m], heading = head heading + pan [rad].
  Pose2 SensorPose() const;

  /// Signed joint angle [rad] of follower i >= 1: WrapAngle(heading(i - 1) - heading(i)),
  /// where a follower's heading is its chord to its predecessor's centre. For i = 0 the
  /// head's joint: head heading minus the chord from rake 1 to the head, i.e. the same as
  /// JointAngle(1) (0 for N = 1). Only the head's joint is steered directly.
  double JointAngle(int i) const;
  /// Largest turn [rad] the head may make now in the direction of `sign` (+1 CCW, -1 CW)
  /// such that no joint (the head's nor any follower's) exceeds max_joint_angle, neither
  /// during the turn nor ever after while the chain then drives straight on along the new
  /// heading. follow_the_leader: to 1e-8 rad (see chain.cc and docs/robot.md; next to a
  /// right-angle corner, a singular place of the rigid hitch, joints are known to about
  /// 1e-8 rad). trailer: exactly the turn that keeps the spread of all headings within
  /// max_joint_angle (robot_detail::HeadingSpread; sufficient, and it never binds a straight
  /// chain before the head's joint does). Unlimited (pi) for a single rake or a
  /// max_joint_angle of pi or more.
  double AllowedTurn(int sign) const;
  /// test(AllowedTurn(sign)), for a test that passes every value above one it passes: the
  /// search is carried only as far as the answer needs (the same answer: most turns asked
  /// about fit well inside the room, which a few steps of the bisection show).
  bool AllowedTurnPasses(int sign, const std::function<bool(double)>& test) const;
  /// How far the head can back along its own path [m] before the tail's start: under
  /// follow_the_leader the whole chain retraces it; a trailer train may jack-knife sooner
  /// (Reverse says so).
  double ReversibleDistance() const;
  /// Head arc-length position along the path [m].
  double s() const { return s_; }
  const Path& path() const { return path_; }

  /// Turns the head in place by delta [rad], clamped to AllowedTurn; returns the turn made.
  double Turn(double delta);
  /// Drives forward along the head's heading by distance >= 0 [m]; returns it.
  double Forward(double distance);
  /// One step of backing along the travelled path, within the turn rate: if the head does
  /// not face along the path segment behind it (it turned in place, or it reached a corner
  /// of its path), it turns toward that direction by at most max_turn [rad] and does not
  /// move; otherwise it backs by up to distance >= 0 [m], never past that segment's start
  /// nor past ReversibleDistance. Under trailer the head retraces its path the same way and
  /// pushes its trailers, which swing out; the move (or the turn) stops where the spread of
  /// headings would pass max_joint_angle, and `jackknife` says it was cut short.
  ReverseMotion Reverse(double distance, double max_turn);
  /// Pans the sensor by delta [rad], clamped to +-pan_limit; returns the pan made.
  double Pan(double delta, double pan_limit);

 private:
  void PlaceFollowers();
  /// The search for the largest turn that fits, one direction at the current place, from
  /// `from_heading` (room_heading_) by bisection: its answer lies in [fitting, failing] and
  /// is `fitting` once done. Valid until the chain drives or backs.
  struct TurnRoom {
    bool valid = false;
    bool done = false;
    double from_heading = 0.0;
    double direction = 1.0;  ///< +1 CCW, -1 CW
    double fitting = 0.0;
    double failing = 0.0;
  };
  /// The room's search for `sign`, started (its first tests made) if it was not.
  TurnRoom& StartedRoom(int sign) const;
  /// One bisection step of a search that is not done.
  void RefineRoom(TurnRoom& room) const;
  bool TurnFitsDrivingOn(const TurnRoom& room, double turn) const;
  /// The head's turn in place since the search began, in its direction (wrapped to a half turn).
  double TurnedSince(const TurnRoom& room) const;
  /// That turn, against a room of `turn`, passed -pi: it counts as the full-range turn it is.
  bool TurnWraps(double turned, double turn) const;
  /// What is left of a room of `turn` after the turns in place made since the search.
  double RoomLeft(const TurnRoom& room, double turn) const;
  mutable TurnRoom ccw_room_;
  mutable TurnRoom cw_room_;
  /// Arc of rake min(2, N - 1): the back of the front three rakes.
  double FrontBackArc() const;
  /// The head and the next two rakes lie on one straight segment of the path.
  bool FrontOnOneSegment() const;

  bool IsTrailer() const { return def_.kinematics == Kinematics::kTrailer; }
  // Trailer kinematics (chain_trailer.cc).
  double TrailerAllowedTurn(int sign) const;
  /// Moves the head's centre straight from where it is by `displacement` [m] in sub-steps,
  /// towing the trailers, and records mid_move_. With `limit_spread`, stops before the
  /// heading spread would pass the joint limit; returns the fraction of the move made.
  double TowHead(Vec2 displacement, bool limit_spread);

  ChainDef def_;
  Path path_;
  double s_ = 0.0;
  std::vector<double> rake_arcs_;  ///< arc length of each rake's centre, head first
  double head_heading_ = 0.0;
  /// The head's heading when the chain last stopped driving or backing: the turn rooms are
  /// worked out from it (AllowedTurn), however the head has turned in place since.
  double room_heading_ = 0.0;
  double pan_ = 0.0;
  /// Trailer: every rake's centre pose (the head's entry kept equal to path_ / head_heading_).
  std::vector<Pose2> trailer_poses_;
  std::vector<MidMovePoses> mid_move_;
  bool record_mid_move_ = false;
};

}  // namespace centibug
