// Modified Critical-SnakeBug (MCSB): static obstacles (M4-M7) and moving ones (M8).
//
// S. K. Das, A. K. Dutta, S. K. Debnath, "Development of path planning algorithm of
// centipede inspired wheeled robot in presence of static and moving obstacles using modified
// critical-snakebug algorithm", IAES International Journal of Artificial Intelligence 8(2),
// 2019, pp. 95-106, doi:10.11591/ijai.v8.i2.pp95-106.
//
// Every departure from the paper is listed in docs/algorithms/mcsb.md.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "centibug/planner.h"
#include "planners/common/decision_engine.h"
#include "planners/common/obstacle_tracker.h"
#include "planners/common/point_memory.h"
#include "planners/common/scan_features.h"
#include "planners/common/scan_filter.h"
#include "planners/common/virtual_obstacle.h"

namespace centibug::planners {

struct McsbParams {
  double margin = 0.02;        ///< [m] added to r when placing sub-goals
  double goal_step = 1.0;      ///< [m] longest straight move toward the goal before re-deciding
  FeatureParams features;
  double visit_factor = 1.0;   ///< T1 tolerance, in units of r
  bool face_goal = true;       ///< turn toward the goal before each decision (the paper's start)
  bool use_memory = true;      ///< keep S_obs (static points) for the safety checks
  bool dynamic = true;         ///< M8: class obstacles as moving and avoid virtual obstacles
  double max_wait = 20.0;      ///< [s] longest wait per decision point for moving obstacles
  /// Step the chain out of a moving obstacle's predicted path rather than wait in it
  /// (common/exposure.h; centibug's whole-body M8, issue 11).
  bool evade = true;
  /// Prove "unreachable" from S_obs (enclosure.h) at each decision point: centibug's own.
  bool enclosure_proof = true;
  int max_decisions = 400;  ///< loop guard: more decisions than this -> stuck

  /// The registry's specs are the defaults (one source); planner_registry_test checks that
  /// McsbParamsFrom(the specs' defaults) equals McsbParams{}.
  bool operator==(const McsbParams&) const = default;
};

const std::vector<ParamSpec>& McsbParamSpecs();
McsbParams McsbParamsFrom(const PlannerParams& params);

class McsbPlanner : public DecisionEngine {
 public:
  explicit McsbPlanner(McsbParams params);

  /// How much the planner remembers (counts, for tests and benchmarks). Each may grow with
  /// the explored area, never with time spent in one place.
  struct MemoryStats {
    std::size_t static_points = 0;  ///< S_obs
    std::size_t visited = 0;        ///< T1
    std::size_t sub_goals = 0;      ///< SG
    std::size_t waypoints = 0;      ///< decision points on the way back
  };
  MemoryStats Memory() const;

 private:
  struct SubGoal {
    Vec2 q;
    Vec2 open_point;
    double to_goal = 0.0;  ///< the set D
    std::size_t waypoint = 0;  ///< where it was seen (index into waypoints())
    bool tried = false;
    bool safe = false;
    bool transient = false;  ///< of a virtual obstacle or an escape: lives for one decision
  };

  // The rules of the decision engine (decision_engine.h).
  double ResetRules(const Problem& problem) override;
  void Perceive(const Observation& observation) override;
  KnownPoints Known() const override;
  bool FacesGoal() const override { return params_.face_goal; }
  std::string Name() const override { return "mcsb"; }
  int MaxDecisions() const override { return params_.max_decisions; }
  double GoalStep() const override { return params_.goal_step; }
  void BeforeGoalLeg(Vec2 head, Vec2 direction, double distance) override;
  bool LegMeetsMoving(Vec2 from, Vec2 to) const override;
  bool Visited(Vec2 p) const override;
  void BeginDecisionPoint() override;
  void Collect(const Observation& observation) override;
  std::optional<Choice> Choose(const Observation& observation) override;
  std::optional<MotionCommand> EvadeHere(const Observation& observation) override;
  bool ShouldWait(const Observation& observation) override;
  void GiveUpHere() override;
  bool Backtracks() const override { return true; }
  void MarkUntried(std::vector<bool>* untried) const override;
  void ReopenAt(std::size_t here) override;
  bool LegNowMeetsMoving(const Observation& observation, Vec2 target) override;
  std::optional<std::string> Arrive(Vec2 reached) override;
  std::string UnreachableReason() const override;
  double IdentificationTime() const override { return identification_time_; }
  std::optional<std::string> ProveUnreachable(const Observation& observation) override;

  /// Erases S_obs points under the rakes' bodies (the body is not an obstacle).
  void ForgetUnderBody(const Observation& observation);
  void AddEscapeSubGoals(const Observation& observation, std::size_t waypoint);
  std::optional<std::size_t> BestCandidate(const Observation& observation,
                                           std::optional<Vec2>* via);
  std::optional<Vec2> ViaPoint(Vec2 head, Vec2 q) const;
  /// The first sub-goal (lowest index) within r of `q`, as a scan of SG in order would find.
  std::optional<std::size_t> SameSubGoal(Vec2 q) const;
  void AddSubGoal(const SubGoal& sub_goal);
  void IndexSubGoal(std::size_t index);
  std::uint64_t SubGoalCell(long cx, long cy) const;
  long SubGoalCellIndex(double v) const;
  /// Recomputes the virtual obstacles for travel from `head` along `direction` over `reach`.
  void UpdateVirtualObstacles(Vec2 head, Vec2 direction, double reach);

  static constexpr double kNoiseSigmas = 3.0;  ///< range noise allowance, in sigmas
  static constexpr double kEdgeSigmas = 5.0;   ///< range jump that makes an edge, in sigmas
  /// How much deeper along its beam a return must also lie in old free space to count as
  /// moved in (TrackerParams::range_allowance), in sigmas. Measured on the canonical scenes
  /// x seeds 1-10 (BENCHMARKS.md, noise): 3 lets a slow obstacle's face move farther before
  /// it counts (range 0.03: two more moving_several collisions against one at 2); 1 leaves
  /// more wall ends classed as moving (range 0.01: one success fewer).
  static constexpr double kDeeperSigmas = 2.0;

  McsbParams params_;
  double radius_ = 0.0;
  double margin_ = 0.0;     ///< [m] params_.margin plus the range-noise allowance
  double corner_cut_ = 0.0;  ///< [m] trailers: TrailerCornerCut, kept round static obstacles
  FeatureParams features_;  ///< params_.features with delta_d_min raised above the noise
  double proof_allowance_ = 0.0;  ///< [m] range noise the enclosure proof allows for
  std::size_t proved_with_ = 0;   ///< S_obs size at the last enclosure attempt
  bool seen_moving_ = false;      ///< a moving obstacle has been classed: no enclosure proof
  PointMemory memory_;
  std::vector<Vec2> scan_points_;   ///< this scan's returns
  const Scan* current_scan_ = nullptr;  ///< the (filtered) scan, valid during Step only
  ScanFilter filter_;                   ///< confirms returns, fills dropouts (faulty sensors)
  ObstacleTracker tracker_;
  std::vector<ObstacleMotionEstimate> moving_;  ///< D_obs seen this scan
  std::vector<Circle> virtual_;
  double identification_time_ = 0.0;  ///< DOT of this step
  double waited_ = 0.0;               ///< [s] waited at the current decision point
  std::optional<Vec2> waited_at_;
  std::vector<Vec2> visited_;  ///< T1
  PointMemory visited_index_;  ///< T1 on a hash grid: Visited() touches only nearby cells
  std::vector<SubGoal> sub_goals_;  ///< SG with D
  /// SG on a hash grid of cell r: indices into sub_goals_, ascending within a cell.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> sub_goal_cells_;
  std::vector<std::size_t> candidates_;  ///< sub-goals seen at the current decision point
  /// Transient sub-goals chosen during this step: re-collected from the same scan they would
  /// be chosen again, and fail again, for ever (the cycle the transition bound reports).
  std::vector<Vec2> transient_tried_this_step_;
  /// Adds a transient sub-goal at `q` as a candidate unless it was tried this step.
  void AddTransient(const SubGoal& sub_goal);
};

}  // namespace centibug::planners
