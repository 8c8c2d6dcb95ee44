// The head's path from the planner's own poses (own_path.h).
#include "planners/common/own_path.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "robot/rigid_hitch.h"

namespace centibug::planner_common {
namespace {

// Arc of every rake along `path` with the head at `head_arc`, head first.
std::vector<double> RakeArcs(const Path& path, double head_arc, const ChainDef& chain) {
  std::vector<double> arcs = {head_arc};
  for (int i = 1; i < chain.rakes; ++i) {
    arcs.push_back(robot_detail::ChordBack(path, arcs.back(), chain.hitch_spacing));
  }
  return arcs;
}

}  // namespace

void OwnPath::Reset(const ChainDef& chain) {
  chain_ = chain;
  started_ = false;
  path_.Clear();
  arc_ = tail_arc_ = reversible_ = 0.0;
}

bool OwnPath::Modelled() const {
  return chain_.kinematics == Kinematics::kFollowTheLeader && chain_.rakes >= 3;
}

bool OwnPath::Known() const { return started_ && Modelled(); }

void OwnPath::Observe(const Observation& observation) {
  // Trailers leave the path, and a chain of one or two rakes has no follower to meet.
  if (!Modelled() || observation.rakes.size() < 2) return;
  const Vec2 head = observation.rakes.front().position;
  if (!started_) {
    // The chain starts straight on its path, the tail at the path's start.
    path_.Append(observation.rakes.back().position);
    path_.Append(head);
    arc_ = path_.Length();
    reversible_ = observation.reversible_distance;
    started_ = true;
  } else {
    const double backed = reversible_ - observation.reversible_distance;
    reversible_ = observation.reversible_distance;
    if (backed > 0.0) {
      arc_ = std::max(0.0, arc_ - backed);
    } else if (Distance(head, path_.PointAt(arc_)) > 1e-12) {
      // A drive: the path beyond the head (left by a reverse) is abandoned.
      if (arc_ < path_.Length()) path_.TruncateAt(arc_);
      path_.Append(head);
      arc_ = path_.Length();
    }
  }
  tail_arc_ = RakeArcs(path_, arc_, chain_).back();
}

std::vector<Pose2> OwnPath::PosesAfterDrive(double heading, double distance) const {
  if (!Known()) return {};
  // Driving on moves every rake forward along the path, so the part from the tail to the
  // head, and the drive, are all that is needed.
  const std::vector<Vec2>& points = path_.points();
  const std::vector<double>& arcs = path_.arcs();
  Path window;
  window.Append(path_.PointAt(tail_arc_));
  for (auto k = static_cast<std::size_t>(
           std::upper_bound(arcs.begin(), arcs.end(), tail_arc_) - arcs.begin());
       k < points.size() && arcs[k] < arc_; ++k) {
    window.Append(points[k]);
  }
  const Vec2 from = path_.PointAt(arc_);
  window.Append(from);
  if (distance > 0.0) window.Append(from + UnitFromAngle(heading) * distance);
  const std::vector<double> rake_arcs = RakeArcs(window, window.Length(), chain_);
  std::vector<Pose2> poses = {{window.PointAt(rake_arcs[0]), heading}};
  for (std::size_t i = 1; i < rake_arcs.size(); ++i) {
    const Vec2 centre = window.PointAt(rake_arcs[i]);
    poses.push_back({centre, AngleOf(poses.back().position - centre)});
  }
  return poses;
}

}  // namespace centibug::planner_common
