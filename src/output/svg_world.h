// Drawing the world into an SVG, shared by the snapshots (snapshots.svg) and the planner
// comparison (compare.svg): the world-to-pixel transform, style shorthands, shapes, the
// static obstacles and grids. Internal to centibug_output.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/world.h"
#include "output/svg_writer.h"

namespace centibug::output_detail {

/// World (y up, metres) to pixels (y down): p -> origin + (p - extent corner) * scale.
struct WorldToPx {
  Aabb extent;
  double scale = 1.0;     ///< [px/m]
  double offset_x = 0.0;  ///< [px] left edge of the drawing
  double offset_y = 0.0;  ///< [px] top edge of the drawing

  Vec2 operator()(Vec2 p) const {
    return {offset_x + (p.x - extent.min.x) * scale, offset_y + (extent.max.y - p.y) * scale};
  }
  std::vector<Vec2> operator()(const std::vector<Vec2>& points) const;
};

SvgStyle Fill(std::string_view fill, std::string_view stroke, double width);
SvgStyle Stroke(std::string_view stroke, double width, std::string dash = "");

void DrawShape(SvgWriter& svg, const WorldToPx& to_px, const Shape& shape, const SvgStyle& style);
/// Static obstacles and grids in one group with the given id (for <defs> and <use>).
void DrawStatic(SvgWriter& svg, const WorldToPx& to_px, const World& world, std::string_view id);
/// Static obstacles and grid runs (`grid_runs`, from GridRuns over every grid) whose bounds
/// meet `box` [m]: for magnified insets, which must not carry the whole world.
void DrawStaticWithin(SvgWriter& svg, const WorldToPx& to_px, const World& world,
                      const std::vector<Aabb>& grid_runs, const Aabb& box);
/// An arrow from pixel `from` to pixel `to` with a filled head (nothing if shorter than 1 px).
void DrawArrow(SvgWriter& svg, Vec2 from, Vec2 to, std::string_view colour, double width);
/// A small cross (or a diamond) centred on the pixel position `p`.
void DrawMarker(SvgWriter& svg, Vec2 p, std::string_view colour, bool diamond);

}  // namespace centibug::output_detail
