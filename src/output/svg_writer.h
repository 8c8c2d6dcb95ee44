// A tiny SVG element builder: coordinates in pixels (y down, as SVG has it), attribute
// values escaped, numbers written with two decimals at most to keep files small.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "centibug/geometry.h"

namespace centibug::output_detail {

/// Presentation attributes of one element. Empty strings / zero widths are left out.
struct SvgStyle {
  std::string fill = "none";
  std::string stroke;
  double stroke_width = 0.0;  ///< [px]
  double opacity = 1.0;       ///< applies to the whole element
  std::string dash;           ///< stroke-dasharray, e.g. "3 2"
};

class SvgWriter {
 public:
  /// Starts the document: width x height pixels.
  SvgWriter(double width, double height);

  /// Opens <g> with the given attributes (name, value); values are escaped.
  void BeginGroup(const std::vector<std::pair<std::string, std::string>>& attributes);
  void EndGroup();
  void BeginDefs();
  void EndDefs();

  void Rect(double x, double y, double width, double height, const SvgStyle& style);
  void Circle(double cx, double cy, double r, const SvgStyle& style);
  void Line(double x1, double y1, double x2, double y2, const SvgStyle& style);
  void Polygon(const std::vector<Vec2>& points, const SvgStyle& style);
  void Polyline(const std::vector<Vec2>& points, const SvgStyle& style);
  /// Text anchored at its start (or "middle" / "end"); `text` is escaped.
  void Text(double x, double y, std::string_view text, double font_size,
            std::string_view anchor = "start", std::string_view weight = "normal");
  /// Text in colour `fill`; `halo` adds a white outline under it, readable on any background.
  void ColouredText(double x, double y, std::string_view text, double font_size,
                    std::string_view fill, std::string_view anchor = "start", bool halo = false);
  /// <use> of an element defined in <defs>, translated by (x, y).
  void Use(std::string_view id, double x, double y);
  /// A clip rectangle that later groups can refer to as url(#id).
  void ClipRect(std::string_view id, double x, double y, double width, double height);

  /// Closes the document and returns it. The writer must not be used afterwards.
  std::string Finish();

 private:
  void AppendStyle(const SvgStyle& style);
  void AppendPoints(const std::vector<Vec2>& points);
  std::string out_;
  int depth_ = 0;
};

/// Pixel coordinate text (at most 2 decimals).
std::string Px(double value);

}  // namespace centibug::output_detail
