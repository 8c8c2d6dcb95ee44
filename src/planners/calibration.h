// Calibration planners: what a benchmark's scenes give away to a robot that does not plan.
//
// `straight` drives at the goal and sees nothing (it turns to face the goal within the joint
// limit, creeping forward when the limit stops the turn, then drives); `still` never moves.
// Neither is an algorithm from the literature: they are the blind straight-line and
// stand-still baselines that crowd-navigation benchmarks report next to real planners (e.g.
// SocNavBench: A. Biswas, A. Wang, G. Silvera, A. Steinfeld, H. Admoni, ACM Transactions on
// Human-Robot Interaction, 2022). A scene that `straight` wins needs no planning; a scene
// where `still` is hit cannot be won by waiting (replayed pedestrians do not react).
// docs/algorithms/calibration.md.
#pragma once

#include <vector>

#include "centibug/planner.h"

namespace centibug::planners {

/// Registry rows of `straight` and `still` (PlannerInfo::calibration set).
std::vector<PlannerInfo> CalibrationPlanners();

/// Both baselines: they know only the goal and their own head pose.
class BlindPlanner : public Planner {
 public:
  enum class Kind { kStraight, kStill };
  explicit BlindPlanner(Kind kind) : kind_(kind) {}
  void Reset(const Problem& problem) override { goal_ = problem.goal; }
  Decision Step(const Observation& observation) override;

 private:
  Kind kind_;
  Vec2 goal_;
};

}  // namespace centibug::planners
