// Tests for the geometry kernel, with emphasis on grazing and degenerate cases.
#include "centibug/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

#include "centibug/random.h"
#include "core/convexity.h"

namespace centibug {
namespace {

constexpr double kTol = 1e-9;

Polygon Box(double x0, double y0, double x1, double y1) {
  return Polygon{{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
}

// U shape: outer [0,3]x[0,3] with the notch [1,2]x[1,3] cut out of the top.
Polygon UShape() {
  return Polygon{{{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}};
}

Ray MakeRay(Vec2 origin, Vec2 direction, double max_range) {
  return Ray{origin, Normalized(direction), max_range};
}

// --- vectors and angles -------------------------------------------------------

TEST(AngleTest, WrapAngleLandsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(WrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), kPi);
  EXPECT_NEAR(WrapAngle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(2.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(WrapAngle(-0.25), -0.25, 1e-15);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = WrapAngle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, 2.0 * kPi), 0.0, 1e-12);
  }
}

TEST(AngleTest, AngleOfExcludesMinusPi) {
  EXPECT_DOUBLE_EQ(AngleOf({-1.0, -0.0}), kPi);
  EXPECT_DOUBLE_EQ(AngleOf({-1.0, 0.0}), kPi);
  EXPECT_DOUBLE_EQ(AngleOf({0.0, 1.0}), 0.5 * kPi);
  EXPECT_DOUBLE_EQ(AngleOf({0.0, 0.0}), 0.0);
}

TEST(VecTest, NormalizedAndTransforms) {
  EXPECT_EQ(Normalized(Vec2{}), Vec2{});
  EXPECT_NEAR(Norm(Normalized({3.0, 4.0})), 1.0, 1e-15);
  const Vec2 r = Rotated({1.0, 0.0}, 0.5 * kPi);
  EXPECT_NEAR(r.x, 0.0, 1e-15);
  EXPECT_NEAR(r.y, 1.0, 1e-15);
  const Vec2 p = TransformPoint(Pose2{{1.0, 2.0}, 0.5 * kPi}, {1.0, 0.0});
  EXPECT_NEAR(p.x, 1.0, 1e-15);
  EXPECT_NEAR(p.y, 3.0, 1e-15);
}

// --- construction -------------------------------------------------------------

TEST(ConstructionTest, RectangleIsCcwWithExpectedArea) {
  const Polygon rect = MakeRectangle(Pose2{{5.0, -1.0}, 0.3}, 2.0, 0.5);
  ASSERT_EQ(rect.vertices.size(), 4u);
  EXPECT_NEAR(SignedArea(rect), 1.0, 1e-12);
  EXPECT_TRUE(IsConvex(rect));
  EXPECT_TRUE(IsSimple(rect));
  // Length runs along the heading.
  const Vec2 front_mid = 0.5 * (rect.vertices[1] + rect.vertices[2]);
  EXPECT_NEAR(Distance(front_mid, {5.0 + std::cos(0.3), -1.0 + std::sin(0.3)}), 0.0, 1e-12);
}

TEST(ConstructionTest, TransformShapeMovesCircleCentre) {
  const Shape s = TransformShape(Circle{{1.0, 0.0}, 0.4}, Pose2{{0.0, 0.0}, kPi});
  const Circle& c = std::get<Circle>(s);
  EXPECT_NEAR(c.center.x, -1.0, 1e-15);
  EXPECT_NEAR(c.center.y, 0.0, 1e-15);
  EXPECT_EQ(c.radius, 0.4);
}

TEST(HullTest, CollinearPointsGiveTheTwoExtremes) {
  const Polygon hull = ConvexHull({{2, 2}, {0, 0}, {3, 3}, {1, 1}, {1.5, 1.5}});
  ASSERT_EQ(hull.vertices.size(), 2u);
  EXPECT_EQ(hull.vertices[0], (Vec2{0, 0}));
  EXPECT_EQ(hull.vertices[1], (Vec2{3, 3}));
}

TEST(HullTest, DropsInteriorDuplicateAndEdgePoints) {
  const Polygon hull = ConvexHull(
      {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}, {1, 1}, {0, 0}, {2, 2}});
  ASSERT_EQ(hull.vertices.size(), 4u);
  EXPECT_NEAR(SignedArea(hull), 4.0, 1e-12);  // positive: CCW
  EXPECT_TRUE(IsConvex(hull));
}

TEST(HullTest, NearlyCollinearRotatedEdgePointIsDropped) {
  // Midpoints of a rotated square's edges are collinear only up to rounding.
  const Polygon square = MakeRectangle(Pose2{{0.3, 0.7}, 0.4}, 1.0, 1.0);
  std::vector<Vec2> points = square.vertices;
  for (std::size_t i = 0; i < 4; ++i) {
    points.push_back(0.5 * (square.vertices[i] + square.vertices[(i + 1) % 4]));
  }
  const Polygon hull = ConvexHull(points);
  EXPECT_EQ(hull.vertices.size(), 4u);
  EXPECT_NEAR(SignedArea(hull), 1.0, 1e-12);
}

TEST(HullTest, OneAndTwoPoints) {
  EXPECT_EQ(ConvexHull({}).vertices.size(), 0u);
  EXPECT_EQ(ConvexHull({{1, 2}}).vertices.size(), 1u);
  EXPECT_EQ(ConvexHull({{1, 2}, {1, 2}}).vertices.size(), 1u);
  const Polygon two = ConvexHull({{3, 0}, {1, 2}});
  ASSERT_EQ(two.vertices.size(), 2u);
  EXPECT_EQ(two.vertices[0], (Vec2{1, 2}));
}

TEST(ShapePredicateTest, ConvexityShortcutAgreesWithTheTurningTest) {
  Rng rng(2026);
  int convex = 0;
  int tried = 0;
  for (int trial = 0; trial < 200000; ++trial) {
    // Triangles and quadrilaterals of every kind: random, rectangles (either order),
    // darts, bowties, nearly collinear corners, repeated and tiny or huge ones.
    const int n = 3 + trial % 2;
    const double scale = trial % 97 == 0 ? 1e-35 : trial % 89 == 0 ? 1e35 : 1.0;
    Polygon polygon;
    const int kind = (trial / 2) % 5;
    for (int k = 0; k < n; ++k) {
      Vec2 v{rng.Uniform(-1.0, 1.0), rng.Uniform(-1.0, 1.0)};
      if (kind == 1) v = UnitFromAngle(((trial / 10) % 2 == 0 ? -1.0 : 1.0) * k * 2.0 * kPi / n);
      if (kind == 2 && k == n - 1) {  // nearly on the line of the first two vertices
        const Vec2 a = polygon.vertices[0];
        const Vec2 b = polygon.vertices[1];
        v = a + rng.Uniform(-0.5, 1.5) * (b - a) +
            rng.Uniform(-3.0, 3.0) * kGeomEps * Perp(b - a);
      }
      if (kind == 3 && k == n - 1) v = polygon.vertices[0];  // repeated vertex
      polygon.vertices.push_back(scale * v);
    }
    if (kind == 4) polygon = MakeRectangle(Pose2{{rng.Uniform(-5.0, 5.0), 0.0},
                                                 rng.Uniform(-kPi, kPi)},
                                           rng.Uniform(1e-9, 2.0), rng.Uniform(1e-9, 2.0));
    // The general test IsConvex falls back on: the shortcut must give its answer.
    const bool expected = internal::IsConvexByTurning(polygon);
    ASSERT_EQ(IsConvex(polygon), expected) << "trial " << trial;
    convex += expected ? 1 : 0;
    ++tried;
  }
  // Both answers are exercised.
  EXPECT_GT(convex, tried / 10);
  EXPECT_LT(convex, tried - tried / 10);
}

TEST(ShapePredicateTest, ConvexityAndSimplicity) {
  EXPECT_TRUE(IsConvex(Box(0, 0, 1, 1)));
  EXPECT_FALSE(IsConvex(UShape()));
  EXPECT_TRUE(IsSimple(UShape()));
  const Polygon bowtie{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}};
  EXPECT_FALSE(IsSimple(bowtie));
  EXPECT_FALSE(IsConvex(bowtie));
  // A pentagram turns the same way at every vertex but is neither convex nor simple.
  Polygon star;
  for (int k = 0; k < 5; ++k) star.vertices.push_back(UnitFromAngle(4.0 * kPi * k / 5.0));
  EXPECT_FALSE(IsConvex(star));
  EXPECT_FALSE(IsSimple(star));
  EXPECT_FALSE(IsSimple(Polygon{{{0, 0}, {1, 0}}}));
  EXPECT_FALSE(IsSimple(Polygon{{{0, 0}, {1, 0}, {2, 0}}}));          // zero area, folds back
  EXPECT_FALSE(IsSimple(Polygon{{{0, 0}, {1, 0}, {1, 0}, {0, 1}}}));  // repeated vertex
  // A vertex touching a non-adjacent edge.
  EXPECT_FALSE(IsSimple(Polygon{{{0, 0}, {4, 0}, {4, 2}, {2, 0}, {0, 2}}}));
}

TEST(BoundsTest, BoxesAndTouching) {
  const Aabb a = BoundsOf(Shape{Circle{{1, 1}, 0.5}});
  EXPECT_EQ(a.min, (Vec2{0.5, 0.5}));
  EXPECT_EQ(a.max, (Vec2{1.5, 1.5}));
  const Aabb b = BoundsOf(Box(1.5, 0, 2, 1));
  EXPECT_TRUE(Overlaps(a, b));  // touching at x = 1.5
  EXPECT_FALSE(Overlaps(a, BoundsOf(Box(1.6, 0, 2, 1))));
  EXPECT_TRUE(Overlaps(Expanded(a, 0.1), BoundsOf(Box(1.6, 0, 2, 1))));
  const Aabb u = Union(a, b);
  EXPECT_EQ(u.min, (Vec2{0.5, 0}));
  EXPECT_EQ(u.max, (Vec2{2, 1.5}));
  EXPECT_FALSE(Overlaps(BoundsOf(Polygon{}), a));
}

// --- ray casts ------------------------------------------------------------------

TEST(RayCastTest, ThroughPolygonVertexExactly) {
  const Polygon diamond{{{1, 0}, {2, -1}, {3, 0}, {2, 1}}};
  const auto t = RayCastPolygon(MakeRay({0, 0}, {1, 0}, 10), diamond);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 1.0, kTol);
}

TEST(RayCastTest, GrazingAVertexWithoutEnteringIsAHit) {
  const Polygon triangle{{{1, -1}, {3, -1}, {2, 0}}};  // apex touches the x axis
  const auto t = RayCastPolygon(MakeRay({0, 0}, {1, 0}, 10), triangle);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 2.0, kTol);
}

TEST(RayCastTest, AimedAtRotatedVerticesAlwaysHits) {
  // Rotated geometry makes exact arithmetic impossible; grazing must survive rounding.
  const Polygon rect = MakeRectangle(Pose2{{4.0, 1.0}, 0.7}, 1.3, 0.4);
  const Vec2 origin{-0.3, 0.2};
  for (const Vec2& v : rect.vertices) {
    const auto t = RayCastPolygon(MakeRay(origin, v - origin, 20), rect);
    ASSERT_TRUE(t.has_value());
    EXPECT_LE(*t, Distance(origin, v) + kTol);
  }
}

TEST(RayCastTest, AlongAnEdgeCollinear) {
  const Polygon box = Box(1, 0, 2, 1);
  for (double y : {0.0, 1.0}) {
    const auto t = RayCastPolygon(MakeRay({0, y}, {1, 0}, 10), box);
    ASSERT_TRUE(t.has_value()) << "y=" << y;
    EXPECT_NEAR(*t, 1.0, kTol);
  }
  // Along the edge's line but pointing away: miss.
  EXPECT_FALSE(RayCastPolygon(MakeRay({0, 0}, {-1, 0}, 10), box).has_value());
  // Collinear segment, origin inside the segment: hit at 0.
  const auto inside = RayCastSegment(MakeRay({1.5, 0}, {1, 0}, 10), Segment{{1, 0}, {2, 0}});
  ASSERT_TRUE(inside.has_value());
  EXPECT_EQ(*inside, 0.0);
}

TEST(RayCastTest, TangentToCircle) {
  const auto t = RayCastCircle(MakeRay({0, 0}, {1, 0}, 10), Circle{{5, 1}, 1});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 5.0, 1e-6);
  // Rotated tangent: the circle touches the ray at distance 3 from the origin.
  const Vec2 d = UnitFromAngle(1.1);
  const Circle c{Vec2{0.2, -0.4} + 3.0 * d + 0.75 * Perp(d), 0.75};
  const auto t2 = RayCastCircle(Ray{{0.2, -0.4}, d, 10}, c);
  ASSERT_TRUE(t2.has_value());
  EXPECT_NEAR(*t2, 3.0, 1e-4);  // tangency is ill-conditioned: sqrt of the rounding
}

TEST(RayCastTest, CircleFrontHitAndMisses) {
  const auto t = RayCastCircle(MakeRay({0, 0}, {1, 0}, 10), Circle{{5, 0}, 1});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 4.0, kTol);
  EXPECT_FALSE(RayCastCircle(MakeRay({0, 0}, {-1, 0}, 10), Circle{{5, 0}, 1}).has_value());
  EXPECT_FALSE(RayCastCircle(MakeRay({0, 0}, {1, 0}, 10), Circle{{5, 1.01}, 1}).has_value());
}

TEST(RayCastTest, OriginInsideOrOnReturnsZero) {
  EXPECT_EQ(RayCastPolygon(MakeRay({0.5, 0.5}, {1, 0}, 10), Box(0, 0, 1, 1)), 0.0);
  EXPECT_EQ(RayCastPolygon(MakeRay({1.0, 0.5}, {1, 0}, 10), Box(0, 0, 1, 1)), 0.0);
  EXPECT_EQ(RayCastCircle(MakeRay({0.1, 0.0}, {1, 0}, 10), Circle{{0, 0}, 1}), 0.0);
  EXPECT_EQ(RayCastCircle(MakeRay({0.0, 1.0}, {0, 1}, 10), Circle{{0, 0}, 1}), 0.0);
  EXPECT_EQ(RayCastShape(MakeRay({0.5, 0.5}, {0, 1}, 10), Shape{Box(0, 0, 1, 1)}), 0.0);
}

TEST(RayCastTest, NearMissesWithinToleranceAreGrazingHits) {
  // 1e-12 m is below kGeomEps: the predicate treats it as contact, so sensors never see
  // through a vertex because of rounding.
  const Polygon triangle{{{1, -1}, {3, -1}, {2, -1e-12}}};
  EXPECT_TRUE(RayCastPolygon(MakeRay({0, 0}, {1, 0}, 10), triangle).has_value());
  EXPECT_TRUE(RayCastCircle(MakeRay({0, 0}, {1, 0}, 10), Circle{{5, 1 + 1e-12}, 1}).has_value());
  // A real miss (1 micrometre) is a miss.
  const Polygon far_triangle{{{1, -1}, {3, -1}, {2, -1e-6}}};
  EXPECT_FALSE(RayCastPolygon(MakeRay({0, 0}, {1, 0}, 10), far_triangle).has_value());
  EXPECT_FALSE(RayCastCircle(MakeRay({0, 0}, {1, 0}, 10), Circle{{5, 1 + 1e-6}, 1}).has_value());
  EXPECT_FALSE(
      RayCastSegment(MakeRay({0, 0}, {1, 0}, 10), Segment{{3, 1e-6}, {5, 1e-6}}).has_value());
}

TEST(RayCastTest, GrazingEndpointOfObliqueSegment) {
  // The endpoint (3, 5e-10) is within kGeomEps of the ray, but the segment is so shallow that
  // the line intersection lies 5e-7 m beyond that endpoint: still a grazing hit at the vertex.
  const auto t = RayCastSegment(MakeRay({0, 0}, {1, 0}, 10), Segment{{3, 5e-10}, {1003, 1}});
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 3.0, kTol);
  // Origin on the segment, ray pointing away from it: contact at 0.
  EXPECT_EQ(RayCastSegment(MakeRay({1, 0}, {0, -1}, 10), Segment{{0, 0}, {2, 0}}), 0.0);
}

TEST(RayCastTest, MaxRangeJustShortAndJustPast) {
  const Segment wall{{5, -1}, {5, 1}};
  EXPECT_FALSE(RayCastSegment(MakeRay({0, 0}, {1, 0}, 5.0 - 1e-6), wall).has_value());
  const auto past = RayCastSegment(MakeRay({0, 0}, {1, 0}, 5.0 + 1e-6), wall);
  ASSERT_TRUE(past.has_value());
  EXPECT_NEAR(*past, 5.0, kTol);
  const auto exact = RayCastSegment(MakeRay({0, 0}, {1, 0}, 5.0), wall);
  ASSERT_TRUE(exact.has_value());
  EXPECT_NEAR(*exact, 5.0, kTol);
  EXPECT_FALSE(RayCastCircle(MakeRay({0, 0}, {1, 0}, 4.0 - 1e-6), Circle{{5, 0}, 1}).has_value());
  EXPECT_TRUE(RayCastCircle(MakeRay({0, 0}, {1, 0}, 4.0 + 1e-6), Circle{{5, 0}, 1}).has_value());
}

TEST(RayCastTest, ReportsNearestOfSeveralEdges) {
  const auto t = RayCastPolygon(MakeRay({-3, 0.5}, {1, 0}, 10), Box(0, 0, 1, 1));
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 3.0, kTol);
  // Non-unit direction still reports metres.
  const auto t2 = RayCastSegment(Ray{{0, 0}, {2, 0}, 10}, Segment{{4, -1}, {4, 1}});
  ASSERT_TRUE(t2.has_value());
  EXPECT_NEAR(*t2, 4.0, kTol);
}

TEST(RayCastTest, DegenerateInputsGiveNoNan) {
  // Zero-length segment on and off the ray.
  const auto on = RayCastSegment(MakeRay({0, 0}, {1, 0}, 10), Segment{{2, 0}, {2, 0}});
  ASSERT_TRUE(on.has_value());
  EXPECT_NEAR(*on, 2.0, kTol);
  EXPECT_FALSE(RayCastSegment(MakeRay({0, 0}, {1, 0}, 10), Segment{{2, 1}, {2, 1}}).has_value());
  // Zero-length ray: a point probe.
  EXPECT_FALSE(RayCastSegment(MakeRay({0, 0}, {1, 0}, 0), Segment{{2, -1}, {2, 1}}).has_value());
  EXPECT_EQ(RayCastSegment(MakeRay({2, 0}, {1, 0}, 0), Segment{{2, -1}, {2, 1}}), 0.0);
  EXPECT_EQ(RayCastCircle(MakeRay({0, 0}, {1, 0}, 0), Circle{{0.5, 0}, 1}), 0.0);
  EXPECT_FALSE(RayCastCircle(MakeRay({0, 0}, {1, 0}, 0), Circle{{5, 0}, 1}).has_value());
  // Zero direction vector.
  EXPECT_FALSE(RayCastSegment(Ray{{0, 0}, {0, 0}, 10}, Segment{{2, -1}, {2, 1}}).has_value());
  EXPECT_FALSE(RayCastCircle(Ray{{0, 0}, {0, 0}, 10}, Circle{{5, 0}, 1}).has_value());
  // Parallel, off the line.
  EXPECT_FALSE(RayCastSegment(MakeRay({0, 0}, {1, 0}, 10), Segment{{1, 1}, {3, 1}}).has_value());
  // Empty and one-vertex polygons.
  EXPECT_FALSE(RayCastPolygon(MakeRay({0, 0}, {1, 0}, 10), Polygon{}).has_value());
  const auto point = RayCastPolygon(MakeRay({0, 0}, {1, 0}, 10), Polygon{{{3, 0}}});
  ASSERT_TRUE(point.has_value());
  EXPECT_NEAR(*point, 3.0, kTol);
  // Zero-radius circle on the ray.
  const auto dot = RayCastCircle(MakeRay({0, 0}, {1, 0}, 10), Circle{{3, 0}, 0});
  ASSERT_TRUE(dot.has_value());
  EXPECT_NEAR(*dot, 3.0, kTol);
}

TEST(RayCastTest, RandomRaysAgreeWithContainment) {
  // Property check on random rotated rectangles: a reported hit lies on the boundary and the
  // ray is outside just before it; a miss never passes through the polygon.
  Rng rng(314159);
  int hits = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Pose2 pose{{rng.Uniform(-3, 3), rng.Uniform(-3, 3)}, rng.Uniform(-kPi, kPi)};
    const Polygon rect = MakeRectangle(pose, rng.Uniform(0.1, 2), rng.Uniform(0.1, 2));
    // Aim roughly at the rectangle so that both hits and misses are common.
    const Vec2 origin{rng.Uniform(-6, 6), rng.Uniform(-6, 6)};
    const double aim = AngleOf(pose.position - origin) + rng.Uniform(-0.6, 0.6);
    const Ray ray{origin, UnitFromAngle(aim), 10.0};
    const std::optional<double> t = RayCastPolygon(ray, rect);
    if (PointInPolygon(ray.origin, rect)) {
      ASSERT_EQ(t, 0.0);
      continue;
    }
    if (t) {
      ++hits;
      const Vec2 hit = ray.origin + *t * ray.direction;
      ASSERT_LE(DistancePointPolygon(hit, rect), 1e-9);
      bool on_boundary = false;
      for (std::size_t i = 0; i < 4; ++i) {
        on_boundary |=
            DistancePointSegment(hit, {rect.vertices[i], rect.vertices[(i + 1) % 4]}) < 1e-9;
      }
      ASSERT_TRUE(on_boundary);
      if (*t > 1e-6) {
        ASSERT_FALSE(PointInPolygon(ray.origin + (*t - 1e-6) * ray.direction, rect));
      }
    } else {
      for (double s = 0.0; s <= ray.max_range; s += 0.01) {
        ASSERT_FALSE(PointInPolygon(ray.origin + s * ray.direction, rect)) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(hits, 200);  // both branches were exercised
  EXPECT_LT(hits, 900);
}

TEST(DistanceTest, RandomPairsAreSymmetricAndZeroExactlyWhenOverlapping) {
  Rng rng(2718);
  int overlapping = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Polygon a = MakeRectangle(
        Pose2{{rng.Uniform(-2, 2), rng.Uniform(-2, 2)}, rng.Uniform(-kPi, kPi)}, 1.0, 0.5);
    const Polygon b = MakeRectangle(
        Pose2{{rng.Uniform(-2, 2), rng.Uniform(-2, 2)}, rng.Uniform(-kPi, kPi)}, 0.8, 0.3);
    const double dab = DistancePolygonPolygon(a, b);
    ASSERT_NEAR(dab, DistancePolygonPolygon(b, a), 1e-12);
    ASSERT_EQ(PolygonsOverlap(a, b), PolygonsOverlap(b, a));
    if (PolygonsOverlap(a, b)) {
      ++overlapping;
      ASSERT_EQ(dab, 0.0);
    } else {
      ASSERT_GT(dab, 0.0);
      // No vertex of one is inside the other.
      for (const Vec2& v : a.vertices) ASSERT_FALSE(PointInPolygon(v, b));
    }
  }
  EXPECT_GT(overlapping, 50);
  EXPECT_LT(overlapping, 950);
}

// --- segments ---------------------------------------------------------------

TEST(SegmentTest, IntersectionCases) {
  // Proper crossing.
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}));
  // Shared endpoint.
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {1, 0}}, {{1, 0}, {1, 1}}));
  // T junction: an endpoint on the other's interior.
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {2, 0}}, {{1, 0}, {1, 1}}));
  // Collinear overlapping, and collinear touching end to end.
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {2, 0}}, {{1, 0}, {3, 0}}));
  EXPECT_TRUE(SegmentsIntersect({{0, 0}, {1, 0}}, {{1, 0}, {3, 0}}));
  // Collinear with a gap.
  EXPECT_FALSE(SegmentsIntersect({{0, 0}, {1, 0}}, {{1.5, 0}, {3, 0}}));
  // Parallel disjoint.
  EXPECT_FALSE(SegmentsIntersect({{0, 0}, {2, 0}}, {{0, 1}, {2, 1}}));
  EXPECT_NEAR(DistanceSegmentSegment({{0, 0}, {2, 0}}, {{0, 1}, {2, 1}}), 1.0, kTol);
  // Lines cross but segments stop short.
  EXPECT_FALSE(SegmentsIntersect({{0, 0}, {1, 0}}, {{2, -1}, {2, 1}}));
  EXPECT_NEAR(DistanceSegmentSegment({{0, 0}, {1, 0}}, {{2, -1}, {2, 1}}), 1.0, kTol);
  // Zero-length segments.
  EXPECT_TRUE(SegmentsIntersect({{1, 0}, {1, 0}}, {{0, 0}, {2, 0}}));
  EXPECT_FALSE(SegmentsIntersect({{1, 1}, {1, 1}}, {{0, 0}, {2, 0}}));
  EXPECT_NEAR(DistanceSegmentSegment({{1, 1}, {1, 1}}, {{0, 0}, {2, 0}}), 1.0, kTol);
  EXPECT_EQ(DistanceSegmentSegment({{0, 0}, {2, 2}}, {{0, 2}, {2, 0}}), 0.0);
}

TEST(SegmentTest, ClosestPoint) {
  const Segment s{{0, 0}, {4, 0}};
  EXPECT_EQ(ClosestPointOnSegment({1, 3}, s), (Vec2{1, 0}));
  EXPECT_EQ(ClosestPointOnSegment({-2, 1}, s), (Vec2{0, 0}));
  EXPECT_EQ(ClosestPointOnSegment({9, 1}, s), (Vec2{4, 0}));
  EXPECT_EQ(ClosestPointOnSegment({9, 1}, Segment{{2, 2}, {2, 2}}), (Vec2{2, 2}));
  EXPECT_NEAR(DistancePointSegment({7, 4}, s), 5.0, kTol);
}

// --- containment and distances ---------------------------------------------------

TEST(ContainmentTest, BoundaryCountsAsInside) {
  const Polygon box = Box(0, 0, 2, 1);
  EXPECT_TRUE(PointInPolygon({1, 0.5}, box));
  EXPECT_TRUE(PointInPolygon({1, 0}, box));    // on an edge
  EXPECT_TRUE(PointInPolygon({2, 0.3}, box));  // on an edge
  EXPECT_TRUE(PointInPolygon({2, 1}, box));    // a vertex
  EXPECT_FALSE(PointInPolygon({2.001, 0.5}, box));
  EXPECT_FALSE(PointInPolygon({-1, 0}, box));  // on an edge's line, outside
  // Rotated edge: its midpoint is on the boundary only up to rounding.
  const Polygon rect = MakeRectangle(Pose2{{0.3, 0.1}, 0.9}, 1.7, 0.6);
  EXPECT_TRUE(PointInPolygon(0.5 * (rect.vertices[1] + rect.vertices[2]), rect));
  // Non-convex: the notch is outside, the arms and base are inside.
  const Polygon u = UShape();
  EXPECT_FALSE(PointInPolygon({1.5, 2}, u));
  EXPECT_TRUE(PointInPolygon({0.5, 2}, u));
  EXPECT_TRUE(PointInPolygon({1.5, 0.5}, u));
  EXPECT_TRUE(PointInPolygon({1.5, 1}, u));  // notch floor
  EXPECT_FALSE(PointInPolygon({0, 0}, Polygon{}));
}

TEST(DistanceTest, PointToRotatedRectangle) {
  const Pose2 pose{{1.0, -2.0}, DegToRad(30)};
  const Polygon rect = MakeRectangle(pose, 2.0, 1.0);  // half extents 1 x 0.5
  // Local (3, 0): 2 beyond the front face. Local (0, 2): 1.5 beyond a side.
  EXPECT_NEAR(DistancePointPolygon(TransformPoint(pose, {3, 0}), rect), 2.0, kTol);
  EXPECT_NEAR(DistancePointPolygon(TransformPoint(pose, {0, 2}), rect), 1.5, kTol);
  // Local (2, 1.5): corner region, (1, 1) from the corner (1, 0.5).
  EXPECT_NEAR(DistancePointPolygon(TransformPoint(pose, {2, 1.5}), rect), std::sqrt(2.0), kTol);
  EXPECT_EQ(DistancePointPolygon(pose.position, rect), 0.0);
  EXPECT_NEAR(DistancePointShape(TransformPoint(pose, {3, 0}), Shape{rect}), 2.0, kTol);
}

TEST(DistanceTest, PointToCircle) {
  EXPECT_NEAR(DistancePointShape({4, 4}, Shape{Circle{{1, 0}, 2}}), 3.0, kTol);
  EXPECT_EQ(DistancePointShape({1.5, 0}, Shape{Circle{{1, 0}, 2}}), 0.0);
}

TEST(DistanceTest, PolygonToPolygon) {
  EXPECT_NEAR(DistancePolygonPolygon(Box(0, 0, 1, 1), Box(3, 0.5, 4, 1.5)), 2.0, kTol);
  EXPECT_NEAR(DistancePolygonPolygon(Box(0, 0, 1, 1), Box(2, 2, 3, 3)), std::sqrt(2.0), kTol);
  // A diamond whose vertex points at the box's side: vertex-to-edge distance.
  const Polygon diamond{{{2.5, 0.5}, {3, 0}, {3.5, 0.5}, {3, 1}}};
  EXPECT_NEAR(DistancePolygonPolygon(Box(0, 0, 1, 1), diamond), 1.5, kTol);
  EXPECT_EQ(DistancePolygonPolygon(Box(0, 0, 2, 2), Box(1, 1, 3, 3)), 0.0);
  EXPECT_EQ(DistancePolygonPolygon(Box(0, 0, 10, 10), Box(4, 4, 5, 5)), 0.0);  // contained
  EXPECT_NEAR(DistanceShapePolygon(Shape{Box(3, 0.5, 4, 1.5)}, Box(0, 0, 1, 1)), 2.0, kTol);
}

TEST(DistanceTest, PolygonToCircle) {
  EXPECT_NEAR(DistancePolygonCircle(Box(0, 0, 1, 1), Circle{{3, 0.5}, 0.5}), 1.5, kTol);
  EXPECT_NEAR(DistancePolygonCircle(Box(0, 0, 1, 1), Circle{{2, 2}, 0.5}), std::sqrt(2.0) - 0.5,
              kTol);
  EXPECT_EQ(DistancePolygonCircle(Box(0, 0, 1, 1), Circle{{1.2, 0.5}, 0.5}), 0.0);
  EXPECT_EQ(DistancePolygonCircle(Box(0, 0, 1, 1), Circle{{0.5, 0.5}, 0.1}), 0.0);
  EXPECT_NEAR(DistanceShapePolygon(Shape{Circle{{3, 0.5}, 0.5}}, Box(0, 0, 1, 1)), 1.5, kTol);
}

// --- overlap ------------------------------------------------------------------

TEST(OverlapTest, TouchingRectanglesOverlap) {
  EXPECT_TRUE(PolygonsOverlap(Box(0, 0, 1, 1), Box(1, 0, 2, 1)));    // shared edge
  EXPECT_TRUE(PolygonsOverlap(Box(0, 0, 1, 1), Box(1, 1, 2, 2)));    // shared corner
  EXPECT_TRUE(PolygonsOverlap(Box(0, 0, 1, 1), Box(1, 0.5, 2, 3)));  // partial edge
  EXPECT_FALSE(PolygonsOverlap(Box(0, 0, 1, 1), Box(1 + 1e-6, 0, 2, 1)));
  // Rotated rectangles touching corner to face.
  const Polygon a = MakeRectangle(Pose2{{0, 0}, 0}, 2, 2);
  const Polygon b = MakeRectangle(Pose2{{1 + std::sqrt(0.5), 0}, kPi / 4}, 1, 1);
  EXPECT_TRUE(PolygonsOverlap(a, b));
  const Polygon c = MakeRectangle(Pose2{{1 + std::sqrt(0.5) + 1e-6, 0}, kPi / 4}, 1, 1);
  EXPECT_FALSE(PolygonsOverlap(a, c));
}

TEST(OverlapTest, ContainmentOverlaps) {
  EXPECT_TRUE(PolygonsOverlap(Box(0, 0, 10, 10), Box(4, 4, 5, 5)));
  EXPECT_TRUE(PolygonsOverlap(Box(4, 4, 5, 5), Box(0, 0, 10, 10)));
  EXPECT_FALSE(PolygonsOverlap(Polygon{}, Box(0, 0, 1, 1)));
}

TEST(OverlapTest, NonConvexNotchAndArm) {
  const Polygon u = UShape();
  // Inside the notch, not touching: its bounds and the U's hull overlap, the U does not.
  EXPECT_FALSE(PolygonsOverlap(u, Box(1.2, 1.5, 1.8, 2.5)));
  EXPECT_FALSE(PolygonsOverlap(Box(1.2, 1.5, 1.8, 2.5), u));
  EXPECT_FALSE(PolygonCircleOverlap(u, Circle{{1.5, 2}, 0.4}));
  // Crossing an arm.
  EXPECT_TRUE(PolygonsOverlap(u, Box(1.5, 1.5, 2.5, 2.5)));
  EXPECT_TRUE(PolygonCircleOverlap(u, Circle{{1.5, 2}, 0.6}));
  // Wholly inside an arm: no edges cross, containment decides.
  EXPECT_TRUE(PolygonsOverlap(u, Box(2.2, 1.5, 2.8, 2.5)));
  // Resting on the notch floor: touching.
  EXPECT_TRUE(PolygonsOverlap(u, Box(1.2, 1.0, 1.8, 2.5)));
}

TEST(OverlapTest, PolygonCircle) {
  const Polygon box = Box(0, 0, 1, 1);
  EXPECT_TRUE(PolygonCircleOverlap(box, Circle{{1.5, 0.5}, 0.5}));  // tangent
  EXPECT_FALSE(PolygonCircleOverlap(box, Circle{{1.5 + 1e-6, 0.5}, 0.5}));
  EXPECT_TRUE(PolygonCircleOverlap(box, Circle{{0.5, 0.5}, 0.1}));  // circle inside
  EXPECT_TRUE(PolygonCircleOverlap(box, Circle{{0.5, 0.5}, 5.0}));  // polygon inside
  EXPECT_FALSE(PolygonCircleOverlap(box, Circle{{2, 2}, std::sqrt(2.0) - 1e-6}));
  EXPECT_TRUE(PolygonCircleOverlap(box, Circle{{2, 2}, std::sqrt(2.0) + 1e-9}));
  EXPECT_TRUE(ShapeOverlapsPolygon(Shape{Circle{{1.5, 0.5}, 0.5}}, box));
  EXPECT_TRUE(ShapeOverlapsPolygon(Shape{Box(1, 1, 2, 2)}, box));
  EXPECT_FALSE(ShapeOverlapsPolygon(Shape{Box(1.1, 1, 2, 2)}, box));
}

// --- continuous collision ---------------------------------------------------------

TEST(SweptTest, FastSquareCannotTunnelThroughThinWall) {
  const double side = 0.05;
  const Polygon from = MakeRectangle(Pose2{{0.0, 0.0}, 0.0}, side, side);
  const Polygon to = MakeRectangle(Pose2{{1.0, 0.0}, 0.0}, side, side);
  const Shape wall{Box(0.5, -1.0, 0.51, 1.0)};  // 0.01 m thick
  EXPECT_FALSE(ShapeOverlapsPolygon(wall, from));
  EXPECT_FALSE(ShapeOverlapsPolygon(wall, to));
  EXPECT_TRUE(SweptConvexOverlaps(from, to, wall));
  // A thin post (circle) in the path, too.
  EXPECT_TRUE(SweptConvexOverlaps(from, to, Shape{Circle{{0.5, 0.0}, 0.005}}));
  // The same wall beside the path is not hit.
  EXPECT_FALSE(SweptConvexOverlaps(from, to, Shape{Box(0.5, 0.1, 0.51, 1.0)}));
  // Diagonal motion past a wall corner: the hull's slanted side clears it.
  const Polygon diag_to = MakeRectangle(Pose2{{1.0, 1.0}, 0.0}, side, side);
  EXPECT_FALSE(SweptConvexOverlaps(from, diag_to, Shape{Box(0.6, 0.0, 0.61, 0.3)}));
  EXPECT_TRUE(SweptConvexOverlaps(from, diag_to, Shape{Box(0.5, 0.4, 0.51, 0.6)}));
}

TEST(SweptTest, NoMotionIsStaticOverlap) {
  const Polygon box = Box(0, 0, 1, 1);
  EXPECT_TRUE(SweptConvexOverlaps(box, box, Shape{Box(1, 0, 2, 1)}));
  EXPECT_FALSE(SweptConvexOverlaps(box, box, Shape{Box(1.1, 0, 2, 1)}));
}

// Rakes 4 and 5 of a straight chain at heading 2.4449 rad, 15 mm apart along their common
// axis (tangentbug on room-64-64-8-619 in full.yaml, t = 35.4 s): their long sides are
// collinear, and the orientation test's rounding once called two of them crossing, a false
// self-collision. So did csb on room-32-32-4-218.
TEST(OverlapTest, CollinearEdgesApartDoNotCross) {
  const double heading = 2.444943660144909;
  const Polygon rake4 =
      MakeRectangle(Pose2{{3.0182905367882435, 0.06604814986588714}, heading}, 0.05, 0.06);
  const Polygon rake5 =
      MakeRectangle(Pose2{{3.0681453201199083, 0.02434082941787987}, heading}, 0.05, 0.06);
  EXPECT_FALSE(PolygonsOverlap(rake4, rake5));
  EXPECT_NEAR(DistancePolygonPolygon(rake4, rake5), 0.015, 1e-12);
  // Collinear edges that do overlap, and edges that touch end to end, still meet.
  const Vec2 end_to_end = Vec2{3.0182905367882435, 0.06604814986588714} +
                          Vec2{0.05 * std::cos(heading), 0.05 * std::sin(heading)};
  const Polygon touching = MakeRectangle(Pose2{end_to_end, heading}, 0.05, 0.06);
  EXPECT_TRUE(PolygonsOverlap(rake4, touching));
  // Many straight chains at random headings: no neighbour pair 15 mm apart ever overlaps.
  Rng rng(3);
  for (int k = 0; k < 20000; ++k) {
    const double h = rng.Uniform(-kPi, kPi);
    const Vec2 c{rng.Uniform(-5.0, 5.0), rng.Uniform(-5.0, 5.0)};
    const Vec2 step{0.065 * std::cos(h), 0.065 * std::sin(h)};
    ASSERT_FALSE(PolygonsOverlap(MakeRectangle(Pose2{c, h}, 0.05, 0.06),
                                 MakeRectangle(Pose2{c + step, h}, 0.05, 0.06)))
        << "heading " << h;
  }
}

}  // namespace
}  // namespace centibug
