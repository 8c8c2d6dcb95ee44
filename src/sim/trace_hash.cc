// FNV-1a (64 bit) over the bit patterns of every simulated number in a trace. Wall-clock
// time and free text (reasons, overlay mode names) are left out, so that the hash changes
// only when the simulation itself does.
#include <bit>
#include <cstdint>
#include <optional>
#include <vector>

#include "centibug/simulator.h"

namespace centibug {
namespace {

class Fnv1a {
 public:
  void Add(std::uint64_t word) {
    // Byte by byte, least significant first: the same on any host byte order.
    for (int byte = 0; byte < 8; ++byte) {
      hash_ ^= (word >> (8 * byte)) & 0xffU;
      hash_ *= 0x100000001b3ULL;
    }
  }
  void Add(double value) { Add(std::bit_cast<std::uint64_t>(value)); }
  void Add(std::int64_t value) { Add(static_cast<std::uint64_t>(value)); }
  void Add(int value) { Add(static_cast<std::int64_t>(value)); }
  void Add(bool value) { Add(static_cast<std::uint64_t>(value ? 1 : 0)); }
  void Add(Vec2 p) {
    Add(p.x);
    Add(p.y);
  }
  void Add(const Pose2& pose) {
    Add(pose.position);
    Add(pose.heading);
  }
  void Add(const std::optional<Vec2>& p) {
    Add(p.has_value());
    if (p) Add(*p);
  }
  template <typename T>
  void AddAll(const std::vector<T>& items) {
    Add(static_cast<std::uint64_t>(items.size()));
    for (const T& item : items) Add(item);
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

void AddOverlay(Fnv1a& h, const PlannerOverlay& overlay) {
  h.AddAll(overlay.open_points);
  h.AddAll(overlay.sub_goals);
  h.Add(overlay.critical_point);
  h.Add(overlay.target);
  h.Add(overlay.d_min);
  h.Add(static_cast<std::uint64_t>(overlay.virtual_obstacles.size()));
  for (const Circle& c : overlay.virtual_obstacles) {
    h.Add(c.center);
    h.Add(c.radius);
  }
  // Only when the planner localises (drifting odometry), so every other trace keeps its hash.
  if (overlay.estimated_head) h.Add(*overlay.estimated_head);
}

void AddFrame(Fnv1a& h, const Frame& frame) {
  h.Add(frame.step);
  h.Add(frame.time);
  h.AddAll(frame.rakes);
  h.Add(frame.sensor_pan);
  h.Add(static_cast<int>(frame.command.type));
  h.Add(frame.command.amount);
  h.Add(frame.moved);
  h.Add(frame.turned);
  h.Add(frame.panned);
  h.Add(frame.identification_time);
  h.Add(frame.min_clearance);
  h.Add(frame.min_clearance_moving);
  h.Add(frame.collisions);
  AddOverlay(h, frame.overlay);
  h.AddAll(frame.scan_ranges);
  h.Add(frame.scan_pose);
  // Only when odometry drifts, so that every trace without drift keeps its hash.
  if (frame.believed_head) h.Add(*frame.believed_head);
}

}  // namespace

std::uint64_t TraceHash(const Trace& trace) {
  Fnv1a h;
  h.AddAll(trace.initial_rakes);
  h.Add(static_cast<std::uint64_t>(trace.frames.size()));
  for (const Frame& frame : trace.frames) AddFrame(h, frame);
  h.Add(static_cast<int>(trace.outcome));
  h.Add(static_cast<std::uint64_t>(trace.collisions.size()));
  for (const CollisionEvent& event : trace.collisions) {
    h.Add(event.time);
    h.Add(event.rake);
    h.Add(event.obstacle_id);
    h.Add(event.moving);
    // Only self-collisions add these, so that the hashes of other traces stay as they were.
    if (event.self) {
      h.Add(event.self);
      h.Add(event.other_rake);
    }
  }
  return h.value();
}

}  // namespace centibug
