// trace.csv: one row per recorded frame (or per `stride` frames), numbers in the shortest
// form that round-trips.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "centibug/output.h"
#include "output/render_common.h"

namespace centibug {
namespace {

// x,y,heading of a pose, or three empty cells (every row keeps the same width).
template <typename Out>
void WriteOptionalPose(Out& it, const std::optional<Pose2>& pose) {
  if (pose) {
    fmt::format_to(it, ",{},{},{}", pose->position.x, pose->position.y, pose->heading);
  } else {
    fmt::format_to(it, ",,,");
  }
}

}  // namespace

std::string TraceCsv(const Trace& trace, std::size_t stride) {
  if (stride < 1) throw std::invalid_argument("TraceCsv: stride must be >= 1");
  std::size_t rakes = trace.initial_rakes.size();
  for (const Frame& frame : trace.frames) rakes = std::max(rakes, frame.rakes.size());
  if (rakes == 0) rakes = static_cast<std::size_t>(std::max(trace.problem.chain.rakes, 0));

  fmt::memory_buffer out;
  auto it = std::back_inserter(out);
  fmt::format_to(it, "step,time_s,command,amount,moved_m,turned_rad,min_clearance_m,collisions");
  for (std::size_t i = 0; i < rakes; ++i) fmt::format_to(it, ",x{0},y{0},heading{0}", i);
  // Odometry drift adds the head pose the planner believed (docs/noise.md); without drift
  // the file is as it always was.
  const bool drift = std::any_of(trace.frames.begin(), trace.frames.end(),
                                 [](const Frame& f) { return f.believed_head.has_value(); });
  if (drift) fmt::format_to(it, ",believed_x0,believed_y0,believed_heading0");
  // A planner that localises reports the head pose it estimated for the start of the step.
  const bool estimated = std::any_of(trace.frames.begin(), trace.frames.end(), [](const Frame& f) {
    return f.overlay.estimated_head.has_value();
  });
  if (estimated) fmt::format_to(it, ",estimated_x0,estimated_y0,estimated_heading0");
  fmt::format_to(it, "\n");
  const std::size_t count = trace.frames.size();
  // A row for steps stride, 2 stride, ... and the last one. Its moved_m, turned_rad and
  // collisions are sums, and min_clearance_m the minimum, over the frames since the previous
  // row, so that thinning loses no distance, collision or close call. Every aggregate starts
  // from the row's own value, so that stride 1 writes each frame's numbers unchanged.
  std::size_t first = 0;  // first frame the next row covers
  for (std::size_t i = 0; i < count; ++i) {
    if ((i + 1) % stride != 0 && i + 1 != count) continue;
    const Frame& frame = trace.frames[i];
    double moved = frame.moved;
    double turned = frame.turned;
    double clearance = frame.min_clearance;
    int collisions = frame.collisions;
    for (std::size_t k = first; k < i; ++k) {
      const Frame& skipped = trace.frames[k];
      moved += skipped.moved;
      turned += skipped.turned;
      // NaN never wins: std::fmin keeps the other value.
      clearance = std::fmin(clearance, skipped.min_clearance);
      collisions += skipped.collisions;
    }
    first = i + 1;
    // "{}" is fmt's shortest round-trip representation of a double.
    fmt::format_to(it, "{},{},{},{},{},{},{},{}", frame.step, frame.time,
                   output_detail::CommandName(frame.command.type), frame.command.amount, moved,
                   turned, clearance, collisions);
    for (std::size_t r = 0; r < rakes; ++r) {
      if (r < frame.rakes.size()) {
        const Pose2& pose = frame.rakes[r];
        fmt::format_to(it, ",{},{},{}", pose.position.x, pose.position.y, pose.heading);
      } else {
        fmt::format_to(it, ",,,");  // keeps every row the same width
      }
    }
    if (drift) WriteOptionalPose(it, frame.believed_head);
    if (estimated) WriteOptionalPose(it, frame.overlay.estimated_head);
    fmt::format_to(it, "\n");
  }
  return fmt::to_string(out);
}

}  // namespace centibug
