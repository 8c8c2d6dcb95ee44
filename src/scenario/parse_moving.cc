// `world.moving` entries: a shape in the obstacle's own frame and a motion model
// (constant, waypoints, bounce, track; see motion_models.h and docs/scenario-format.md).
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/motion_models.h"
#include "centibug/errors.h"
#include "scenario/parse.h"
#include "scenario/ranges.h"

namespace centibug::scenario_internal {
namespace {

// A velocity [vx, vy], each component within +-kMaxSpeed.
Vec2 Velocity(const Field& field) { return field.Point(Symmetric(kMaxSpeed)); }

std::string PointText(Vec2 p) { return "[" + FormatNumber(p.x) + ", " + FormatNumber(p.y) + "]"; }

// The shape centred on the obstacle frame's origin; returns its type name.
std::string ParseLocalShape(const Field& shape, Shape* out) {
  const Field type = shape.Required("type");
  const std::string name = type.String();
  if (name == "rectangle") {
    shape.ExpectKeys({"type", "size"});
    const Vec2 size = PositiveSize(shape.Required("size"));
    *out = MakeRectangle(Pose2{}, size.x, size.y);
  } else if (name == "circle") {
    shape.ExpectKeys({"type", "radius"});
    *out = Circle{{0.0, 0.0}, shape.Required("radius").Number(PositiveUpTo(kMaxObstacleSize))};
  } else if (name == "polygon") {
    shape.ExpectKeys({"type", "vertices"});
    *out = ParsePolygonVertices(shape.Required("vertices"));
  } else {
    type.Fail("unknown shape type '" + ClipValue(name) + "' (expected one of: rectangle, circle, polygon)");
  }
  return name;
}

std::shared_ptr<const ObstacleMotion> ParseConstant(const Field& motion, std::string* text) {
  motion.ExpectKeys({"type", "start", "velocity", "start_time", "end_time", "heading_deg"});
  const Vec2 start = Position(motion.Required("start"));
  const Vec2 velocity = Velocity(motion.Required("velocity"));
  const double start_time = NumberOr(motion, "start_time", 0.0, Symmetric(kMaxTime));
  std::optional<double> end_time;
  if (const std::optional<Field> end = motion.Optional("end_time")) {
    end_time = end->Number(Symmetric(kMaxTime));
    if (*end_time < start_time) {
      end->Fail("must be >= start_time (" + FormatNumber(start_time) + "), got " +
                FormatNumber(*end_time));
    }
  }
  const double heading = HeadingOr(motion, "heading_deg", AngleOf(velocity));
  *text = "constant from " + PointText(start) + " at " + PointText(velocity) +
          " m/s from t = " + FormatNumber(start_time) + " s" +
          (end_time ? " to t = " + FormatNumber(*end_time) + " s" : "");
  return ConstantVelocityMotion(Pose2{start, heading}, velocity, start_time, end_time);
}

std::shared_ptr<const ObstacleMotion> ParseWaypoints(const Field& motion, std::string* text) {
  motion.ExpectKeys({"type", "points", "speed", "dwell", "turn_rate_deg", "loop"});
  const Field points_field = motion.Required("points");
  const std::vector<Field> items = points_field.Items();
  std::vector<Vec2> points;
  for (const Field& item : items) {
    points.push_back(Position(item));
    if (points.size() > 1 && Distance(points[points.size() - 2], points.back()) <= kGeomEps) {
      item.Fail("repeats the previous point (a leg of zero length)");
    }
  }
  if (points.size() < 2) {
    points_field.Fail("needs at least 2 points, got " + std::to_string(points.size()));
  }
  const double speed = motion.Required("speed").Number(PositiveUpTo(kMaxSpeed));
  std::vector<double> dwell;
  if (const std::optional<Field> dwell_field = motion.Optional("dwell")) {
    for (const Field& item : dwell_field->Items())
      dwell.push_back(item.Number(NonNegativeUpTo(kMaxTime)));
    if (dwell.size() != points.size()) {
      dwell_field->Fail("needs one dwell time per point (" + std::to_string(points.size()) +
                        "), got " + std::to_string(dwell.size()));
    }
  }
  const double turn_rate =
      DegreesOr(motion, "turn_rate_deg", DegToRad(90.0), PositiveUpTo(kMaxTurnRateDeg));
  bool loop = false;
  if (const std::optional<Field> loop_field = motion.Optional("loop")) {
    loop = loop_field->Bool();
    if (loop && Distance(points.front(), points.back()) <= kGeomEps) {
      items.back().Fail(
          "with loop: true the path returns to points[0] by itself; the last point must differ "
          "from the first");
    }
  }
  *text = "waypoints " + PointText(points.front()) + " .. " + PointText(points.back()) + " (" +
          std::to_string(points.size()) + " points) at " + FormatNumber(speed) + " m/s" +
          (loop ? ", looping" : "");
  return WaypointMotion(std::move(points), speed, std::move(dwell), turn_rate, loop);
}

std::shared_ptr<const ObstacleMotion> ParseBounce(const Field& motion, std::string* text) {
  motion.ExpectKeys({"type", "a", "b", "speed"});
  const Vec2 a = Position(motion.Required("a"));
  const Field b_field = motion.Required("b");
  const Vec2 b = Position(b_field);
  if (Distance(a, b) <= kGeomEps) b_field.Fail("must differ from a");
  const double speed = motion.Required("speed").Number(PositiveUpTo(kMaxSpeed));
  *text = "bounce " + PointText(a) + " <-> " + PointText(b) + " at " + FormatNumber(speed) + " m/s";
  return BounceMotion(a, b, speed);
}

std::shared_ptr<const ObstacleMotion> ParseTrack(const Field& motion, std::string* text) {
  motion.ExpectKeys({"type", "samples"});
  const Field samples_field = motion.Required("samples");
  std::vector<TrackSample> samples;
  for (const Field& item : samples_field.Items()) {
    if (!item.node().IsSequence() || item.node().size() != 3) {
      item.Fail("expected a list of 3 numbers [t, x, y]");
    }
    const std::vector<Field> values = item.Items();
    const TrackSample sample{
        values[0].Number(Symmetric(kMaxTime)),
        {values[1].Number(CoordinateRange()), values[2].Number(CoordinateRange())}};
    if (!samples.empty() && !(sample.t > samples.back().t)) {
      values[0].Fail("sample times must increase strictly, got t = " + FormatNumber(sample.t) +
                     " after t = " + FormatNumber(samples.back().t));
    }
    samples.push_back(sample);
  }
  if (samples.size() < 2) {
    samples_field.Fail("needs at least 2 samples, got " + std::to_string(samples.size()));
  }
  *text = "track of " + std::to_string(samples.size()) +
          " samples, t = " + FormatNumber(samples.front().t) + " .. " +
          FormatNumber(samples.back().t) + " s";
  return TrackReplayMotion(std::move(samples));
}

}  // namespace

MovingObstacleDef ParseMovingObstacle(const Field& entry) {
  entry.ExpectKeys({"shape", "motion"});
  MovingObstacleDef def;
  def.type = ParseLocalShape(entry.Required("shape"), &def.local_shape);
  const Field motion = entry.Required("motion");
  const Field type = motion.Required("type");
  def.motion_type = type.String();
  try {
    if (def.motion_type == "constant") {
      def.motion = ParseConstant(motion, &def.description);
    } else if (def.motion_type == "waypoints") {
      def.motion = ParseWaypoints(motion, &def.description);
    } else if (def.motion_type == "bounce") {
      def.motion = ParseBounce(motion, &def.description);
    } else if (def.motion_type == "track") {
      def.motion = ParseTrack(motion, &def.description);
    } else {
      type.Fail("unknown motion type '" + ClipValue(def.motion_type) +
                "' (expected one of: constant, waypoints, bounce, track)");
    }
  } catch (const std::invalid_argument& error) {
    // The checks above mirror the factories'; this only catches a case they missed.
    motion.Fail(error.what());
  }
  def.description = def.type + ", " + def.description;
  return def;
}

}  // namespace centibug::scenario_internal
