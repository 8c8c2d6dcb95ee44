// The world: static shapes, occupancy grids and moving obstacles. Only the simulator and the
// renderers read it; planners never see it (they get an Observation, see planner.h).
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "centibug/geometry.h"
#include "centibug/obstacle_motion.h"
#include "centibug/occupancy_grid.h"

namespace centibug {

/// Rays from one origin at evenly spaced angles (a range sensor's scan): beam i points at
/// heading + angle_min + i * angle_increment [rad] and directions[i] is that unit vector
/// (to rounding; the fan's angular pruning allows for far more than rounding).
struct RayFan {
  Vec2 origin;
  double heading = 0.0;          ///< [rad]
  double angle_min = 0.0;        ///< [rad] of beam 0, relative to heading
  double angle_increment = 0.0;  ///< [rad]
  double max_range = 0.0;        ///< [m]
  std::span<const Vec2> directions;
};

/// An obstacle placed at time t, in the world frame.
struct PlacedObstacle {
  int id = 0;
  Shape shape;
  bool moving = false;
};

class World {
 public:
  World();
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  /// Adds a static shape (world frame); returns its id.
  int AddStatic(Shape shape);
  /// Adds a moving obstacle: `local_shape` in the obstacle frame, placed by motion->PoseAt(t).
  int AddMoving(Shape local_shape, std::shared_ptr<const ObstacleMotion> motion);
  void AddGrid(OccupancyGrid grid);

  const std::vector<OccupancyGrid>& grids() const { return grids_; }
  std::size_t static_count() const { return static_shapes_.size(); }
  std::size_t moving_count() const { return moving_.size(); }

  /// Every obstacle present at time t (static first, then moving); grids are separate.
  std::vector<PlacedObstacle> ObstaclesAt(double t) const;

  /// Distance to the first obstacle (static, grid or moving as placed at t) along the ray.
  std::optional<double> RayCast(const Ray& ray, double t) const;

  /// The world at one time t, moving obstacles placed once: for many queries at that time
  /// (the beams of one scan). Answers exactly as the World's own queries at t. It refers to
  /// the World, which must outlive it and not change meanwhile.
  class AtTime {
   public:
    /// Same as World::RayCast(ray, t).
    std::optional<double> RayCast(const Ray& ray) const;
    /// ranges[i] = RayCast(Ray{fan.origin, fan.directions[i], fan.max_range}), or +inf for
    /// no hit [m], bit for bit; ranges.size() must equal fan.directions.size(). Cheaper than
    /// one RayCast per beam: each static shape near the origin is cast only against the
    /// beams whose angles can reach it.
    void RayCastFan(const RayFan& fan, std::span<double> ranges) const;

   private:
    friend class World;
    const World* world_ = nullptr;
    std::vector<Shape> moving_shapes_;  // present at t, in the order of moving_
    std::vector<Aabb> moving_bounds_;
  };
  AtTime At(double t) const;
  /// Whether the polygon touches anything at time t.
  bool Overlaps(const Polygon& polygon, double t) const;
  bool ContainsPoint(Vec2 p, double t) const;
  /// Distance from the polygon to the nearest obstacle at t, capped at max_distance.
  double Clearance(const Polygon& polygon, double t, double max_distance) const;
  /// Clearance to static obstacles and grids only / to moving obstacles only.
  double StaticClearance(const Polygon& polygon, double max_distance) const;
  double MovingClearance(const Polygon& polygon, double t, double max_distance) const;

  /// Continuous collision of a rigid convex polygon (`local`, in its own frame, e.g.
  /// MakeRectangle({}, length, width)) placed at `from` at t0 and at `to` at t1 [s], in
  /// between moving uniformly: position linear in time, heading turning at a constant rate
  /// the short way (by WrapAngle(to.heading - from.heading)); t1 <= t0 tests `from` at t0.
  /// Every obstacle is tested continuously with its true motion (moving ones piece by piece
  /// of ObstacleMotion::AppendPieces). Returns the id of the obstacle touched first (grids
  /// report -1 - grid index), or nullopt. Exact to a stated tolerance: nullopt means the
  /// polygon stayed farther than kGeomEps from every obstacle throughout; a hit means it came
  /// within kGeomEps + 1e-10 m of that obstacle (docs/architecture.md, "Collision check").
  std::optional<int> SweptHit(const Polygon& local, const Pose2& from, const Pose2& to, double t0,
                              double t1) const;
  bool IsMovingId(int id) const;

  /// Bounds of every static shape and grid (moving obstacles excluded).
  std::optional<Aabb> StaticBounds() const;

 private:
  struct IndexCache;  // grid index over static_bounds_, rebuilt on the first query after a change
  const IndexCache& Index() const;
  /// Nearest static or grid hit along the ray; `limited` shrinks to it.
  std::optional<double> RayCastFixed(Ray* limited) const;

  struct Moving {
    int id = 0;
    Shape local_shape;
    std::shared_ptr<const ObstacleMotion> motion;
  };
  std::vector<Shape> static_shapes_;
  std::vector<int> static_ids_;  // parallel to static_shapes_
  std::vector<Aabb> static_bounds_;
  std::vector<Moving> moving_;
  std::vector<OccupancyGrid> grids_;
  int next_id_ = 0;  // shared by static and moving obstacles, in order of addition
  std::unique_ptr<IndexCache> index_;
};

}  // namespace centibug
