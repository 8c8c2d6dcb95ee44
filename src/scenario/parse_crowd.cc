// `world.crowds` entries: recorded pedestrian tracks (ETH format) as moving discs.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/motion_models.h"
#include "scenario/parse.h"
#include "scenario/ranges.h"

namespace centibug::scenario_internal {
namespace {

Aabb ParseRegion(const Field& region) {
  if (!region.node().IsSequence() || region.node().size() != 4) {
    region.Fail("expected a list of 4 numbers [xmin, ymin, xmax, ymax]");
  }
  const std::vector<Field> values = region.Items();
  const Aabb box{{values[0].Number(CoordinateRange()), values[1].Number(CoordinateRange())},
                 {values[2].Number(CoordinateRange()), values[3].Number(CoordinateRange())}};
  if (!(box.min.x < box.max.x) || !(box.min.y < box.max.y)) {
    region.Fail("needs xmin < xmax and ymin < ymax");
  }
  return box;
}

}  // namespace

CrowdDef ParseCrowd(const Field& crowd, const std::string& base_dir, const LoadOptions& options,
                    std::vector<MovingObstacleDef>* moving) {
  const Field type = crowd.Required("type");
  CrowdDef def;
  def.type = type.String();
  if (def.type != "eth") type.Fail("unknown crowd type '" + ClipValue(def.type) + "' (expected: eth)");
  crowd.ExpectKeys({"type", "file", "radius", "time_offset", "translate", "rotate_deg", "region",
                    "max_pedestrians", "entry_margin"});
  const Field file = crowd.Required("file");
  def.file = file.String();
  def.resolved = ExistingFile(file, base_dir, options, "pedestrian track");

  CrowdOptions crowd_options;
  crowd_options.radius =
      NumberOr(crowd, "radius", crowd_options.radius, PositiveUpTo(kMaxRobotPart));
  crowd_options.time_offset = NumberOr(crowd, "time_offset", 0.0, Symmetric(kMaxTime));
  if (const std::optional<Field> translate = crowd.Optional("translate")) {
    crowd_options.translate = Position(*translate);
  }
  crowd_options.rotate = HeadingOr(crowd, "rotate_deg", 0.0);
  const std::optional<Field> region = crowd.Optional("region");
  if (region) crowd_options.region = ParseRegion(*region);
  if (const std::optional<Field> max = crowd.Optional("max_pedestrians")) {
    crowd_options.max_pedestrians = static_cast<int>(max->Integer(1, 1000000));
  }
  if (const std::optional<Field> margin = crowd.Optional("entry_margin")) {
    if (!region) margin->Fail("needs a `region` (the border it is measured from)");
    crowd_options.entry_margin =
        NumberOr(crowd, "entry_margin", 0.0, NonNegativeUpTo(kMaxRobotPart));
  }

  std::vector<Track> tracks;
  try {
    tracks = LoadEthTracks(def.resolved);
  } catch (const InputError& error) {
    // Errors inside the track file keep that file and line; the field names this entry.
    throw InputError(
        error.file(), error.line(), crowd.path(),
        error.field().empty() ? error.message() : error.field() + ": " + error.message());
  }
  std::vector<MovingDisc> discs;
  try {
    discs = MakeCrowd(tracks, crowd_options);
  } catch (const std::invalid_argument& error) {
    crowd.Fail(error.what());  // the checks above mirror MakeCrowd's
  }
  if (discs.empty()) {
    (region ? *region : crowd)
        .Fail("no pedestrian of '" + ClipValue(def.file, 200) + "' appears during the run" +
              (region ? " inside the region" : "") + " (track times shifted by time_offset " +
              FormatNumber(crowd_options.time_offset) + " s)");
  }
  const std::string name = std::filesystem::path(def.file).filename().string();
  for (const MovingDisc& disc : discs) {
    moving->push_back(MovingObstacleDef{"circle", disc.local_shape, "eth",
                                        "circle r " + FormatNumber(disc.local_shape.radius) + ", " +
                                            name + " pedestrian " +
                                            std::to_string(disc.pedestrian_id),
                                        disc.motion});
  }
  def.pedestrians = static_cast<int>(discs.size());
  return def;
}

}  // namespace centibug::scenario_internal
