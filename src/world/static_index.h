// A uniform grid over the bounding boxes of the world's static shapes, so that a ray, a box
// or a distance query touches only the shapes near it instead of all of them.
//
// The index only narrows the candidates; every caller still runs its exact test on them, in
// the same order or with an order-independent reduction, so results are bit-identical to a
// scan over every shape (tests/spatial_index_test.cc checks that against brute force).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "centibug/geometry.h"

namespace centibug::internal {

class StaticIndex {
 public:
  /// Indexes boxes[i] under the value i. Replaces any previous contents.
  void Build(const std::vector<Aabb>& boxes);
  std::size_t size() const { return count_; }
  /// (box, cell) entries held: linear in size() whatever the boxes (tests check it).
  std::size_t entries() const { return values_.size(); }

  /// Every indexed value whose box may overlap `box`, ascending, each once.
  void Candidates(const Aabb& box, std::vector<int>* out) const;

  /// Walks the cells the ray crosses within [0, max_range], nearest first, calling
  /// visit(values, t_enter) per cell, t_enter [m] being where the ray enters the cell.
  /// A value may appear in several cells. Stops when visit returns false.
  template <typename Visit>
  void WalkRay(const Ray& ray, Visit&& visit) const;

 private:
  std::span<const int> Cell(int cx, int cy) const;
  int ColOf(double x) const;
  int RowOf(double y) const;

  std::size_t count_ = 0;
  Aabb bounds_{};
  double cell_size_ = 1.0;
  int cols_ = 0;
  int rows_ = 0;
  std::vector<std::uint32_t> cell_start_;  // CSR: values of cell c are [start[c], start[c+1])
  std::vector<int> values_;
};

// --- implementation ---------------------------------------------------------

inline std::span<const int> StaticIndex::Cell(int cx, int cy) const {
  const std::size_t c =
      static_cast<std::size_t>(cy) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(cx);
  return {values_.data() + cell_start_[c], values_.data() + cell_start_[c + 1]};
}

template <typename Visit>
void StaticIndex::WalkRay(const Ray& ray, Visit&& visit) const {
  if (count_ == 0) return;
  double t_enter = 0.0;
  double t_exit = 0.0;
  if (!RayLineInBox(ray, bounds_, &t_enter, &t_exit)) return;
  t_enter = std::max(t_enter, 0.0);
  t_exit = std::min(t_exit, ray.max_range);
  if (t_enter > t_exit) return;
  const Vec2 d = ray.direction;
  const Vec2 start = ray.origin + d * t_enter;
  int cx = ColOf(start.x);
  int cy = RowOf(start.y);
  const int step_x = d.x > 0.0 ? 1 : (d.x < 0.0 ? -1 : 0);
  const int step_y = d.y > 0.0 ? 1 : (d.y < 0.0 ? -1 : 0);
  constexpr double kNever = 1e300;
  // Ray distance at which the next vertical / horizontal cell boundary is crossed.
  const auto next_x = [&](int col) {
    if (step_x == 0) return kNever;
    const double edge = bounds_.min.x + (step_x > 0 ? col + 1 : col) * cell_size_;
    return (edge - ray.origin.x) / d.x;
  };
  const auto next_y = [&](int row) {
    if (step_y == 0) return kNever;
    const double edge = bounds_.min.y + (step_y > 0 ? row + 1 : row) * cell_size_;
    return (edge - ray.origin.y) / d.y;
  };
  double t_next_x = next_x(cx);
  double t_next_y = next_y(cy);
  double t_cell = t_enter;
  for (;;) {
    if (!visit(Cell(cx, cy), t_cell)) return;
    if (t_next_x <= t_next_y) {
      t_cell = t_next_x;
      cx += step_x;
      t_next_x = next_x(cx);
    } else {
      t_cell = t_next_y;
      cy += step_y;
      t_next_y = next_y(cy);
    }
    if (t_cell > t_exit || cx < 0 || cy < 0 || cx >= cols_ || cy >= rows_) return;
  }
}

}  // namespace centibug::internal
