// One 181-beam scan: centibug (World + spatial index, Sense) against Box2D 2.4
// (b2World::RayCast, closest-hit callback, one call per beam, one static body per
// rectangle) on the same seeded rectangle fields; and centibug on the largest MovingAI maps.
// The *Self cases add self-occlusion (issue 10): the robot's own 5 followers (default rakes,
// chain straight behind the head, sensor panned 90 degrees left, so that beams 143..180
// stop on rake 1). centibug casts them in Sense; Box2D gets them as 5 static bodies of a
// second, small b2World per pose, cast after the field with the same clipping callback.
//
// Before timing, every case checks that both engines return the same ranges (hit or miss
// alike, and within 1e-5 of the sensor's range: Box2D computes in single precision).
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bench_worlds.h"
#include "centibug/occupancy_grid.h"
#include "centibug/range_sensor.h"
#include "centibug/robot.h"
#include "centibug/world.h"

namespace centibug {
namespace {

constexpr int kPoses = 16;            // scans cycle over these sensor poses
constexpr double kPoseRadius = 10.0;  // [m] around the field's centre
constexpr double kAgreeRelative = 1e-5;

RangeSensorDef Sensor() { return RangeSensorDef{}; }  // 181 beams, 180 degrees, 3 m

class ClosestHit : public b2RayCastCallback {
 public:
  float ReportFixture(b2Fixture* /*fixture*/, const b2Vec2& /*point*/, const b2Vec2& /*normal*/,
                      float fraction) override {
    hit_ = true;
    fraction_ = fraction;
    return fraction;  // clip the ray here: only nearer fixtures are reported from now on
  }
  void Clear() {
    hit_ = false;
    fraction_ = 1.0f;
  }
  void Report(float fraction) {
    hit_ = true;
    fraction_ = fraction;
  }
  bool hit() const { return hit_; }
  float fraction() const { return fraction_; }

 private:
  bool hit_ = false;
  float fraction_ = 1.0f;
};

// One Box2D scan with the beams of Sense(); +inf for no return, as in centibug's Scan.
void Box2dScan(const b2World& world, const Pose2& pose, const RangeSensorDef& def,
               std::vector<double>* ranges, const b2World* body = nullptr) {
  const int beams = BeamCount(def);
  ranges->assign(static_cast<std::size_t>(beams), std::numeric_limits<double>::infinity());
  const double angle_min = -0.5 * def.fov;
  const b2Vec2 p1(static_cast<float>(pose.position.x), static_cast<float>(pose.position.y));
  ClosestHit callback;
  for (int i = 0; i < beams; ++i) {
    const double angle = WrapAngle(pose.heading + angle_min + i * def.angle_increment);
    const b2Vec2 p2(static_cast<float>(pose.position.x + def.range_max * std::cos(angle)),
                    static_cast<float>(pose.position.y + def.range_max * std::sin(angle)));
    callback.Clear();
    world.RayCast(&callback, p1, p2);
    if (body != nullptr) {
      // Only what is nearer than the field's hit: the callback's fraction clips the ray.
      const b2Vec2 clipped = p1 + callback.fraction() * (p2 - p1);
      const float before = callback.fraction();
      ClosestHit own;
      own.Clear();
      body->RayCast(&own, p1, clipped);
      if (own.hit()) callback.Report(own.fraction() * before);
    }
    if (callback.hit()) {
      (*ranges)[static_cast<std::size_t>(i)] =
          static_cast<double>(callback.fraction()) * def.range_max;
    }
  }
}

std::unique_ptr<b2World> Box2dWorldOf(const std::vector<Polygon>& rects) {
  auto world = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
  for (const Polygon& rect : rects) {
    b2BodyDef body_def;
    body_def.type = b2_staticBody;
    b2Body* body = world->CreateBody(&body_def);
    b2Vec2 vertices[4];
    for (int v = 0; v < 4; ++v) {
      vertices[v].Set(static_cast<float>(rect.vertices[static_cast<std::size_t>(v)].x),
                      static_cast<float>(rect.vertices[static_cast<std::size_t>(v)].y));
    }
    b2PolygonShape shape;
    shape.Set(vertices, 4);
    body->CreateFixture(&shape, 0.0f);
  }
  return world;
}

// The robot's followers (rakes 1..5 of the default chain) for a sensor at `sensor`, panned
// 90 degrees left of a straight chain: the head heading is the sensor heading - 90 deg.
std::vector<Polygon> OwnBodyAt(const Pose2& sensor) {
  const ChainDef def;
  const Pose2 head{sensor.position, sensor.heading - 0.5 * kPi};
  const Chain chain(def, head);
  std::vector<Polygon> body;
  for (int i = 1; i < chain.size(); ++i) body.push_back(chain.RakePolygon(i));
  return body;
}

// The worlds of one K, built once per process and shared by both engines' cases.
struct RectCase {
  bench_worlds::RectField field;
  World world;
  std::unique_ptr<b2World> box2d;
  std::vector<Pose2> poses;
  std::vector<std::vector<Polygon>> bodies;             // per pose, for the *Self cases
  std::vector<std::unique_ptr<b2World>> box2d_bodies;   // the same, as small b2Worlds
  std::string disagreement;  // empty when the engines agree on every beam of every pose
  double max_difference = 0.0;
  double hit_fraction = 0.0;
  double body_fraction = 0.0;  // beams that stop on the own body (the *Self cases)
};

// Ranges of the *Self cases as a plain number per beam: Sense reports body beams as NaN
// (self_filter), so the agreement check asks for ordinary returns (self_filter off).
RangeSensorDef SelfSensor() {
  RangeSensorDef def = Sensor();
  def.self_filter = false;
  return def;
}

std::string CheckAgreement(RectCase* c, bool self) {
  const RangeSensorDef def = self ? SelfSensor() : Sensor();
  std::vector<double> theirs;
  int hits = 0;
  int beams = 0;
  for (std::size_t p = 0; p < c->poses.size(); ++p) {
    const Pose2& pose = c->poses[p];
    const Scan ours = self ? Sense(c->world, 0.0, pose, def, nullptr, nullptr, c->bodies[p])
                           : Sense(c->world, 0.0, pose, def, nullptr);
    Box2dScan(*c->box2d, pose, def, &theirs, self ? c->box2d_bodies[p].get() : nullptr);
    for (std::size_t i = 0; i < ours.size(); ++i) {
      ++beams;
      const double a = ours.ranges[i];
      const double b = theirs[i];
      if (std::isinf(a) && std::isinf(b)) continue;
      ++hits;
      const double tolerance = kAgreeRelative * def.range_max;
      // A return at the very end of the range may fall either side of it in float.
      if (std::isinf(a) != std::isinf(b)) {
        if (std::abs((std::isinf(a) ? b : a) - def.range_max) <= tolerance) continue;
        return "beam " + std::to_string(i) + ": centibug " + std::to_string(a) + ", Box2D " +
               std::to_string(b);
      }
      c->max_difference = std::max(c->max_difference, std::abs(a - b));
      if (std::abs(a - b) > tolerance) {
        return "beam " + std::to_string(i) + ": centibug " + std::to_string(a) + ", Box2D " +
               std::to_string(b);
      }
    }
  }
  if (!self) c->hit_fraction = beams > 0 ? static_cast<double>(hits) / beams : 0.0;
  return "";
}

// Beams of the *Self cases that stop on the body (self_filter on: NaN and flagged).
double BodyFraction(const RectCase& c) {
  int body = 0;
  int beams = 0;
  for (std::size_t p = 0; p < c.poses.size(); ++p) {
    const Scan scan = Sense(c.world, 0.0, c.poses[p], Sensor(), nullptr, nullptr, c.bodies[p]);
    for (std::size_t i = 0; i < scan.size(); ++i) body += scan.OwnBody(i) ? 1 : 0;
    beams += static_cast<int>(scan.size());
  }
  return beams > 0 ? static_cast<double>(body) / beams : 0.0;
}

RectCase& RectCaseFor(int count) {
  static std::map<int, std::unique_ptr<RectCase>> cases;
  std::unique_ptr<RectCase>& c = cases[count];
  if (!c) {
    c = std::make_unique<RectCase>();
    c->field = bench_worlds::MakeRectField(count, 20240501u + static_cast<std::uint64_t>(count));
    c->world = bench_worlds::WorldOf(c->field);
    c->box2d = Box2dWorldOf(c->field.rects);
    c->poses = bench_worlds::FreePoses(c->world, kPoses,
                                       std::min(kPoseRadius, 0.8 * c->field.half_side), 7);
    for (const Pose2& pose : c->poses) {
      c->bodies.push_back(OwnBodyAt(pose));
      c->box2d_bodies.push_back(Box2dWorldOf(c->bodies.back()));
    }
    c->disagreement = CheckAgreement(c.get(), false);
    if (c->disagreement.empty()) {
      const std::string self = CheckAgreement(c.get(), true);
      if (!self.empty()) c->disagreement = "with the own body: " + self;
    }
    c->body_fraction = BodyFraction(*c);
  }
  return *c;
}

// The worlds of K = state.range(0) for a timed case; nullptr, with the case marked as failed,
// when the two engines disagree on them (then neither engine's time means anything).
const RectCase* AgreedCase(benchmark::State& state) {
  const RectCase& c = RectCaseFor(static_cast<int>(state.range(0)));
  if (!c.disagreement.empty()) {
    state.SkipWithError(("engines disagree: " + c.disagreement).c_str());
    return nullptr;
  }
  return &c;
}

void SetCaseCounters(benchmark::State& state, const RectCase& c, bool self = false) {
  state.counters["rects"] = static_cast<double>(c.field.rects.size());
  state.counters["hit_fraction"] = c.hit_fraction;
  state.counters["max_diff_m"] = c.max_difference;
  // Every case reports the same counters (0 without the body): the CSV reporter aborts
  // when a run lacks a counter that an earlier run, in the interleaved order, had.
  state.counters["body_fraction"] = self ? c.body_fraction : 0.0;
}

void BM_ScanRects_Centibug(benchmark::State& state) {
  const RectCase* agreed = AgreedCase(state);
  if (agreed == nullptr) return;
  const RectCase& c = *agreed;
  const RangeSensorDef def = Sensor();
  std::size_t k = 0;
  for (auto _ : state) {
    Scan scan = Sense(c.world, 0.0, c.poses[k++ % c.poses.size()], def, nullptr);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  SetCaseCounters(state, c);
}

void BM_ScanRects_Box2d(benchmark::State& state) {
  const RectCase* agreed = AgreedCase(state);
  if (agreed == nullptr) return;
  const RectCase& c = *agreed;
  const RangeSensorDef def = Sensor();
  std::vector<double> ranges;
  std::size_t k = 0;
  for (auto _ : state) {
    Box2dScan(*c.box2d, c.poses[k++ % c.poses.size()], def, &ranges);
    benchmark::DoNotOptimize(ranges.data());
  }
  SetCaseCounters(state, c);
}

// With self-occlusion: the default sensor (self_filter on) and the robot's own followers.
void BM_ScanRects_CentibugSelf(benchmark::State& state) {
  const RectCase* agreed = AgreedCase(state);
  if (agreed == nullptr) return;
  const RectCase& c = *agreed;
  const RangeSensorDef def = Sensor();
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t p = k++ % c.poses.size();
    Scan scan = Sense(c.world, 0.0, c.poses[p], def, nullptr, nullptr, c.bodies[p]);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  SetCaseCounters(state, c, true);
}

void BM_ScanRects_Box2dSelf(benchmark::State& state) {
  const RectCase* agreed = AgreedCase(state);
  if (agreed == nullptr) return;
  const RectCase& c = *agreed;
  const RangeSensorDef def = Sensor();
  std::vector<double> ranges;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t p = k++ % c.poses.size();
    Box2dScan(*c.box2d, c.poses[p], def, &ranges, c.box2d_bodies[p].get());
    benchmark::DoNotOptimize(ranges.data());
  }
  SetCaseCounters(state, c, true);
}

// What every scan cost before the index: each beam tests every rectangle's box, then the
// rectangle (as World::RayCast did), for reference.
void BM_ScanRects_NoIndex(benchmark::State& state) {
  RectCase& c = RectCaseFor(static_cast<int>(state.range(0)));
  const RangeSensorDef def = Sensor();
  std::vector<Aabb> boxes;
  for (const Polygon& rect : c.field.rects) boxes.push_back(Expanded(BoundsOf(rect), kGeomEps));
  std::vector<double> ranges(static_cast<std::size_t>(BeamCount(def)));
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose2& pose = c.poses[k++ % c.poses.size()];
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      const double angle =
          WrapAngle(pose.heading - 0.5 * def.fov + static_cast<double>(i) * def.angle_increment);
      Ray ray{pose.position, UnitFromAngle(angle), def.range_max};
      std::optional<double> best;
      for (std::size_t s = 0; s < boxes.size(); ++s) {
        double t0 = 0.0;
        double t1 = 0.0;
        if (!RayLineInBox(ray, boxes[s], &t0, &t1) || t1 < 0.0 || t0 > ray.max_range) continue;
        const std::optional<double> hit = RayCastPolygon(ray, c.field.rects[s]);
        if (hit && (!best || *hit < *best)) {
          best = hit;
          ray.max_range = *hit;
        }
      }
      ranges[i] = best ? *best : std::numeric_limits<double>::infinity();
    }
    benchmark::DoNotOptimize(ranges.data());
  }
  SetCaseCounters(state, c);
}

BENCHMARK(BM_ScanRects_Centibug)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanRects_Box2d)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanRects_CentibugSelf)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanRects_Box2dSelf)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanRects_NoIndex)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Unit(benchmark::kMicrosecond);

// --- MovingAI maps ------------------------------------------------------------

struct MapCase {
  World world;
  std::vector<Pose2> poses;
  int width = 0;
  int height = 0;
};

MapCase& MapCaseFor(const std::string& name, double cell_size) {
  static std::map<std::pair<std::string, double>, std::unique_ptr<MapCase>> cases;
  std::unique_ptr<MapCase>& c = cases[{name, cell_size}];
  if (!c) {
    c = std::make_unique<MapCase>();
    const std::string path = bench_worlds::DataDir() + "/movingai/maps/" + name + ".map";
    OccupancyGrid probe = LoadMovingAiMap(path, cell_size, Vec2{});
    const Vec2 half{0.5 * probe.width() * cell_size, 0.5 * probe.height() * cell_size};
    c->width = probe.width();
    c->height = probe.height();
    c->world.AddGrid(LoadMovingAiMap(path, cell_size, -half));
    c->poses = bench_worlds::FreePoses(c->world, kPoses, 0.4 * std::min(half.x, half.y), 11);
  }
  return *c;
}

void ScanMap(benchmark::State& state, const std::string& name, double cell_size) {
  MapCase& c = MapCaseFor(name, cell_size);
  const RangeSensorDef def = Sensor();
  std::size_t k = 0;
  int hits = 0;
  int beams = 0;
  for (auto _ : state) {
    Scan scan = Sense(c.world, 0.0, c.poses[k++ % c.poses.size()], def, nullptr);
    for (const double r : scan.ranges) hits += std::isfinite(r) ? 1 : 0;
    beams += static_cast<int>(scan.size());
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["cells"] = static_cast<double>(c.width) * c.height;
  state.counters["hit_fraction"] = beams > 0 ? static_cast<double>(hits) / beams : 0.0;
}

BENCHMARK_CAPTURE(ScanMap, orz900d_0_1m, std::string("orz900d"), 0.1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ScanMap, orz900d_1m, std::string("orz900d"), 1.0)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ScanMap, w_woundedcoast_0_1m, std::string("w_woundedcoast"), 0.1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(ScanMap, w_woundedcoast_1m, std::string("w_woundedcoast"), 1.0)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace centibug

BENCHMARK_MAIN();
