// The head's path as the planner has seen it (docs/algorithms/README.md "The body guard").
#pragma once

#include <vector>

#include "centibug/planner.h"
#include "centibug/robot.h"

namespace centibug::planner_common {

/// Under follow_the_leader every follower's centre lies on the head's path, one hitch (a
/// straight distance) behind its predecessor (docs/robot.md, "Rigid hitch"). Round tight
/// curls of that path a follower moves faster than the head, and not along its heading, so
/// where the chain will be after a step is known only from the path. The planner knows its
/// path from its own poses: the straight chain at the start, then every place the head
/// drove to; a reverse takes it back along the path (Observation::reversible_distance
/// falls), and the next drive cuts the path there. Sensor-based: observed poses only.
class OwnPath {
 public:
  /// Forgets the path; the next Observe starts it from the chain seen then (straight).
  void Reset(const ChainDef& chain);
  /// Follows the head to where `observation` shows it (call once per step, in order).
  void Observe(const Observation& observation);
  /// Whether the path is known (follow_the_leader, a chain of three or more, observed).
  bool Known() const;
  /// The rake poses (head first) with the head driven `distance` [m] straight on along
  /// `heading` [rad] from where it is now: followers at chord hitch_spacing, each facing its
  /// predecessor. Empty unless Known().
  std::vector<Pose2> PosesAfterDrive(double heading, double distance) const;

 private:
  bool Modelled() const;  // follow_the_leader with followers the head can meet

  ChainDef chain_;
  bool started_ = false;
  Path path_;                 // the whole path: a reverse may take the chain far back along it
  double arc_ = 0.0;          // the head's arc along path_
  double tail_arc_ = 0.0;     // the tail's (a drive moves every rake forward from there)
  double reversible_ = 0.0;   // Observation::reversible_distance last seen
};

}  // namespace centibug::planner_common
