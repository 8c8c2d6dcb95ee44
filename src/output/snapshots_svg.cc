// snapshots.svg: the paper's Figure 12 layout, a grid of snapshots of one run at evenly
// spaced states (the first is the start, the last the final frame), each with a scale bar
// and, when the robot is small, a magnified inset around it; a legend under the grid.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <stdexcept>

#include "centibug/output.h"
#include "output/render_common.h"
#include "output/svg_world.h"
#include "output/svg_writer.h"

namespace centibug {
namespace {

using output_detail::DrawMarker;
using output_detail::DrawShape;
using output_detail::Fill;
using output_detail::Palette;
using output_detail::Stroke;
using output_detail::SvgStyle;
using output_detail::SvgWriter;
using output_detail::WorldToPx;

constexpr int kMaxColumns = 4;
constexpr double kDrawWidth = 300.0;  ///< [px] drawing area of one panel
constexpr double kPad = 6.0;          ///< [px] inside the panel border
constexpr double kCaption = 18.0;     ///< [px] caption strip under the drawing
constexpr double kGap = 10.0;         ///< [px] between panels
constexpr double kMargin = 12.0;      ///< [px] around everything
constexpr double kTitle = 26.0;       ///< [px] title strip
constexpr double kInset = 130.0;      ///< [px] side of the magnified inset (at most)
constexpr double kInsetGap = 5.0;     ///< [px] between the inset and the drawing's edge
/// The inset appears when the whole chain is drawn smaller than this [px].
constexpr double kSmallRobotPx = 70.0;
/// The chain fills this share of the inset.
constexpr double kInsetFill = 0.85;
constexpr double kArrowSeconds = 2.0;   ///< velocity arrows end where the obstacle is then
constexpr double kLegendEntry = 156.0;  ///< [px] width of one legend entry
constexpr double kLegendLine = 17.0;    ///< [px] height of one legend row

/// Head to tail plus a virtual circle on either end and a rake [m]: the robot's size.
double ChainSpan(const Trace& trace) {
  const std::vector<Pose2>& rakes = output_detail::StateRakes(trace, 0);
  double span = 0.0;
  for (const Pose2& pose : rakes) {
    span = std::max(span, Distance(pose.position, rakes.front().position));
  }
  const RakeDef& rake = trace.problem.chain.rake;
  return span + 2.0 * VirtualRadius(rake) + RakeLength(rake);
}

/// The moving obstacles at `time`: shape, velocity arrow and id label.
void DrawMoving(SvgWriter& svg, const WorldToPx& to_px, const World& world, double time, double h,
                const Aabb* within, double font_size) {
  for (const output_detail::MovingState& m : output_detail::MovingAt(world, time, h)) {
    if (within != nullptr && !Overlaps(BoundsOf(m.shape), *within)) continue;
    svg.BeginGroup({{"class", "moving"}, {"data-id", std::to_string(m.id)}});
    DrawShape(svg, to_px, m.shape, Fill(Palette::kMovingFill, Palette::kMovingStroke, 0.8));
    const Vec2 c = to_px(m.centre);
    output_detail::DrawArrow(svg, c, to_px(m.centre + m.velocity * kArrowSeconds),
                             Palette::kVelocity, 1.0);
    svg.ColouredText(c.x, c.y + 0.35 * font_size, std::to_string(m.id), font_size, "#000000",
                     "middle", true);
    svg.EndGroup();
  }
}

/// The latest virtual obstacles predicted in (since, state]: they live only while a
/// prediction holds, often between two panels.
const Frame* LatestPrediction(const Trace& trace, std::size_t since, std::size_t state) {
  for (std::size_t s = state; s > since; --s) {
    const Frame* f = output_detail::StateFrame(trace, s);
    if (f != nullptr && !f->overlay.virtual_obstacles.empty()) return f;
  }
  return nullptr;
}

void DrawVirtualObstacles(SvgWriter& svg, const WorldToPx& to_px, const Frame* predicted) {
  if (predicted == nullptr) return;
  for (const Circle& virtual_obstacle : predicted->overlay.virtual_obstacles) {
    const Vec2 c = to_px(virtual_obstacle.center);
    svg.Circle(c.x, c.y, virtual_obstacle.radius * to_px.scale,
               Stroke(Palette::kVirtualObstacle, 0.8, "3 2"));
  }
}

/// Every rake with its virtual circle (tail first, so that the head is on top), then the
/// planner's target and critical point.
void DrawRobot(SvgWriter& svg, const WorldToPx& to_px, const Trace& trace, std::size_t state) {
  const RakeDef& rake = trace.problem.chain.rake;
  const double virtual_radius = VirtualRadius(rake) * to_px.scale;
  const std::vector<Pose2>& rakes = output_detail::StateRakes(trace, state);
  svg.BeginGroup({{"class", "robot"}});
  for (std::size_t k = rakes.size(); k-- > 0;) {
    const bool head = k == 0;
    const Vec2 c = to_px(rakes[k].position);
    svg.Circle(c.x, c.y, virtual_radius, Stroke(Palette::kVirtualCircle, 0.5));
    svg.Polygon(to_px(output_detail::RakeRectangle(rakes[k], rake).vertices),
                head ? Fill(Palette::kHeadFill, Palette::kHeadStroke, 0.6)
                     : Fill(Palette::kRakeFill, Palette::kRakeStroke, 0.6));
  }
  svg.EndGroup();
  if (const Frame* frame = output_detail::StateFrame(trace, state)) {
    if (frame->overlay.target) {
      DrawMarker(svg, to_px(*frame->overlay.target), Palette::kTarget, false);
    }
    if (frame->overlay.critical_point) {
      DrawMarker(svg, to_px(*frame->overlay.critical_point), Palette::kCritical, true);
    }
  }
}

/// The head path up to `state`, as polylines: only the pieces that come near `within`
/// (when given), so that a magnified inset does not carry the whole path.
void DrawPath(SvgWriter& svg, const WorldToPx& to_px, const Trace& trace, std::size_t state,
              const Aabb* within) {
  // Half a pixel of thinning keeps long runs small without visible change.
  const std::vector<Vec2> path = output_detail::HeadPath(trace, state, 0.5 / to_px.scale);
  const SvgStyle style = Stroke(Palette::kPath, 1.0);
  if (within == nullptr) {
    svg.Polyline(to_px(path), style);
    return;
  }
  std::vector<Vec2> piece;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Aabb segment{{std::min(path[i].x, path[i + 1].x), std::min(path[i].y, path[i + 1].y)},
                       {std::max(path[i].x, path[i + 1].x), std::max(path[i].y, path[i + 1].y)}};
    if (Overlaps(segment, *within)) {
      if (piece.empty()) piece.push_back(to_px(path[i]));
      piece.push_back(to_px(path[i + 1]));
    } else if (!piece.empty()) {
      svg.Polyline(piece, style);
      piece.clear();
    }
  }
  svg.Polyline(piece, style);
}

/// A scale bar with its length, left end at pixel (x, y).
void DrawScaleBar(SvgWriter& svg, double x, double y, double scale, double max_px) {
  const double metres = output_detail::NiceLength(max_px / scale);
  const double px = metres * scale;
  svg.BeginGroup({{"class", "scale-bar"},
                  {"data-metres", output_detail::FormatFixed(metres, 6)},
                  {"data-px", output_detail::Px(px)}});
  const SvgStyle bar = Stroke("#333333", 1.5);
  svg.Line(x, y, x + px, y, bar);
  svg.Line(x, y - 3.0, x, y, bar);
  svg.Line(x + px, y - 3.0, x + px, y, bar);
  svg.ColouredText(x + px + 4.0, y + 3.0, output_detail::FormatFixed(metres, 6) + " m", 10.0,
                   "#333333", "start", true);
  svg.EndGroup();
}

struct PanelLayout {
  double draw_h = 0.0;       ///< [px] drawing area height
  double inset = 0.0;        ///< [px] inset side; 0 = no inset
  double inset_scale = 0.0;  ///< [px/m]
  /// Top-left corners of the places an inset may take: top left, top right, bottom right
  /// (bottom left holds the scale bar).
  std::array<Vec2, 3> corners{};
};

struct PanelInput {
  const World* world = nullptr;
  const Trace* trace = nullptr;
  const std::vector<Aabb>* grid_runs = nullptr;
  double velocity_h = 0.05;
};

void DrawInset(SvgWriter& svg, const PanelLayout& layout, const PanelInput& in,
               const WorldToPx& panel, std::size_t since, std::size_t state) {
  const Trace& trace = *in.trace;
  const std::vector<Pose2>& rakes = output_detail::StateRakes(trace, state);
  if (rakes.empty()) return;
  Vec2 centre{0.0, 0.0};
  for (const Pose2& pose : rakes) centre = centre + pose.position;
  centre = centre * (1.0 / static_cast<double>(rakes.size()));
  // The corner whose inset is farthest from the head, so that it never hides the robot.
  const Vec2 head = panel(rakes.front().position);
  std::size_t corner = 0;
  double best = -1.0;
  for (std::size_t k = 0; k < layout.corners.size(); ++k) {
    const Vec2 middle = layout.corners[k] + Vec2{layout.inset / 2.0, layout.inset / 2.0};
    const double d = Distance(middle, head);
    if (d > best) {
      best = d;
      corner = k;
    }
  }
  const Vec2 at = layout.corners[corner];
  const double half = layout.inset / 2.0 / layout.inset_scale;  // [m]
  WorldToPx to_px;
  to_px.extent = Aabb{{centre.x - half, centre.y - half}, {centre.x + half, centre.y + half}};
  to_px.scale = layout.inset_scale;
  to_px.offset_x = at.x;
  to_px.offset_y = at.y;
  const Aabb within = to_px.extent;

  svg.BeginGroup(
      {{"class", "inset"},
       {"data-magnification", output_detail::FormatFixed(layout.inset_scale / panel.scale, 2)}});
  svg.BeginGroup({{"clip-path", fmt::format("url(#inset-clip-{})", corner)}});
  svg.Rect(at.x, at.y, layout.inset, layout.inset, Fill("#ffffff", "", 0.0));
  output_detail::DrawStaticWithin(svg, to_px, *in.world, *in.grid_runs, within);
  DrawMoving(svg, to_px, *in.world, output_detail::StateTime(trace, state), in.velocity_h, &within,
             9.0);
  DrawVirtualObstacles(svg, to_px, LatestPrediction(trace, since, state));
  DrawPath(svg, to_px, trace, state, &within);
  for (const output_detail::CollisionMark& mark : output_detail::CollisionMarks(trace)) {
    if (mark.time <= output_detail::StateTime(trace, state)) {
      DrawMarker(svg, to_px(mark.position), Palette::kCollision, false);
    }
  }
  DrawRobot(svg, to_px, trace, state);
  svg.EndGroup();
  svg.Rect(at.x, at.y, layout.inset, layout.inset, Fill("none", "#555555", 0.8));
  svg.ColouredText(at.x + 3.0, at.y + 10.0,
                   fmt::format("robot \u00d7{}",
                               output_detail::FormatFixed(layout.inset_scale / panel.scale, 1)),
                   9.0, "#333333", "start", true);
  svg.EndGroup();
}

void DrawPanel(SvgWriter& svg, const WorldToPx& to_px, const PanelLayout& layout,
               const PanelInput& in, std::size_t since, std::size_t state) {
  const Trace& trace = *in.trace;
  const double time = output_detail::StateTime(trace, state);
  DrawMoving(svg, to_px, *in.world, time, in.velocity_h, nullptr, 9.0);
  DrawVirtualObstacles(svg, to_px, LatestPrediction(trace, since, state));
  DrawPath(svg, to_px, trace, state, nullptr);

  const double marker_radius = std::max(3.5, trace.problem.goal_tolerance * to_px.scale);
  const Vec2 start = to_px(trace.problem.start);
  const Vec2 goal = to_px(trace.problem.goal);
  svg.Circle(start.x, start.y, 3.5, Fill(Palette::kStart, Palette::kStartStroke, 0.8));
  svg.Circle(goal.x, goal.y, marker_radius, Fill(Palette::kStartGoal, Palette::kGoalStroke, 0.6));

  for (const output_detail::CollisionMark& mark : output_detail::CollisionMarks(trace)) {
    if (mark.time <= time) DrawMarker(svg, to_px(mark.position), Palette::kCollision, false);
  }
  DrawRobot(svg, to_px, trace, state);
  DrawScaleBar(svg, kPad + 6.0, kPad + layout.draw_h - 7.0, to_px.scale, 0.3 * kDrawWidth);
  if (layout.inset > 0.0) DrawInset(svg, layout, in, to_px, since, state);
}

/// The legend under the panels: one entry per symbol, as many per row as fit in `width`.
/// Returns its height [px].
double DrawLegend(SvgWriter& svg, double x0, double y0, double width, bool moving, bool inset) {
  using Draw = std::function<void(double, double)>;  // symbol centred at (x, y)
  struct Entry {
    Draw draw;
    std::string text;
  };
  std::vector<Entry> entries;
  const auto box = [&svg](std::string_view fill, std::string_view stroke) {
    return [&svg, fill, stroke](double x, double y) {
      svg.Rect(x - 8.0, y - 5.0, 16.0, 10.0, Fill(fill, stroke, 0.8));
    };
  };
  const auto disc = [&svg](std::string_view fill, std::string_view stroke) {
    return [&svg, fill, stroke](double x, double y) {
      svg.Circle(x, y, 4.0, Fill(fill, stroke, 0.8));
    };
  };
  entries.push_back({box(Palette::kStaticFill, Palette::kStaticStroke), "static obstacle"});
  if (moving) {
    entries.push_back({box(Palette::kMovingFill, Palette::kMovingStroke), "moving obstacle, id"});
    entries.push_back({[&svg](double x, double y) {
                         output_detail::DrawArrow(svg, {x - 9.0, y + 3.0}, {x + 9.0, y - 3.0},
                                                  Palette::kVelocity, 1.0);
                       },
                       "velocity (2 s ahead)"});
  }
  entries.push_back({disc(Palette::kStart, Palette::kStartStroke), "start"});
  entries.push_back({disc(Palette::kStartGoal, Palette::kGoalStroke), "goal"});
  entries.push_back({[&svg](double x, double y) {
                       svg.Line(x - 9.0, y, x + 9.0, y, Stroke(Palette::kPath, 1.2));
                     },
                     "head path so far"});
  entries.push_back({[&svg](double x, double y) {
                       svg.Rect(x - 7.0, y - 3.0, 14.0, 6.0,
                                Fill(Palette::kHeadFill, Palette::kHeadStroke, 0.6));
                     },
                     "head rake"});
  entries.push_back({[&svg](double x, double y) {
                       svg.Rect(x - 7.0, y - 3.0, 14.0, 6.0,
                                Fill(Palette::kRakeFill, Palette::kRakeStroke, 0.6));
                     },
                     "rake"});
  entries.push_back(
      {[&svg](double x, double y) { svg.Circle(x, y, 5.5, Stroke(Palette::kVirtualCircle, 0.8)); },
       "virtual circle"});
  entries.push_back({[&svg](double x, double y) {
                       svg.Circle(x, y, 5.5, Stroke(Palette::kVirtualObstacle, 1.0, "3 2"));
                     },
                     "virtual obstacle"});
  entries.push_back({[&svg](double x, double y) {
                       DrawMarker(svg, {x, y}, Palette::kCritical, true);
                     },
                     "critical point"});
  entries.push_back({[&svg](double x, double y) {
                       DrawMarker(svg, {x, y}, Palette::kTarget, false);
                     },
                     "target"});
  entries.push_back({[&svg](double x, double y) {
                       DrawMarker(svg, {x, y}, Palette::kCollision, false);
                     },
                     "collision"});
  if (inset) {
    entries.push_back({[&svg](double x, double y) {
                         svg.Rect(x - 8.0, y - 6.0, 16.0, 12.0, Fill("#ffffff", "#555555", 0.8));
                       },
                       "inset: robot magnified"});
  }
  const std::size_t per_row =
      std::max<std::size_t>(1, static_cast<std::size_t>(width / kLegendEntry));
  svg.BeginGroup({{"class", "legend"}});
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const double x = x0 + static_cast<double>(k % per_row) * kLegendEntry;
    const double y = y0 + static_cast<double>(k / per_row) * kLegendLine + kLegendLine / 2.0;
    entries[k].draw(x + 10.0, y);
    svg.ColouredText(x + 24.0, y + 4.0, entries[k].text, 11.0, "#222222");
  }
  svg.EndGroup();
  return static_cast<double>((entries.size() + per_row - 1) / per_row) * kLegendLine;
}

}  // namespace

std::string SnapshotsSvg(const ScenarioDef& scenario, const World& world, const Trace& trace,
                         int panels) {
  if (panels < 1) throw std::invalid_argument("SnapshotsSvg: panels must be >= 1");
  const int columns = std::min(panels, kMaxColumns);
  const int rows = (panels + columns - 1) / columns;

  WorldToPx to_px;
  to_px.extent = output_detail::RunExtent(world, trace);
  const double extent_w = to_px.extent.max.x - to_px.extent.min.x;
  const double extent_h = to_px.extent.max.y - to_px.extent.min.y;
  PanelLayout layout;
  // Very tall or very flat worlds get letter-boxed instead of making absurd panels.
  layout.draw_h = std::clamp(kDrawWidth * extent_h / extent_w, 0.35 * kDrawWidth, 1.6 * kDrawWidth);
  to_px.scale = std::min(kDrawWidth / extent_w, layout.draw_h / extent_h);
  to_px.offset_x = kPad + (kDrawWidth - extent_w * to_px.scale) / 2.0;
  to_px.offset_y = kPad + (layout.draw_h - extent_h * to_px.scale) / 2.0;
  const double draw_h = layout.draw_h;

  // A magnified inset when the robot is small in the panel.
  const double span = ChainSpan(trace);
  if (!trace.initial_rakes.empty() && span * to_px.scale < kSmallRobotPx) {
    layout.inset = std::min(kInset, 0.45 * draw_h);
    layout.inset_scale = kInsetFill * layout.inset / span;
    const double left = kPad + kInsetGap;
    const double right = kPad + kDrawWidth - kInsetGap - layout.inset;
    const double top = kPad + kInsetGap;
    const double bottom = kPad + draw_h - kInsetGap - layout.inset;
    layout.corners = {Vec2{left, top}, Vec2{right, top}, Vec2{right, bottom}};
  }

  const double panel_w = kDrawWidth + 2.0 * kPad;
  const double panel_h = draw_h + 2.0 * kPad + kCaption;
  const double width = 2.0 * kMargin + columns * panel_w + (columns - 1) * kGap;
  const double grid_bottom = kMargin + kTitle + rows * panel_h + (rows - 1) * kGap;

  // The legend's height decides the picture's: draw it into a scratch writer first.
  const bool has_moving = world.moving_count() > 0;
  const double legend_width = width - 2.0 * kMargin;
  SvgWriter scratch(1, 1);
  const double legend_h = DrawLegend(scratch, 0, 0, legend_width, has_moving, layout.inset > 0.0);
  const double height = grid_bottom + kGap + legend_h + kMargin;

  SvgWriter svg(width, height);
  svg.Rect(0, 0, width, height, Fill("#ffffff", "", 0.0));
  svg.BeginDefs();
  svg.ClipRect("panel-clip", kPad, kPad, kDrawWidth, draw_h);
  if (layout.inset > 0.0) {
    for (std::size_t k = 0; k < layout.corners.size(); ++k) {
      svg.ClipRect(fmt::format("inset-clip-{}", k), layout.corners[k].x, layout.corners[k].y,
                   layout.inset, layout.inset);
    }
  }
  output_detail::DrawStatic(svg, to_px, world, "world-static");
  svg.EndDefs();

  const std::string title =
      fmt::format("{}  |  planner: {}  |  outcome: {}  |  {:.1f} s, {} steps", scenario.name,
                  scenario.planner.type, OutcomeName(trace.outcome),
                  output_detail::StateTime(trace, trace.frames.size()), trace.frames.size());
  svg.Text(kMargin, kMargin + 15.0, title, 14.0, "start", "bold");

  std::vector<Aabb> grid_runs;
  if (layout.inset > 0.0) {
    for (const OccupancyGrid& grid : world.grids()) {
      const std::vector<Aabb> runs = output_detail::GridRuns(grid);
      grid_runs.insert(grid_runs.end(), runs.begin(), runs.end());
    }
  }
  PanelInput input;
  input.world = &world;
  input.trace = &trace;
  input.grid_runs = &grid_runs;
  const double dt = trace.problem.dt;
  input.velocity_h = std::isfinite(dt) && dt > 0.0 ? dt : 0.05;

  const std::size_t last_state = output_detail::StateCount(trace) - 1;
  std::size_t previous_state = 0;
  for (int k = 0; k < panels; ++k) {
    const std::size_t state =
        panels == 1 ? last_state
                    : static_cast<std::size_t>(std::llround(
                          static_cast<double>(k) * static_cast<double>(last_state) / (panels - 1)));
    const double x = kMargin + (k % columns) * (panel_w + kGap);
    const double y = kMargin + kTitle + (k / columns) * (panel_h + kGap);
    svg.BeginGroup({{"class", "panel"},
                    {"id", fmt::format("panel-{}", k)},
                    {"transform",
                     fmt::format("translate({},{})", output_detail::Px(x), output_detail::Px(y))}});
    svg.Rect(0, 0, panel_w, draw_h + 2.0 * kPad, Fill("#ffffff", "#888888", 0.8));
    svg.BeginGroup({{"clip-path", "url(#panel-clip)"}});
    svg.Use("world-static", 0, 0);
    DrawPanel(svg, to_px, layout, input, previous_state, state);
    previous_state = state;
    svg.EndGroup();
    svg.Text(panel_w / 2.0, draw_h + 2.0 * kPad + 13.0,
             fmt::format("t = {:.1f} s", output_detail::StateTime(trace, state)), 12.0, "middle");
    svg.EndGroup();
  }
  DrawLegend(svg, kMargin, grid_bottom + kGap, legend_width, has_moving, layout.inset > 0.0);
  return svg.Finish();
}

}  // namespace centibug
