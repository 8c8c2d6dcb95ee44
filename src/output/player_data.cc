#include "output/player_data.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>

#include "output/render_common.h"

namespace centibug::output_detail {
namespace {

using nlohmann::json;

/// 0.1 mm is far below anything visible and keeps the file small.
json Coord(double value) {
  if (!std::isfinite(value)) return nullptr;
  return std::round(value * 1e4) / 1e4;
}
json Angle(double value) {
  if (!std::isfinite(value)) return nullptr;
  return std::round(value * 1e5) / 1e5;
}
json Number(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }
json Point(Vec2 p) { return json::array({Coord(p.x), Coord(p.y)}); }
json Points(const std::vector<Vec2>& points) {
  json out = json::array();
  for (const Vec2& p : points) out.push_back(Point(p));
  return out;
}
json OptionalPoint(const std::optional<Vec2>& p) { return p ? Point(*p) : json(nullptr); }

/// {"poly": [[x, y], ...]} or {"circle": [x, y, r]}.
json ShapeJson(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> json {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Polygon>) {
          return {{"poly", Points(s.vertices)}};
        } else {
          return {{"circle", {Coord(s.center.x), Coord(s.center.y), Coord(s.radius)}}};
        }
      },
      shape);
}

/// A shape with the simulator's obstacle id: {"id": 3, "poly": ...} or {"id": 3, "circle": ...}.
json ShapeWithId(int id, const Shape& shape) {
  json out = ShapeJson(shape);
  out["id"] = id;
  return out;
}

/// Moving obstacles at t: id, shape, centre "c" and velocity "v" [m/s].
json MovingJson(const World& world, double t, double h) {
  json out = json::array();
  for (const MovingState& m : MovingAt(world, t, h)) {
    json o = ShapeWithId(m.id, m.shape);
    o["c"] = Point(m.centre);
    o["v"] = {std::round(m.velocity.x * 1e3) / 1e3, std::round(m.velocity.y * 1e3) / 1e3};
    out.push_back(std::move(o));
  }
  return out;
}

/// Approximate JSON size of one frame [bytes] (about 16 per point, 26 per pose), to pick the
/// subsampling stride before building anything.
std::size_t EstimateFrameBytes(const Frame& frame, std::size_t moving) {
  const PlannerOverlay& o = frame.overlay;
  std::size_t returns = 0;
  for (const double range : frame.scan_ranges) returns += std::isfinite(range) ? 1 : 0;
  return 100 + o.mode.size() + 26 * frame.rakes.size() +
         16 * (o.open_points.size() + o.sub_goals.size() + returns) +
         26 * o.virtual_obstacles.size() + 140 * moving;
}

json StateJson(const World& world, const Trace& trace, const RangeSensorDef& sensor,
               std::size_t state, double velocity_h) {
  json f = json::object();
  f["t"] = Number(StateTime(trace, state));
  json rakes = json::array();
  for (const Pose2& pose : StateRakes(trace, state)) {
    rakes.push_back({Coord(pose.position.x), Coord(pose.position.y), Angle(pose.heading)});
  }
  f["r"] = rakes;
  if (world.moving_count() > 0) f["mo"] = MovingJson(world, StateTime(trace, state), velocity_h);
  const Frame* frame = StateFrame(trace, state);
  if (frame == nullptr) {
    f["step"] = 0;
    f["cmd"] = "start";
    f["mode"] = "";
    return f;
  }
  f["step"] = frame->step;
  f["cmd"] = CommandName(frame->command.type);
  f["clr"] = Coord(frame->min_clearance);
  f["col"] = frame->collisions;
  const PlannerOverlay& o = frame->overlay;
  f["mode"] = o.mode;
  f["dmin"] = Coord(o.d_min);
  if (!o.open_points.empty()) f["op"] = Points(o.open_points);
  if (!o.sub_goals.empty()) f["sg"] = Points(o.sub_goals);
  if (o.critical_point) f["cp"] = OptionalPoint(o.critical_point);
  if (o.target) f["tg"] = OptionalPoint(o.target);
  if (!o.virtual_obstacles.empty()) {
    json vo = json::array();
    for (const Circle& c : o.virtual_obstacles) {
      vo.push_back({Coord(c.center.x), Coord(c.center.y), Coord(c.radius)});
    }
    f["vo"] = vo;
  }
  if (!frame->scan_ranges.empty()) {
    f["scan"] = {{"o", Point(frame->scan_pose.position)},
                 {"h", Points(ScanHitPoints(*frame, sensor))}};
  }
  return f;
}

}  // namespace

json PlayerData(const ScenarioDef& scenario, const World& world, const Trace& trace,
                const Metrics& metrics, std::size_t frame_budget) {
  json data = json::object();
  data["scenario"] = scenario.name;
  data["description"] = scenario.description;
  data["planner"] = scenario.planner.type;
  data["source"] = scenario.source;

  const Aabb extent = RunExtent(world, trace);
  data["bounds"] = {Coord(extent.min.x), Coord(extent.min.y), Coord(extent.max.x),
                    Coord(extent.max.y)};
  json statics = json::array();
  for (const PlacedObstacle& obstacle : world.ObstaclesAt(0.0)) {
    if (!obstacle.moving) statics.push_back(ShapeWithId(obstacle.id, obstacle.shape));
  }
  data["static"] = statics;
  json grid = json::array();
  for (const OccupancyGrid& g : world.grids()) {
    for (const Aabb& run : GridRuns(g)) {
      grid.push_back({Coord(run.min.x), Coord(run.min.y), Coord(run.max.x), Coord(run.max.y)});
    }
  }
  data["grid"] = grid;

  const Problem& problem = trace.problem;
  data["start"] = {Coord(problem.start.x), Coord(problem.start.y), Angle(problem.start_heading)};
  data["goal"] = Point(problem.goal);
  data["goal_tolerance"] = Coord(problem.goal_tolerance);
  const RakeDef& rake = problem.chain.rake;
  data["robot"] = {{"rakes", problem.chain.rakes},
                   {"length", Coord(RakeLength(rake))},
                   {"width", Coord(rake.width)},
                   {"virtual_radius", Coord(VirtualRadius(rake))}};
  data["dt"] = Number(problem.dt);

  json colours = json::object();
  colours["static_fill"] = Palette::kStaticFill;
  colours["static_stroke"] = Palette::kStaticStroke;
  colours["moving_fill"] = Palette::kMovingFill;
  colours["moving_stroke"] = Palette::kMovingStroke;
  colours["start_goal"] = Palette::kStartGoal;  // the goal (the name predates kStart)
  colours["goal"] = Palette::kStartGoal;
  colours["goal_stroke"] = Palette::kGoalStroke;
  colours["start"] = Palette::kStart;
  colours["start_stroke"] = Palette::kStartStroke;
  colours["velocity"] = Palette::kVelocity;
  colours["path"] = Palette::kPath;
  colours["rake_fill"] = Palette::kRakeFill;
  colours["rake_stroke"] = Palette::kRakeStroke;
  colours["head_fill"] = Palette::kHeadFill;
  colours["head_stroke"] = Palette::kHeadStroke;
  colours["virtual_circle"] = Palette::kVirtualCircle;
  colours["critical"] = Palette::kCritical;
  colours["target"] = Palette::kTarget;
  colours["open_point"] = Palette::kOpenPoint;
  colours["sub_goal"] = Palette::kSubGoal;
  colours["scan"] = Palette::kScan;
  colours["dmin"] = Palette::kDmin;
  colours["virtual_obstacle"] = Palette::kVirtualObstacle;
  colours["collision"] = Palette::kCollision;
  data["colors"] = colours;

  // Frames: state 0 (the start) and then every k-th frame, always the last.
  std::size_t bytes = 0;
  for (const Frame& frame : trace.frames) bytes += EstimateFrameBytes(frame, world.moving_count());
  const std::size_t stride = std::max<std::size_t>(1, (bytes + frame_budget - 1) / frame_budget);
  const std::size_t last_state = StateCount(trace) - 1;
  json frames = json::array();
  // Velocities by a difference over one simulation step (0.05 s if dt is unusable).
  const double velocity_h = std::isfinite(problem.dt) && problem.dt > 0.0 ? problem.dt : 0.05;
  for (std::size_t state = 0; state <= last_state; state += stride) {
    frames.push_back(StateJson(world, trace, problem.sensor, state, velocity_h));
  }
  if (last_state % stride != 0)
    frames.push_back(StateJson(world, trace, problem.sensor, last_state, velocity_h));
  data["frames"] = frames;
  data["frame_stride"] = stride;
  data["total_frames"] = trace.frames.size();

  // The full head path, so that subsampling never loses its shape; thinned to well below
  // a pixel of a full-window view.
  const double min_step =
      std::max(1e-3, std::max(extent.max.x - extent.min.x, extent.max.y - extent.min.y) / 4000.0);
  json path = json::array();
  Vec2 last{};
  for (std::size_t state = 0; state <= last_state; ++state) {
    const std::vector<Pose2>& rakes = StateRakes(trace, state);
    if (rakes.empty()) continue;
    const Vec2 p = rakes.front().position;
    if (path.empty() || state == last_state || Distance(p, last) >= min_step) {
      path.push_back({Coord(p.x), Coord(p.y), Number(StateTime(trace, state))});
      last = p;
    }
  }
  data["path"] = path;

  json collisions = json::array();
  for (const CollisionMark& mark : CollisionMarks(trace)) {
    json item = {{"t", Number(mark.time)},
                 {"p", Point(mark.position)},
                 {"moving", mark.moving},
                 {"id", mark.obstacle_id},
                 {"rake", mark.rake}};
    if (mark.self) {
      item["self"] = true;
      item["other"] = mark.other_rake;
    }
    collisions.push_back(item);
  }
  data["collisions"] = collisions;

  json m = json::object();
  m["outcome"] =
      metrics.outcome.empty() ? std::string(OutcomeName(trace.outcome)) : metrics.outcome;
  m["reason"] = metrics.reason.empty() ? trace.reason : metrics.reason;
  m["sim_time_s"] = Number(metrics.sim_time_s);
  m["time_cost_tc_s"] = Number(metrics.time_cost_tc_s);
  m["head_path_length_m"] = Number(metrics.head_path_length_m);
  // null when nothing came within the clearance cap (the player then shows "none").
  m["min_clearance_m"] = metrics.clearance_capped ? json(nullptr) : Number(metrics.min_clearance_m);
  m["collisions"] = metrics.collisions;
  m["steps"] = metrics.steps;
  data["metrics"] = m;
  return data;
}

}  // namespace centibug::output_detail
