// Per-layout beam directions (see beam_table.h).
#include "sensor/beam_table.h"

#include <bit>
#include <cstdint>

namespace centibug::sensor_internal {
namespace {

struct LayoutTable {
  std::uint64_t angle_min = 0;  // bit patterns: a layout is the same only when bit-identical
  std::uint64_t increment = 0;
  std::vector<Vec2> directions;
  bool valid = false;
};

}  // namespace

const std::vector<Vec2>& LayoutDirections(double angle_min, double increment, std::size_t beams) {
  thread_local LayoutTable table;
  const std::uint64_t min_bits = std::bit_cast<std::uint64_t>(angle_min);
  const std::uint64_t inc_bits = std::bit_cast<std::uint64_t>(increment);
  if (table.valid && table.angle_min == min_bits && table.increment == inc_bits &&
      table.directions.size() == beams) {
    return table.directions;
  }
  table.directions.resize(beams);
  for (std::size_t i = 0; i < beams; ++i) {
    // The expression of Scan::BeamDirection, so that the table and it agree bit for bit.
    table.directions[i] = UnitFromAngle(angle_min + static_cast<double>(i) * increment);
  }
  table.angle_min = min_bits;
  table.increment = inc_bits;
  table.valid = true;
  return table.directions;
}

}  // namespace centibug::sensor_internal
