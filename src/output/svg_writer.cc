#include "output/svg_writer.h"

#include <fmt/format.h>

#include <stdexcept>

#include "output/render_common.h"

namespace centibug::output_detail {

std::string Px(double value) { return FormatFixed(value, 2); }

SvgWriter::SvgWriter(double width, double height) {
  out_ = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      "width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"Helvetica, Arial, sans-serif\">\n",
      Px(width), Px(height));
}

void SvgWriter::BeginGroup(const std::vector<std::pair<std::string, std::string>>& attributes) {
  out_ += "<g";
  for (const auto& [name, value] : attributes) {
    out_ += fmt::format(" {}=\"{}\"", name, XmlEscape(value));
  }
  out_ += ">\n";
  ++depth_;
}

void SvgWriter::EndGroup() {
  if (depth_ <= 0) throw std::logic_error("SvgWriter: EndGroup without BeginGroup");
  out_ += "</g>\n";
  --depth_;
}

void SvgWriter::BeginDefs() { out_ += "<defs>\n"; }
void SvgWriter::EndDefs() { out_ += "</defs>\n"; }

void SvgWriter::AppendStyle(const SvgStyle& style) {
  out_ += fmt::format(" fill=\"{}\"", XmlEscape(style.fill));
  if (!style.stroke.empty() && style.stroke_width > 0.0) {
    out_ += fmt::format(" stroke=\"{}\" stroke-width=\"{}\"", XmlEscape(style.stroke),
                        Px(style.stroke_width));
    if (!style.dash.empty()) out_ += fmt::format(" stroke-dasharray=\"{}\"", XmlEscape(style.dash));
  }
  if (style.opacity < 1.0) out_ += fmt::format(" opacity=\"{}\"", FormatFixed(style.opacity, 3));
}

void SvgWriter::AppendPoints(const std::vector<Vec2>& points) {
  out_ += " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out_ += ' ';
    out_ += Px(points[i].x);
    out_ += ',';
    out_ += Px(points[i].y);
  }
  out_ += '"';
}

void SvgWriter::Rect(double x, double y, double width, double height, const SvgStyle& style) {
  out_ += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"", Px(x), Px(y), Px(width),
                      Px(height));
  AppendStyle(style);
  out_ += "/>\n";
}

void SvgWriter::Circle(double cx, double cy, double r, const SvgStyle& style) {
  out_ += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\"", Px(cx), Px(cy), Px(r));
  AppendStyle(style);
  out_ += "/>\n";
}

void SvgWriter::Line(double x1, double y1, double x2, double y2, const SvgStyle& style) {
  out_ +=
      fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"", Px(x1), Px(y1), Px(x2), Px(y2));
  AppendStyle(style);
  out_ += "/>\n";
}

void SvgWriter::Polygon(const std::vector<Vec2>& points, const SvgStyle& style) {
  if (points.empty()) return;
  out_ += "<polygon";
  AppendPoints(points);
  AppendStyle(style);
  out_ += "/>\n";
}

void SvgWriter::Polyline(const std::vector<Vec2>& points, const SvgStyle& style) {
  if (points.size() < 2) return;
  out_ += "<polyline";
  AppendPoints(points);
  AppendStyle(style);
  out_ += " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
}

void SvgWriter::Text(double x, double y, std::string_view text, double font_size,
                     std::string_view anchor, std::string_view weight) {
  out_ += fmt::format(
      "<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\" font-weight=\"{}\">{}</text>\n",
      Px(x), Px(y), Px(font_size), XmlEscape(anchor), XmlEscape(weight), XmlEscape(text));
}

void SvgWriter::ColouredText(double x, double y, std::string_view text, double font_size,
                             std::string_view fill, std::string_view anchor, bool halo) {
  out_ += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\" text-anchor=\"{}\" fill=\"{}\"",
                      Px(x), Px(y), Px(font_size), XmlEscape(anchor), XmlEscape(fill));
  if (halo) out_ += " stroke=\"#ffffff\" stroke-width=\"2.5\" paint-order=\"stroke\"";
  out_ += fmt::format(">{}</text>\n", XmlEscape(text));
}

void SvgWriter::Use(std::string_view id, double x, double y) {
  out_ += fmt::format("<use xlink:href=\"#{}\" x=\"{}\" y=\"{}\"/>\n", XmlEscape(id), Px(x), Px(y));
}

void SvgWriter::ClipRect(std::string_view id, double x, double y, double width, double height) {
  out_ += fmt::format(
      "<clipPath id=\"{}\"><rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\"/></clipPath>\n",
      XmlEscape(id), Px(x), Px(y), Px(width), Px(height));
}

std::string SvgWriter::Finish() {
  while (depth_ > 0) EndGroup();
  out_ += "</svg>\n";
  return std::move(out_);
}

}  // namespace centibug::output_detail
