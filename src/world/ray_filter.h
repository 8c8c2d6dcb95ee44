// A cheap, conservative ray test per static shape: a lower bound on where a ray can first
// touch the shape, or "cannot touch it". The exact ray cast (core's RayCastShape, with its
// kGeomEps grazing rule) then runs only on the few shapes this does not rule out, nearest
// first, so the answers stay those of the exact test while most shapes cost a few flops.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "centibug/geometry.h"

namespace centibug::internal {

class RayFilters {
 public:
  void Build(const std::vector<Shape>& shapes);

  struct Bound {
    double t = 0.0;  ///< [m] no contact before this; > limit when there is none at all
    /// The origin is outside the grown convex polygon, so the fast exact cast applies.
    bool origin_clear = false;
  };
  /// Where a ray (origin o, unit direction d) could first touch shape i within the exact
  /// test's tolerance, up to `limit` [m].
  Bound EntryBound(std::size_t i, Vec2 o, Vec2 d, double limit) const;

  /// RayCastPolygon(ray, polygon) for shape i, a convex polygon whose Bound had
  /// origin_clear; `d` must be UnitDirection(ray.direction). The same operations as core's
  /// RayCastSegment per edge (bit-identical results, checked by spatial_index_test), minus
  /// the tests an origin away from the polygon makes moot, and with the edge lengths kept.
  /// True with the distance in *t where RayCastPolygon has one (a bool and an out value, not
  /// std::optional: returning the optional stalled on store forwarding, ~1/5 of this call).
  bool ConvexRayCast(std::size_t i, const Polygon& polygon, const Ray& ray, Vec2 d,
                     double* t) const;

 private:
  enum class Kind : std::uint8_t { kBoxOnly, kConvex, kCircle };
  struct Entry {
    std::uint32_t first = 0;  // into planes_ (kConvex) or circles_ (kCircle)
    std::uint32_t count = 0;
    Kind kind = Kind::kBoxOnly;
  };
  struct Plane {  // inside (grown by the margin): n . x <= c
    double nx, ny, c;
    double u_tolerance;  // kGeomEps / Norm(edge), as RayCastSegment computes it per cast
  };
  std::vector<Entry> entries_;
  std::vector<Plane> planes_;
  std::vector<Circle> circles_;  // radius grown by the margin
};

}  // namespace centibug::internal
