// Follow-the-leader chain kinematics with rigid hitches: every rake centre rides on the head's
// path, one straight hitch spacing behind its predecessor. The trailer model's own parts are
// in chain_trailer.cc.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <stdexcept>

#include "centibug/robot.h"
#include "robot/drive_on.h"
#include "robot/rigid_hitch.h"

namespace centibug {
namespace {

// Rounding allowance on the joint limit [rad], the resolution of AllowedTurn [rad], and how
// far the head's heading may differ from its path and still count as along it [rad].
constexpr double kJointSlack = 1e-12;
constexpr double kTurnResolution = 1e-8;
constexpr double kAlongPath = 1e-9;

}  // namespace

Chain::Chain(const ChainDef& def, const Pose2& head_start)
    : def_(def), head_heading_(WrapAngle(head_start.heading)), room_heading_(head_heading_) {
  if (def.rakes < 1) throw std::invalid_argument("Chain: rakes must be >= 1");
  if (def.rakes > 1 && !(def.hitch_spacing > 0.0)) {
    throw std::invalid_argument("Chain: hitch_spacing must be > 0");
  }
  const double length = ChainLength(def);
  // A straight stretch behind the head, so that the chain starts straight.
  path_.Append(head_start.position - UnitFromAngle(head_heading_) * length);
  path_.Append(head_start.position);
  s_ = path_.Length();
  PlaceFollowers();
  if (IsTrailer()) {
    const Vec2 back = UnitFromAngle(head_heading_) * -def.hitch_spacing;
    for (int i = 0; i < size(); ++i) {
      trailer_poses_.push_back({head_start.position + back * static_cast<double>(i),
                                head_heading_});
    }
  }
}

Chain::Chain(const ChainDef& def, const std::vector<Pose2>& rakes, double reversible)
    : Chain(def, rakes.empty() ? Pose2{} : rakes.front()) {
  if (!IsTrailer()) throw std::invalid_argument("Chain: poses are for a trailer chain only");
  if (rakes.size() != static_cast<std::size_t>(def.rakes)) {
    throw std::invalid_argument("Chain: one pose per rake expected");
  }
  if (reversible > 0.0) {
    const Vec2 head = rakes.front().position;
    path_.Clear();
    path_.Append(head - UnitFromAngle(head_heading_) * (ChainLength(def) + reversible));
    path_.Append(head);
    s_ = path_.Length();
    PlaceFollowers();
  }
  trailer_poses_ = rakes;
  trailer_poses_.front().heading = head_heading_;
}

const char* KinematicsName(Kinematics kinematics) {
  return kinematics == Kinematics::kTrailer ? "trailer" : "follow_the_leader";
}

// Rigid hitches: each follower one chord behind its predecessor (docs/robot.md).
void Chain::PlaceFollowers() {
  if (IsTrailer()) {
    rake_arcs_.assign(1, s_);  // the followers are off the path, towed (chain_trailer.cc)
    return;
  }
  rake_arcs_.resize(static_cast<std::size_t>(size()));
  rake_arcs_[0] = s_;
  for (std::size_t i = 1; i < rake_arcs_.size(); ++i) {
    rake_arcs_[i] = robot_detail::ChordBack(path_, rake_arcs_[i - 1], def_.hitch_spacing);
  }
}

Pose2 Chain::RakePose(int i) const {
  assert(i >= 0 && i < size());
  const auto k = static_cast<std::size_t>(i);
  if (IsTrailer()) return trailer_poses_[k];
  const Vec2 center = path_.PointAt(rake_arcs_[k]);
  if (i == 0) return {center, head_heading_};
  return {center, AngleOf(path_.PointAt(rake_arcs_[k - 1]) - center)};
}

std::vector<Pose2> Chain::RakePoses() const {
  if (IsTrailer()) return trailer_poses_;
  std::vector<Pose2> poses;
  poses.reserve(static_cast<std::size_t>(size()));
  for (int i = 0; i < size(); ++i) poses.push_back(RakePose(i));
  return poses;
}

std::vector<Pose2> Chain::RakePosesAt(double head_arc, double head_heading) const {
  std::vector<Pose2> poses;
  poses.reserve(static_cast<std::size_t>(size()));
  poses.push_back({path_.PointAt(head_arc), head_heading});
  double arc = head_arc;
  for (int i = 1; i < size(); ++i) {
    arc = robot_detail::ChordBack(path_, arc, def_.hitch_spacing);
    const Vec2 center = path_.PointAt(arc);
    poses.push_back({center, AngleOf(poses.back().position - center)});
  }
  return poses;
}

Polygon Chain::RakePolygon(int i) const {
  return MakeRectangle(RakePose(i), RakeLength(def_.rake), def_.rake.width);
}

Pose2 Chain::SensorPose() const {
  const Pose2 head = Head();
  return {head.position, WrapAngle(head.heading + pan_)};
}

double Chain::JointAngle(int i) const {
  assert(i >= 0 && i < size());
  if (size() == 1) return 0.0;
  const int follower = std::max(i, 1);
  return WrapAngle(RakePose(follower - 1).heading - RakePose(follower).heading);
}

double Chain::FrontBackArc() const {
  return rake_arcs_[static_cast<std::size_t>(std::min(2, size() - 1))];
}

bool Chain::FrontOnOneSegment() const {
  const double back = FrontBackArc();
  const std::vector<double>& arcs = path_.arcs();
  const auto first = std::upper_bound(arcs.begin(), arcs.end(), back);
  return first == arcs.end() || *first >= s_;
}

// A turn fits if no joint exceeds the limit during it or at any moment of the straight drive
// after it (MaxJointDrivingOn); the largest fitting turn is found by bisection. While the
// head and the next two rakes lie on one straight segment, that drive passes a single corner
// of the turn's angle, whose joints never exceed it: the head room alone decides. Joints
// further back lie on the travelled path, checked when the turn that made it was allowed.
// The chain starts straight, so no joint ever exceeds the limit.
double Chain::AllowedTurn(int sign) const {
  const double omega = def_.max_joint_angle;
  // |WrapAngle(...)| <= pi, so a limit of pi or more never binds.
  if (size() == 1 || omega >= kPi) return kPi;
  if (IsTrailer()) return TrailerAllowedTurn(sign);
  TurnRoom& room = StartedRoom(sign);
  while (!room.done) RefineRoom(room);
  return RoomLeft(room, room.fitting);
}

bool Chain::AllowedTurnPasses(int sign, const std::function<bool(double)>& test) const {
  // No search behind these: AllowedTurn answers at once.
  if (size() == 1 || def_.max_joint_angle >= kPi || IsTrailer()) return test(AllowedTurn(sign));
  TurnRoom& room = StartedRoom(sign);
  // The search's answer lies in [fitting, failing]; where what is left of both ends decides
  // the test, the rest of the search is not needed (most turns asked about are far inside).
  while (!room.done) {
    const double turned = TurnedSince(room);
    if (TurnWraps(turned, room.fitting) == TurnWraps(turned, room.failing)) {
      if (test(RoomLeft(room, room.fitting))) return true;
      if (!test(RoomLeft(room, room.failing))) return false;
    }
    RefineRoom(room);
  }
  return test(RoomLeft(room, room.fitting));
}

// Turning in place moves only the head: the headings that fit form one interval for as long
// as the chain does not drive, so it is searched for once per place and direction, from the
// heading the chain stopped driving at, whenever first asked: the answer is then the same
// whether it was asked before or after turns in place, and however far the search had gone.
Chain::TurnRoom& Chain::StartedRoom(int sign) const {
  TurnRoom& room = sign >= 0 ? ccw_room_ : cw_room_;
  if (room.valid) return room;
  room = TurnRoom{};
  room.valid = true;
  room.from_heading = room_heading_;
  room.direction = sign >= 0 ? 1.0 : -1.0;
  const double omega = def_.max_joint_angle;
  // During the turn in place only the head's joint moves, by exactly the turn.
  const double head_joint = WrapAngle(room.from_heading - RakePose(1).heading);
  const double head_room = std::max(0.0, omega - room.direction * head_joint);
  room.done = true;
  room.fitting = head_room;
  if (FrontOnOneSegment()) return room;
  // A turn may not stop at a heading from which a follower would leap, so it may not enter
  // one: the room ends where the first such heading begins.
  room.fitting = robot_detail::LeapFreeTurn(path_, s_, room.from_heading, def_.hitch_spacing,
                                            sign, head_room);
  if (TurnFitsDrivingOn(room, room.fitting)) return room;
  // Bisection keeps `fitting` a turn that fits (0 does: the path so far was checked when its
  // last turn was made, and driving on after a reverse repeats that drive).
  room.failing = room.fitting;
  room.fitting = 0.0;
  room.done = !(room.failing - room.fitting > kTurnResolution);
  return room;
}

void Chain::RefineRoom(TurnRoom& room) const {
  assert(room.valid && !room.done);
  const double mid = 0.5 * (room.fitting + room.failing);
  (TurnFitsDrivingOn(room, mid) ? room.fitting : room.failing) = mid;
  room.done = !(room.failing - room.fitting > kTurnResolution);
}

// A turn fits if no joint exceeds the limit during it or at any moment of the straight drive
// after it (MaxJointDrivingOn), and no follower leaps on that drive.
bool Chain::TurnFitsDrivingOn(const TurnRoom& room, double turn) const {
  const double limit = def_.max_joint_angle + kJointSlack;
  const double heading = room.from_heading + room.direction * turn;
  if (robot_detail::ChordJumpsDrivingOn(path_, s_, heading, def_.hitch_spacing)) return false;
  return robot_detail::MaxJointDrivingOn(path_, s_, FrontBackArc(), heading, def_.hitch_spacing,
                                         size(), limit) <= limit;
}

// The head's heading stays within the joint range, which spans 2 omega < 2 pi, so the true
// turn made since the search lies in [turn - 2 omega, turn]; a full-range turn of pi (omega =
// 90 degrees, from one limit to the other) wraps to -pi and must count as pi.
double Chain::TurnedSince(const TurnRoom& room) const {
  return room.direction * WrapAngle(head_heading_ - room.from_heading);
}

bool Chain::TurnWraps(double turned, double turn) const {
  return turned < turn - 2.0 * def_.max_joint_angle - kJointSlack;
}

// What is left of a room of `turn` from the search's heading, after the turns made since.
double Chain::RoomLeft(const TurnRoom& room, double turn) const {
  double turned = TurnedSince(room);
  if (TurnWraps(turned, turn)) turned += 2.0 * kPi;
  return std::max(0.0, turn - turned);
}

double Chain::ReversibleDistance() const { return std::max(0.0, s_ - ChainLength(def_)); }

double Chain::Turn(double delta) {
  if (!std::isfinite(delta) || delta == 0.0) return 0.0;
  const int sign = delta > 0.0 ? 1 : -1;
  // sign * min(|delta|, AllowedTurn(sign)), without the whole search when delta fits.
  const double want = std::abs(delta);
  const bool fits = AllowedTurnPasses(sign, [want](double room) { return room >= want; });
  const double made = sign * (fits ? want : AllowedTurn(sign));
  head_heading_ = WrapAngle(head_heading_ + made);
  if (IsTrailer()) trailer_poses_.front().heading = head_heading_;
  mid_move_.clear();
  return made;
}

double Chain::Forward(double distance) {
  if (!std::isfinite(distance) || distance <= 0.0) return 0.0;
  // After a reverse the head sits inside its path: the part ahead is abandoned.
  if (s_ < path_.Length()) path_.TruncateAt(s_);
  const Vec2 head = path_.PointAt(s_);
  path_.Append(head + UnitFromAngle(head_heading_) * distance);
  // Track the path's own length (not s_ + distance) so that s_ never drifts off its end.
  s_ = path_.Length();
  PlaceFollowers();
  if (IsTrailer()) {
    TowHead(path_.PointAt(s_) - head, false);
    trailer_poses_.front().position = path_.PointAt(s_);
  }
  ccw_room_.valid = cw_room_.valid = false;
  room_heading_ = head_heading_;
  return distance;
}

// Backing retraces the path segment by segment. The head must face along the segment it
// backs along; where it does not (it turned in place, or it reached a corner of its path)
// it first turns toward it at the turn rate, exactly as it turned there on the way out.
// Follow-the-leader followers retrace their own places, since they are a function of the
// head's arc; towed trailers are pushed instead (TowHead) and may jack-knife, which cuts the
// turn or the move short.
ReverseMotion Chain::Reverse(double distance, double max_turn) {
  ReverseMotion motion;
  mid_move_.clear();
  if (!std::isfinite(distance) || distance <= 0.0 || !(max_turn >= 0.0)) return motion;
  const double reversible = ReversibleDistance();
  if (reversible <= 0.0) return motion;
  const Path::Segment behind = path_.SegmentBehind(s_);
  const double misalign = WrapAngle(AngleOf(behind.direction) - head_heading_);
  if (std::abs(misalign) > kAlongPath) {
    const double want = std::min(std::abs(misalign), max_turn);
    const double allowed = IsTrailer() ? TrailerAllowedTurn(misalign > 0.0 ? 1 : -1) : want;
    motion.turned = std::copysign(std::min(want, allowed), misalign);
    motion.jackknife = allowed < want;
    head_heading_ = WrapAngle(head_heading_ + motion.turned);
    if (IsTrailer()) trailer_poses_.front().heading = head_heading_;
    return motion;
  }
  const double to_corner = s_ - behind.start_arc;
  const double want = std::min({distance, reversible, to_corner});
  if (want <= 0.0) return motion;
  head_heading_ = AngleOf(behind.direction);
  double made = 1.0;  // the fraction of `want` backed
  if (IsTrailer()) {
    trailer_poses_.front().heading = head_heading_;
    made = TowHead(behind.direction * -want, true);
    motion.jackknife = made < 1.0;
  }
  motion.moved = want * made;
  // Land exactly on the corner or the start, so that no sliver of a segment is left.
  if (made == 1.0 && want == to_corner) {
    s_ = behind.start_arc;
  } else if (made == 1.0 && want == reversible) {
    s_ = ChainLength(def_);
  } else {
    s_ -= motion.moved;
  }
  if (IsTrailer()) trailer_poses_.front().position = path_.PointAt(s_);
  PlaceFollowers();
  ccw_room_.valid = cw_room_.valid = false;
  room_heading_ = head_heading_;
  return motion;
}

double Chain::Pan(double delta, double pan_limit) {
  if (!std::isfinite(delta)) return 0.0;
  const double limit = std::abs(pan_limit);
  const double target = std::clamp(pan_ + delta, -limit, limit);
  const double made = target - pan_;
  pan_ = target;
  return made;
}

}  // namespace centibug
