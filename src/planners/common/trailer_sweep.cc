// Trailer-aware safety of a leg for the decision engine: the followers' sweep predicted with
// the robot's own N-trailer model (docs/robot.md "Trailer kinematics"; Altafini 2001).
#include "planners/common/trailer_sweep.h"

#include <algorithm>
#include <cmath>

#include "centibug/robot.h"

namespace centibug::planners {
namespace {

// [m] the head's drive between two checks of the followers' circles: the chord between two
// checked places is swept by CorridorBlocked, and a follower's track bends far less than
// the circle's radius over it.
constexpr double kCheckEvery = 0.02;
// Chain lengths past a turn after which the sweep is no longer predicted.
constexpr double kSettleLengths = 3.0;

}  // namespace

double TrailerSettleDistance(const ChainDef& chain) {
  return kSettleLengths * ChainLength(chain) + chain.hitch_spacing;
}

double TrailerCornerCut(const ChainDef& chain) {
  if (chain.rakes < 2) return 0.0;
  ChainDef def = chain;
  def.kinematics = Kinematics::kTrailer;
  // The head at the origin facing +y, the train straight behind it; the path's corner is the
  // origin and the head leaves it along `out`.
  Chain train(def, Pose2{{0.0, 0.0}, kPi / 2.0});
  const double turned = train.Turn(-def.max_joint_angle);
  const Vec2 out = UnitFromAngle(kPi / 2.0 + turned);
  const double settle = TrailerSettleDistance(def);
  double worst = 0.0;
  for (double driven = 0.0; driven < settle; driven += kCheckEvery / 4.0) {
    train.Forward(kCheckEvery / 4.0);
    for (int i = 1; i < train.size(); ++i) {
      const Vec2 p = train.RakePose(i).position;
      // Distance to the path: the ray in along -y up to the corner, and the ray out.
      const double to_in = p.y > 0.0 ? Norm(p) : std::abs(p.x);
      const double along = std::max(0.0, Dot(p, out));
      const double to_out = Norm(p - out * along);
      worst = std::max(worst, std::min(to_in, to_out));
    }
  }
  return worst;
}

double TrailerTurnRoundCreep(const ChainDef& chain, double nudge) {
  if (chain.rakes < 2 || !(nudge > 0.0)) return 0.0;
  ChainDef def = chain;
  def.kinematics = Kinematics::kTrailer;
  Chain train(def, Pose2{{0.0, 0.0}, 0.0});
  double turned = 0.0;
  double crept = 0.0;
  constexpr double kDone = 1e-9;  // [rad]
  // Each creep lets the head turn further (the spread shrinks as the followers line up), so
  // this ends; the bound is a guard only.
  while (kPi - turned > kDone && crept < 100.0 * ChainLength(def)) {
    const double turn = train.Turn(kPi - turned);
    turned += turn;
    if (turn <= kDone) {
      train.Forward(nudge);
      crept += nudge;
    }
  }
  return crept;
}

namespace {

// Where the head has been (observed, then predicted), oldest first. The followers may come as
// near to a remembered point as the head came (the premise of follow-the-leader): such a
// point, passed by the head moving away from it, blocks a follower only where it would come
// nearer.
class HeadTrack {
 public:
  explicit HeadTrack(const std::vector<Vec2>* observed) {
    if (observed != nullptr) points_ = *observed;
  }
  bool enabled() const { return !points_.empty(); }
  void Add(Vec2 head) { points_.push_back(head); }
  double DistanceTo(Vec2 p) const {
    double best2 = NormSquared(points_.front() - p);
    for (std::size_t i = 1; i < points_.size(); ++i) {
      const Vec2 a = points_[i - 1];
      const Vec2 d = points_[i] - a;
      const double len2 = NormSquared(d);
      const double t = len2 > 0.0 ? std::clamp(Dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
      best2 = std::min(best2, NormSquared(a + d * t - p));
    }
    return std::sqrt(best2);
  }

 private:
  std::vector<Vec2> points_;
};

// Whether driving `train` straight on by `distance` [m] brings a follower (and, with
// `with_head`, the head) within `radius` of a known point, per rake every kCheckEvery of the
// drive (CorridorBlocked; a follower no nearer to a remembered point than the head came is
// tolerated).
bool DriveBlocked(Chain* train, const KnownPoints& known, double distance, double radius,
                  bool with_head, HeadTrack* track) {
  constexpr double kNoNearer = 1e-9;  // [m] rounding allowance
  std::vector<Pose2> before = train->RakePoses();
  // Only remembered (static) points: what the scan sees now may have moved in since the
  // head passed.
  const KnownPoints seen_now{known.scan_points, nullptr, nullptr};
  const KnownPoints remembered{nullptr, known.memory, known.current};
  const auto follower_blocked = [&](Vec2 from, Vec2 to) {
    if (!track->enabled()) return CorridorBlocked(known, from, to, radius);
    return CorridorBlocked(seen_now, from, to, radius) ||
           CorridorBlockedUnless(remembered, from, to, radius, [&](Vec2 p, double closest) {
             return closest >= track->DistanceTo(p) - kNoNearer;
           });
  };
  for (double driven = 0.0; driven < distance;) {
    const double chunk = std::min(kCheckEvery, distance - driven);
    train->Forward(chunk);
    driven += chunk;
    const std::vector<Pose2> after = train->RakePoses();
    if (with_head && CorridorBlocked(known, before[0].position, after[0].position, radius)) {
      return true;
    }
    if (track->enabled()) track->Add(after[0].position);
    for (std::size_t i = 1; i < after.size(); ++i) {
      if (follower_blocked(before[i].position, after[i].position)) return true;
    }
    before = after;
  }
  return false;
}

// The leg as SteerTo drives it when the joint limit cuts the turn short: turn as far as the
// limit lets, creep one nudge, turn again, ... until the head faces the target (more than
// `creep.limit` of creep in all gives the target up, as the engine does), then the straight
// drive. The head leaves its straight corridor while it creeps, so its sweep is checked too.
bool CreepTurnBlocked(Chain train, const KnownPoints& known, Vec2 target, double radius,
                      const TrailerCreep& creep, double horizon, HeadTrack track) {
  double crept = 0.0;
  for (;;) {
    const Pose2 head = train.Head();
    const double turn = WrapAngle(AngleOf(target - head.position) - head.heading);
    if (std::abs(turn) <= creep.facing) break;
    if (train.AllowedTurn(turn > 0.0 ? 1 : -1) > creep.facing) {
      train.Turn(turn);
      continue;
    }
    const double step = std::min(creep.nudge, Distance(head.position, target));
    crept += step;
    if (!(step > 0.0) || crept > creep.limit) return true;
    if (DriveBlocked(&train, known, step, radius, true, &track)) return true;
  }
  const double rest = std::min(Distance(train.Head().position, target), horizon);
  return DriveBlocked(&train, known, rest, radius, false, &track);
}

}  // namespace

bool TrailerSweepBlocked(const Observation& observation, const Problem& problem,
                         const KnownPoints& known, Vec2 target, double radius,
                         const std::optional<TrailerCreep>& creep,
                         const std::vector<Vec2>* head_track) {
  if (problem.chain.rakes < 2 || observation.rakes.size() < 2) return false;
  Chain train(problem.chain, observation.rakes);
  const Chain start = train;
  const Pose2 head = train.Head();
  const double wanted = WrapAngle(AngleOf(target - head.position) - head.heading);
  const double turned = train.Turn(wanted);
  const double settle = TrailerSettleDistance(problem.chain);
  const double horizon = std::min(Distance(head.position, target), settle);
  const HeadTrack track(head_track);
  HeadTrack straight = track;
  if (!DriveBlocked(&train, known, horizon, radius, false, &straight)) return false;
  // That turn was cut short by the joint limit: the creep and turn the head will actually
  // make may still be clear where the straight drive on is not (turning round in a tight
  // space, where the cut-short heading points at a wall).
  if (!creep || std::abs(turned) >= std::abs(wanted)) return true;
  return CreepTurnBlocked(start, known, target, radius, *creep, settle, track);
}

}  // namespace centibug::planners
