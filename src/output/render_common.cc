#include "output/render_common.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

namespace centibug::output_detail {

std::size_t StateCount(const Trace& trace) { return trace.frames.size() + 1; }

const std::vector<Pose2>& StateRakes(const Trace& trace, std::size_t state) {
  if (state == 0 || trace.frames.empty()) return trace.initial_rakes;
  return trace.frames[std::min(state, trace.frames.size()) - 1].rakes;
}

double StateTime(const Trace& trace, std::size_t state) {
  if (state == 0 || trace.frames.empty()) return 0.0;
  return trace.frames[std::min(state, trace.frames.size()) - 1].time;
}

const Frame* StateFrame(const Trace& trace, std::size_t state) {
  if (state == 0 || trace.frames.empty()) return nullptr;
  return &trace.frames[std::min(state, trace.frames.size()) - 1];
}

namespace {

void Include(std::optional<Aabb>& box, Vec2 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  const Aabb point{p, p};
  box = box ? Union(*box, point) : point;
}

}  // namespace

Aabb RunExtent(const World& world, const Trace& trace) {
  std::optional<Aabb> box = world.StaticBounds();
  Include(box, trace.problem.start);
  Include(box, trace.problem.goal);
  for (const Pose2& pose : trace.initial_rakes) Include(box, pose.position);
  for (const Frame& frame : trace.frames) {
    for (const Pose2& pose : frame.rakes) Include(box, pose.position);
  }
  Aabb extent = box.value_or(Aabb{{-1.0, -1.0}, {1.0, 1.0}});
  const double size = std::max(extent.max.x - extent.min.x, extent.max.y - extent.min.y);
  // The margin keeps rakes at the edge fully visible and leaves some air around the scene.
  const double margin = std::max({0.05 * size, VirtualRadius(trace.problem.chain.rake), 0.1});
  return Expanded(extent, margin);
}

std::vector<Aabb> GridRuns(const OccupancyGrid& grid) {
  std::vector<Aabb> rects;
  const double cell = grid.cell_size();
  const Vec2 origin = grid.origin();
  // Spans [first, end) of the previous row and the rectangle each one extends.
  std::vector<std::pair<int, int>> previous;
  std::vector<std::size_t> previous_rect;
  for (int row = 0; row < grid.height(); ++row) {
    const double y0 = origin.y + (grid.height() - 1 - row) * cell;
    std::vector<std::pair<int, int>> spans;
    std::vector<std::size_t> span_rect;
    std::size_t match = 0;  // both span lists are sorted by column
    int col = 0;
    while (col < grid.width()) {
      if (!grid.Occupied(col, row)) {
        ++col;
        continue;
      }
      const int first = col;
      while (col < grid.width() && grid.Occupied(col, row)) ++col;
      while (match < previous.size() && previous[match].first < first) ++match;
      if (match < previous.size() && previous[match] == std::make_pair(first, col)) {
        rects[previous_rect[match]].min.y = y0;  // same span one row down: grow downwards
        span_rect.push_back(previous_rect[match]);
      } else {
        rects.push_back(Aabb{{origin.x + first * cell, y0}, {origin.x + col * cell, y0 + cell}});
        span_rect.push_back(rects.size() - 1);
      }
      spans.emplace_back(first, col);
    }
    previous = std::move(spans);
    previous_rect = std::move(span_rect);
  }
  return rects;
}

Polygon RakeRectangle(const Pose2& pose, const RakeDef& rake) {
  return MakeRectangle(pose, RakeLength(rake), rake.width);
}

std::vector<Vec2> ScanHitPoints(const Frame& frame, const RangeSensorDef& sensor) {
  std::vector<Vec2> hits;
  const double angle_min = -sensor.fov / 2.0;
  for (std::size_t i = 0; i < frame.scan_ranges.size(); ++i) {
    const double range = frame.scan_ranges[i];
    if (!std::isfinite(range)) continue;  // +inf = no return
    const double angle =
        frame.scan_pose.heading + angle_min + static_cast<double>(i) * sensor.angle_increment;
    hits.push_back(frame.scan_pose.position + UnitFromAngle(angle) * range);
  }
  return hits;
}

std::vector<Vec2> HeadPath(const Trace& trace, std::size_t last_state, double min_step) {
  std::vector<Vec2> path;
  const std::size_t end = std::min(last_state, StateCount(trace) - 1);
  Vec2 pending;
  bool has_pending = false;
  for (std::size_t state = 0; state <= end; ++state) {
    const std::vector<Pose2>& rakes = StateRakes(trace, state);
    if (rakes.empty()) continue;
    const Vec2 p = rakes.front().position;
    if (path.empty() || Distance(path.back(), p) >= min_step) {
      path.push_back(p);
      has_pending = false;
    } else {
      pending = p;
      has_pending = true;
    }
  }
  if (has_pending) path.push_back(pending);
  return path;
}

std::vector<CollisionMark> CollisionMarks(const Trace& trace) {
  std::vector<CollisionMark> marks;
  for (const CollisionEvent& event : trace.collisions) {
    const auto frame = std::lower_bound(trace.frames.begin(), trace.frames.end(), event.time,
                                        [](const Frame& f, double t) { return f.time < t; });
    const std::vector<Pose2>& rakes =
        frame == trace.frames.end() ? StateRakes(trace, trace.frames.size()) : frame->rakes;
    if (event.rake < 0 || static_cast<std::size_t>(event.rake) >= rakes.size()) continue;
    marks.push_back({event.time, rakes[static_cast<std::size_t>(event.rake)].position, event.moving,
                     event.obstacle_id, event.rake, event.self, event.other_rake});
  }
  return marks;
}

Vec2 ShapeCentre(const Shape& shape) {
  return std::visit(
      [](const auto& s) -> Vec2 {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Polygon>) {
          Vec2 sum{0.0, 0.0};
          for (const Vec2& v : s.vertices) sum = sum + v;
          return s.vertices.empty() ? sum : sum * (1.0 / static_cast<double>(s.vertices.size()));
        } else {
          return s.center;
        }
      },
      shape);
}

std::vector<MovingState> MovingAt(const World& world, double t, double h) {
  std::vector<MovingState> out;
  if (world.moving_count() == 0) return out;
  const auto moving_centres = [&world](double time) {
    std::vector<std::pair<int, Vec2>> centres;
    for (const PlacedObstacle& o : world.ObstaclesAt(time)) {
      if (o.moving) centres.emplace_back(o.id, ShapeCentre(o.shape));
    }
    return centres;
  };
  const auto find = [](const std::vector<std::pair<int, Vec2>>& centres,
                       int id) -> std::optional<Vec2> {
    for (const auto& [other, centre] : centres) {
      if (other == id) return centre;
    }
    return std::nullopt;
  };
  const bool can_step = h > 0.0 && std::isfinite(h);
  const std::vector<std::pair<int, Vec2>> before =
      can_step && t - h >= 0.0 ? moving_centres(t - h) : std::vector<std::pair<int, Vec2>>{};
  std::vector<std::pair<int, Vec2>> after;
  bool after_done = false;
  for (const PlacedObstacle& o : world.ObstaclesAt(t)) {
    if (!o.moving) continue;
    MovingState state{o.id, o.shape, ShapeCentre(o.shape), Vec2{0.0, 0.0}};
    if (can_step) {
      if (const std::optional<Vec2> past = find(before, o.id)) {
        state.velocity = (state.centre - *past) * (1.0 / h);
      } else {
        if (!after_done) {
          after = moving_centres(t + h);
          after_done = true;
        }
        if (const std::optional<Vec2> next = find(after, o.id)) {
          state.velocity = (*next - state.centre) * (1.0 / h);
        }
      }
    }
    if (!std::isfinite(state.velocity.x) || !std::isfinite(state.velocity.y)) {
      state.velocity = Vec2{0.0, 0.0};
    }
    out.push_back(std::move(state));
  }
  return out;
}

double NiceLength(double max_m) {
  if (!(max_m > 0.0) || !std::isfinite(max_m)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(max_m)));
  for (const double m : {5.0, 2.0, 1.0}) {
    if (m * power <= max_m) return m * power;
  }
  return power;
}

const char* CommandName(CommandType type) {
  switch (type) {
    case CommandType::kStop:
      return "stop";
    case CommandType::kTurn:
      return "turn";
    case CommandType::kForward:
      return "forward";
    case CommandType::kReverse:
      return "reverse";
    case CommandType::kPan:
      return "pan";
  }
  return "unknown";
}

std::string XmlEscape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters other than tab / newline are not allowed in XML 1.0.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += ' ';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string FormatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  std::string s = fmt::format("{:.{}f}", value, decimals);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

}  // namespace centibug::output_detail
