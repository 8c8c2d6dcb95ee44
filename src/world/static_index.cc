#include "world/static_index.h"

#include <algorithm>
#include <cmath>

namespace centibug::internal {
namespace {

// Boxes are entered into every cell they come within this distance [m] of, so grazing
// contacts (kGeomEps) and rounding at cell boundaries never hide a shape from a query.
constexpr double kCellMargin = 1e-6;
// Cells per axis at most: bounds memory for worlds of a few huge shapes.
constexpr int kMaxCellsPerAxis = 2048;

// Cell entries per box on average at most (see Build).
constexpr double kMaxEntriesPerBox = 8.0;

// How many (box, cell) entries a grid of square cells of `cell_size` would hold, at most.
double EstimatedEntries(const std::vector<Aabb>& boxes, const std::vector<int>& kept,
                        double cell_size) {
  double entries = 0.0;
  for (const int i : kept) {
    const Aabb& b = boxes[static_cast<std::size_t>(i)];
    entries += (std::floor((b.max.x - b.min.x) / cell_size) + 2.0) *
               (std::floor((b.max.y - b.min.y) / cell_size) + 2.0);
  }
  return entries;
}

}  // namespace

int StaticIndex::ColOf(double x) const {
  const double c = std::floor((x - bounds_.min.x) / cell_size_);
  if (!(c >= 0.0)) return 0;  // below the grid, or NaN
  return static_cast<int>(std::clamp(c, 0.0, static_cast<double>(cols_ - 1)));
}

int StaticIndex::RowOf(double y) const {
  const double r = std::floor((y - bounds_.min.y) / cell_size_);
  if (!(r >= 0.0)) return 0;
  return static_cast<int>(std::clamp(r, 0.0, static_cast<double>(rows_ - 1)));
}

void StaticIndex::Build(const std::vector<Aabb>& boxes) {
  count_ = 0;
  cols_ = rows_ = 0;
  cell_start_.clear();
  values_.clear();
  // Empty polygons have inverted boxes: they overlap nothing and are left out.
  std::vector<int> kept;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Aabb& b = boxes[i];
    if (!(b.min.x <= b.max.x && b.min.y <= b.max.y)) continue;
    if (!std::isfinite(b.min.x + b.max.x + b.min.y + b.max.y)) continue;
    if (kept.empty()) {
      bounds_ = b;
    } else {
      bounds_ = Union(bounds_, b);
    }
    kept.push_back(static_cast<int>(i));
  }
  count_ = boxes.size();
  if (kept.empty()) {
    count_ = 0;
    return;
  }
  bounds_ = Expanded(bounds_, kCellMargin);
  const double width = bounds_.max.x - bounds_.min.x;
  const double height = bounds_.max.y - bounds_.min.y;
  // About one shape per cell: a query then looks at O(1) shapes per cell it crosses.
  cell_size_ = std::sqrt(width * height / static_cast<double>(kept.size()));
  cell_size_ = std::max({cell_size_, width / kMaxCellsPerAxis, height / kMaxCellsPerAxis});
  // Boxes much larger than a cell (or many coincident ones) would be entered into many cells
  // each: grow the cells until the entries stay linear in the number of boxes.
  const double max_entries = kMaxEntriesPerBox * static_cast<double>(kept.size());
  while (cell_size_ < std::max(width, height) &&
         EstimatedEntries(boxes, kept, cell_size_) > max_entries) {
    cell_size_ *= 2.0;
  }
  cols_ = std::max(1, static_cast<int>(std::ceil(width / cell_size_)));
  rows_ = std::max(1, static_cast<int>(std::ceil(height / cell_size_)));
  cols_ = std::min(cols_, kMaxCellsPerAxis);
  rows_ = std::min(rows_, kMaxCellsPerAxis);

  const std::size_t cells = static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows_);
  std::vector<std::uint32_t> counts(cells + 1, 0);
  const auto for_cells = [&](const Aabb& box, auto&& f) {
    const Aabb grown = Expanded(box, kCellMargin);
    const int c0 = ColOf(grown.min.x);
    const int c1 = ColOf(grown.max.x);
    const int r0 = RowOf(grown.min.y);
    const int r1 = RowOf(grown.max.y);
    for (int cy = r0; cy <= r1; ++cy) {
      for (int cx = c0; cx <= c1; ++cx) {
        f(static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols_) +
          static_cast<std::size_t>(cx));
      }
    }
  };
  for (const int i : kept) {
    for_cells(boxes[static_cast<std::size_t>(i)], [&](std::size_t c) { ++counts[c + 1]; });
  }
  for (std::size_t c = 0; c < cells; ++c) counts[c + 1] += counts[c];
  cell_start_ = counts;
  values_.resize(counts[cells]);
  // Values go in ascending order within each cell, as `kept` is ascending.
  for (const int i : kept) {
    for_cells(boxes[static_cast<std::size_t>(i)], [&](std::size_t c) { values_[counts[c]++] = i; });
  }
}

void StaticIndex::Candidates(const Aabb& box, std::vector<int>* out) const {
  out->clear();
  if (count_ == 0 || cols_ == 0) return;
  if (!(box.min.x <= box.max.x && box.min.y <= box.max.y)) return;
  const int c0 = ColOf(box.min.x);
  const int c1 = ColOf(box.max.x);
  const int r0 = RowOf(box.min.y);
  const int r1 = RowOf(box.max.y);
  for (int cy = r0; cy <= r1; ++cy) {
    for (int cx = c0; cx <= c1; ++cx) {
      const std::span<const int> cell = Cell(cx, cy);
      out->insert(out->end(), cell.begin(), cell.end());
    }
  }
  if (c0 != c1 || r0 != r1) {
    std::sort(out->begin(), out->end());
    out->erase(std::unique(out->begin(), out->end()), out->end());
  }
}

}  // namespace centibug::internal
