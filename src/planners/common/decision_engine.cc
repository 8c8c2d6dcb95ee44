#include "planners/common/decision_engine.h"

#include "planners/common/body_guard.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "planners/common/decision_moves.h"
#include "planners/common/trailer_sweep.h"
#include "planners/common/waypoints.h"

namespace centibug::planners {

std::vector<ParamSpec> GoalAndFeatureParamSpecs(const std::string& jump_meaning) {
  return {
      {"goal_step", 1.0, 0.05, 100.0, "m", "longest straight move toward the goal per decision"},
      {"delta_d_min", 0.05, 0.001, 10.0, "m", "smallest range jump that " + jump_meaning},
      {"max_incidence_deg", 80.0, 0.0, 89.9, "deg",
       "steepest wall incidence still seen as one surface (sets delta_d)"},
  };
}

void GoalAndFeatureParamsFrom(const PlannerParams& params, double* goal_step,
                              FeatureParams* features) {
  *goal_step = params.at("goal_step");
  features->delta_d_min = params.at("delta_d_min");
  features->max_incidence = DegToRad(params.at("max_incidence_deg"));
}

const char* DecisionEngine::ModeName(const Mode& mode) {
  struct Names {
    const char* operator()(const Deciding&) const { return "decide"; }
    const char* operator()(const FacingGoal&) const { return "face-goal"; }
    const char* operator()(const Moving& m) const { return m.to_goal ? "to-goal" : "to-subgoal"; }
    const char* operator()(const Choosing&) const { return "choose"; }
    const char* operator()(const Waiting&) const { return "wait"; }
    const char* operator()(const Evading&) const { return "evade"; }
    const char* operator()(const Panning&) const { return "pan"; }
    const char* operator()(const Backing&) const { return "backtrack"; }
    const char* operator()(const Finished&) const { return "done"; }
  };
  return std::visit(Names{}, mode);
}

void DecisionEngine::Reset(const Problem& problem) {
  problem_ = problem;
  const double radius = ResetRules(problem);
  steer_ = ChainSteerParams(problem, radius);
  creep_limit_ = CreepLimit(problem, steer_);
  waypoints_.clear();
  faced_at_.reset();
  goal_blocked_at_.reset();
  jackknifed_.reset();
  head_track_.clear();
  own_path_.Reset(problem.chain);
  mode_ = Deciding{};
  overlay_ = PlannerOverlay{};
  decisions_ = 0;
  still_at_.reset();
  still_since_ = 0.0;
  transitions_ = 0;
}

std::size_t DecisionEngine::Here(const Observation& observation) {
  return CurrentWaypoint(observation, &waypoints_);
}

Decision DecisionEngine::Step(const Observation& raw) {
  // Every rule sees the scan with the own body filtered out (own_body_filter.h).
  const Observation& observation = own_body_.Apply(raw, problem_);
  own_path_.Observe(observation);
  Perceive(observation);
  const bool at_goal = HeadAtGoal(observation, problem_, &overlay_);
  if (std::holds_alternative<Finished>(mode_)) return FinalDecision();
  if (at_goal) {
    Finish(PlannerStatus::kReached, "the head is within the goal tolerance");
    return FinalDecision();
  }
  const Vec2 head = observation.rakes.front().position;
  if (problem_.chain.kinematics == Kinematics::kTrailer) RecordHeadTrack(head);
  if (!still_at_ || Distance(*still_at_, head) > kStillRadius) {
    still_at_ = head;
    still_since_ = observation.time;
  } else if (observation.time - still_since_ > kMaxStillTime) {
    Finish(PlannerStatus::kStuck,
           "no progress: the head has stayed within " +
               std::to_string(static_cast<int>(kStillRadius * 1000.0)) + " mm of one place for " +
               std::to_string(static_cast<int>(kMaxStillTime)) + " s (mode " + ModeName(mode_) +
               ")");
    return FinalDecision();
  }
  for (transitions_ = 0;; ++transitions_) {
    trail_[static_cast<std::size_t>(transitions_) % trail_.size()] = ModeName(mode_);
    const std::optional<MotionCommand> command =
        std::visit([&](auto& mode) { return Handle(observation, mode); }, mode_);
    if (command) {
      overlay_.mode = ModeName(mode_);
      return RunningDecision(*command, overlay_, IdentificationTime());
    }
    if (std::holds_alternative<Finished>(mode_)) return FinalDecision();
    if (transitions_ + 1 >= kMaxTransitions) {
      Finish(PlannerStatus::kError, "decision loop: " + std::to_string(kMaxTransitions) +
                                        " mode transitions in one step without a command "
                                        "(last modes: " +
                                        TransitionTrail() + ")");
      return FinalDecision();
    }
  }
}

std::string DecisionEngine::TransitionTrail() const {
  std::string trail;
  const std::size_t n = trail_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const char* name = trail_[(static_cast<std::size_t>(transitions_) + 1 + i) % n];
    if (name == nullptr) continue;
    if (!trail.empty()) trail += " -> ";
    trail += name;
  }
  return trail;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation& observation, Deciding&) {
  if (++decisions_ > MaxDecisions()) {
    Finish(PlannerStatus::kStuck, Name() + " loop guard: more than " +
                                      std::to_string(MaxDecisions()) +
                                      " decisions without reaching the goal");
    return std::nullopt;
  }
  const Vec2 head = observation.rakes.front().position;
  if (FacesGoal() && !(faced_at_ && Distance(*faced_at_, head) < kSamePlace)) {
    mode_ = FacingGoal{};
    return std::nullopt;
  }
  // The corridor of half-width r toward the goal, as far as the sensor reaches.
  const double d_min = Distance(head, problem_.goal);
  const Vec2 direction = Normalized(problem_.goal - head);
  const double look = std::min(d_min, problem_.sensor.range_max);
  BeforeGoalLeg(head, direction, d_min);
  const bool blocked_here = goal_blocked_at_ && Distance(*goal_blocked_at_, head) < kSamePlace;
  if (!blocked_here && !CorridorBlocked(Known(), head, head + direction * look, clearance())) {
    const double step = std::min(GoalStep(), d_min);
    const Vec2 next = head + direction * step;
    if ((step >= d_min || !Visited(next)) && !LegMeetsMoving(head, next)) {
      mode_ = Moving{next, true, std::nullopt, 0.0};
      return std::nullopt;
    }
  }
  if (std::optional<std::string> proof = ProveUnreachable(observation)) {
    Finish(PlannerStatus::kUnreachable, std::move(*proof));
    return std::nullopt;
  }
  BeginDecisionPoint();
  Collect(observation);
  mode_ = Choosing{};
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Evade(const Observation& observation) {
  const std::optional<MotionCommand> evade = EvadeHere(observation);
  if (!evade || planner_common::StepMeetsOwnBody(observation, problem_, *evade, &own_path_)) {
    return std::nullopt;
  }
  return evade;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation& observation, FacingGoal&) {
  if (const auto turn = FaceGoalTurn(observation, problem_.goal, steer_.angle_tolerance)) {
    // Not into its own body, nor (trailers) toward a leg that would drag a trailer into
    // something: then it decides from the heading it has, and may swing wide first.
    if (!planner_common::StepMeetsOwnBody(observation, problem_, *turn, &own_path_) &&
        !TrailerLegBlocked(observation, problem_.goal)) {
      return turn;
    }
  }
  faced_at_ = observation.rakes.front().position;
  mode_ = Deciding{};
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation& observation,
                                                    Moving& moving) {
  overlay_.target = moving.target;
  const Vec2 target = moving.target;
  const bool meets_moving = LegNowMeetsMoving(observation, target);
  const MoveResult steer = SteerTo(observation, target, Known(), steer_);
  MoveState state = steer.state;
  bool blocked_by_moving = false;
  if (state == MoveState::kMoving && steer.command.type == CommandType::kForward &&
      meets_moving) {
    state = MoveState::kBlocked;  // a moving obstacle would now meet the chain on this leg
    blocked_by_moving = true;
  }
  // The chain's own body is an obstacle like any other for the head.
  if (state == MoveState::kMoving &&
      planner_common::StepMeetsOwnBody(observation, problem_, steer.command, &own_path_)) {
    state = MoveState::kBlocked;
  }
  // Passive trailers cut corners: the followers' predicted sweep must be clear as well.
  if (state == MoveState::kMoving && problem_.chain.kinematics == Kinematics::kTrailer) {
    if (!moving.body_checked) {
      if (!TrailerLegBlocked(observation, target, true)) {
        moving.body_checked = true;
      } else if (const std::optional<MotionCommand> wide = SwingWide(observation, moving)) {
        return wide;
      } else {
        state = MoveState::kBlocked;
      }
    }
    if (state == MoveState::kMoving && steer.command.type == CommandType::kForward &&
        TrailerStepBlocked(observation, steer.command.amount)) {
      state = MoveState::kBlocked;
    }
  }
  // Creeping to ease the joint limit. A target too close to reach that way would be circled
  // for ever: give it up once the creep has covered more than the chain's length.
  if (state == MoveState::kMoving &&
      CreptTooFar(observation, steer.command, target, steer_, creep_limit_,
                  &moving.creep)) {
    state = MoveState::kBlocked;
  }
  if (state == MoveState::kMoving) return steer.command;
  const Vec2 head = observation.rakes.front().position;
  // A static blockage holds for this place; a moving obstacle's passes.
  if (state == MoveState::kBlocked && moving.to_goal && !blocked_by_moving) {
    goal_blocked_at_ = head;
  }
  if (state == MoveState::kArrived && moving.then) {
    const Vec2 then = *moving.then;
    mode_ = Moving{then, false, std::nullopt, 0.0};
    return std::nullopt;
  }
  std::optional<std::string> stop = Arrive(state == MoveState::kArrived ? target : head);
  if (stop) {
    Finish(PlannerStatus::kStuck, std::move(*stop));
  } else {
    mode_ = Deciding{};
  }
  return std::nullopt;
}

bool DecisionEngine::SamePose(const Pose2& a, const Pose2& b) {
  return Distance(a.position, b.position) < kSamePlace &&
         std::abs(WrapAngle(a.heading - b.heading)) < 1e-3;
}

bool DecisionEngine::TrailerLegBlocked(const Observation& observation, Vec2 target,
                                       bool as_steered) const {
  if (problem_.chain.kinematics != Kinematics::kTrailer) return false;
  std::optional<TrailerCreep> creep;
  if (as_steered) creep = TrailerCreep{steer_.nudge, steer_.angle_tolerance, creep_limit_};
  return TrailerSweepBlocked(observation, problem_, Known(), target, clearance(), creep,
                             &head_track_);
}

void DecisionEngine::RecordHeadTrack(Vec2 head) {
  // Far enough back to cover every follower, and the corner its tail is still cutting.
  constexpr double kHeadTrackLengths = 2.0;
  if (!head_track_.empty() && head_track_.back() == head) return;
  head_track_.push_back(head);
  double length = 0.0;
  std::size_t keep = head_track_.size() - 1;
  const double limit = kHeadTrackLengths * ChainLength(problem_.chain);
  while (keep > 0 && length < limit) {
    length += Distance(head_track_[keep - 1], head_track_[keep]);
    --keep;
  }
  head_track_.erase(head_track_.begin(), head_track_.begin() + static_cast<std::ptrdiff_t>(keep));
}

// One step (or `distance`, if shorter) straight on along the head's heading.
bool DecisionEngine::TrailerStepBlocked(const Observation& observation, double distance) const {
  const Pose2& head = observation.rakes.front();
  const double step = std::min(distance, problem_.chain.speed * problem_.dt);
  return TrailerSweepBlocked(observation, problem_, Known(),
                             head.position + UnitFromAngle(head.heading) * step, clearance(),
                             std::nullopt, &head_track_);
}

// A truck driver's wide turn: while turning toward the target now would bring a trailer
// into something known, drive on along the present heading (the head's corridor and the
// followers' sweep of that nudge clear), up to twice the chain's length, then look again.
std::optional<MotionCommand> DecisionEngine::SwingWide(const Observation& observation,
                                                       Moving& moving) const {
  const double nudge = steer_.nudge;
  if (moving.swing + nudge > 2.0 * ChainLength(problem_.chain)) return std::nullopt;
  const Pose2& head = observation.rakes.front();
  const Vec2 ahead = head.position + UnitFromAngle(head.heading) * nudge;
  const MotionCommand forward{CommandType::kForward, nudge};
  if (CorridorBlocked(Known(), head.position, ahead, clearance()) ||
      TrailerStepBlocked(observation, nudge) ||
      planner_common::StepMeetsOwnBody(observation, problem_, forward, &own_path_)) {
    return std::nullopt;
  }
  moving.swing += nudge;
  return forward;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation& observation, Choosing&) {
  if (const std::optional<Choice> choice = Choose(observation)) {
    mode_ = Moving{choice->target, false, choice->then, 0.0};
    return std::nullopt;
  }
  if (const std::optional<MotionCommand> evade = Evade(observation)) {
    faced_at_ = observation.rakes.front().position;
    mode_ = Evading{};
    return evade;
  }
  if (ShouldWait(observation)) {
    // Blocked while something moves nearby: let it pass rather than judge the place.
    faced_at_ = observation.rakes.front().position;
    mode_ = Waiting{};
    return MotionCommand{CommandType::kStop, 0.0};
  }
  GiveUpHere();
  const std::size_t here = Here(observation);
  if (!waypoints_[here].panned) {
    // Local minimum (MCSB Figure 10): pan the sensor left, scan, right, scan.
    waypoints_[here].panned = true;
    mode_ = Panning{};
    return std::nullopt;
  }
  if (const std::optional<Escape> escape = EscapeHere(observation)) {
    if (escape->forward) {
      mode_ = Moving{*escape->forward, false, std::nullopt, 0.0};
    } else {
      mode_ = Backing{escape->back_to, true};
    }
    return std::nullopt;
  }
  // Backing jack-knifed twice at this very pose (not even the head turned in between):
  // a third try would only repeat it.
  if (Backtracks() && jackknifed_ && jackknifed_->times >= 2 &&
      SamePose(jackknifed_->at, observation.rakes.front())) {
    Finish(PlannerStatus::kStuck,
           "cannot back to the last decision point with something untried: the passive "
           "trailers would jack-knife");
    return std::nullopt;
  }
  if (Backtracks()) {
    // A chain cannot turn round in place: back along the travelled path (known free) to the
    // last decision point with something untried.
    std::vector<bool> untried(here, false);
    MarkUntried(&untried);
    if (const std::optional<double> odometry =
            BacktrackOdometry(here, observation.reversible_distance,
                              [&](std::size_t w) { return untried[w]; }, &waypoints_)) {
      mode_ = Backing{*odometry, false};
      return std::nullopt;
    }
  }
  Finish(PlannerStatus::kUnreachable, UnreachableReason());
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation&, Waiting&) {
  mode_ = Deciding{};
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation&, Evading&) {
  mode_ = Deciding{};  // decide afresh from the new place: the way may be free now
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation& observation,
                                                    Panning& panning) {
  if (const auto pan = PanSweep(observation, problem_.sensor.pan_limit, &panning.phase,
                                [&] { Collect(observation); })) {
    return pan;
  }
  mode_ = Choosing{};
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation& observation,
                                                    Backing& backing) {
  // A train of passive trailers that would jack-knife cannot back further: decide from here.
  if (observation.reverse_jackknifed) {
    const Pose2& head = observation.rakes.front();
    const bool again = jackknifed_ && SamePose(jackknifed_->at, head);
    jackknifed_ = Jackknife{head, again ? jackknifed_->times + 1 : 1};
    mode_ = Deciding{};
    return std::nullopt;
  }
  if (const auto reverse = ReverseTo(observation, backing.to_odometry)) return reverse;
  if (backing.for_room) {
    mode_ = Deciding{};  // a step back for room, not a return to an earlier decision point
    return std::nullopt;
  }
  // Arrived at the decision point backed to (the last one kept). Where it was recorded can
  // differ from where the head stands: odometry drift, or the point lay on a branch of the
  // path since abandoned (a step back for room, then on elsewhere), at the same odometry.
  // It is this place now, so that its untried candidates are reopened here, and given up
  // here if none is usable; else the same backtrack would be chosen again and again.
  const Vec2 head = observation.rakes.front().position;
  if (!waypoints_.empty() && Distance(waypoints_.back().position, head) >= kSamePlace) {
    waypoints_.back().position = head;
  }
  BeginDecisionPoint();
  ReopenAt(Here(observation));
  Collect(observation);
  mode_ = Choosing{};
  return std::nullopt;
}

std::optional<MotionCommand> DecisionEngine::Handle(const Observation&, Finished&) {
  return std::nullopt;
}

void DecisionEngine::Finish(PlannerStatus status, std::string reason) {
  mode_ = Finished{status, std::move(reason)};
}

Decision DecisionEngine::FinalDecision() {
  const Finished& done = std::get<Finished>(mode_);
  return planners::FinalDecision(done.status, done.reason, &overlay_);
}

}  // namespace centibug::planners
