// Metrics of a run, computed from the trace alone (the paper's TC of section 3.2, path
// lengths, clearances, collisions and how far any rake strayed from the head's path), and
// the crowd-navigation ones (collisions by part and at rest, discomfort, standing still while
// approached; after CrowdNav, Chen et al. 2019, and SocNavBench, Biswas et al. 2022).
#include "centibug/metrics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "centibug/geometry.h"

namespace centibug {
namespace {

// Distance queries against a long polyline through a uniform grid of its segments, so that
// off-tracking over a long run stays linear in the number of frames.
class PolylineIndex {
 public:
  explicit PolylineIndex(const std::vector<Vec2>& points) {
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      if (!(points[k] == points[k + 1])) segments_.push_back({points[k], points[k + 1]});
    }
    if (segments_.empty() && !points.empty()) segments_.push_back({points[0], points[0]});
    if (segments_.empty()) return;
    box_ = {segments_[0].a, segments_[0].a};
    for (const Segment& s : segments_) {
      for (const Vec2 p : {s.a, s.b}) {
        box_.min = {std::min(box_.min.x, p.x), std::min(box_.min.y, p.y)};
        box_.max = {std::max(box_.max.x, p.x), std::max(box_.max.y, p.y)};
      }
    }
    const double extent = std::max(box_.max.x - box_.min.x, box_.max.y - box_.min.y);
    cell_ = std::max(extent / kCellsPerSide, 1e-3);
    nx_ = CellIndex(box_.max.x - box_.min.x) + 1;
    ny_ = CellIndex(box_.max.y - box_.min.y) + 1;
    cells_.resize(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_));
    for (std::size_t k = 0; k < segments_.size(); ++k) {
      const Segment& s = segments_[k];
      const int x0 = CellX(std::min(s.a.x, s.b.x)), x1 = CellX(std::max(s.a.x, s.b.x));
      const int y0 = CellY(std::min(s.a.y, s.b.y)), y1 = CellY(std::max(s.a.y, s.b.y));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) Cell(x, y).push_back(k);
      }
    }
  }

  /// Distance [m] from p to the polyline (0 for an empty one).
  double DistanceTo(Vec2 p) const {
    if (segments_.empty()) return 0.0;
    const int cx = CellX(p.x), cy = CellY(p.y);
    double best = std::numeric_limits<double>::infinity();
    // Rings of cells around p's cell: every cell beyond ring r is at least r cells away.
    for (int r = 0; r <= std::max(nx_, ny_); ++r) {
      for (int y = std::max(cy - r, 0); y <= std::min(cy + r, ny_ - 1); ++y) {
        for (int x = std::max(cx - r, 0); x <= std::min(cx + r, nx_ - 1); ++x) {
          if (std::max(std::abs(x - cx), std::abs(y - cy)) != r) continue;
          for (const std::size_t k : Cell(x, y)) {
            best = std::min(best, DistancePointSegment(p, segments_[k]));
          }
        }
      }
      if (best <= static_cast<double>(r) * cell_) break;
    }
    return best;
  }

 private:
  static constexpr double kCellsPerSide = 256.0;

  int CellIndex(double offset) const {
    return static_cast<int>(std::floor(std::max(offset, 0.0) / cell_));
  }
  int CellX(double x) const { return std::min(CellIndex(x - box_.min.x), nx_ - 1); }
  int CellY(double y) const { return std::min(CellIndex(y - box_.min.y), ny_ - 1); }
  std::vector<std::size_t>& Cell(int x, int y) {
    return cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
                  static_cast<std::size_t>(x)];
  }
  const std::vector<std::size_t>& Cell(int x, int y) const {
    return cells_[static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) +
                  static_cast<std::size_t>(x)];
  }

  std::vector<Segment> segments_;
  Aabb box_;
  double cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

// Largest distance of any rake centre, in any frame, from the head's path (the initial
// straight chain included, since the followers start on it).
double MaxOffTracking(const Trace& trace) {
  if (trace.initial_rakes.empty()) return 0.0;
  std::vector<Vec2> head_path = {trace.initial_rakes.back().position,
                                 trace.initial_rakes.front().position};
  for (const Frame& frame : trace.frames) {
    if (!frame.rakes.empty()) head_path.push_back(frame.rakes.front().position);
  }
  const PolylineIndex index(head_path);
  double worst = 0.0;
  for (const Pose2& rake : trace.initial_rakes) {
    worst = std::max(worst, index.DistanceTo(rake.position));
  }
  for (const Frame& frame : trace.frames) {
    for (const Pose2& rake : frame.rakes) {
      worst = std::max(worst, index.DistanceTo(rake.position));
    }
  }
  return worst;
}

// Collisions by part and at rest, from the collision events and the frame of each.
void CountCollisions(const Trace& trace, Metrics& m) {
  const int tail = static_cast<int>(trace.initial_rakes.size()) - 1;
  for (const CollisionEvent& event : trace.collisions) {
    if (event.self) {
      ++m.collisions_self;
    } else if (event.moving) {
      ++m.collisions_moving;
    } else {
      ++m.collisions_static;
    }
    ++(event.rake == 0      ? m.collisions_head
       : event.rake == tail ? m.collisions_tail
                            : m.collisions_body);
    // The step of the event is the first frame that ends at or after it (a contact found
    // inside a step is timed inside it); one at the start has none.
    const auto frame =
        std::lower_bound(trace.frames.begin(), trace.frames.end(), event.time,
                         [](const Frame& f, double time) { return f.time < time - 1e-9; });
    if (frame != trace.frames.end() && frame->moved == 0.0) ++m.collisions_at_rest;
    if (m.first_collision_time_s < 0.0 || event.time < m.first_collision_time_s) {
      m.first_collision_time_s = event.time;
    }
  }
}

// Discomfort and standing still while approached, step by step: each frame stands for the
// simulated time since the one before.
void CountExposure(const Trace& trace, Metrics& m) {
  double previous_time = 0.0;
  double previous_clearance = kClearanceCap;
  double near = 0.0;
  for (const Frame& frame : trace.frames) {
    const double dt = frame.time - previous_time;
    if (frame.min_clearance_moving < kDiscomfortDistance) near += dt;
    if (frame.moved == 0.0 && frame.min_clearance_moving < kApproachDistance &&
        frame.min_clearance_moving < previous_clearance) {
      m.still_while_approached_s += dt;
    }
    previous_time = frame.time;
    previous_clearance = frame.min_clearance_moving;
  }
  m.discomfort = m.sim_time_s > 0.0 ? near / m.sim_time_s : 0.0;
}

// A frame's estimate is of the head at the start of its step: the true head then is the
// previous frame's (the initial chain's for the first).
void LocalisationErrors(const Trace& trace, Metrics& m) {
  if (trace.initial_rakes.empty()) return;
  Vec2 true_head = trace.initial_rakes.front().position;
  for (const Frame& frame : trace.frames) {
    if (frame.overlay.estimated_head) {
      const double error = Distance(frame.overlay.estimated_head->position, true_head);
      m.localisation_error_max_m = std::max(m.localisation_error_max_m, error);
      m.localisation_error_final_m = error;
    }
    if (!frame.rakes.empty()) true_head = frame.rakes.front().position;
  }
}

}  // namespace

Metrics ComputeMetrics(const ScenarioDef& scenario, const Trace& trace) {
  Metrics m;
  m.outcome = OutcomeName(trace.outcome);
  m.reason = trace.reason;
  m.planner = scenario.planner.type;
  m.seed = scenario.sim.seed;
  m.steps = static_cast<std::int64_t>(trace.frames.size());
  m.sim_time_s = trace.frames.empty() ? 0.0 : trace.frames.back().time;
  m.planner_us_per_step =
      m.steps > 0 ? trace.planner_wall_seconds / static_cast<double>(m.steps) * 1e6 : 0.0;

  // Per rake: distance travelled [m] and rotation [rad] (the head's includes sensor pans,
  // which the paper charges like any rotation).
  const std::size_t rakes = trace.initial_rakes.size();
  m.link_path_length_m.assign(rakes, 0.0);
  std::vector<double> rotation(rakes, 0.0);
  std::vector<Pose2> previous = trace.initial_rakes;
  double dot_sum = 0.0;
  m.min_clearance_m = kClearanceCap;
  m.min_clearance_moving_m = kClearanceCap;
  for (const Frame& frame : trace.frames) {
    m.head_path_length_m += frame.moved;
    dot_sum += frame.identification_time;
    if (rakes > 0) rotation[0] += frame.panned;
    for (std::size_t i = 0; i < std::min(rakes, frame.rakes.size()); ++i) {
      m.link_path_length_m[i] += Distance(frame.rakes[i].position, previous[i].position);
      rotation[i] += std::abs(WrapAngle(frame.rakes[i].heading - previous[i].heading));
      previous[i] = frame.rakes[i];
    }
    m.min_clearance_m = std::min(m.min_clearance_m, frame.min_clearance);
    m.min_clearance_moving_m = std::min(m.min_clearance_moving_m, frame.min_clearance_moving);
  }
  // Frames cap clearances at kClearanceCap, so a minimum at the cap means nothing was nearer.
  m.clearance_capped = !(m.min_clearance_m < kClearanceCap);
  m.moving_clearance_capped = !(m.min_clearance_moving_m < kClearanceCap);

  // TC = sum over links of C_i, C_i = d_i / v + alpha_i / omega + sum of DOT (section 3.2).
  const double speed = trace.problem.chain.speed;
  const double turn_rate = trace.problem.chain.turn_rate;
  for (std::size_t i = 0; i < rakes; ++i) {
    const double move_time = speed > 0.0 ? m.link_path_length_m[i] / speed : 0.0;
    const double turn_time = turn_rate > 0.0 ? rotation[i] / turn_rate : 0.0;
    m.time_cost_tc_s += move_time + turn_time + dot_sum;
  }

  m.collisions = static_cast<int>(trace.collisions.size());
  CountCollisions(trace, m);
  CountExposure(trace, m);
  m.max_off_tracking_m = MaxOffTracking(trace);
  LocalisationErrors(trace, m);
  m.trace_hash = TraceHash(trace);
  return m;
}

}  // namespace centibug
