// The planner interface. A planner is given the Problem once and then, every simulation
// step, an Observation: its own poses (odometry), the latest scan and the goal. It never
// sees the World: sensor-based planning is enforced by these types.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/range_sensor.h"
#include "centibug/robot.h"

namespace centibug {

struct Problem {
  Vec2 start;                    ///< head centre at t = 0 [m]
  double start_heading = 0.0;    ///< [rad]
  Vec2 goal;                     ///< [m]
  double goal_tolerance = 0.05;  ///< [m] reached when the head centre is this close
  ChainDef chain;
  RangeSensorDef sensor;
  double dt = 0.05;  ///< [s] control period: Step is called once per dt
};

/// The largest head turns in place that the joint limits permit now [rad], counter-clockwise
/// and clockwise (both >= 0). In a simulation each is worked out when first asked (a search
/// over the chain's next drive, which most steps never need) and copies share the answer.
/// Ask during the step the observation was given for: once the chain has moved on, a value
/// never asked is gone (std::logic_error). Not for use from several threads at once.
class TurnLimits {
 public:
  TurnLimits() = default;             ///< no turn either way
  TurnLimits(double ccw, double cw);  ///< known values (tests, replays, own chain models)
  /// A test of a limit: passes every value above one it passes (monotone).
  using Test = std::function<bool(double limit)>;
  /// Worked out by compute(+1) (CCW) and compute(-1) (CW) on first ask; `passes(sign, test)`,
  /// if given, answers test(compute(sign)) with less work (Chain::AllowedTurnPasses).
  explicit TurnLimits(std::function<double(int sign)> compute,
                      std::function<bool(int sign, const Test& test)> passes = nullptr);
  double ccw() const { return Get(+1); }
  double cw() const { return Get(-1); }
  /// The limit on the side of `turn`: ccw() for turn >= 0, else cw().
  double Toward(double turn) const { return Get(turn >= 0.0 ? +1 : -1); }
  /// test(the limit on the side of `turn`), for a monotone test: where the limit is not known
  /// yet, the search behind it goes only as far as the answer needs.
  bool Passes(double turn, const Test& test) const;
  /// The chain has moved on: values not asked yet can no longer be worked out.
  void Expire();

 private:
  double Get(int sign) const;
  struct State;
  std::shared_ptr<State> state_;
};

struct Observation {
  double time = 0.0;               ///< [s]
  std::vector<Pose2> rakes;        ///< centre pose of every rake, head first (odometry)
  double sensor_pan = 0.0;         ///< [rad] relative to the head heading
  Scan scan;                       ///< taken at `time` from the head's sensor
  TurnLimits allowed_turn;         ///< [rad] largest head turns the joint limit permits now
  double reversible_distance = 0;  ///< [m] how far the chain can back along its own path
  /// The last step's reverse was cut short: backing further would jack-knife the passive
  /// trailers past the joint limit (robot.kinematics trailer only).
  bool reverse_jackknifed = false;
};

enum class CommandType {
  kStop,     ///< stand still this step
  kTurn,     ///< turn the head in place by `amount` [rad], + = CCW
  kForward,  ///< drive forward `amount` [m] along the head's heading
  kReverse,  ///< back `amount` [m] along the travelled path (the head retraces it; under
             ///< follow_the_leader the whole chain does, trailers are pushed and may jack-knife)
  kPan,      ///< pan the sensor to `amount` [rad] relative to the head heading
};

/// The simulator executes at most one step's worth (v*dt metres or omega*dt radians) of a
/// command, then asks again; `amount` is what the planner still wants in total.
struct MotionCommand {
  CommandType type = CommandType::kStop;
  double amount = 0.0;
};

enum class PlannerStatus {
  kRunning,
  kReached,      ///< the planner believes it is at the goal (the simulator checks)
  kUnreachable,  ///< the planner has proven (by its own rule) the goal cannot be reached
  kStuck,        ///< the planner gives up without such a proof
  kError,        ///< the planner broke one of its own bounds (a defect): outcome `error`
};

/// What a planner shows about its reasoning, for the player and the snapshots.
struct PlannerOverlay {
  std::string mode;                       ///< e.g. "to-goal", "to-subgoal", "pan", "backtrack"
  std::vector<Vec2> open_points;          ///< world frame, this step's scan
  std::vector<Vec2> sub_goals;            ///< world frame, this step's candidates
  std::optional<Vec2> critical_point;     ///< the selected sub-goal (M4)
  std::optional<Vec2> target;             ///< where the head is going now
  double d_min = 0.0;                     ///< [m] head to goal
  std::vector<Circle> virtual_obstacles;  ///< M8 (moving-obstacle predictions)
  /// Obstacles the planner has classed as moving (D_obs): where, how big, how fast.
  struct MovingEstimate {
    Circle extent;
    Vec2 velocity;  ///< [m/s], eq 9
  };
  std::vector<MovingEstimate> moving_obstacles;
  /// The head pose the planner estimated for the observation it decided on (the start of the
  /// step), when it corrects its odometry (the built-in planners do when the odometry
  /// drifts: docs/algorithms/scan-localisation.md); nullopt otherwise.
  std::optional<Pose2> estimated_head;
};

struct Decision {
  PlannerStatus status = PlannerStatus::kRunning;
  MotionCommand command;
  PlannerOverlay overlay;
  /// [s] time this step spent identifying moving obstacles (the paper's DOT, section 3.2).
  double identification_time = 0.0;
  std::string reason;  ///< why the planner stopped (unreachable / stuck), for the user
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual void Reset(const Problem& problem) = 0;
  virtual Decision Step(const Observation& observation) = 0;
};

/// A named numeric parameter with its default and allowed range. Unit "bool" allows only
/// 0 / 1, unit "count" only whole numbers.
struct ParamSpec {
  std::string name;
  double default_value = 0.0;
  double min_value = 0.0;
  double max_value = 0.0;
  std::string unit;
  std::string help;
  /// A value outside [min_value, max_value] that is also accepted, with its own meaning
  /// (e.g. -1 = "work it out from the robot"); nullopt: none.
  std::optional<double> special_value = std::nullopt;
};

using PlannerParams = std::map<std::string, double>;

struct PlannerInfo {
  std::string name;
  std::string summary;
  std::string citation;
  std::vector<ParamSpec> params;
  /// `params` holds every declared parameter (defaults filled in by ResolveParams).
  std::function<std::unique_ptr<Planner>(const PlannerParams& params)> make;
  /// A calibration baseline (`straight`, `still`), not a planner: a suite's `planners: all`
  /// leaves it out (name it to run it), and the conformance harness allows it collisions.
  bool calibration = false;
};

/// Every built-in planner, in a fixed order (explicit registry: src/planners/registry.cc).
const std::vector<PlannerInfo>& PlannerRegistry();
/// Adds a planner written outside the library (the Python bindings' user planners) so that
/// scenarios, MakePlanner and bench suites find it by name like a built-in one. Throws
/// std::invalid_argument for an empty name, a built-in's name, or another user planner's
/// name unless `replace`. Thread-safe; a pointer from FindPlanner stays valid until the same
/// name is registered again with `replace`.
void RegisterPlanner(PlannerInfo info, bool replace = false);
/// The user planners added by RegisterPlanner, in order of registration.
std::vector<std::string> UserPlannerNames();
/// A built-in planner, else a registered user planner; nullptr if there is none.
const PlannerInfo* FindPlanner(const std::string& name);
/// Fills defaults and checks names and ranges; throws std::invalid_argument with a message
/// naming the parameter (the scenario loader turns it into an InputError with file:line).
PlannerParams ResolveParams(const PlannerInfo& info, const PlannerParams& given);
std::unique_ptr<Planner> MakePlanner(const std::string& name, const PlannerParams& given);

}  // namespace centibug
