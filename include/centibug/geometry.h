// Geometry kernel: plain value types and pure queries.
// Units: metres and radians, angles counter-clockwise from +x, world frame x right, y up.
#pragma once

#include <optional>
#include <variant>
#include <vector>

namespace centibug {

inline constexpr double kPi = 3.14159265358979323846;
/// Tolerance for geometric predicates on metre-scale worlds.
inline constexpr double kGeomEps = 1e-9;

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
};

constexpr Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
constexpr Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
constexpr Vec2 operator-(Vec2 a) { return {-a.x, -a.y}; }
constexpr Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
constexpr Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
constexpr Vec2 operator/(Vec2 a, double s) { return {a.x / s, a.y / s}; }
constexpr bool operator==(Vec2 a, Vec2 b) { return a.x == b.x && a.y == b.y; }

constexpr double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
/// z of the 3D cross product: > 0 when b is counter-clockwise of a.
constexpr double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
constexpr double NormSquared(Vec2 a) { return Dot(a, a); }
double Norm(Vec2 a);
double Distance(Vec2 a, Vec2 b);
/// Unit vector; the zero vector stays zero.
Vec2 Normalized(Vec2 a);
/// The unit vector of a ray direction: `a` itself when it is already unit to within
/// kUnitTolerance in its squared norm (a beam direction from the sensor's table, so no hypot
/// per cast), else Normalized(a). Every ray cast normalises through this, so the same ray
/// gives the same bits whichever caster (per beam or per fan) takes it.
inline constexpr double kUnitTolerance = 1e-14;
inline Vec2 UnitDirection(Vec2 a) {
  const double squared = NormSquared(a);
  if (squared >= 1.0 - kUnitTolerance && squared <= 1.0 + kUnitTolerance) return a;
  return Normalized(a);
}
/// a rotated by +90 degrees.
constexpr Vec2 Perp(Vec2 a) { return {-a.y, a.x}; }
Vec2 Rotated(Vec2 a, double angle_rad);
Vec2 UnitFromAngle(double angle_rad);
/// atan2 of the vector, in (-pi, pi].
double AngleOf(Vec2 a);
/// Wraps to (-pi, pi].
double WrapAngle(double angle_rad);
constexpr double DegToRad(double deg) { return deg * kPi / 180.0; }
constexpr double RadToDeg(double rad) { return rad * 180.0 / kPi; }

/// Position in metres, heading in radians CCW from +x.
struct Pose2 {
  Vec2 position;
  double heading = 0.0;
};
/// Maps a point from the pose's local frame (x forward, y left) to the world.
Vec2 TransformPoint(const Pose2& pose, Vec2 local);

struct Segment {
  Vec2 a;
  Vec2 b;
};

struct Circle {
  Vec2 center;
  double radius = 0.0;
};

/// A simple polygon, vertices counter-clockwise, no repeated closing vertex.
struct Polygon {
  std::vector<Vec2> vertices;
};

struct Aabb {
  Vec2 min;
  Vec2 max;
};

/// Obstacle geometry in the world frame.
using Shape = std::variant<Polygon, Circle>;

// --- construction -----------------------------------------------------------
/// Rectangle centred at pose.position, `length` along pose.heading, `width` across (metres,
/// both >= 0); vertices CCW starting at the rear right corner.
Polygon MakeRectangle(const Pose2& pose, double length, double width);
Polygon TransformPolygon(const Polygon& local, const Pose2& pose);
Shape TransformShape(const Shape& local, const Pose2& pose);
/// Convex hull (Andrew's monotone chain), CCW, duplicate and collinear (within kGeomEps)
/// points dropped. Fewer than 3 distinct points, or all collinear, give the 1 or 2 extremes.
Polygon ConvexHull(std::vector<Vec2> points);
/// Positive for counter-clockwise vertex order.
double SignedArea(const Polygon& polygon);
bool IsConvex(const Polygon& polygon);
/// True when no two non-adjacent edges touch and there are >= 3 vertices.
bool IsSimple(const Polygon& polygon);

// --- bounds -----------------------------------------------------------------
// An empty polygon has an inverted box (min = +inf, max = -inf) that overlaps nothing.
Aabb BoundsOf(const Polygon& polygon);
Aabb BoundsOf(const Circle& circle);
Aabb BoundsOf(const Shape& shape);
Aabb Expanded(const Aabb& box, double margin);
Aabb Union(const Aabb& a, const Aabb& b);
bool Overlaps(const Aabb& a, const Aabb& b);

// --- ray casts --------------------------------------------------------------
/// A ray from origin along a unit direction, up to max_range metres.
struct Ray {
  Vec2 origin;
  Vec2 direction;
  double max_range = 0.0;
};
/// The interval [t_enter, t_exit] of the ray's whole line (any t, ignoring max_range) inside
/// the box, by the slab test; false when the line misses it.
bool RayLineInBox(const Ray& ray, const Aabb& box, double* t_enter, double* t_exit);
/// Distance along the ray to the first contact within [0, max_range], or nullopt.
/// Grazing contact (through a vertex, tangent to a circle, along an edge) counts as a hit;
/// so does passing within kGeomEps of the shape. The direction is normalised internally, so
/// the result is in metres; a zero direction only probes the origin. An origin on the
/// segment or circle returns 0.
std::optional<double> RayCastSegment(const Ray& ray, const Segment& segment);
std::optional<double> RayCastCircle(const Ray& ray, const Circle& circle);
/// An origin inside (or on) the polygon returns 0.
std::optional<double> RayCastPolygon(const Ray& ray, const Polygon& polygon);
std::optional<double> RayCastShape(const Ray& ray, const Shape& shape);

// --- distances and containment ---------------------------------------------
Vec2 ClosestPointOnSegment(Vec2 p, const Segment& segment);
double DistancePointSegment(Vec2 p, const Segment& segment);
/// Boundary counts as inside.
bool PointInPolygon(Vec2 p, const Polygon& polygon);
/// 0 inside or on the boundary; +infinity for an empty polygon.
double DistancePointPolygon(Vec2 p, const Polygon& polygon);
double DistancePointShape(Vec2 p, const Shape& shape);
bool SegmentsIntersect(const Segment& s, const Segment& t);
double DistanceSegmentSegment(const Segment& s, const Segment& t);

// --- overlap (touching counts as overlap) -----------------------------------
// Valid for simple polygons, convex or not. "Touching" means within kGeomEps metres.
// An empty polygon overlaps nothing.
bool PolygonsOverlap(const Polygon& a, const Polygon& b);
bool PolygonCircleOverlap(const Polygon& polygon, const Circle& circle);
bool ShapeOverlapsPolygon(const Shape& shape, const Polygon& polygon);
/// 0 when they overlap; +infinity when either polygon is empty.
double DistancePolygonPolygon(const Polygon& a, const Polygon& b);
double DistancePolygonCircle(const Polygon& polygon, const Circle& circle);
double DistanceShapePolygon(const Shape& shape, const Polygon& polygon);

// --- continuous collision ---------------------------------------------------
/// Whether a convex polygon moving from `from` to `to` over one step touches `shape`.
/// Tests the convex hull of both placements: exact for a pure translation, and a superset
/// of the swept area up to the arc bulge for a small rotation (keep per-step rotation small).
/// Nothing thinner than the step can be tunnelled through.
bool SweptConvexOverlaps(const Polygon& from, const Polygon& to, const Shape& shape);

}  // namespace centibug
