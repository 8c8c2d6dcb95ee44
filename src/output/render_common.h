// Helpers shared by the output renderers (SVG snapshots, HTML player, CSV, JSON): the
// palette, the drawing extent of a run, run-merged grid cells and small formatters.
// Internal to centibug_output.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/occupancy_grid.h"
#include "centibug/planner.h"
#include "centibug/robot.h"
#include "centibug/simulator.h"
#include "centibug/world.h"

namespace centibug::output_detail {

/// One palette for the SVG and the player, so that both look alike (Figure 12 colours).
struct Palette {
  static constexpr std::string_view kStaticFill = "#2e9e44";
  static constexpr std::string_view kStaticStroke = "#1b5e20";
  static constexpr std::string_view kMovingFill = "#9e9e9e";
  static constexpr std::string_view kMovingStroke = "#555555";
  static constexpr std::string_view kStartGoal = "#d62728";  ///< the goal (and its stroke below)
  static constexpr std::string_view kGoalStroke = "#7f0000";
  /// The start: yellow, so that it is never mistaken for the red goal.
  static constexpr std::string_view kStart = "#ffc400";
  static constexpr std::string_view kStartStroke = "#7a5c00";
  static constexpr std::string_view kPath = "#000000";
  static constexpr std::string_view kRakeFill = "#4c78a8";
  static constexpr std::string_view kRakeStroke = "#23486e";
  static constexpr std::string_view kHeadFill = "#f28e2b";
  static constexpr std::string_view kHeadStroke = "#9a520f";
  static constexpr std::string_view kVirtualCircle = "#6f6f6f";
  static constexpr std::string_view kCritical = "#d000d0";
  static constexpr std::string_view kTarget = "#7b3fbf";
  static constexpr std::string_view kOpenPoint = "#17a2b8";
  static constexpr std::string_view kSubGoal = "#b8a000";
  static constexpr std::string_view kScan = "#ff8a80";
  static constexpr std::string_view kDmin = "#d62728";
  static constexpr std::string_view kVirtualObstacle = "#ff7f0e";
  static constexpr std::string_view kCollision = "#e00000";
  static constexpr std::string_view kVelocity = "#303030";  ///< moving obstacles' arrows
};

/// The pose of every rake at "state" k of a run: state 0 is the start (t = 0,
/// trace.initial_rakes), state k >= 1 is trace.frames[k - 1].
std::size_t StateCount(const Trace& trace);
const std::vector<Pose2>& StateRakes(const Trace& trace, std::size_t state);
double StateTime(const Trace& trace, std::size_t state);
/// nullptr for state 0 (no planner step has happened yet).
const Frame* StateFrame(const Trace& trace, std::size_t state);

/// World extent [m] drawn for a run: static bounds, start, goal and every rake position in
/// the trace, grown by a margin; never degenerate.
Aabb RunExtent(const World& world, const Trace& trace);

/// Occupied cells of a grid merged into world-frame boxes [m]: one per horizontal run, and
/// identical runs in consecutive rows joined into one box (keeps files small).
std::vector<Aabb> GridRuns(const OccupancyGrid& grid);

/// The rake's body rectangle in the world frame (pose = the rake's centre pose).
Polygon RakeRectangle(const Pose2& pose, const RakeDef& rake);

/// World-frame points of a recorded scan's returns (empty if the frame has no scan).
std::vector<Vec2> ScanHitPoints(const Frame& frame, const RangeSensorDef& sensor);

/// Head path up to and including `last_state`, thinned so that consecutive points are at
/// least `min_step` metres apart (the last point is always kept).
std::vector<Vec2> HeadPath(const Trace& trace, std::size_t last_state, double min_step);

/// Where each recorded collision happened: the colliding rake's centre at the first frame at
/// or after the event time [m], with the event time [s].
struct CollisionMark {
  double time = 0.0;
  Vec2 position;
  bool moving = false;
  int obstacle_id = 0;  ///< as the simulator reports it (grids: -1 - grid index)
  int rake = 0;
  bool self = false;    ///< a self-collision: `rake` with rake `other_rake`
  int other_rake = -1;
};
std::vector<CollisionMark> CollisionMarks(const Trace& trace);

/// Centre of a shape [m]: a circle's centre, a polygon's vertex mean (for a rigid moving
/// shape its change is the obstacle's translation).
Vec2 ShapeCentre(const Shape& shape);

/// A moving obstacle at time t: its id (the simulator's obstacle id, as in result.json
/// reasons), its placed shape, its centre and its velocity [m/s] by a finite difference over
/// `h` seconds (backward, or forward where the obstacle did not exist h seconds earlier;
/// zero if it exists at t only).
struct MovingState {
  int id = 0;
  Shape shape;
  Vec2 centre;
  Vec2 velocity;
};
std::vector<MovingState> MovingAt(const World& world, double t, double h);

/// A "nice" scale-bar length [m] (1, 2 or 5 times a power of ten) no longer than `max_m`.
double NiceLength(double max_m);

const char* CommandName(CommandType type);

/// Escapes & < > " ' for XML / HTML text and attribute values.
std::string XmlEscape(std::string_view text);

/// Fixed-point with at most `decimals` decimals, trailing zeros dropped ("1.5", "-2", "0").
std::string FormatFixed(double value, int decimals);

}  // namespace centibug::output_detail
