// Modified Critical-SnakeBug (MCSB): Das, Dutta, Debnath, IAES IJ-AI 8(2) 2019, 95-106,
// doi:10.11591/ijai.v8.i2.pp95-106. Departures from the paper: docs/algorithms/mcsb.md.
#include "planners/mcsb.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/common/decision_moves.h"
#include "planners/common/enclosure.h"
#include "planners/common/exposure.h"
#include "planners/common/sub_goals.h"
#include "planners/common/trailer_sweep.h"
#include "planners/common/waypoints.h"

namespace centibug::planners {

const std::vector<ParamSpec>& McsbParamSpecs() {
  static const std::vector<ParamSpec> specs = [] {
    std::vector<ParamSpec> all = {
        {"margin", 0.02, 0.0, 1.0, "m", "added to r when placing sub-goals (sensor resolution)"}};
    for (ParamSpec& spec : GoalAndFeatureParamSpecs("separates two obstacles")) {
      all.push_back(std::move(spec));
    }
    all.insert(all.end(), {
      {"visit_factor", 1.0, 0.01, 10.0, "r", "T1 tolerance: points this close count as visited"},
      {"face_goal", 1.0, 0.0, 1.0, "bool", "turn toward the goal before each decision"},
      {"use_memory", 1.0, 0.0, 1.0, "bool", "remember static obstacle points (S_obs)"},
      {"dynamic", 1.0, 0.0, 1.0, "bool",
       "class obstacles as moving (D_obs) and avoid virtual obstacles (M8)"},
      {"max_wait", 20.0, 0.0, 1000.0, "s",
       "longest wait at one decision point for moving obstacles to clear"},
      {"evade", 1.0, 0.0, 1.0, "bool",
       "before waiting, step the whole chain out of a moving obstacle's predicted path "
       "(centibug's whole-body M8; 0: the paper's wait)"},
      {"enclosure_proof", 1.0, 0.0, 1.0, "bool",
       "end 'unreachable' once the seen obstacles enclose the goal or the robot (centibug's)"},
      {"max_decisions", 400.0, 1.0, 1e6, "count",
       "loop guard: stuck after this many decisions (sub-goals that keep coming back)"},
    });
    return all;
  }();
  return specs;
}

McsbParams McsbParamsFrom(const PlannerParams& params) {
  McsbParams p;
  p.margin = params.at("margin");
  GoalAndFeatureParamsFrom(params, &p.goal_step, &p.features);
  p.visit_factor = params.at("visit_factor");
  p.face_goal = params.at("face_goal") != 0.0;
  p.use_memory = params.at("use_memory") != 0.0;
  p.dynamic = params.at("dynamic") != 0.0;
  p.max_wait = params.at("max_wait");
  p.evade = params.at("evade") != 0.0;
  p.enclosure_proof = params.at("enclosure_proof") != 0.0;
  p.max_decisions = static_cast<int>(params.at("max_decisions"));
  return p;
}

McsbPlanner::McsbPlanner(McsbParams params) : params_(params) {}

double McsbPlanner::ResetRules(const Problem& problem) {
  radius_ = VirtualRadius(problem.chain.rake);
  // Range noise (the sensor's stated sigma): an open point may lie up to 3 sigma nearer than
  // the true edge and remembered returns up to 3 sigma into the free side, so sub-goals keep
  // that much more margin; two neighbouring beams differ by sqrt(2) sigma on one surface, so a
  // range jump must exceed 5 sqrt(2) sigma to mean an edge. No noise: the paper's values.
  const double sigma = problem.sensor.noise_stddev;
  margin_ = params_.margin + kNoiseSigmas * sigma;
  // Passive trailers cut corners: sub-goals round static obstacles that much wider, so that
  // the head leaves room for its tail. (Not the virtual obstacles of moving ones: such a disc
  // is where an obstacle would be at one time, not a corner the tail cuts later; the leg's
  // own check, eq 10-13 over the chain's length, guards the train against it.)
  corner_cut_ = problem.chain.kinematics == Kinematics::kTrailer ? TrailerCornerCut(problem.chain)
                                                                 : 0.0;
  features_ = params_.features;
  features_.delta_d_min = std::max(features_.delta_d_min, kEdgeSigmas * std::sqrt(2.0) * sigma);
  proof_allowance_ = kNoiseSigmas * sigma;
  filter_ = ScanFilter(FilterFor(problem.sensor, 2.0 * radius_));
  proved_with_ = 0;
  seen_moving_ = false;
  memory_ = PointMemory{};
  scan_points_.clear();
  // A return counts against an old beam's free range only beyond the noise: 3 sigma more,
  // and only if the old beam also passed 2 sigma deeper along the return's own beam.
  TrackerParams tracking;
  tracking.free_margin += kNoiseSigmas * sigma;
  tracking.range_allowance = kDeeperSigmas * sigma;
  tracker_ = ObstacleTracker{tracking};
  moving_.clear();
  virtual_.clear();
  identification_time_ = 0.0;
  waited_ = 0.0;
  waited_at_.reset();
  visited_.clear();
  // Cells of the T1 tolerance; merge distance 0 keeps every point, as visited_ does.
  visited_index_ = PointMemory(std::max(params_.visit_factor * radius_, 1e-3), 0.0);
  sub_goals_.clear();
  sub_goal_cells_.clear();
  candidates_.clear();
  return radius_;
}

KnownPoints McsbPlanner::Known() const {
  return KnownPoints{&scan_points_, params_.use_memory ? &memory_ : nullptr,
                     params_.dynamic ? current_scan_ : nullptr};
}

bool McsbPlanner::LegMeetsMoving(Vec2 from, Vec2 to) const {
  const double reach = Distance(from, to);
  if (!params_.dynamic || reach <= 0.0) return false;
  const RobotMotion robot{from, (to - from) / reach, problem().chain.speed, reach,
                          ChainLength(problem().chain), radius_};
  return std::any_of(moving_.begin(), moving_.end(), [&](const ObstacleMotionEstimate& o) {
    return VirtualObstacle(robot, o).has_value();
  });
}

void McsbPlanner::UpdateVirtualObstacles(Vec2 head, Vec2 direction, double reach) {
  virtual_.clear();
  if (!params_.dynamic) return;
  const RobotMotion robot{head, direction, problem().chain.speed, reach,
                          ChainLength(problem().chain), radius_};
  for (const ObstacleMotionEstimate& obstacle : moving_) {
    if (const std::optional<Circle> v = VirtualObstacle(robot, obstacle)) {
      virtual_.push_back(*v);
    }
  }
  overlay().virtual_obstacles = virtual_;
}

void McsbPlanner::Perceive(const Observation& observation) {
  const Scan& scan = filter_.Apply(observation.scan);
  current_scan_ = &scan;
  transient_tried_this_step_.clear();
  ScanHits(scan, &scan_points_);
  moving_.clear();
  virtual_.clear();
  overlay().virtual_obstacles.clear();
  overlay().moving_obstacles.clear();
  identification_time_ = 0.0;
  if (params_.dynamic) {
    // OBSTACLE_DETECTION: only returns of static obstacles go into S_obs.
    const TrackerUpdate update = tracker_.Update(
        scan, ExtractFeatures(scan, features_),
        params_.use_memory ? &memory_ : nullptr);
    if (params_.use_memory) {
      for (const Vec2& p : update.static_points) memory_.Insert(p);
    }
    // The proof holds for a static world: S_obs may keep a moving obstacle's returns from
    // before it was classed, which could close a gap that is open.
    if (!update.moving.empty()) seen_moving_ = true;
    for (const MovingTrack* track : update.moving) {
      moving_.push_back(ObstacleMotionEstimate{track->extent, track->velocity});
      overlay().moving_obstacles.push_back({track->extent, track->velocity});
    }
    identification_time_ = update.identification_time;
  } else if (params_.use_memory) {
    for (const Vec2& p : scan_points_) memory_.Insert(p);
  }
  if (params_.use_memory && problem().chain.kinematics == Kinematics::kTrailer) {
    ForgetUnderBody(observation);
  }
}

// Nothing static lies under the robot's own body: a remembered point there is the trail of a
// moving obstacle taken for a still one. Ahead, the scan sees through such points (stale);
// the trailers' checks look beside and behind the head too, where it cannot.
void McsbPlanner::ForgetUnderBody(const Observation& observation) {
  const RakeDef& rake = problem().chain.rake;
  const double inside = 0.5 * std::min(RakeLength(rake), rake.width);  // the inscribed disc
  for (const Pose2& pose : observation.rakes) memory_.EraseWithin(pose.position, inside);
}

std::optional<std::string> McsbPlanner::ProveUnreachable(const Observation& observation) {
  // Only S_obs can enclose (moving obstacles pass), and only what is new can change the
  // verdict: the proof runs again once the memory has grown.
  if (!params_.enclosure_proof || !params_.use_memory || memory_.size() == proved_with_ ||
      proof_allowance_ >= radius_ || seen_moving_) {
    return std::nullopt;
  }
  proved_with_ = memory_.size();
  EnclosureOptions options;
  options.radius = radius_;
  options.allowance = proof_allowance_;
  options.goal_tolerance = problem().goal_tolerance;
  std::vector<Vec2> points = CollectPoints(memory_, memory_.bounds());
  // What this scan sees through is gone (stale), as in every other check (KnownPoints).
  std::erase_if(points, [&](Vec2 p) { return ScanSeesThrough(*current_scan_, p, kStaleMargin); });
  const EnclosureResult result =
      ProveEnclosure(points, observation.rakes.front().position, problem().goal, options);
  if (!result.unreachable) return std::nullopt;
  // The head stands where it stands: a region round it smaller than its own disc means the
  // points are wrong (phantom returns), not that the robot is shut in.
  const double shrunk = radius_ - proof_allowance_;
  if (result.side == EnclosedSide::kHead && result.enclosed_area_m2 < kPi * shrunk * shrunk) {
    return std::nullopt;
  }
  return "enclosure proof: " + EnclosureReason(result);
}

void McsbPlanner::BeforeGoalLeg(Vec2 head, Vec2 direction, double distance) {
  // Main procedure, "IF obstacle or virtual obstacle in direction".
  UpdateVirtualObstacles(head, direction, distance);
}

bool McsbPlanner::LegNowMeetsMoving(const Observation& observation, Vec2 target) {
  // The virtual obstacles of this very leg, from where the head stands now.
  const Vec2 position = observation.rakes.front().position;
  UpdateVirtualObstacles(position, Normalized(target - position), Distance(position, target));
  return !virtual_.empty();
}

std::optional<std::string> McsbPlanner::Arrive(Vec2 reached) {
  // T1: the places the head has been taken to.
  if (!Visited(reached)) {
    visited_.push_back(reached);
    visited_index_.Insert(reached);
  }
  return std::nullopt;
}

void McsbPlanner::BeginDecisionPoint() {
  candidates_.clear();
  if (std::erase_if(sub_goals_, [](const SubGoal& s) { return s.transient; }) > 0) {
    // Indices moved: index again (once per decision point that had transient sub-goals).
    sub_goal_cells_.clear();
    for (std::size_t i = 0; i < sub_goals_.size(); ++i) IndexSubGoal(i);
  }
  overlay().open_points.clear();
  overlay().sub_goals.clear();
}

void McsbPlanner::Collect(const Observation& observation) {
  const Scan& scan = *current_scan_;
  const ScanFeatures features = ExtractFeatures(scan, features_);
  const std::size_t waypoint = Here(observation);
  const Vec2 sensor = scan.sensor_pose.position;
  PlannerOverlay& shown = overlay();
  for (const OpenPoint& open_point : features.open_points) {
    shown.open_points.push_back(open_point.point);
    // The obstacle's true edge may reach up to one beam spacing past the last return.
    const double offset_radius =
        radius_ + margin_ + corner_cut_ + open_point.range * scan.angle_increment;
    const std::optional<Vec2> q = SubGoalOf(open_point, sensor, offset_radius);
    if (!q) continue;
    shown.sub_goals.push_back(*q);
    // M5 SAFE_POINT: the gap the sub-goal leads through must be at least 2r wide. (The paper
    // writes "IF Sd < 2r RETURN safe", which is inverted.)
    const bool safe = GapWidth(scan, features, open_point) >= 2.0 * radius_;
    // "Don't calculate the same set from OP twice": a sub-goal within r of a known one is it.
    const std::optional<std::size_t> same = SameSubGoal(*q);
    std::size_t index = 0;
    if (same) {
      index = *same;
      if (!sub_goals_[index].tried) sub_goals_[index].waypoint = waypoint;
    } else {
      index = sub_goals_.size();
      AddSubGoal(SubGoal{*q, open_point.point, Distance(*q, problem().goal), waypoint, false,
                         safe});
    }
    if (std::find(candidates_.begin(), candidates_.end(), index) == candidates_.end()) {
      candidates_.push_back(index);
    }
  }
  AddEscapeSubGoals(observation, waypoint);
  // VIRTUALOBSTACLE: "calculate the open points and save in OP".
  for (const Circle& v : virtual_) {
    for (const OpenPoint& open_point : DiscOpenPoints(v, sensor)) {
      shown.open_points.push_back(open_point.point);
      const std::optional<Vec2> q = SubGoalOf(open_point, sensor, radius_ + margin_);
      if (!q) continue;
      shown.sub_goals.push_back(*q);
      // Virtual obstacles move: their sub-goals live for one decision, never merged.
      SubGoal around{*q, open_point.point, Distance(*q, problem().goal), waypoint, false, true};
      around.transient = true;
      AddTransient(around);
    }
  }
}

std::optional<Vec2> McsbPlanner::ViaPoint(Vec2 head, Vec2 q) const {
  // A sub-goal reached beside a corner can leave the head closer than r to the next face, so
  // the straight move along that face is blocked although a small sideways step frees it.
  const Vec2 side = Perp(Normalized(q - head));
  for (const double shift : {0.5, 1.0, 1.5}) {
    for (const double sign : {1.0, -1.0}) {
      const Vec2 via = head + side * (sign * shift * radius_);
      if (!CorridorBlocked(Known(), head, via, radius_) &&
          !CorridorBlocked(Known(), via, q, radius_)) {
        return via;
      }
    }
  }
  return std::nullopt;
}

void McsbPlanner::AddEscapeSubGoals(const Observation& observation, std::size_t waypoint) {
  // Head-on: a moving obstacle whose own path comes within reach of the head. Its virtual
  // obstacle then sits on the head itself and has no open points to go round, so step out
  // of its way, sideways to its motion, far enough for both circles to pass.
  const Vec2 head = observation.rakes.front().position;
  for (const ObstacleMotionEstimate& obstacle : moving_) {
    const double speed = Norm(obstacle.velocity);
    if (speed < 0.02) continue;
    const Vec2 along = obstacle.velocity / speed;
    const Vec2 to_head = head - obstacle.extent.center;
    if (Dot(to_head, along) <= 0.0) continue;  // already past the head
    const double lateral = Cross(along, to_head);
    // The tail of a passive train lags behind a side-step: it keeps the corner cut too.
    const double clearance = obstacle.extent.radius + radius_ + margin_ + corner_cut_;
    if (std::abs(lateral) >= clearance) continue;
    for (const double side : {1.0, -1.0}) {
      const Vec2 q = head + Perp(along) * (side * clearance - lateral);
      overlay().sub_goals.push_back(q);
      SubGoal escape{q, head, Distance(q, problem().goal), waypoint, false, true};
      escape.transient = true;
      AddTransient(escape);
    }
  }
}

std::optional<std::size_t> McsbPlanner::BestCandidate(const Observation& observation,
                                                      std::optional<Vec2>* via) {
  const Vec2 head = observation.rakes.front().position;
  std::vector<std::size_t> order;
  for (const std::size_t index : candidates_) {
    SubGoal& sub_goal = sub_goals_[index];
    if (sub_goal.tried || !sub_goal.safe) continue;
    if (Visited(sub_goal.q)) {  // the set T1
      sub_goal.tried = true;
      continue;
    }
    if (!CircleBlocked(Known(), sub_goal.q, radius_)) order.push_back(index);
  }
  // The set D: least distance to the goal first (ties keep the order they were seen in).
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return sub_goals_[a].to_goal < sub_goals_[b].to_goal;
  });
  for (const std::size_t index : order) {
    const Vec2 q = sub_goals_[index].q;
    via->reset();
    if (LegMeetsMoving(head, q)) continue;
    if (!CorridorBlocked(Known(), head, q, radius_)) return index;
    if (sub_goals_[index].transient) continue;
    if ((*via = ViaPoint(head, q))) return index;
  }
  return std::nullopt;
}

std::optional<DecisionEngine::Choice> McsbPlanner::Choose(const Observation& observation) {
  std::optional<Vec2> via;
  const std::optional<std::size_t> best = BestCandidate(observation, &via);
  if (!best) return std::nullopt;
  SubGoal& chosen = sub_goals_[*best];
  chosen.tried = true;
  if (chosen.transient) transient_tried_this_step_.push_back(chosen.q);
  overlay().critical_point = chosen.q;
  if (via) return Choice{*via, chosen.q};
  return Choice{chosen.q, std::nullopt};
}

std::optional<MotionCommand> McsbPlanner::EvadeHere(const Observation& observation) {
  if (!params_.evade || moving_.empty()) return std::nullopt;
  ExposureParams exposure;
  exposure.rake_radius = radius_ + margin_;
  exposure.speed = problem().chain.speed;
  return EvadeMove(observation, moving_, Known(), radius_, exposure);
}

bool McsbPlanner::ShouldWait(const Observation& observation) {
  const Vec2 head = observation.rakes.front().position;
  if (!waited_at_ || Distance(*waited_at_, head) >= kSamePlace) {
    waited_at_ = head;
    waited_ = 0.0;
  }
  if (moving_.empty() || waited_ >= params_.max_wait) return false;
  waited_ += problem().dt;
  return true;
}

void McsbPlanner::GiveUpHere() {
  // Nothing usable from here: what was seen here has been judged.
  for (const std::size_t index : candidates_) sub_goals_[index].tried = true;
}

void McsbPlanner::MarkUntried(std::vector<bool>* untried) const {
  for (const SubGoal& s : sub_goals_) {
    if (s.waypoint < untried->size() && !s.tried && s.safe) (*untried)[s.waypoint] = true;
  }
}

void McsbPlanner::ReopenAt(std::size_t here) { AddUntriedAt(sub_goals_, here, &candidates_); }

std::string McsbPlanner::UnreachableReason() const {
  return "every sub-goal has been tried (" + std::to_string(sub_goals_.size()) +
         " sub-goals, " + std::to_string(waypoints().size()) + " decision points)";
}

McsbPlanner::MemoryStats McsbPlanner::Memory() const {
  return MemoryStats{memory_.size(), visited_.size(), sub_goals_.size(), waypoints().size()};
}

long McsbPlanner::SubGoalCellIndex(double v) const {
  return static_cast<long>(std::floor(v / std::max(radius_, 1e-3)));
}

std::uint64_t McsbPlanner::SubGoalCell(long cx, long cy) const {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(cx)) << 32) |
         static_cast<std::uint32_t>(cy);
}

void McsbPlanner::IndexSubGoal(std::size_t index) {
  const Vec2 q = sub_goals_[index].q;
  sub_goal_cells_[SubGoalCell(SubGoalCellIndex(q.x), SubGoalCellIndex(q.y))].push_back(index);
}

void McsbPlanner::AddTransient(const SubGoal& sub_goal) {
  const bool tried_now = std::any_of(
      transient_tried_this_step_.begin(), transient_tried_this_step_.end(),
      [&](Vec2 q) { return Distance(q, sub_goal.q) < kSamePlace; });
  if (tried_now) return;
  candidates_.push_back(sub_goals_.size());
  AddSubGoal(sub_goal);
}

void McsbPlanner::AddSubGoal(const SubGoal& sub_goal) {
  sub_goals_.push_back(sub_goal);
  IndexSubGoal(sub_goals_.size() - 1);
}

std::optional<std::size_t> McsbPlanner::SameSubGoal(Vec2 q) const {
  // Every point within r lies in the cells the box q +- r covers (floor is monotone).
  std::optional<std::size_t> first;
  for (long cx = SubGoalCellIndex(q.x - radius_); cx <= SubGoalCellIndex(q.x + radius_); ++cx) {
    for (long cy = SubGoalCellIndex(q.y - radius_); cy <= SubGoalCellIndex(q.y + radius_);
         ++cy) {
      const auto it = sub_goal_cells_.find(SubGoalCell(cx, cy));
      if (it == sub_goal_cells_.end()) continue;
      for (const std::size_t index : it->second) {
        if (first && index >= *first) break;  // ascending: none earlier in this cell
        if (Distance(sub_goals_[index].q, q) < radius_) first = index;
      }
    }
  }
  return first;
}

bool McsbPlanner::Visited(Vec2 p) const {
  const double tolerance = params_.visit_factor * radius_;
  const Aabb near{{p.x - tolerance, p.y - tolerance}, {p.x + tolerance, p.y + tolerance}};
  return visited_index_.AnyInBox(near, [&](Vec2 v) { return Distance(v, p) < tolerance; });
}

}  // namespace centibug::planners
