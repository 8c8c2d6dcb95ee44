// Occupancy-grid maps as obstacles: MovingAI .map files and ROS map_server .pgm + .yaml.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "centibug/geometry.h"

namespace centibug {

/// A grid of square cells. Cell (col, row) follows the file layout: row 0 is the top row.
/// In the world frame (y up) cell (col, row) covers
///   x in [origin.x + col * cell_size, origin.x + (col + 1) * cell_size]
///   y in [origin.y + (height - 1 - row) * cell_size, origin.y + (height - row) * cell_size]
/// so `origin` is the world position of the map's lower-left corner.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  /// `occupied` is row-major, row 0 first, width * height entries (non-zero = blocked).
  OccupancyGrid(int width, int height, double cell_size, Vec2 origin,
                std::vector<std::uint8_t> occupied);

  int width() const { return width_; }
  int height() const { return height_; }
  double cell_size() const { return cell_size_; }
  Vec2 origin() const { return origin_; }
  /// Out-of-range cells are free (the world outside a map is open plane).
  bool Occupied(int col, int row) const;
  Aabb Bounds() const;
  /// World-frame square of one cell.
  Polygon CellPolygon(int col, int row) const;
  Vec2 CellCenter(int col, int row) const;
  /// Cell containing a world point (may be out of range).
  void CellOf(Vec2 p, int* col, int* row) const;
  bool ContainsPoint(Vec2 p) const;

  /// Cell-by-cell (DDA, Amanatides & Woo 1987) ray cast; distance to the first occupied cell.
  std::optional<double> RayCast(const Ray& ray) const;
  bool Overlaps(const Polygon& polygon) const;
  /// Distance from the polygon to the nearest occupied cell, capped at max_distance.
  double Distance(const Polygon& polygon, double max_distance) const;
  /// Continuous test for a convex polygon moving over one step (hull of both placements).
  bool SweptOverlaps(const Polygon& from, const Polygon& to) const;

 private:
  int width_ = 0;
  int height_ = 0;
  double cell_size_ = 1.0;
  Vec2 origin_;
  std::vector<std::uint8_t> occupied_;
};

/// MovingAI .map (Sturtevant 2012): `.` and `G` free; `@ O T S W` blocked.
/// Throws InputError naming the file and line on a malformed file.
OccupancyGrid LoadMovingAiMap(const std::string& path, double cell_size, Vec2 origin);
/// ROS map_server map: the YAML (image, resolution, origin, negate, occupied_thresh,
/// free_thresh) and its PGM (P5 or P2). Unknown cells count as free unless
/// `unknown_is_occupied`. Throws InputError on a malformed file.
OccupancyGrid LoadRosMap(const std::string& yaml_path, bool unknown_is_occupied);

// --- the same readers on text in memory (what the Load functions do after reading the file;
// every error names `source_name`). Accepted input and limits: docs/input-formats.md.

/// LoadMovingAiMap on the text of a .map file.
OccupancyGrid ParseMovingAiMap(std::string_view text, const std::string& source_name,
                               double cell_size, Vec2 origin);

/// The checked contents of a ROS map_server map.yaml.
struct RosMapYaml {
  std::string image;   ///< image file as written (relative to the YAML's folder)
  int image_line = 0;  ///< 1-based line of `image`
  double resolution = 0.0;
  Vec2 origin;
  bool negate = false;
  double occupied_thresh = 0.0;
  double free_thresh = 0.0;
};
/// A map.yaml (strict: no unknown or repeated key, numbers unquoted and finite).
RosMapYaml ParseRosMapYaml(std::string_view yaml_text, const std::string& source_name);
/// The grid of a parsed map.yaml over the bytes of its PGM image.
OccupancyGrid RosMapFromPgm(const RosMapYaml& map, std::string_view pgm_bytes,
                            const std::string& pgm_name, bool unknown_is_occupied);

}  // namespace centibug
