// `world:` section: static obstacles (rectangle, polygon, circle) and occupancy-grid maps;
// moving obstacles and crowds are parsed in parse_moving.cc / parse_crowd.cc.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>

#include "centibug/errors.h"
#include "scenario/parse.h"
#include "scenario/ranges.h"

namespace centibug::scenario_internal {

Vec2 PositiveSize(const Field& field) {
  const Vec2 size = field.Point();
  if (!(size.x > 0.0) || !(size.y > 0.0)) {
    field.Fail("length and width must be > 0, got [" + field.Items()[0].String() + ", " +
               field.Items()[1].String() + "]");
  }
  for (const Field& item : field.Items()) item.Number(PositiveUpTo(kMaxObstacleSize));
  return size;
}

Polygon ParsePolygonVertices(const Field& vertices) {
  Polygon polygon;
  for (const Field& vertex : vertices.Items()) polygon.vertices.push_back(Position(vertex));
  if (polygon.vertices.size() < 3) {
    vertices.Fail("a polygon needs at least 3 vertices, got " +
                  std::to_string(polygon.vertices.size()));
  }
  const double area = SignedArea(polygon);
  if (std::abs(area) < kGeomEps) vertices.Fail("the polygon has zero area");
  // Geometry expects counter-clockwise vertices; accept either order in files.
  if (area < 0.0) std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  if (!IsSimple(polygon)) {
    vertices.Fail("the polygon is not simple (two edges cross or touch, or a vertex repeats)");
  }
  return polygon;
}

// Checks the file exists first so that a wrong path is reported at the scenario's line.
std::string ExistingFile(const Field& file, const std::string& base_dir, const LoadOptions& options,
                         const std::string& kind) {
  const std::string written = file.String();
  const std::string resolved = ResolvePath(written, base_dir, options);
  std::error_code error;
  if (!std::filesystem::is_regular_file(resolved, error)) {
    file.Fail(kind + " file not found: '" + ClipValue(resolved, 200) + "'" +
              (written.starts_with("data:") ? " (data: paths resolve against the data directory, "
                                              "--data-dir or CENTIBUG_DATA)"
                                            : ""));
  }
  return resolved;
}

namespace {

ObstacleDef ParseRectangle(const Field& obstacle) {
  obstacle.ExpectKeys({"type", "center", "size", "heading_deg"});
  const Vec2 center = Position(obstacle.Required("center"));
  const Vec2 size = PositiveSize(obstacle.Required("size"));
  const double heading = HeadingOr(obstacle, "heading_deg", 0.0);
  return ObstacleDef{"rectangle", MakeRectangle(Pose2{center, heading}, size.x, size.y)};
}

ObstacleDef ParsePolygon(const Field& obstacle) {
  obstacle.ExpectKeys({"type", "vertices"});
  return ObstacleDef{"polygon", ParsePolygonVertices(obstacle.Required("vertices"))};
}

ObstacleDef ParseCircle(const Field& obstacle) {
  obstacle.ExpectKeys({"type", "center", "radius"});
  const Vec2 center = Position(obstacle.Required("center"));
  const double radius = obstacle.Required("radius").Number(PositiveUpTo(kMaxObstacleSize));
  return ObstacleDef{"circle", Circle{center, radius}};
}

ObstacleDef ParseObstacle(const Field& obstacle) {
  const Field type = obstacle.Required("type");
  const std::string name = type.String();
  if (name == "rectangle") return ParseRectangle(obstacle);
  if (name == "polygon") return ParsePolygon(obstacle);
  if (name == "circle") return ParseCircle(obstacle);
  type.Fail("unknown obstacle type '" + ClipValue(name) + "' (expected one of: rectangle, polygon, circle)");
}

MapDef ParseMap(const Field& map, const std::string& base_dir, const LoadOptions& options) {
  const Field type = map.Required("type");
  MapDef def;
  def.type = type.String();
  if (def.type == "movingai") {
    map.ExpectKeys({"type", "file", "cell_size", "origin"});
  } else if (def.type == "ros") {
    map.ExpectKeys({"type", "file", "unknown_is_occupied"});
  } else {
    type.Fail("unknown map type '" + ClipValue(def.type) + "' (expected one of: movingai, ros)");
  }
  const Field file = map.Required("file");
  def.file = file.String();
  def.resolved = ExistingFile(file, base_dir, options, "map");
  try {
    if (def.type == "movingai") {
      const double cell_size = map.Required("cell_size").Number(PositiveUpTo(kMaxCellSize));
      const std::optional<Field> origin = map.Optional("origin");
      def.grid = LoadMovingAiMap(def.resolved, cell_size, origin ? Position(*origin) : Vec2{});
    } else {
      const std::optional<Field> unknown = map.Optional("unknown_is_occupied");
      def.grid = LoadRosMap(def.resolved, unknown ? unknown->Bool() : false);
    }
  } catch (const InputError& error) {
    // Errors inside the map file keep that file and line; the field names the scenario
    // entry that loaded it. Errors of this scenario's own fields pass unchanged.
    if (error.file() != map.file()) {
      throw InputError(
          error.file(), error.line(), map.path(),
          error.field().empty() ? error.message() : error.field() + ": " + error.message());
    }
    throw;
  }
  return def;
}

}  // namespace

void ParseWorld(const Field& world, const std::string& base_dir, const LoadOptions& options,
                ScenarioDef* def) {
  world.ExpectKeys({"obstacles", "maps", "moving", "crowds"});
  if (const std::optional<Field> obstacles = world.Optional("obstacles")) {
    for (const Field& obstacle : obstacles->Items()) {
      def->obstacles.push_back(ParseObstacle(obstacle));
    }
  }
  if (const std::optional<Field> maps = world.Optional("maps")) {
    for (const Field& map : maps->Items()) def->maps.push_back(ParseMap(map, base_dir, options));
  }
  if (const std::optional<Field> moving = world.Optional("moving")) {
    for (const Field& entry : moving->Items()) def->moving.push_back(ParseMovingObstacle(entry));
  }
  if (const std::optional<Field> crowds = world.Optional("crowds")) {
    for (const Field& crowd : crowds->Items()) {
      def->crowds.push_back(ParseCrowd(crowd, base_dir, options, &def->moving));
    }
  }
}

}  // namespace centibug::scenario_internal
