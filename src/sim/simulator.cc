// The simulation loop: world at t -> scan -> planner step -> chain kinematics ->
// continuous collision check of every rake -> one recorded frame.
#include "centibug/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <sstream>
#include <utility>

#include "centibug/random.h"
#include "centibug/range_sensor.h"
#include "centibug/robot.h"
#include "robot/rigid_hitch.h"
#include "sim/odometry_drift.h"

namespace centibug {
namespace {

// (rake, obstacle id) pairs in contact; for self-contacts (rake, other rake).
using ContactSet = std::set<std::pair<int, int>>;

// Pairs of rakes whose bodies overlap (touching within kGeomEps counts), i < j. Neighbours
// are included: their rigid hitch keeps them apart (the loader's joint range), so an overlap
// of neighbours is as real a failure as any other. Bounding boxes first: most pairs are far.
ContactSet SelfOverlaps(const std::vector<Polygon>& rakes) {
  ContactSet pairs;
  std::vector<Aabb> boxes;
  boxes.reserve(rakes.size());
  for (const Polygon& rake : rakes) boxes.push_back(BoundsOf(rake));
  for (std::size_t i = 0; i < rakes.size(); ++i) {
    for (std::size_t j = i + 1; j < rakes.size(); ++j) {
      if (Overlaps(boxes[i], boxes[j]) && PolygonsOverlap(rakes[i], rakes[j])) {
        pairs.insert({static_cast<int>(i), static_cast<int>(j)});
      }
    }
  }
  return pairs;
}

std::string Describe(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

// One rake's rectangle in its own frame (centred on its pose), for the swept test.
Polygon RakeOutline(const ChainDef& chain) {
  return MakeRectangle(Pose2{}, RakeLength(chain.rake), chain.rake.width);
}

std::vector<Polygon> RakePolygons(const Chain& chain) {
  std::vector<Polygon> polygons;
  polygons.reserve(static_cast<std::size_t>(chain.size()));
  for (int i = 0; i < chain.size(); ++i) polygons.push_back(chain.RakePolygon(i));
  return polygons;
}

// Head arcs strictly between s0 and s1 (one step's move along the path) at which some
// follower's centre passes a vertex of the path, in the order of travel. Between two of
// them every centre runs along one straight segment, as the swept test assumes; across a
// vertex the chord between a step's two poses would cut the corner (by up to about a third
// of a step). A follower's arc grows with the head's, so each passage is found by bisection.
std::vector<double> CornerPassages(const Chain& chain, double s0, double s1,
                                   const std::vector<double>& arcs_before) {
  std::vector<double> passages;
  const std::vector<double>& vertices = chain.path().arcs();
  const std::vector<double>& arcs_after = chain.RakeArcs();
  const double lo_head = std::min(s0, s1);
  const double hi_head = std::max(s0, s1);
  const double h = chain.def().hitch_spacing;
  const auto follower_arc = [&](std::size_t i, double head_arc) {
    double arc = head_arc;
    for (std::size_t k = 0; k < i; ++k) arc = robot_detail::ChordBack(chain.path(), arc, h);
    return arc;
  };
  for (std::size_t i = 1; i < arcs_after.size(); ++i) {
    const double lo = std::min(arcs_before[i], arcs_after[i]);
    const double hi = std::max(arcs_before[i], arcs_after[i]);
    auto v = std::upper_bound(vertices.begin(), vertices.end(), lo);
    for (; v != vertices.end() && *v < hi; ++v) {
      double a = lo_head;
      double b = hi_head;
      for (int k = 0; k < 60 && b - a > 1e-12; ++k) {
        const double mid = 0.5 * (a + b);
        (follower_arc(i, mid) < *v ? a : b) = mid;
      }
      passages.push_back(0.5 * (a + b));
    }
  }
  std::sort(passages.begin(), passages.end());
  if (s1 < s0) std::reverse(passages.begin(), passages.end());
  return passages;
}

struct StepMotion {
  double moved = 0.0;   // [m]
  double turned = 0.0;  // [rad], >= 0
  double panned = 0.0;  // [rad], >= 0
  bool jackknife = false;  // a reverse cut short by the trailers' joint limit
};

// Executes at most one step's worth of `command`. A NaN, infinite or negative distance is a
// planner bug; the robot then stands still rather than guessing.
StepMotion Execute(const MotionCommand& command, const Problem& problem, Chain& chain) {
  const double max_turn = problem.chain.turn_rate * problem.dt;
  const double max_move = problem.chain.speed * problem.dt;
  const double amount = command.amount;
  StepMotion motion;
  if (!std::isfinite(amount)) return motion;
  switch (command.type) {
    case CommandType::kStop:
      break;
    case CommandType::kTurn: {
      const double want = std::copysign(std::min(std::abs(amount), max_turn), amount);
      motion.turned = std::abs(chain.Turn(want));
      break;
    }
    case CommandType::kForward:
      if (amount > 0.0) motion.moved = chain.Forward(std::min(amount, max_move));
      break;
    case CommandType::kReverse:
      if (amount > 0.0) {
        // Facing along the path again at a corner is a turn in place, within the turn rate.
        const ReverseMotion back = chain.Reverse(std::min(amount, max_move), max_turn);
        motion.moved = back.moved;
        motion.turned = std::abs(back.turned);
        motion.jackknife = back.jackknife;
      }
      break;
    case CommandType::kPan: {
      const double delta = std::clamp(amount - chain.pan(), -max_turn, max_turn);
      motion.panned = std::abs(chain.Pan(delta, problem.sensor.pan_limit));
      break;
    }
  }
  return motion;
}

}  // namespace

// Each noise source draws from a stream of its own, so that turning one on leaves the
// others' numbers as they were. The range noise keeps the seed itself (every trace from
// before the other sources existed); the others' seeds are it mixed with a fixed constant.
constexpr std::uint64_t kBeamFaultStream = 0x9e3779b97f4a7c15ULL;
constexpr std::uint64_t kOdometryStream = 0xbf58476d1ce4e5b9ULL;

struct Simulator::State {
  State(const ChainDef& def, Pose2 start, std::uint64_t seed)
      : chain(def, start),
        rng(seed),
        fault_rng(seed ^ kBeamFaultStream),
        odometry_rng(seed ^ kOdometryStream) {
    if (HasOdometryNoise(def.odometry)) odometry.emplace(def.odometry, chain.Head(), odometry_rng);
    chain.RecordMidMove(true);  // the swept test of a trailer move
  }
  Chain chain;
  Rng rng;           // range noise
  Rng fault_rng;     // dropout and spurious returns
  Rng odometry_rng;  // the run's odometry calibration errors
  std::optional<sim_internal::OdometryDrift> odometry;  // only when robot.odometry drifts
  Pose2 sensor_pose;  // true sensor pose of the latest scan
  ContactSet contacts;  // (rake, obstacle) pairs in contact after the last step
  ContactSet self_contacts;  // (rake, rake) pairs overlapping after the last step
  bool jackknifed = false;  // the last step's reverse was cut short (trailers)
  // Wall time of the chain's turn-limit searches the planner asked for: the robot's model,
  // not the planner's work, so it is taken out of planner_wall_seconds.
  double turn_limit_seconds = 0.0;
  double t = 0.0;
  std::int64_t step = 0;
};

Simulator::Simulator(const World& world, Problem problem, SimConfig config,
                     std::unique_ptr<Planner> planner)
    : world_(&world),
      problem_(std::move(problem)),
      config_(config),
      planner_(std::move(planner)) {}

// Copies of the last observation may outlive the chain their turn limits would ask.
Simulator::~Simulator() { DropState(); }

void Simulator::DropState() {
  observation_.allowed_turn.Expire();
  state_.reset();
}

void Simulator::SetPlanner(std::unique_ptr<Planner> planner) { planner_ = std::move(planner); }

void Simulator::Finish(Outcome outcome, std::string reason) {
  trace_.outcome = outcome;
  trace_.reason = std::move(reason);
  done_ = true;
  DropState();
}

void Simulator::Reset() {
  DropState();
  trace_ = Trace{};
  trace_.problem = problem_;
  done_ = false;
  state_ = std::make_unique<State>(problem_.chain, Pose2{problem_.start, problem_.start_heading},
                                   config_.seed);
  const Chain& chain = state_->chain;
  trace_.initial_rakes = chain.RakePoses();

  // A chain that starts inside an obstacle has collided before anything happened.
  const Polygon outline = RakeOutline(problem_.chain);
  for (int i = 0; i < chain.size(); ++i) {
    const Pose2 pose = chain.RakePose(i);
    if (const std::optional<int> id = world_->SweptHit(outline, pose, pose, 0.0, 0.0)) {
      trace_.collisions.push_back({0.0, i, *id, world_->IsMovingId(*id)});
    }
  }
  if (!trace_.collisions.empty()) {
    Finish(Outcome::kCollision, "the chain starts overlapping obstacle " +
                                    std::to_string(trace_.collisions.front().obstacle_id));
    return;
  }
  const ContactSet overlapping = SelfOverlaps(RakePolygons(chain));
  for (const auto& [i, j] : overlapping) trace_.collisions.push_back({0.0, i, -1, false, true, j});
  if (!overlapping.empty()) {
    Finish(Outcome::kCollision, "the chain starts with rake " +
                                    std::to_string(overlapping.begin()->first) +
                                    " overlapping rake " +
                                    std::to_string(overlapping.begin()->second));
    return;
  }
  planner_->Reset(problem_);
  CheckEndOrSense();
}

// At the start of every step: the goal, then the limits, then the scan (the order fixes the
// random numbers each run draws, so it is the same in Run and step by step).
void Simulator::CheckEndOrSense() {
  State& s = *state_;
  const double to_goal = Distance(s.chain.Head().position, problem_.goal);
  if (to_goal <= problem_.goal_tolerance) {
    Finish(Outcome::kReached, "head within " + Describe(to_goal) + " m of the goal");
    return;
  }
  if (s.step >= config_.max_steps || s.t >= config_.max_time) {
    Finish(Outcome::kTimeout, s.step >= config_.max_steps
                                  ? "step limit " + std::to_string(config_.max_steps) + " reached"
                                  : "time limit " + Describe(config_.max_time) + " s reached");
    return;
  }
  // A copy the planner kept can no longer work out the last place's turn limits.
  observation_.allowed_turn.Expire();
  observation_ = Observation{};
  observation_.time = s.t;
  observation_.rakes = s.chain.RakePoses();
  observation_.sensor_pan = s.chain.pan();
  // The world is real: the scan is cast from the true pose. With odometry drift the planner
  // then sees it, and its own rakes, where it believes they are.
  s.sensor_pose = s.chain.SensorPose();
  // Beams stop on the true followers too (self-occlusion; not the head, which carries the
  // sensor at its centre).
  std::vector<Polygon> body;
  body.reserve(static_cast<std::size_t>(std::max(s.chain.size() - 1, 0)));
  for (int i = 1; i < s.chain.size(); ++i) body.push_back(s.chain.RakePolygon(i));
  observation_.scan =
      Sense(*world_, s.t, s.sensor_pose, problem_.sensor, &s.rng, &s.fault_rng, body);
  if (s.odometry) {
    for (Pose2& rake : observation_.rakes) rake = s.odometry->Observe(rake);
    observation_.scan.sensor_pose = s.odometry->Observe(s.sensor_pose);
  }
  // Worked out only if the planner asks (most steps drive on); the chain answers from the
  // place it stopped at, so asking later in the step gives the same bits.
  State* state = &s;
  const auto timed = [state](const auto& ask) {
    const auto start = std::chrono::steady_clock::now();
    const auto answer = ask(state->chain);
    state->turn_limit_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return answer;
  };
  observation_.allowed_turn = TurnLimits(
      [timed](int sign) { return timed([sign](const Chain& c) { return c.AllowedTurn(sign); }); },
      [timed](int sign, const TurnLimits::Test& test) {
        return timed([&](const Chain& c) { return c.AllowedTurnPasses(sign, test); });
      });
  observation_.reversible_distance = s.chain.ReversibleDistance();
  observation_.reverse_jackknifed = s.jackknifed;
}

bool Simulator::Step() {
  if (done_) return false;
  const double limits_before = state_->turn_limit_seconds;
  const auto wall_start = std::chrono::steady_clock::now();
  Decision decision;
  try {
    decision = planner_->Step(observation_);
  } catch (const std::exception& e) {
    // One planner's failure is this run's outcome, with its trace so far, not the end of a
    // whole benchmark or session.
    decision = Decision{};
    decision.status = PlannerStatus::kError;
    decision.reason = std::string("the planner threw: ") + e.what();
  }
  trace_.planner_wall_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count() -
      (state_->turn_limit_seconds - limits_before);
  return Step(std::move(decision));
}

bool Simulator::Step(Decision decision) {
  if (done_) return false;
  State& s = *state_;
  Chain& chain = s.chain;
  if (decision.status == PlannerStatus::kUnreachable) {
    Finish(Outcome::kUnreachable, decision.reason);
    return false;
  }
  if (decision.status == PlannerStatus::kStuck) {
    Finish(Outcome::kStuck, decision.reason);
    return false;
  }
  if (decision.status == PlannerStatus::kError) {
    Finish(Outcome::kError, decision.reason);
    return false;
  }
  if (decision.status == PlannerStatus::kReached) {
    const double to_goal = Distance(chain.Head().position, problem_.goal);
    Finish(Outcome::kStuck, "planner reported the goal reached, but the head is " +
                                Describe(to_goal) + " m from it (tolerance " +
                                Describe(problem_.goal_tolerance) + " m)");
    return false;
  }

  // Time from the step count, not by accumulation, so long runs do not drift.
  const double t = s.t;
  const double t_next = static_cast<double>(s.step + 1) * problem_.dt;
  const std::vector<Pose2> before = chain.RakePoses();
  const std::vector<double> arcs_before = chain.RakeArcs();
  const double s_before = chain.s();
  const Pose2 head_before = chain.Head();
  const StepMotion motion = Execute(decision.command, problem_, chain);
  const std::vector<Polygon> after = RakePolygons(chain);
  if (s.odometry) {
    const double sign = decision.command.type == CommandType::kReverse ? -1.0 : 1.0;
    s.odometry->Advance(head_before, chain.Head(), sign * motion.moved);
  }

  Frame frame;
  frame.step = s.step;
  frame.time = t_next;
  frame.rakes = chain.RakePoses();
  frame.sensor_pan = chain.pan();
  frame.command = decision.command;
  frame.moved = motion.moved;
  frame.turned = motion.turned;
  frame.panned = motion.panned;
  frame.identification_time = decision.identification_time;
  frame.min_clearance = kClearanceCap;
  frame.min_clearance_moving = kClearanceCap;

  s.jackknifed = motion.jackknife;
  // The step's poses: before, where a follower passes a corner of the path (towed trailers:
  // every few millimetres of the move), after.
  std::vector<std::vector<Pose2>> stages = {before};
  std::vector<double> stage_times = {t};
  if (motion.moved > 0.0 && problem_.chain.kinematics == Kinematics::kTrailer) {
    for (const MidMovePoses& mid : chain.MidMove()) {
      stages.push_back(mid.rakes);
      stage_times.push_back(t + (t_next - t) * mid.fraction);
    }
  } else if (motion.moved > 0.0) {
    const double s_after = chain.s();
    for (const double arc : CornerPassages(chain, s_before, s_after, arcs_before)) {
      stages.push_back(chain.RakePosesAt(arc, chain.Head().heading));
      stage_times.push_back(t + (t_next - t) * std::abs(arc - s_before) /
                                    std::abs(s_after - s_before));
    }
  }
  stages.push_back(frame.rakes);
  stage_times.push_back(t_next);

  // A contact is counted when it starts, not again on every step it continues.
  ContactSet now;
  const Polygon outline = RakeOutline(problem_.chain);
  for (int i = 0; i < chain.size(); ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    std::optional<int> hit;
    for (std::size_t j = 0; j + 1 < stages.size() && !hit; ++j) {
      hit = world_->SweptHit(outline, stages[j][k], stages[j + 1][k], stage_times[j],
                             stage_times[j + 1]);
    }
    if (const std::optional<int> id = hit) {
      now.insert({i, *id});
      if (s.contacts.count({i, *id}) == 0) {
        trace_.collisions.push_back({t_next, i, *id, world_->IsMovingId(*id)});
        ++frame.collisions;
      }
    }
    // Each search is bounded by the step's closest so far: a clearance is min(true, bound)
    // and only the minimum is kept, so the bits are those of searches bounded by the cap.
    // (min_clearance <= min_clearance_moving, which every rake's moving clearance bounds.)
    const double moving = world_->MovingClearance(after[k], t_next, frame.min_clearance_moving);
    frame.min_clearance_moving = std::min(frame.min_clearance_moving, moving);
    frame.min_clearance = std::min(
        {frame.min_clearance, moving, world_->StaticClearance(after[k], frame.min_clearance)});
  }
  s.contacts = std::move(now);
  // Rakes move at most v dt or turn omega dt in a step, far less than a body's size, so two
  // bodies cannot pass through each other between the ends of a step unseen.
  ContactSet self_now = SelfOverlaps(after);
  for (const auto& [i, j] : self_now) {
    if (s.self_contacts.count({i, j}) == 0) {
      trace_.collisions.push_back({t_next, i, -1, false, true, j});
      ++frame.collisions;
    }
  }
  s.self_contacts = std::move(self_now);

  frame.overlay = std::move(decision.overlay);
  if (config_.scan_record_every > 0 && s.step % config_.scan_record_every == 0) {
    frame.scan_ranges = observation_.scan.ranges;
  }
  frame.scan_pose = s.sensor_pose;
  if (s.odometry) frame.believed_head = s.odometry->believed_head();
  const int new_collisions = frame.collisions;
  trace_.frames.push_back(std::move(frame));
  s.t = t_next;
  ++s.step;

  if (new_collisions > 0 && config_.stop_on_collision) {
    const CollisionEvent& hit = trace_.collisions.back();
    const std::string what = hit.self ? "rake " + std::to_string(hit.other_rake) +
                                            " of its own chain (self-collision)"
                                      : std::string(hit.moving ? "moving" : "static") +
                                            " obstacle " + std::to_string(hit.obstacle_id);
    Finish(Outcome::kCollision, "rake " + std::to_string(hit.rake) + " hit " + what +
                                    " at t = " + Describe(hit.time) + " s");
    return false;
  }
  CheckEndOrSense();
  return !done_;
}

Trace Simulator::TakeTrace() {
  Trace trace = std::move(trace_);
  trace_ = Trace{};
  DropState();
  done_ = true;
  return trace;
}

Trace Simulator::Run() {
  Reset();
  while (Step()) {
  }
  return TakeTrace();
}

}  // namespace centibug
