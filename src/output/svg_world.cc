#include "output/svg_world.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>

#include "output/render_common.h"

namespace centibug::output_detail {

std::vector<Vec2> WorldToPx::operator()(const std::vector<Vec2>& points) const {
  std::vector<Vec2> out;
  out.reserve(points.size());
  for (const Vec2& p : points) out.push_back((*this)(p));
  return out;
}

SvgStyle Fill(std::string_view fill, std::string_view stroke, double width) {
  SvgStyle style;
  style.fill = std::string(fill);
  style.stroke = std::string(stroke);
  style.stroke_width = width;
  return style;
}

SvgStyle Stroke(std::string_view stroke, double width, std::string dash) {
  SvgStyle style;
  style.stroke = std::string(stroke);
  style.stroke_width = width;
  style.dash = std::move(dash);
  return style;
}

void DrawShape(SvgWriter& svg, const WorldToPx& to_px, const Shape& shape, const SvgStyle& style) {
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Polygon>) {
          svg.Polygon(to_px(s.vertices), style);
        } else {
          const Vec2 c = to_px(s.center);
          svg.Circle(c.x, c.y, s.radius * to_px.scale, style);
        }
      },
      shape);
}

void DrawStatic(SvgWriter& svg, const WorldToPx& to_px, const World& world, std::string_view id) {
  svg.BeginGroup({{"id", std::string(id)}});
  // Crisp edges: anti-aliased neighbouring cells would leave hairline seams between them.
  svg.BeginGroup({{"shape-rendering", "crispEdges"}});
  const SvgStyle grid_style = Fill(Palette::kStaticFill, "", 0.0);
  for (const OccupancyGrid& grid : world.grids()) {
    for (const Aabb& run : GridRuns(grid)) {
      const Vec2 top_left = to_px(Vec2{run.min.x, run.max.y});
      const Vec2 bottom_right = to_px(Vec2{run.max.x, run.min.y});
      svg.Rect(top_left.x, top_left.y, bottom_right.x - top_left.x, bottom_right.y - top_left.y,
               grid_style);
    }
  }
  svg.EndGroup();
  const SvgStyle style = Fill(Palette::kStaticFill, Palette::kStaticStroke, 0.8);
  for (const PlacedObstacle& obstacle : world.ObstaclesAt(0.0)) {
    if (!obstacle.moving) DrawShape(svg, to_px, obstacle.shape, style);
  }
  svg.EndGroup();
}

void DrawStaticWithin(SvgWriter& svg, const WorldToPx& to_px, const World& world,
                      const std::vector<Aabb>& grid_runs, const Aabb& box) {
  svg.BeginGroup({{"shape-rendering", "crispEdges"}});
  const SvgStyle grid_style = Fill(Palette::kStaticFill, "", 0.0);
  for (const Aabb& run : grid_runs) {
    if (!Overlaps(run, box)) continue;
    const Vec2 top_left = to_px(Vec2{run.min.x, run.max.y});
    const Vec2 bottom_right = to_px(Vec2{run.max.x, run.min.y});
    svg.Rect(top_left.x, top_left.y, bottom_right.x - top_left.x, bottom_right.y - top_left.y,
             grid_style);
  }
  svg.EndGroup();
  const SvgStyle style = Fill(Palette::kStaticFill, Palette::kStaticStroke, 0.8);
  for (const PlacedObstacle& obstacle : world.ObstaclesAt(0.0)) {
    if (!obstacle.moving && Overlaps(BoundsOf(obstacle.shape), box)) {
      DrawShape(svg, to_px, obstacle.shape, style);
    }
  }
}

void DrawArrow(SvgWriter& svg, Vec2 from, Vec2 to, std::string_view colour, double width) {
  const Vec2 d = to - from;
  const double length = std::hypot(d.x, d.y);
  if (!(length >= 1.0)) return;
  const Vec2 u = d * (1.0 / length);
  const Vec2 n{-u.y, u.x};
  const double head = std::min(6.0, 0.5 * length + 2.0);
  const Vec2 base = to - u * head;
  svg.Line(from.x, from.y, base.x, base.y, Stroke(colour, width));
  svg.Polygon({to, base + n * (0.45 * head), base - n * (0.45 * head)}, Fill(colour, "", 0.0));
}

void DrawMarker(SvgWriter& svg, Vec2 p, std::string_view colour, bool diamond) {
  constexpr double kSize = 3.5;  // [px]
  if (diamond) {
    svg.Polygon({{p.x, p.y - kSize}, {p.x + kSize, p.y}, {p.x, p.y + kSize}, {p.x - kSize, p.y}},
                Fill(colour, "#ffffff", 0.5));
  } else {
    const SvgStyle style = Stroke(colour, 1.2);
    svg.Line(p.x - kSize, p.y - kSize, p.x + kSize, p.y + kSize, style);
    svg.Line(p.x - kSize, p.y + kSize, p.x + kSize, p.y - kSize, style);
  }
}

}  // namespace centibug::output_detail
