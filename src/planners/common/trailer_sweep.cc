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

bool TrailerSweepBlocked(const Observation& observation, const Problem& problem,
                         const KnownPoints& known, Vec2 target, double radius) {
  if (problem.chain.rakes < 2 || observation.rakes.size() < 2) return false;
  Chain train(problem.chain, observation.rakes);
  const Pose2 head = train.Head();
  train.Turn(WrapAngle(AngleOf(target - head.position) - head.heading));
  const double horizon =
      std::min(Distance(head.position, target), TrailerSettleDistance(problem.chain));
  std::vector<Pose2> before = train.RakePoses();
  for (double driven = 0.0; driven < horizon;) {
    const double chunk = std::min(kCheckEvery, horizon - driven);
    train.Forward(chunk);
    driven += chunk;
    const std::vector<Pose2> after = train.RakePoses();
    for (std::size_t i = 1; i < after.size(); ++i) {
      if (CorridorBlocked(known, before[i].position, after[i].position, radius)) return true;
    }
    before = after;
  }
  return false;
}

}  // namespace centibug::planners
