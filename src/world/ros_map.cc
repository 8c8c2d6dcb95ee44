// ROS map_server map loader: the YAML description plus its PGM image, with map_server's
// trinary interpretation (http://wiki.ros.org/map_server, "Value Interpretation").
// Accepted and rejected input: docs/input-formats.md.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "centibug/errors.h"
#include "centibug/occupancy_grid.h"
#include "world/pgm_image.h"
#include "world/text_input.h"
#include "yaml/strict_yaml.h"

namespace centibug {
namespace {

using strict_yaml::Field;
using strict_yaml::Limits;

// A map.yaml is a handful of lines.
constexpr std::uintmax_t kMaxYamlBytes = 1u << 20;
// Coordinates far beyond any building, so that the map's extent stays finite and exact.
constexpr double kMaxOrigin = 1e9;     // [m]
constexpr double kMaxResolution = 1e3;  // [m] per cell

// map_server writes `negate: 0`; YAML's true and false mean the same.
bool Negate(const Field& field) {
  const YAML::Node& node = field.node();
  if (node.IsScalar() && node.Tag() != "!") {
    if (node.Scalar() == "0") return false;
    if (node.Scalar() == "1") return true;
  }
  if (!field.IsBoolLiteral()) field.Fail("must be 0, 1, true or false");
  return field.Bool();
}

std::string ImagePath(const Field& field) {
  const std::string image = field.String();
  if (image.empty()) field.Fail("must not be empty");
  // A NUL would cut the name short at the operating system, a line break cannot be meant.
  for (const char c : image) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      field.Fail("control character in the file name '" + ClipValue(image) + "'");
    }
  }
  return image;
}

Vec2 Origin(const Field& field) {
  const std::vector<Field> items = field.Items();
  if (items.size() != 3) {
    field.Fail("must be [x, y, yaw], got a list of " + std::to_string(items.size()));
  }
  const Limits coordinate = strict_yaml::Between(-kMaxOrigin, true, kMaxOrigin, true);
  const Vec2 origin{items[0].Number(coordinate), items[1].Number(coordinate)};
  const double yaw = items[2].Number();
  if (std::abs(yaw) > kGeomEps) items[2].Fail("rotated maps are unsupported (yaw must be 0)");
  return origin;
}

}  // namespace

RosMapYaml ParseRosMapYaml(std::string_view yaml_text, const std::string& source_name) {
  // A NUL byte has no place in this format (and would end the text early for some parsers).
  text_input::RejectNulBytes(yaml_text, source_name);
  const Field root = strict_yaml::RootField(
      strict_yaml::LoadYamlText(std::string(yaml_text), source_name), source_name);
  root.ExpectKeys({"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh",
                   "mode"});
  RosMapYaml map;
  const Field image = root.Required("image");
  map.image = ImagePath(image);
  map.image_line = image.line();
  map.resolution =
      root.Required("resolution").Number(strict_yaml::Between(0.0, false, kMaxResolution, true));
  map.origin = Origin(root.Required("origin"));
  map.negate = Negate(root.Required("negate"));
  map.occupied_thresh = root.Required("occupied_thresh").Number(strict_yaml::Between(0.0, true, 1.0, true));
  map.free_thresh =
      root.Required("free_thresh").Number(strict_yaml::Between(0.0, true, map.occupied_thresh, true));
  // "scale" differs from "trinary" only for the in-between band, which a binary grid cannot
  // hold; "raw" reads pixels as occupancy percentages, which the thresholds do not describe.
  if (const std::optional<Field> mode = root.Optional("mode")) {
    const std::string m = mode->String();
    if (m != "trinary" && m != "scale") {
      mode->Fail("unsupported mode '" + ClipValue(m) + "' (want trinary or scale)");
    }
  }
  return map;
}

OccupancyGrid RosMapFromPgm(const RosMapYaml& map, std::string_view pgm_bytes,
                            const std::string& pgm_name, bool unknown_is_occupied) {
  const PgmImage image = ParsePgm(pgm_bytes, pgm_name);
  std::vector<std::uint8_t> occupied(image.pixels.size());
  const double max_value = image.max_value;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const double value = image.pixels[i];
    // map_server: darker = more likely occupied unless negated.
    const double p = map.negate ? value / max_value : (max_value - value) / max_value;
    bool blocked = unknown_is_occupied;
    if (p > map.occupied_thresh) {
      blocked = true;
    } else if (p < map.free_thresh) {
      blocked = false;
    }
    occupied[i] = blocked ? 1 : 0;
  }
  // PGM row 0 is the top of the image, which is the grid's row 0 too.
  return OccupancyGrid(image.width, image.height, map.resolution, map.origin, std::move(occupied));
}

OccupancyGrid LoadRosMap(const std::string& yaml_path, bool unknown_is_occupied) {
  const RosMapYaml map =
      ParseRosMapYaml(text_input::ReadInputFile(yaml_path, kMaxYamlBytes), yaml_path);
  std::filesystem::path image_path(map.image);
  if (image_path.is_relative()) {
    image_path = std::filesystem::path(yaml_path).parent_path() / image_path;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(image_path, error)) {
    throw InputError(yaml_path, map.image_line, "image",
                     "cannot open image '" + ClipValue(image_path.string()) + "'");
  }
  const std::string pgm_path = image_path.string();
  return RosMapFromPgm(map, text_input::ReadInputFile(pgm_path, text_input::kMaxDataFileBytes),
                       pgm_path, unknown_is_occupied);
}

}  // namespace centibug
