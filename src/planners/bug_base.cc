#include "planners/bug_base.h"

#include <algorithm>
#include <cmath>

#include "planners/common/enclosure.h"

namespace centibug::planners {

namespace {

constexpr double kArrived = 1e-6;      // [m]
constexpr int kMaxStoppedSteps = 200;  // steps without a command before kStuck
constexpr int kMaxSameHit = 3;         // hits at one place before kStuck (a cycle)
// The shortest loop round an obstacle at clearance c is 2 pi c (round a single point); the
// sampled path cuts corners, so a return counts after this fraction of it.
constexpr double kMinLoopFraction = 0.8;
// [s] longest stay within progress_radius_ of one place: more is a loop of turns and
// back-ups that repeats without end (a real loop, whatever its followed length).
constexpr double kMaxTimeInPlace = 120.0;
// The enclosure proof's allowance for range noise, in sigmas (as MCSB's).
constexpr double kProofNoiseSigmas = 3.0;

}  // namespace

std::vector<ParamSpec> BugParamSpecs(bool with_dist_step) {
  std::vector<ParamSpec> specs = {
      {"margin", 0.02, 0.0, 0.5, "m", "following clearance c = r + margin"},
      {"step", 0.03, 0.005, 0.5, "m", "length of one boundary-following leg"},
      {"goal_step", 0.5, 0.01, 100.0, "m", "longest straight leg toward the goal"},
      {"turn_left", 1.0, 0.0, 1.0, "bool",
       "follow direction: at a hit point turn left (obstacle on the right) or right"},
      {"max_follow", 60.0, 1.0, 100000.0, "m",
       "longest following of one obstacle before giving up (kStuck)"},
      {"max_path", 100.0, 1.0, 1000000.0, "m",
       "longest head path of the whole run before giving up (kStuck)"},
  };
  if (with_dist_step) {
    specs.push_back({"dist_step", 0.1, 0.0, 10.0, "m",
                     "DistBug's Step F: leave when d(x,T) - R(x) <= d_min - F"});
  }
  return specs;
}

BugParams BugParamsFrom(const PlannerParams& params) {
  BugParams p;
  p.margin = params.at("margin");
  p.step = params.at("step");
  p.goal_step = params.at("goal_step");
  p.turn_left = params.at("turn_left") != 0.0;
  p.max_follow = params.at("max_follow");
  p.max_path = params.at("max_path");
  if (const auto it = params.find("dist_step"); it != params.end()) p.dist_step = it->second;
  return p;
}

void BoundaryBugBase::Reset(const Problem& problem) {
  problem_ = problem;
  radius_ = VirtualRadius(problem.chain.rake);
  clearance_ = radius_ + params_.margin;
  follow_ = FollowParams{};
  follow_.clearance = clearance_;
  follow_.step = params_.step;
  follow_.search = clearance_ + std::max(0.3, 4.0 * params_.step);
  follow_.drive_step = problem.chain.speed * problem.dt;
  follow_.creep_limit = std::max(ChainLength(problem.chain), 4.0 * follow_.drive_step);
  SteerParams follow_steer;
  follow_steer.arrive_tolerance = follow_.arrive_tolerance;
  SteerTolerances(problem, &follow_steer);
  follow_.arrive_tolerance = follow_steer.arrive_tolerance;
  follow_.lateral_tolerance = follow_steer.lateral_tolerance;
  SteerParams steer;
  steer.radius = clearance_;
  steer.nudge = follow_.drive_step;
  steer.arrive_tolerance = kArrived;
  SteerTolerances(problem, &steer);
  leg_ = StraightLeg{};
  leg_.Configure(steer, follow_.creep_limit);
  follower_ = BoundaryFollower{};
  memory_ = PointMemory{};
  hit_.reset();
  previous_head_.reset();
  previous_command_ = CommandType::kStop;
  overlay_ = PlannerOverlay{};
  following_ = false;
  left_hit_ = false;
  back_at_hit_ = false;
  followed_arc_ = 0.0;
  net_followed_arc_ = 0.0;
  hit_wall_.reset();
  path_length_ = 0.0;
  head_now_ = problem.start;
  anchor_ = problem.start;
  anchor_time_ = 0.0;
  // A chain turning and backing up in one tight spot stays within about its own length.
  progress_radius_ = follow_.creep_limit;
  blocked_steps_ = 0;
  hits_.clear();
  cycle_ = false;
  done_ = false;
  final_status_ = PlannerStatus::kRunning;
  final_reason_.clear();
  OnReset();
}

void BoundaryBugBase::TrackFollowing(Vec2 head, bool forward) {
  if (!previous_head_ || !hit_) return;
  // Backing up retraces the path toward the hit point: that is no return to it. Nor is
  // driving again what was backed over: a chain that backs and goes on near the hit point
  // (room to turn a corner) would otherwise pass it with the arc of a loop it never made.
  if (!forward) {
    net_followed_arc_ = std::max(0.0, net_followed_arc_ - Distance(*previous_head_, head));
    return;
  }
  followed_arc_ += Distance(*previous_head_, head);
  net_followed_arc_ += Distance(*previous_head_, head);
  if (Distance(head, *hit_) > std::max(3.0 * params_.step, clearance_)) left_hit_ = true;
  const double min_loop = std::max(6.0 * params_.step, kMinLoopFraction * 2.0 * kPi * clearance_);
  if (!left_hit_ || net_followed_arc_ < min_loop ||
      DistancePointSegment(*hit_, {*previous_head_, head}) > 2.0 * params_.step) {
    return;
  }
  // The same place on the boundary: the wall point that blocked the hit is still beside the
  // head (it stood about c + step ahead of the hit point; the head is within 2 step of it).
  back_at_hit_ = WallInReach(head) &&
                 (!hit_wall_ || Distance(*hit_wall_, head) <= clearance_ + 4.0 * params_.step);
}

bool BoundaryBugBase::NoProgress(Vec2 head, double time) {
  if (Distance(head, anchor_) > progress_radius_) {
    anchor_ = head;
    anchor_time_ = time;
    return false;
  }
  return time - anchor_time_ > kMaxTimeInPlace;
}

Decision BoundaryBugBase::Step(const Observation& raw) {
  // Everything below sees the scan with the own body filtered out (own_body_filter.h).
  const Observation& observation = own_body_.Apply(raw, problem_);
  RememberReturns(observation.scan, &memory_);
  head_now_ = Head(observation);
  const Vec2 head = Head(observation);
  overlay_.d_min = ToGoal(head);
  if (previous_head_) path_length_ += Distance(*previous_head_, head);
  back_at_hit_ = false;
  // The last command says whether the head drove on or backed up (the reversible distance
  // stays 0 for the whole first chain length, so it cannot tell).
  const bool forward = previous_command_ != CommandType::kReverse;
  if (following_) TrackFollowing(head, forward);
  Decision decision;
  if (done_) {
    decision = Finish(final_status_, final_reason_);
  } else if (overlay_.d_min <= problem_.goal_tolerance) {
    decision = Finish(PlannerStatus::kReached, "the head is within the goal tolerance");
  } else if (path_length_ > params_.max_path) {
    decision =
        Finish(PlannerStatus::kStuck, "the head path exceeded max_path without reaching the goal");
  } else if (NoProgress(head, observation.time)) {
    decision = Finish(PlannerStatus::kStuck,
                      "the head stayed within a chain length of one place for 120 s: a loop "
                      "of turns and back-ups that does not end");
  } else if (following_ && followed_arc_ > params_.max_follow) {
    decision = Finish(PlannerStatus::kStuck,
                      "followed one obstacle farther than max_follow without leaving it or "
                      "coming back to the hit point");
  } else {
    decision = Act(observation);
    if (cycle_ && !done_) {
      decision = Finish(PlannerStatus::kStuck,
                        "the same hit point came round again: the planner is in a cycle");
    } else if (decision.status == PlannerStatus::kRunning &&
               decision.command.type == CommandType::kStop) {
      if (++blocked_steps_ > kMaxStoppedSteps) {
        decision = Finish(PlannerStatus::kStuck, "no move for too many steps");
      }
    } else {
      blocked_steps_ = 0;
    }
  }
  previous_head_ = head;
  previous_command_ = decision.command.type;
  return decision;
}

std::optional<double> BoundaryBugBase::LegLengthToward(Vec2 head, Vec2 target) const {
  const double distance = Distance(head, target);
  if (distance <= kArrived) return 0.0;
  const Vec2 direction = (target - head) / distance;
  const double reach = std::min(params_.goal_step, distance);
  const double free = FreeRangeAlong(head, direction, reach);
  if (free >= distance - kArrived) return distance;
  // Stop a following step before contact at clearance c: room for the chain to turn away.
  const double leg = free < reach ? free - params_.step : free;
  if (leg < 0.5 * params_.step) return std::nullopt;
  return leg;
}

bool BoundaryBugBase::CanStartLegToward(const Observation& observation, Vec2 target) const {
  const Pose2& head = observation.rakes.front();
  const std::optional<double> leg = LegLengthToward(head.position, target);
  if (!leg) return false;
  if (*leg <= kArrived) return true;
  // When the joint limit stops the turn, the leg driver creeps on along the heading it
  // reached, up to creep_limit: that creep must be free all the way, else it runs into the
  // wall just left (a re-hit at once, the same place).
  const double turn = WrapAngle(AngleOf(target - head.position) - head.heading);
  if (TurnFits(observation, turn)) return true;
  const double reached = head.heading + ClampTurn(observation, turn);
  return LegFree(head.position, head.position + UnitFromAngle(reached) * follow_.creep_limit);
}

bool BoundaryBugBase::WayFreeToward(const Observation& observation, Vec2 target) const {
  return LegLengthToward(Head(observation), target).has_value();
}

MoveResult BoundaryBugBase::MoveTo(const Observation& observation, Vec2 target) {
  following_ = false;
  follower_.Cancel();
  overlay_.target = target;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const Vec2 head = Head(observation);
    if (leg_.active()) {
      const MoveResult result = leg_.Step(observation, Known());
      if (result.state == MoveState::kMoving) return result;
    }
    const double distance = Distance(head, target);
    if (distance <= kArrived) return {MoveState::kArrived, {}};
    const std::optional<double> leg = LegLengthToward(head, target);
    if (!leg) return {MoveState::kBlocked, {}};
    leg_.Start(AngleOf(target - head), *leg);
  }
  return {MoveState::kBlocked, {}};
}

void BoundaryBugBase::BeginFollow(const Observation& observation, int side) {
  const Vec2 head = Head(observation);
  const auto same = std::count_if(hits_.begin(), hits_.end(),
                                  [&](Vec2 h) { return Distance(h, head) < params_.step; });
  if (same + 1 >= kMaxSameHit) cycle_ = true;
  hits_.push_back(head);
  hit_ = head;
  hit_wall_ = NearestKnown(Known(), head, follow_.search);
  leg_.Cancel();
  follower_.Start(follow_, side);
  following_ = true;
  left_hit_ = false;
  back_at_hit_ = false;
  followed_arc_ = 0.0;
  net_followed_arc_ = 0.0;
}

void BoundaryBugBase::ResumeFollow(int side) {
  leg_.Cancel();
  follower_.Start(follow_, side);
  following_ = true;
}

void BoundaryBugBase::RestartLoop() {
  left_hit_ = false;
  back_at_hit_ = false;
  net_followed_arc_ = 0.0;
}

bool BoundaryBugBase::MetMLineCloserThan(Vec2 head, double distance, double closer) const {
  if (ToGoal(head) >= distance - closer) return false;
  const Segment m_line{problem_.start, problem_.goal};
  if (DistancePointSegment(head, m_line) <= 0.5 * params_.step) return true;
  return previous_head_ && SegmentsIntersect({*previous_head_, head}, m_line);
}

std::optional<MotionCommand> BoundaryBugBase::FollowStep(const Observation& observation) {
  const MoveResult result = follower_.Step(observation, Known());
  if (result.state == MoveState::kBlocked) return std::nullopt;
  return result.command;
}

double BoundaryBugBase::SensedFreeRange(const Observation& observation, double direction) const {
  const Scan& scan = observation.scan;
  if (scan.size() == 0 || scan.angle_increment <= 0.0) return 0.0;
  const double bearing = WrapAngle(direction - scan.sensor_pose.heading);
  if (std::abs(bearing) > -scan.angle_min + 1e-9) return 0.0;
  const double index = std::round((bearing - scan.angle_min) / scan.angle_increment);
  const auto beam =
      static_cast<std::size_t>(std::clamp(index, 0.0, static_cast<double>(scan.size() - 1)));
  // +inf: nothing within range_max; NaN (the own body): unknown, so not known to be free.
  const double raw = scan.ranges[beam];
  const double beam_range = std::isnan(raw) ? 0.0 : scan.HasReturn(beam) ? raw : scan.range_max;
  const double free = FreeRangeAlong(Head(observation), UnitFromAngle(direction), scan.range_max);
  return std::min(free, beam_range);
}

Decision BoundaryBugBase::FollowOrStuck(const Observation& observation, const std::string& planner,
                                        const std::string& mode) {
  if (const std::optional<MotionCommand> command = FollowStep(observation)) {
    return Running(*command, mode);
  }
  return Finish(PlannerStatus::kStuck, planner + ": the boundary follower is boxed in");
}

std::optional<Decision> BoundaryBugBase::TowardGoal(const Observation& observation,
                                                    const std::string& mode) {
  const MoveResult move = MoveTo(observation, problem_.goal);
  if (move.state == MoveState::kMoving) return Running(move.command, mode);
  if (move.state == MoveState::kArrived) {
    return Finish(PlannerStatus::kReached, "arrived at the goal");
  }
  return std::nullopt;
}

Decision BoundaryBugBase::TowardGoalOrFollow(const Observation& observation,
                                             const std::string& planner) {
  if (std::optional<Decision> toward = TowardGoal(observation, "to-goal")) {
    return *std::move(toward);
  }
  BeginFollow(observation, DefaultSide());
  return FollowOrStuck(observation, planner);
}

Decision BoundaryBugBase::Running(MotionCommand command, const std::string& mode) {
  overlay_.mode = mode;
  Decision decision;
  decision.command = command;
  decision.overlay = overlay_;
  return decision;
}

std::optional<std::string> BoundaryBugBase::ProveUnreachable() const {
  const double allowance = kProofNoiseSigmas * problem_.sensor.noise_stddev;
  if (memory_.size() == 0 || allowance >= radius_) return std::nullopt;
  EnclosureOptions options;
  options.radius = radius_;
  options.allowance = allowance;
  options.goal_tolerance = problem_.goal_tolerance;
  const std::vector<Vec2> points = CollectPoints(memory_, memory_.bounds());
  const EnclosureResult result = ProveEnclosure(points, head_now_, problem_.goal, options);
  if (!result.unreachable) return std::nullopt;
  return EnclosureReason(result);
}

Decision BoundaryBugBase::Finish(PlannerStatus status, std::string reason) {
  if (status == PlannerStatus::kUnreachable && !done_) {
    if (const std::optional<std::string> proof = ProveUnreachable()) {
      reason += " (" + *proof + ")";
    } else {
      status = PlannerStatus::kStuck;
      reason +=
          ", but the seen obstacles enclose neither the goal nor the robot: no proof "
          "that the goal is unreachable";
    }
  }
  done_ = true;
  final_status_ = status;
  final_reason_ = reason;
  overlay_.mode = "done";
  Decision decision;
  decision.status = status;
  decision.overlay = overlay_;
  decision.reason = std::move(reason);
  return decision;
}

}  // namespace centibug::planners
