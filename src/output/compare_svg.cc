// compare.svg: several planners' head paths overlaid in one scene, like Figure 1 of the
// MCSB paper (Das, Dutta, Debnath 2019), with the optimal reference dashed and a legend.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <unordered_set>

#include "centibug/output.h"
#include "output/render_common.h"
#include "output/svg_world.h"
#include "output/svg_writer.h"

namespace centibug {
namespace {

using output_detail::Fill;
using output_detail::Palette;
using output_detail::Stroke;
using output_detail::SvgWriter;
using output_detail::WorldToPx;

constexpr double kDrawWidth = 720.0;  ///< [px]
constexpr double kMargin = 12.0;      ///< [px]
constexpr double kTitle = 26.0;       ///< [px]
constexpr double kLegendLine = 18.0;  ///< [px] per legend entry

/// Distinct from the palette's red (start / goal) and green (obstacles); after ten colours
/// the dash pattern changes so that every run stays distinguishable.
constexpr std::array<std::string_view, 10> kRunColours = {
    "#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2",
    "#17becf", "#bcbd22", "#000000", "#7f7f7f", "#0b3d91"};
constexpr std::array<std::string_view, 3> kRunDashes = {"", "6 3", "2 2"};

Aabb CombinedExtent(const World& world, const std::vector<ComparedRun>& runs) {
  Aabb extent = output_detail::RunExtent(world, *runs.front().trace);
  for (const ComparedRun& run : runs) {
    const Aabb e = output_detail::RunExtent(world, *run.trace);
    extent.min = {std::min(extent.min.x, e.min.x), std::min(extent.min.y, e.min.y)};
    extent.max = {std::max(extent.max.x, e.max.x), std::max(extent.max.y, e.max.y)};
  }
  return extent;
}

/// Drawn paths closer than about this many pixels look like one line.
constexpr double kCoincidePx = 1.5;
/// Runs that share at least this share of one's drawn path are nested (wider below).
constexpr double kOverlapShare = 0.5;
/// ... and called "the same path" when each covers this share of the other.
constexpr double kSameShare = 0.95;
constexpr double kThinWidth = 1.6;  ///< [px] the top (or a lone) path
constexpr double kWidthStep = 2.0;  ///< [px] wider per path nested below it

/// A drawn path as cells of kCoincidePx pixels, with the path resampled every pixel.
struct PathCells {
  std::vector<std::pair<std::int64_t, std::int64_t>> samples;
  std::unordered_set<std::uint64_t> cells;
};

std::uint64_t CellKey(std::int64_t x, std::int64_t y) {
  return (static_cast<std::uint64_t>(x) << 32) ^ (static_cast<std::uint64_t>(y) & 0xffffffffULL);
}

PathCells Cells(const std::vector<Vec2>& px) {
  PathCells out;
  const auto add = [&out](Vec2 p) {
    const auto cx = static_cast<std::int64_t>(std::floor(p.x / kCoincidePx));
    const auto cy = static_cast<std::int64_t>(std::floor(p.y / kCoincidePx));
    out.samples.emplace_back(cx, cy);
    out.cells.insert(CellKey(cx, cy));
  };
  if (!px.empty()) add(px.front());
  for (std::size_t i = 0; i + 1 < px.size(); ++i) {
    const double length = Distance(px[i], px[i + 1]);
    const int steps = static_cast<int>(std::min(1e6, std::ceil(length)));
    for (int k = 1; k <= steps; ++k) {
      add(px[i] + (px[i + 1] - px[i]) * (static_cast<double>(k) / steps));
    }
  }
  return out;
}

/// Share of a's samples that lie within a cell of b's path (or a neighbouring cell).
double Covered(const PathCells& a, const PathCells& b) {
  if (a.samples.empty()) return 0.0;
  std::size_t hit = 0;
  for (const auto& [x, y] : a.samples) {
    bool near = false;
    for (std::int64_t dx = -1; dx <= 1 && !near; ++dx) {
      for (std::int64_t dy = -1; dy <= 1 && !near; ++dy)
        near = b.cells.count(CellKey(x + dx, y + dy)) > 0;
    }
    hit += near ? 1 : 0;
  }
  return static_cast<double>(hit) / static_cast<double>(a.samples.size());
}

std::string JoinLabels(const std::vector<std::string>& labels) {
  std::string out;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    if (i > 0) out += i + 1 == labels.size() ? " and " : ", ";
    out += labels[i];
  }
  return out;
}

std::string LegendText(const ComparedRun& run, double reference_length_m) {
  const Metrics& m = run.metrics;
  std::string text =
      fmt::format("{}: {}, path {:.2f} m", run.label, m.outcome, m.head_path_length_m);
  if (reference_length_m > 0.0 && m.outcome == "reached") {
    text += fmt::format(" ({:.2f} x optimal)", m.head_path_length_m / reference_length_m);
  }
  text += fmt::format(", TC {:.1f} s, {:.1f} s sim", m.time_cost_tc_s, m.sim_time_s);
  if (m.collisions > 0) text += fmt::format(", {} collision(s)", m.collisions);
  return text;
}

}  // namespace

std::string CompareSvg(const ScenarioDef& scenario, const World& world,
                       const std::vector<ComparedRun>& runs, const std::vector<Vec2>& reference,
                       double reference_length_m) {
  if (runs.empty()) throw std::invalid_argument("CompareSvg: no runs");
  for (const ComparedRun& run : runs) {
    if (run.trace == nullptr) throw std::invalid_argument("CompareSvg: run without a trace");
  }
  WorldToPx to_px;
  to_px.extent = CombinedExtent(world, runs);
  const double extent_w = to_px.extent.max.x - to_px.extent.min.x;
  const double extent_h = to_px.extent.max.y - to_px.extent.min.y;
  const double draw_h =
      std::clamp(kDrawWidth * extent_h / extent_w, 0.35 * kDrawWidth, 1.4 * kDrawWidth);
  to_px.scale = std::min(kDrawWidth / extent_w, draw_h / extent_h);
  to_px.offset_x = kMargin + (kDrawWidth - extent_w * to_px.scale) / 2.0;
  to_px.offset_y = kMargin + kTitle + (draw_h - extent_h * to_px.scale) / 2.0;

  std::vector<std::vector<Vec2>> paths;
  std::vector<PathCells> cells;
  for (const ComparedRun& run : runs) {
    const Trace& trace = *run.trace;
    const std::size_t last = output_detail::StateCount(trace) - 1;
    paths.push_back(to_px(output_detail::HeadPath(trace, last, 0.5 / to_px.scale)));
    cells.push_back(Cells(paths.back()));
  }
  // Paths that share much of their drawn line are nested: groups (union-find) of runs that
  // overlap, the first of a group drawn widest and each later one narrower on top of it, so
  // that every colour shows. The legend names the runs whose paths coincide.
  const std::size_t n = runs.size();
  std::vector<std::size_t> group(n);
  std::iota(group.begin(), group.end(), std::size_t{0});
  const auto root = [&group](std::size_t k) {
    while (group[k] != k) k = group[k] = group[group[k]];
    return k;
  };
  std::vector<std::vector<std::string>> same(n), on(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const double ab = Covered(cells[a], cells[b]);
      const double ba = Covered(cells[b], cells[a]);
      if (std::max(ab, ba) >= kOverlapShare) group[root(b)] = root(a);
      if (ab >= kSameShare && ba >= kSameShare) {
        same[a].push_back(runs[b].label);
        same[b].push_back(runs[a].label);
      } else if (ab >= kSameShare) {
        on[a].push_back(runs[b].label);
      } else if (ba >= kSameShare) {
        on[b].push_back(runs[a].label);
      }
    }
  }
  std::vector<double> widths(n, kThinWidth);
  for (std::size_t a = 0; a < n; ++a) {
    std::size_t later = 0;  // members of a's group after a: drawn on top of it
    for (std::size_t b = a + 1; b < n; ++b) later += root(b) == root(a) ? 1 : 0;
    widths[a] = kThinWidth + kWidthStep * static_cast<double>(later);
  }
  // Widest first; equal widths keep the run order.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&widths](std::size_t a, std::size_t b) { return widths[a] > widths[b]; });
  const bool nested =
      std::any_of(widths.begin(), widths.end(), [](double w) { return w > kThinWidth; });
  const std::size_t legend_lines = runs.size() + (reference.empty() ? 0 : 1) + (nested ? 1 : 0);
  const double width = 2.0 * kMargin + kDrawWidth;
  const double legend_top = kMargin + kTitle + draw_h + kMargin;
  const double height = legend_top + static_cast<double>(legend_lines) * kLegendLine + kMargin;

  SvgWriter svg(width, height);
  svg.Rect(0, 0, width, height, Fill("#ffffff", "", 0.0));
  svg.Text(kMargin, kMargin + 15.0,
           fmt::format("{}  |  {} planners compared", scenario.name, runs.size()), 14.0, "start",
           "bold");
  svg.Rect(kMargin, kMargin + kTitle, kDrawWidth, draw_h, Fill("#ffffff", "#888888", 0.8));
  output_detail::DrawStatic(svg, to_px, world, "world-static");
  for (const PlacedObstacle& obstacle : world.ObstaclesAt(0.0)) {
    if (obstacle.moving) {
      output_detail::DrawShape(svg, to_px, obstacle.shape,
                               Fill(Palette::kMovingFill, Palette::kMovingStroke, 0.8));
    }
  }

  if (!reference.empty()) {
    svg.Polyline(to_px(reference), Stroke(Palette::kStartGoal, 1.2, "5 4"));
  }
  const auto colour_of = [](std::size_t k) { return kRunColours[k % kRunColours.size()]; };
  const auto dash_of = [](std::size_t k) {
    return std::string(kRunDashes[(k / kRunColours.size()) % kRunDashes.size()]);
  };
  for (const std::size_t k : order) {
    const Trace& trace = *runs[k].trace;
    svg.BeginGroup({{"class", "run"},
                    {"data-planner", runs[k].label},
                    {"data-width", output_detail::Px(widths[k])}});
    svg.Polyline(paths[k], Stroke(colour_of(k), widths[k], dash_of(k)));
    const Vec2 end = paths[k].back();
    svg.Circle(end.x, end.y, 3.0 + widths[k] / 2.0 - kThinWidth / 2.0,
               Fill(colour_of(k), "#ffffff", 0.6));
    for (const output_detail::CollisionMark& mark : output_detail::CollisionMarks(trace)) {
      output_detail::DrawMarker(svg, to_px(mark.position), Palette::kCollision, false);
    }
    svg.EndGroup();
  }

  const Problem& problem = runs.front().trace->problem;
  const Vec2 start = to_px(problem.start);
  const Vec2 goal = to_px(problem.goal);
  svg.Circle(start.x, start.y, 4.0, Fill(Palette::kStart, Palette::kStartStroke, 0.8));
  svg.Circle(goal.x, goal.y, std::max(4.0, problem.goal_tolerance * to_px.scale),
             Fill(Palette::kStartGoal, Palette::kGoalStroke, 0.6));

  double y = legend_top;
  for (std::size_t k = 0; k < runs.size(); ++k) {
    svg.Line(kMargin, y + 9.0, kMargin + 28.0, y + 9.0,
             Stroke(colour_of(k), std::min(std::max(2.5, widths[k]), 8.0), dash_of(k)));
    std::string text = LegendText(runs[k], reference_length_m);
    if (!same[k].empty()) text += "; same path as " + JoinLabels(same[k]);
    if (!on[k].empty()) text += "; on the path of " + JoinLabels(on[k]);
    svg.Text(kMargin + 36.0, y + 13.0, text, 12.0);
    y += kLegendLine;
  }
  if (!reference.empty()) {
    svg.Line(kMargin, y + 9.0, kMargin + 28.0, y + 9.0, Stroke(Palette::kStartGoal, 1.5, "5 4"));
    svg.Text(kMargin + 36.0, y + 13.0,
             fmt::format("optimal reference (full knowledge, disc of radius r): {:.2f} m",
                         reference_length_m),
             12.0);
    y += kLegendLine;
  }
  if (nested) {
    svg.BeginGroup({{"class", "coincide-note"}});
    svg.Text(kMargin, y + 13.0,
             "Paths that coincide are drawn nested: the earlier planner wider, underneath.", 12.0);
    svg.EndGroup();
  }
  return svg.Finish();
}

}  // namespace centibug
