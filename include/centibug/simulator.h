// The simulator: the only owner of time and randomness. One step:
//   world at t -> scan -> planner step -> chain kinematics -> continuous collision check
//   (true geometry of every rake against every obstacle) -> one recorded frame.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "centibug/planner.h"
#include "centibug/world.h"

namespace centibug {

struct SimConfig {
  double max_time = 600.0;         ///< [s] simulated; then "timeout"
  std::int64_t max_steps = 200000; ///< then "timeout"
  /// Every random number of a run: range noise, beam faults, odometry drift (one stream each).
  std::uint64_t seed = 1;
  bool stop_on_collision = true;
  /// Planner overlays are recorded every step; full scans every `scan_record_every` steps
  /// (0 = never) to keep traces small.
  int scan_record_every = 1;
};

/// [m] Clearances in frames (and metrics) are capped here: nothing farther matters.
inline constexpr double kClearanceCap = 10.0;

/// kError: the planner failed (it threw, or reported PlannerStatus::kError); the reason says
/// how. Never a result of the algorithm, always a defect to report.
enum class Outcome { kReached, kUnreachable, kStuck, kCollision, kTimeout, kError };
const char* OutcomeName(Outcome outcome);

struct Frame {
  std::int64_t step = 0;
  double time = 0.0;              ///< [s] at the end of the step
  std::vector<Pose2> rakes;       ///< after the step, head first
  double sensor_pan = 0.0;        ///< [rad]
  MotionCommand command;          ///< what the planner asked for this step
  double moved = 0.0;             ///< [m] head arc length covered this step (reverse > 0 too)
  double turned = 0.0;            ///< [rad] |head turn| this step
  double panned = 0.0;            ///< [rad] |sensor pan| this step
  double identification_time = 0.0;  ///< [s] DOT reported by the planner this step
  double min_clearance = 0.0;     ///< [m] closest any rake came to any obstacle (capped)
  double min_clearance_moving = 0.0;  ///< [m] to moving obstacles only (capped)
  int collisions = 0;             ///< new collisions detected this step
  PlannerOverlay overlay;
  std::vector<double> scan_ranges;  ///< the scan the planner saw (empty if not recorded)
  Pose2 scan_pose;                  ///< true sensor pose of that scan (the rays' real origin)
  /// The head pose the planner's odometry believes after the step; set only when
  /// robot.odometry drifts (docs/noise.md). `rakes` stay the true poses.
  std::optional<Pose2> believed_head;
};

/// A contact as it starts: rake `rake` with an obstacle, or (self) with another rake.
struct CollisionEvent {
  double time = 0.0;
  int rake = 0;
  int obstacle_id = 0;  ///< -1 for a self-collision
  bool moving = false;
  /// A self-collision: `rake` overlaps rake `other_rake` (> rake) of the same chain.
  bool self = false;
  int other_rake = -1;
};

struct Trace {
  Problem problem;
  std::vector<Pose2> initial_rakes;
  std::vector<Frame> frames;
  Outcome outcome = Outcome::kTimeout;
  std::string reason;
  std::vector<CollisionEvent> collisions;
  double planner_wall_seconds = 0.0;  ///< measured wall time inside Planner::Step, less the chain's turn-limit searches it asked for (not hashed)
};

/// Step by step (Reset, then Step until Done) or in one go (Run, the same trace bit for
/// bit). Between steps, observation() is what the planner sees next: a user may inspect it,
/// decide on their own and pass the decision to Step(decision), or let the planner decide.
class Simulator {
 public:
  /// Keeps a reference to `world`, which must outlive the simulator.
  Simulator(const World& world, Problem problem, SimConfig config,
            std::unique_ptr<Planner> planner);
  /// A temporary world would dangle: build it first and keep it.
  Simulator(World&& world, Problem problem, SimConfig config,
            std::unique_ptr<Planner> planner) = delete;
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;
  Simulator(Simulator&&) = default;
  ~Simulator();

  /// Puts the chain at the start, resets the planner and the random numbers (same seed, same
  /// run), and senses the first observation. Done() at once if the start is in collision or
  /// already within the goal tolerance.
  void Reset();
  /// One step with the planner's decision for observation(). Returns !Done().
  bool Step();
  /// One step with `decision` instead of the planner's (a kUnreachable / kStuck status ends
  /// the run as the planner's would). Returns !Done().
  bool Step(Decision decision);
  bool Done() const { return done_; }

  /// What the next Step decides on (valid after Reset while !Done()).
  const Observation& observation() const { return observation_; }
  /// Everything so far; outcome and reason are final once Done().
  const Trace& trace() const { return trace_; }
  /// Moves the trace out (the simulator then needs a Reset).
  Trace TakeTrace();

  /// Swaps in another planner; it takes effect at the next Reset.
  void SetPlanner(std::unique_ptr<Planner> planner);
  Planner& planner() { return *planner_; }
  const Problem& problem() const { return problem_; }
  const SimConfig& config() const { return config_; }

  /// Reset, Step until Done, TakeTrace. Always terminates (max_steps / max_time).
  Trace Run();

 private:
  struct State;  // chain, random numbers, contacts: only valid between Reset and Done

  void CheckEndOrSense();
  void Finish(Outcome outcome, std::string reason);
  /// Frees the run's state, expiring the turn limits that observation copies would ask of it.
  void DropState();

  const World* world_;
  Problem problem_;
  SimConfig config_;
  std::unique_ptr<Planner> planner_;
  std::unique_ptr<State> state_;
  Observation observation_;
  Trace trace_;
  bool done_ = true;
};

/// FNV-1a over every simulated quantity of the trace (bit patterns of the doubles);
/// wall-clock fields are excluded. Same scenario and seed -> same hash.
std::uint64_t TraceHash(const Trace& trace);

}  // namespace centibug
