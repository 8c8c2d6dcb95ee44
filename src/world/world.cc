// World queries: static shapes, grids and moving obstacles placed at time t.
#include "centibug/world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "world/beam_window.h"
#include "world/ray_filter.h"
#include "world/static_index.h"
#include "world/swept_contact.h"

namespace centibug {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Whether the ray (within [0, max_range]) meets the box, grazing included.
bool RayHitsBox(const Ray& ray, const Aabb& box) {
  double t_enter = 0.0;
  double t_exit = 0.0;
  return RayLineInBox(ray, Expanded(box, kGeomEps), &t_enter, &t_exit) && t_exit >= 0.0 &&
         t_enter <= ray.max_range;
}

bool BoxesTouch(const Aabb& a, const Aabb& b) { return Overlaps(Expanded(a, kGeomEps), b); }

double BoxGap(const Aabb& a, const Aabb& b) {
  const double dx = std::max({0.0, a.min.x - b.max.x, b.min.x - a.max.x});
  const double dy = std::max({0.0, a.min.y - b.max.y, b.min.y - a.max.y});
  return std::hypot(dx, dy);
}

bool ShapeContainsPoint(const Shape& shape, Vec2 p) {
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    return Distance(p, circle->center) <= circle->radius + kGeomEps;
  }
  return PointInPolygon(p, std::get<Polygon>(shape));
}

// Farthest point of a local shape from its frame origin: bounds the shape under any rotation.
double ReachFromOrigin(const Shape& local) {
  if (const auto* circle = std::get_if<Circle>(&local)) {
    return Norm(circle->center) + circle->radius;
  }
  double reach = 0.0;
  for (const Vec2& v : std::get<Polygon>(local).vertices) reach = std::max(reach, Norm(v));
  return reach;
}

// Whether the shape comes within margin (+ kGeomEps) of the convex hull; margin 0 is the
// overlap test itself (touching within kGeomEps).
bool ShapeWithin(const Shape& shape, const Polygon& hull, double margin) {
  if (!(margin > 0.0)) return ShapeOverlapsPolygon(shape, hull);
  return DistanceShapePolygon(shape, hull) <= margin + kGeomEps;
}

bool GridWithin(const OccupancyGrid& grid, const Polygon& hull, double margin) {
  if (!(margin > 0.0)) return grid.Overlaps(hull);
  const double reach = margin + kGeomEps;
  return grid.Distance(hull, 2.0 * reach) <= reach;
}

// Candidate lists reused across queries on this thread (queries never nest).
std::vector<int>& Scratch() {
  thread_local std::vector<int> scratch;
  return scratch;
}

// Motion pieces of one moving obstacle over one SweptHit (reused, as Scratch).
std::vector<MotionPiece>& Pieces() {
  thread_local std::vector<MotionPiece> pieces;
  return pieces;
}

// A candidate must beat the best hit by more than rounding to matter; cells entered beyond
// best + this cannot hold a nearer hit.
constexpr double kRaySlack = 1e-6;
// Bounding circles of the static shapes are grown by this much [m] when a ray fan picks the
// beams that can reach them (far above kGeomEps and rounding).
constexpr double kFanMargin = 1e-6;

// A circle holding `shape` (whose box is `box`), grown by kFanMargin: the smaller of the
// box's circumcircle and the circle about the mean of the vertices through the farthest one
// (a rotated rectangle's box circle is up to 41% wider, and each beam it adds costs an entry
// bound). Either holds the shape, so a beam that misses it misses the shape by more than
// the exact casts' grazing tolerance.
Circle FanCircle(const Shape& shape, const Aabb& box) {
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    return Circle{circle->center, circle->radius + kFanMargin};
  }
  Circle best{0.5 * (box.min + box.max), 0.5 * std::sqrt(NormSquared(box.max - box.min))};
  const std::vector<Vec2>& vertices = std::get<Polygon>(shape).vertices;
  if (!vertices.empty()) {
    Vec2 centre{};
    for (const Vec2& v : vertices) centre = centre + v;
    centre = centre / static_cast<double>(vertices.size());
    double radius2 = 0.0;
    for (const Vec2& v : vertices) radius2 = std::max(radius2, NormSquared(v - centre));
    const double radius = std::sqrt(radius2);
    if (radius < best.radius) best = Circle{centre, radius};
  }
  return Circle{best.center, best.radius + kFanMargin};
}

}  // namespace

// Built lazily so that adding N shapes costs one build, and guarded so that concurrent
// readers of one const World (parallel runs) build it once.
struct World::IndexCache {
  std::mutex mutex;
  std::atomic<bool> valid{false};
  internal::StaticIndex index;
  internal::RayFilters filters;
  // Per static shape, a circle holding it grown by kFanMargin: the beams a fan casts at it.
  std::vector<Circle> fan_circles;
};

World::World() : index_(std::make_unique<IndexCache>()) {}
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

const World::IndexCache& World::Index() const {
  static const IndexCache kEmpty;  // a moved-from World has no cache and no shapes
  if (!index_) return kEmpty;
  if (!index_->valid.load(std::memory_order_acquire)) {
    const std::lock_guard<std::mutex> lock(index_->mutex);
    if (!index_->valid.load(std::memory_order_relaxed)) {
      index_->index.Build(static_bounds_);
      index_->filters.Build(static_shapes_);
      index_->fan_circles.clear();
      for (std::size_t i = 0; i < static_shapes_.size(); ++i) {
        index_->fan_circles.push_back(FanCircle(static_shapes_[i], static_bounds_[i]));
      }
      index_->valid.store(true, std::memory_order_release);
    }
  }
  return *index_;
}

namespace {

bool IsFinitePoint(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }

bool IsFiniteShape(const Shape& shape) {
  if (const auto* circle = std::get_if<Circle>(&shape)) {
    return IsFinitePoint(circle->center) && std::isfinite(circle->radius);
  }
  const auto& polygon = std::get<Polygon>(shape);
  return std::all_of(polygon.vertices.begin(), polygon.vertices.end(), IsFinitePoint);
}

// Loaders keep every number finite and in range; a shape that still is not finite is a bug
// upstream, and leaving it out of the index would make an obstacle silently vanish.
void RequireFinite(const Shape& shape, const char* where) {
  if (!IsFiniteShape(shape)) {
    throw std::logic_error(std::string("internal error: World::") + where +
                           ": a shape with non-finite coordinates");
  }
}

}  // namespace

int World::AddStatic(Shape shape) {
  RequireFinite(shape, "AddStatic");
  const int id = next_id_++;
  if (!index_) index_ = std::make_unique<IndexCache>();
  index_->valid.store(false, std::memory_order_relaxed);
  static_bounds_.push_back(BoundsOf(shape));
  static_shapes_.push_back(std::move(shape));
  static_ids_.push_back(id);
  return id;
}

int World::AddMoving(Shape local_shape, std::shared_ptr<const ObstacleMotion> motion) {
  RequireFinite(local_shape, "AddMoving");
  const int id = next_id_++;
  moving_.push_back(Moving{id, std::move(local_shape), std::move(motion)});
  return id;
}

void World::AddGrid(OccupancyGrid grid) { grids_.push_back(std::move(grid)); }

std::vector<PlacedObstacle> World::ObstaclesAt(double t) const {
  std::vector<PlacedObstacle> out;
  out.reserve(static_shapes_.size() + moving_.size());
  for (std::size_t i = 0; i < static_shapes_.size(); ++i) {
    out.push_back(PlacedObstacle{static_ids_[i], static_shapes_[i], false});
  }
  for (const Moving& m : moving_) {
    if (const std::optional<Pose2> pose = m.motion->PoseAt(t)) {
      out.push_back(PlacedObstacle{m.id, TransformShape(m.local_shape, *pose), true});
    }
  }
  return out;
}

std::optional<double> World::RayCastFixed(Ray* limited) const {
  std::optional<double> best;
  const auto consider = [&](std::optional<double> hit) {
    if (hit && (!best || *hit < *best)) {
      best = hit;
      limited->max_range = *hit;
    }
  };
  // The nearest hit is the minimum over shapes whatever the order they are tested in, so
  // walking the grid cells nearest first and stopping past the best hit gives the answer of
  // a test of every shape.
  // The walk and the filter only need a direction within rounding of unit length; the
  // exact cast needs UnitDirection(direction) itself, computed only if a shape gets that far.
  Ray walk = *limited;
  const double length2 = NormSquared(walk.direction);
  if (!(std::abs(length2 - 1.0) < 1e-12)) walk.direction = Normalized(walk.direction);
  std::optional<Vec2> exact_direction;
  const IndexCache& cache = Index();
  // Shapes of one cell that the cheap filter cannot rule out, by their entry bound.
  thread_local std::vector<std::pair<double, int>> near;
  int last = -1;  // a shape spanning consecutive cells is looked at once per run of cells
  cache.index.WalkRay(walk, [&](std::span<const int> cell, double t_enter) {
    const double reach = best ? *best + kRaySlack : walk.max_range + kRaySlack;
    if (t_enter > reach) return false;
    near.clear();
    for (const int i : cell) {
      if (i == last) continue;
      last = i;
      const internal::RayFilters::Bound bound =
          cache.filters.EntryBound(static_cast<std::size_t>(i), walk.origin, walk.direction, reach);
      // Negative values mark shapes for the fast exact cast.
      if (bound.t <= reach) near.emplace_back(bound.t, bound.origin_clear ? -1 - i : i);
    }
    if (near.size() > 1) std::sort(near.begin(), near.end());
    for (const auto& [bound, tagged] : near) {
      if (best && bound > *best + kRaySlack) break;
      const bool clear = tagged < 0;
      const std::size_t k = static_cast<std::size_t>(clear ? -1 - tagged : tagged);
      if (!RayHitsBox(*limited, static_bounds_[k])) continue;
      if (clear) {
        if (!exact_direction) exact_direction = UnitDirection(limited->direction);
        double t = 0.0;
        if (cache.filters.ConvexRayCast(k, std::get<Polygon>(static_shapes_[k]), *limited,
                                        *exact_direction, &t)) {
          consider(t);
        }
      } else {
        consider(RayCastShape(*limited, static_shapes_[k]));
      }
    }
    return true;
  });
  for (const OccupancyGrid& grid : grids_) consider(grid.RayCast(*limited));
  return best;
}

std::optional<double> World::RayCast(const Ray& ray, double t) const {
  Ray limited = ray;  // shrinks to the nearest hit so far, to prune the rest
  std::optional<double> best = RayCastFixed(&limited);
  for (const Moving& m : moving_) {
    if (const std::optional<Pose2> pose = m.motion->PoseAt(t)) {
      const Shape shape = TransformShape(m.local_shape, *pose);
      if (RayHitsBox(limited, BoundsOf(shape))) {
        const std::optional<double> hit = RayCastShape(limited, shape);
        if (hit && (!best || *hit < *best)) {
          best = hit;
          limited.max_range = *hit;
        }
      }
    }
  }
  return best;
}

World::AtTime World::At(double t) const {
  AtTime at;
  at.world_ = this;
  for (const Moving& m : moving_) {
    if (const std::optional<Pose2> pose = m.motion->PoseAt(t)) {
      at.moving_shapes_.push_back(TransformShape(m.local_shape, *pose));
      at.moving_bounds_.push_back(BoundsOf(at.moving_shapes_.back()));
    }
  }
  return at;
}

std::optional<double> World::AtTime::RayCast(const Ray& ray) const {
  Ray limited = ray;
  std::optional<double> best = world_->RayCastFixed(&limited);
  for (std::size_t i = 0; i < moving_shapes_.size(); ++i) {
    if (!RayHitsBox(limited, moving_bounds_[i])) continue;
    const std::optional<double> hit = RayCastShape(limited, moving_shapes_[i]);
    if (hit && (!best || *hit < *best)) {
      best = hit;
      limited.max_range = *hit;
    }
  }
  return best;
}

void World::AtTime::RayCastFan(const RayFan& fan, std::span<double> ranges) const {
  const std::size_t n = fan.directions.size();
  if (ranges.size() != n) throw std::invalid_argument("RayCastFan: ranges.size() != beams");
  const World& world = *world_;
  const Vec2 o = fan.origin;
  const auto per_beam = [&] {
    for (std::size_t i = 0; i < n; ++i) {
      const std::optional<double> hit = RayCast(Ray{o, fan.directions[i], fan.max_range});
      ranges[i] = hit ? *hit : kInf;
    }
  };
  const bool regular = n > 0 && std::isfinite(fan.max_range) && fan.max_range >= 0.0 &&
                       fan.angle_increment > 0.0 && std::isfinite(fan.angle_increment) &&
                       std::isfinite(fan.heading + fan.angle_min + o.x + o.y);
  if (!regular) return per_beam();
  const IndexCache& cache = world.Index();
  std::vector<int>& candidates = Scratch();
  cache.index.Candidates(Expanded(Aabb{o, o}, fan.max_range + kRaySlack), &candidates);
  // Many shapes in reach (a long range in a dense world): the per-beam grid walk, which
  // stops at each beam's first hit, looks at fewer of them.
  if (candidates.size() > 2 * n + 16) return per_beam();

  std::fill(ranges.begin(), ranges.end(), kInf);
  // Per static shape near the origin, the beams whose angle can reach its bounding circle.
  struct Target {
    double near;  // [m] no contact nearer than this
    int shape;
    int first_beam;
    int last_beam;
    Vec2 centre;    // of the shape's fan circle, from the origin
    double radius;  // of that circle
  };
  thread_local std::vector<Target> targets;
  targets.clear();
  const int last = static_cast<int>(n) - 1;
  for (const int c : candidates) {
    const Circle& circle = cache.fan_circles[static_cast<std::size_t>(c)];
    const Vec2 v = circle.center - o;
    const double radius = circle.radius;
    const double dist = std::sqrt(NormSquared(v));
    if (dist - radius > fan.max_range + kRaySlack) continue;
    if (dist <= radius) {
      targets.push_back(Target{0.0, c, 0, last, v, radius});
      continue;
    }
    internal::ForBeamsReachingDisc(
        v, dist, radius, fan.heading, fan.angle_min, fan.angle_increment, last,
        [&](int first, int final_beam) {
          targets.push_back(Target{dist - radius, c, first, final_beam, v, radius});
        });
  }
  // Nearest first, so that farther shapes mostly fail the entry bound against the best hit.
  std::sort(targets.begin(), targets.end(), [](const Target& a, const Target& b) {
    return a.near != b.near ? a.near < b.near : a.shape < b.shape;
  });
  for (const Target& target : targets) {
    const std::size_t k = static_cast<std::size_t>(target.shape);
    const Shape& shape = world.static_shapes_[k];
    for (int b = target.first_beam; b <= target.last_beam; ++b) {
      const std::size_t i = static_cast<std::size_t>(b);
      double& best = ranges[i];
      const bool has_best = best != kInf;
      if (has_best && target.near > best + kRaySlack) continue;
      const Vec2 d = fan.directions[i];
      // The beam's line passes the fan circle by more than its radius (d is unit to 1e-14):
      // it misses the shape, and the entry bound's divisions are not needed to say so.
      if (std::abs(Cross(d, target.centre)) > target.radius) continue;
      const double reach = (has_best ? best : fan.max_range) + kRaySlack;
      const internal::RayFilters::Bound bound = cache.filters.EntryBound(k, o, d, reach);
      if (!(bound.t <= reach)) continue;
      // Limited to the best hit so far, as RayCastFixed does (the minimum is the same).
      const Ray ray{o, d, has_best ? best : fan.max_range};
      if (bound.origin_clear) {
        double t = 0.0;
        if (cache.filters.ConvexRayCast(k, std::get<Polygon>(shape), ray, UnitDirection(d), &t) &&
            t < best) {
          best = t;
        }
      } else {
        const std::optional<double> hit = RayCastShape(ray, shape);
        if (hit && *hit < best) best = *hit;
      }
    }
  }
  if (world.grids_.empty() && moving_shapes_.empty()) return;
  for (std::size_t i = 0; i < n; ++i) {
    double& best = ranges[i];
    Ray limited{o, fan.directions[i], best != kInf ? best : fan.max_range};
    const auto consider = [&](std::optional<double> hit) {
      if (hit && *hit < best) {
        best = *hit;
        limited.max_range = *hit;
      }
    };
    for (const OccupancyGrid& grid : world.grids_) consider(grid.RayCast(limited));
    for (std::size_t m = 0; m < moving_shapes_.size(); ++m) {
      if (!RayHitsBox(limited, moving_bounds_[m])) continue;
      consider(RayCastShape(limited, moving_shapes_[m]));
    }
  }
}

bool World::Overlaps(const Polygon& polygon, double t) const {
  if (polygon.vertices.empty()) return false;
  const Aabb box = BoundsOf(polygon);
  std::vector<int>& candidates = Scratch();
  Index().index.Candidates(Expanded(box, kGeomEps), &candidates);
  for (const int c : candidates) {
    const std::size_t i = static_cast<std::size_t>(c);
    if (BoxesTouch(box, static_bounds_[i]) && ShapeOverlapsPolygon(static_shapes_[i], polygon)) {
      return true;
    }
  }
  for (const OccupancyGrid& grid : grids_) {
    if (grid.Overlaps(polygon)) return true;
  }
  for (const Moving& m : moving_) {
    if (const std::optional<Pose2> pose = m.motion->PoseAt(t)) {
      const Shape shape = TransformShape(m.local_shape, *pose);
      if (BoxesTouch(box, BoundsOf(shape)) && ShapeOverlapsPolygon(shape, polygon)) return true;
    }
  }
  return false;
}

bool World::ContainsPoint(Vec2 p, double t) const {
  const Aabb box{p, p};
  std::vector<int>& candidates = Scratch();
  Index().index.Candidates(Expanded(box, kGeomEps), &candidates);
  for (const int c : candidates) {
    const std::size_t i = static_cast<std::size_t>(c);
    if (BoxesTouch(box, static_bounds_[i]) && ShapeContainsPoint(static_shapes_[i], p)) {
      return true;
    }
  }
  for (const OccupancyGrid& grid : grids_) {
    if (grid.ContainsPoint(p)) return true;
  }
  for (const Moving& m : moving_) {
    if (const std::optional<Pose2> pose = m.motion->PoseAt(t)) {
      if (ShapeContainsPoint(TransformShape(m.local_shape, *pose), p)) return true;
    }
  }
  return false;
}

double World::StaticClearance(const Polygon& polygon, double max_distance) const {
  if (polygon.vertices.empty()) return max_distance;
  double best = max_distance;
  const Aabb box = BoundsOf(polygon);
  // Rings of growing reach: a shape nearer than `best` has its box within `best` of the
  // polygon's box, so once best <= reach the shapes outside the reach cannot matter.
  const internal::StaticIndex& index = Index().index;
  std::vector<int>& candidates = Scratch();
  std::vector<int> tested;
  double reach = 0.5;
  while (best > 0.0 && index.size() > 0) {
    reach = std::min(reach, max_distance);
    index.Candidates(Expanded(box, reach + kRaySlack), &candidates);
    for (const int c : candidates) {
      if (best <= 0.0) break;
      if (std::binary_search(tested.begin(), tested.end(), c)) continue;
      const std::size_t i = static_cast<std::size_t>(c);
      if (BoxGap(box, static_bounds_[i]) >= best) continue;
      best = std::min(best, DistanceShapePolygon(static_shapes_[i], polygon));
    }
    if (best <= reach || reach >= max_distance) break;
    tested.swap(candidates);  // sorted: every shape within this reach is done
    reach = std::min(std::max(2.0 * reach, best), max_distance);
  }
  for (std::size_t i = 0; i < grids_.size() && best > 0.0; ++i) {
    best = std::min(best, grids_[i].Distance(polygon, best));
  }
  return std::max(best, 0.0);
}

double World::MovingClearance(const Polygon& polygon, double t, double max_distance) const {
  if (polygon.vertices.empty()) return max_distance;
  double best = max_distance;
  const Aabb box = BoundsOf(polygon);
  for (const Moving& m : moving_) {
    if (best <= 0.0) break;
    if (const std::optional<Pose2> pose = m.motion->PoseAt(t)) {
      const Shape shape = TransformShape(m.local_shape, *pose);
      if (BoxGap(box, BoundsOf(shape)) >= best) continue;
      best = std::min(best, DistanceShapePolygon(shape, polygon));
    }
  }
  return std::max(best, 0.0);
}

double World::Clearance(const Polygon& polygon, double t, double max_distance) const {
  const double static_clearance = StaticClearance(polygon, max_distance);
  return MovingClearance(polygon, t, std::min(static_clearance, max_distance));
}

std::optional<int> World::SweptHit(const Polygon& local, const Pose2& from, const Pose2& to,
                                   double t0, double t1) const {
  if (local.vertices.empty()) return std::nullopt;
  using internal::FirstContact;
  using internal::RelativeSweep;
  using internal::UniformPose;
  t1 = std::max(t1, t0);
  const UniformPose robot = internal::UniformBetween(from, to, t0, t1);
  // Static shapes and grids: the robot seen from the world frame.
  const RelativeSweep sweep(local, robot, UniformPose{t0, Pose2{}, {}, 0.0});
  const Polygon hull = internal::HullOfBoth(sweep.At(t0), sweep.At(t1));
  const double bulge = sweep.Bulge(t0, t1);
  const Aabb swept_box = Expanded(BoundsOf(hull), bulge);

  // The obstacle with the earliest contact wins; ties go to the one tested first (static,
  // then grids, then moving), so the result is deterministic.
  std::optional<int> hit_id;
  double hit_time = kInf;
  const auto record = [&](int id, std::optional<double> time) {
    if (time && *time < hit_time) {
      hit_time = *time;
      hit_id = id;
    }
  };

  std::vector<int>& candidates = Scratch();
  Index().index.Candidates(Expanded(swept_box, kGeomEps), &candidates);
  for (const int c : candidates) {  // ascending, as a scan of every shape would test them
    const std::size_t i = static_cast<std::size_t>(c);
    if (!BoxesTouch(swept_box, static_bounds_[i])) continue;
    const Shape& shape = static_shapes_[i];
    const auto within = [&](const Polygon& h, double margin) {
      return ShapeWithin(shape, h, margin);
    };
    if (!within(hull, bulge)) continue;
    record(static_ids_[i],
           FirstContact(
               sweep, t0, t1, hit_time,
               [&](const Polygon& p) { return ShapeOverlapsPolygon(shape, p); }, within));
  }
  for (std::size_t g = 0; g < grids_.size(); ++g) {
    const OccupancyGrid& grid = grids_[g];
    const auto within = [&](const Polygon& h, double margin) {
      return GridWithin(grid, h, margin);
    };
    if (!within(hull, bulge)) continue;
    record(
        -1 - static_cast<int>(g),
        FirstContact(
            sweep, t0, t1, hit_time, [&](const Polygon& p) { return grid.Overlaps(p); }, within));
  }

  // Moving obstacles, one motion piece at a time: within a piece the obstacle moves
  // uniformly, so in its frame the robot makes a smooth rigid motion and the same exact test
  // applies; a jump of heading or velocity falls between two pieces.
  std::vector<MotionPiece>& pieces = Pieces();
  for (const Moving& m : moving_) {
    pieces.clear();
    m.motion->AppendPieces(t0, t1, &pieces);
    const double reach = ReachFromOrigin(m.local_shape);
    for (const MotionPiece& piece : pieces) {
      if (piece.t0 >= hit_time) break;  // cannot beat the earliest contact found so far
      if (!piece.present) continue;
      const UniformPose frame{piece.t0, piece.start, piece.velocity, piece.turn_rate};
      // Cheap rejection: the obstacle stays within its reach of its origin, which runs along
      // a segment during the piece.
      const Vec2 o0 = piece.start.position;
      const Vec2 o1 = frame.At(piece.t1).position;
      const Aabb around = Expanded(Aabb{{std::min(o0.x, o1.x), std::min(o0.y, o1.y)},
                                        {std::max(o0.x, o1.x), std::max(o0.y, o1.y)}},
                                   reach + piece.slack);
      if (!BoxesTouch(swept_box, around)) continue;
      // An envelope piece stands for the obstacle anywhere within slack of its origin.
      const Shape envelope = Circle{{0.0, 0.0}, reach + piece.slack};
      const Shape& shape = piece.slack > 0.0 ? envelope : m.local_shape;
      const RelativeSweep relative(local, robot, frame);
      record(m.id,
             FirstContact(
                 relative, piece.t0, piece.t1, hit_time,
                 [&](const Polygon& p) { return ShapeOverlapsPolygon(shape, p); },
                 [&](const Polygon& h, double margin) { return ShapeWithin(shape, h, margin); }));
    }
  }
  return hit_id;
}

bool World::IsMovingId(int id) const {
  return std::any_of(moving_.begin(), moving_.end(), [id](const Moving& m) { return m.id == id; });
}

std::optional<Aabb> World::StaticBounds() const {
  std::optional<Aabb> bounds;
  const auto add = [&](const Aabb& box) { bounds = bounds ? Union(*bounds, box) : box; };
  for (const Aabb& box : static_bounds_) add(box);
  for (const OccupancyGrid& grid : grids_) add(grid.Bounds());
  return bounds;
}

}  // namespace centibug
