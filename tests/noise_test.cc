// Sensor and odometry noise (docs/noise.md): beam dropout and spurious returns (McGuire, de
// Croon and Tuyls, RAS 121, 2019) and odometry drift. Fractions are checked against binomial
// bounds, the drift's spread against its model over many seeds, and the true world (ranges,
// collisions, goal) against runs without noise.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "centibug/errors.h"
#include "centibug/geometry.h"
#include "centibug/random.h"
#include "centibug/range_sensor.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "centibug/world.h"

namespace centibug {
namespace {

// --- beam faults ------------------------------------------------------------------------

// A wall along y = 1; a 90 degree fan looking up from the origin hits it on every beam
// (at most sqrt(2) m away, inside range_max).
World WallWorld() {
  World world;
  world.AddStatic(Polygon{{{-100.0, 1.0}, {100.0, 1.0}, {100.0, 1.5}, {-100.0, 1.5}}});
  return world;
}
const Pose2 kFacingUp{{0.0, 0.0}, kPi / 2.0};

RangeSensorDef Fan90() {
  RangeSensorDef def;
  def.fov = kPi / 2.0;
  def.range_min = 0.1;
  return def;
}

// |count - n p| within 5 binomial standard deviations.
void ExpectBinomial(std::size_t count, std::size_t n, double p) {
  const double mean = static_cast<double>(n) * p;
  const double sigma = std::sqrt(static_cast<double>(n) * p * (1.0 - p));
  EXPECT_NEAR(static_cast<double>(count), mean, 5.0 * sigma) << "of " << n << " beams";
}

struct FaultCounts {
  std::size_t beams = 0;
  std::size_t dropped = 0;   // true return, reported none
  std::size_t spurious = 0;  // reported a range other than the true one
};

// Many scans from one fault stream, each beam compared with the noise-free scan.
FaultCounts CountFaults(const World& world, const Pose2& pose, const RangeSensorDef& def,
                        int scans) {
  RangeSensorDef clean = def;
  clean.dropout = 0.0;
  clean.spurious = 0.0;
  const Scan truth = Sense(world, 0.0, pose, clean, nullptr);
  Rng faults(7);
  FaultCounts counts;
  for (int k = 0; k < scans; ++k) {
    const Scan scan = Sense(world, 0.0, pose, def, nullptr, &faults);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      ++counts.beams;
      const double seen = scan.ranges[i];
      const double real = truth.ranges[i];
      if (!scan.HasReturn(i) && truth.HasReturn(i)) ++counts.dropped;
      if (scan.HasReturn(i) && seen != real) {
        ++counts.spurious;
        // Never longer than the truth (or range_max where nothing is hit), never below range_min.
        EXPECT_LT(seen, std::min(real, def.range_max)) << "beam " << i;
        EXPECT_GE(seen, def.range_min) << "beam " << i;
      }
    }
  }
  return counts;
}

TEST(BeamFaults, DropoutFractionIsWithinBinomialBounds) {
  RangeSensorDef def = Fan90();
  def.dropout = 0.1;
  const FaultCounts counts = CountFaults(WallWorld(), kFacingUp, def, 300);
  EXPECT_EQ(counts.beams, 300u * 91u);
  ExpectBinomial(counts.dropped, counts.beams, 0.1);
  EXPECT_EQ(counts.spurious, 0u);
}

TEST(BeamFaults, SpuriousFractionIsWithinBinomialBoundsAndNeverLongerThanTheTruth) {
  RangeSensorDef def = Fan90();
  def.spurious = 0.15;
  const FaultCounts counts = CountFaults(WallWorld(), kFacingUp, def, 300);
  ExpectBinomial(counts.spurious, counts.beams, 0.15);
  EXPECT_EQ(counts.dropped, 0u);
}

TEST(BeamFaults, BothTogetherSplitOneDraw) {
  RangeSensorDef def = Fan90();
  def.dropout = 0.3;
  def.spurious = 0.2;
  const FaultCounts counts = CountFaults(WallWorld(), kFacingUp, def, 300);
  ExpectBinomial(counts.dropped, counts.beams, 0.3);
  ExpectBinomial(counts.spurious, counts.beams, 0.2);
  def.dropout = 0.0;
  def.spurious = 1.0;  // every beam spurious
  const FaultCounts all = CountFaults(WallWorld(), kFacingUp, def, 20);
  EXPECT_EQ(all.spurious, all.beams);
}

TEST(BeamFaults, SpuriousReturnsAppearWhereNothingIsHitBelowRangeMax) {
  // Facing away from the wall: no beam has a true return.
  const Pose2 facing_down{{0.0, 0.0}, -kPi / 2.0};
  RangeSensorDef def = Fan90();
  def.spurious = 0.25;
  const FaultCounts counts = CountFaults(WallWorld(), facing_down, def, 300);
  ExpectBinomial(counts.spurious, counts.beams, 0.25);  // bounds checked inside
}

TEST(BeamFaults, SameSeedSameScanAndOtherSeedsDiffer) {
  RangeSensorDef def = Fan90();
  def.noise_stddev = 0.01;
  def.dropout = 0.1;
  def.spurious = 0.1;
  const World world = WallWorld();
  Rng noise_a(3), faults_a(4), noise_b(3), faults_b(4), noise_c(3), faults_c(5);
  const Scan a = Sense(world, 0.0, kFacingUp, def, &noise_a, &faults_a);
  const Scan b = Sense(world, 0.0, kFacingUp, def, &noise_b, &faults_b);
  const Scan c = Sense(world, 0.0, kFacingUp, def, &noise_c, &faults_c);
  EXPECT_EQ(a.ranges, b.ranges);
  EXPECT_NE(a.ranges, c.ranges);
}

TEST(BeamFaults, LeaveTheRangeNoiseDrawsAsTheyWere) {
  // The faults draw from their own stream: every beam they leave alone has exactly the
  // range of the noise-only scan from the same range-noise seed.
  RangeSensorDef noisy = Fan90();
  noisy.noise_stddev = 0.02;
  RangeSensorDef faulty = noisy;
  faulty.dropout = 0.2;
  faulty.spurious = 0.2;
  const World world = WallWorld();
  Rng noise_only(11), noise(11), faults(12);
  const Scan expected = Sense(world, 0.0, kFacingUp, noisy, &noise_only);
  const Scan scan = Sense(world, 0.0, kFacingUp, faulty, &noise, &faults);
  std::size_t same = 0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    if (scan.ranges[i] == expected.ranges[i]) ++same;
  }
  EXPECT_GT(same, scan.size() / 2);  // about 60 % are untouched
  EXPECT_EQ(noise.NextU64(), noise_only.NextU64());  // the same number of noise draws
}

TEST(BeamFaults, OffDrawsNothingAndOnNeedsAnRng) {
  Rng faults(5), fresh(5);
  const Scan scan = Sense(WallWorld(), 0.0, kFacingUp, Fan90(), nullptr, &faults);
  EXPECT_EQ(faults.NextU64(), fresh.NextU64());
  EXPECT_EQ(scan.ranges, Sense(WallWorld(), 0.0, kFacingUp, Fan90(), nullptr).ranges);
  RangeSensorDef def = Fan90();
  def.dropout = 0.5;
  EXPECT_THROW(Sense(WallWorld(), 0.0, kFacingUp, def, nullptr), std::invalid_argument);
}

// --- odometry drift ---------------------------------------------------------------------

// Plays a fixed list of commands whatever it sees, and records what it was shown.
class ScriptPlanner : public Planner {
 public:
  explicit ScriptPlanner(std::vector<MotionCommand> script) : script_(std::move(script)) {}
  void Reset(const Problem&) override {
    step_ = 0;
    seen.clear();
  }
  Decision Step(const Observation& observation) override {
    seen.push_back(observation);
    Decision decision;
    if (step_ < script_.size()) decision.command = script_[step_++];
    return decision;
  }
  std::vector<Observation> seen;

 private:
  std::vector<MotionCommand> script_;
  std::size_t step_ = 0;
};

// `steps` steps of one command.
void Repeat(std::vector<MotionCommand>& script, CommandType type, double amount, int steps) {
  for (int i = 0; i < steps; ++i) script.push_back({type, amount});
}

// Forward 1 m, turn 90 degrees left, forward 0.5 m, back 0.3 m, pan, turn right.
std::vector<MotionCommand> Tour() {
  std::vector<MotionCommand> script;
  Repeat(script, CommandType::kForward, 1.0, 100);  // 0.2 m/s x 0.05 s = 0.01 m a step
  Repeat(script, CommandType::kTurn, 1.0, 32);      // 1 rad/s: 0.05 rad a step
  Repeat(script, CommandType::kForward, 1.0, 50);
  Repeat(script, CommandType::kReverse, 1.0, 30);
  Repeat(script, CommandType::kPan, 0.5, 10);
  Repeat(script, CommandType::kTurn, -1.0, 20);
  return script;
}

Problem OpenProblem(int rakes = 4) {
  Problem problem;
  problem.start = {0.0, 0.0};
  problem.goal = {50.0, 50.0};  // never reached: the script runs to its end
  problem.chain.rakes = rakes;
  problem.chain.max_joint_angle = kPi;  // any turn allowed, so the script is what happens
  return problem;
}

struct RunResult {
  Trace trace;
  std::vector<Observation> seen;
};

RunResult Simulate(const World& world, const Problem& problem, std::vector<MotionCommand> script,
             std::uint64_t seed = 1, std::int64_t max_steps = -1) {
  SimConfig config;
  config.seed = seed;
  // By default the run ends (timeout) when the script does.
  config.max_steps = max_steps > 0 ? max_steps : static_cast<std::int64_t>(script.size());
  auto planner = std::make_unique<ScriptPlanner>(script);
  ScriptPlanner* seen = planner.get();
  Simulator sim(world, problem, config, std::move(planner));
  sim.Reset();
  while (sim.Step()) {
  }
  return {sim.TakeTrace(), seen->seen};
}

void ExpectSamePose(const Pose2& a, const Pose2& b) {
  EXPECT_EQ(a.position.x, b.position.x);
  EXPECT_EQ(a.position.y, b.position.y);
  EXPECT_EQ(a.heading, b.heading);
}

// Bit patterns of ranges, so that NaN (unknown: the own body) compares equal to itself.
std::vector<std::uint64_t> RangeBits(const std::vector<double>& ranges) {
  std::vector<std::uint64_t> bits;
  for (const double r : ranges) bits.push_back(std::bit_cast<std::uint64_t>(r));
  return bits;
}

TEST(OdometryDrift, TheTrueTraceIsTheSameWithAndWithoutDrift) {
  World world = WallWorld();  // something to see, ranges in the trace
  Problem problem = OpenProblem();
  problem.start = {0.0, -2.0};
  problem.sensor.noise_stddev = 0.01;  // the other streams keep their numbers too
  problem.sensor.dropout = 0.05;
  const std::int64_t steps = static_cast<std::int64_t>(Tour().size());
  const RunResult truth = Simulate(world, problem, Tour(), 1, steps);
  problem.chain.odometry = {0.05, 0.05};
  const RunResult drift = Simulate(world, problem, Tour(), 1, steps);

  ASSERT_EQ(truth.trace.frames.size(), drift.trace.frames.size());
  EXPECT_EQ(truth.trace.outcome, drift.trace.outcome);
  for (std::size_t k = 0; k < truth.trace.frames.size(); ++k) {
    const Frame& a = truth.trace.frames[k];
    const Frame& b = drift.trace.frames[k];
    ASSERT_EQ(a.rakes.size(), b.rakes.size());
    for (std::size_t i = 0; i < a.rakes.size(); ++i) ExpectSamePose(a.rakes[i], b.rakes[i]);
    // Cast from the true pose: the same bits (beams on the own body are NaN in both).
    EXPECT_EQ(RangeBits(a.scan_ranges), RangeBits(b.scan_ranges)) << "step " << k;
    ExpectSamePose(a.scan_pose, b.scan_pose);                  // the true sensor pose
    EXPECT_FALSE(a.believed_head.has_value());
    ASSERT_TRUE(b.believed_head.has_value());
  }
  // The planner was shown other poses, and so a different trace hash.
  const Pose2 seen_truth = truth.seen.back().rakes.front();
  const Pose2 seen_drift = drift.seen.back().rakes.front();
  EXPECT_GT(Distance(seen_truth.position, seen_drift.position), 1e-4);
  EXPECT_NE(TraceHash(truth.trace), TraceHash(drift.trace));
  // Without drift the planner sees the truth bit for bit.
  ExpectSamePose(seen_truth, truth.trace.frames[truth.seen.size() - 2].rakes.front());
}

TEST(OdometryDrift, TheObservedChainIsTheTrueOneMovedRigidly) {
  Problem problem = OpenProblem(5);
  problem.chain.odometry = {0.1, 0.1};
  const World world;
  const RunResult run = Simulate(world, problem, Tour());
  const std::vector<Observation>& seen = run.seen;
  ASSERT_EQ(seen.size(), Tour().size());
  for (std::size_t k = 1; k < seen.size(); ++k) {
    const std::vector<Pose2>& believed = seen[k].rakes;
    const std::vector<Pose2>& real = run.trace.frames[k - 1].rakes;  // after step k - 1
    const double rotation = WrapAngle(believed[0].heading - real[0].heading);
    for (std::size_t i = 1; i < real.size(); ++i) {
      EXPECT_NEAR(Distance(believed[i].position, believed[0].position),
                  Distance(real[i].position, real[0].position), 1e-12);
      EXPECT_NEAR(WrapAngle(believed[i].heading - real[i].heading), rotation, 1e-12);
    }
    // The scan's pose is the head's believed pose turned by the (true) pan.
    EXPECT_NEAR(Distance(seen[k].scan.sensor_pose.position, believed[0].position), 0.0, 1e-12);
    EXPECT_NEAR(WrapAngle(seen[k].scan.sensor_pose.heading - believed[0].heading),
                seen[k].sensor_pan, 1e-12);
    // Joint encoders are not odometry: what the joints allow stays true.
    EXPECT_GE(seen[k].reversible_distance, 0.0);
  }
}

TEST(OdometryDrift, ReversingRetracesTheBelief) {
  // Systematic errors undo themselves when the same wheel turns are driven back.
  std::vector<MotionCommand> script;
  Repeat(script, CommandType::kForward, 1.0, 80);
  Repeat(script, CommandType::kReverse, 1.0, 80);
  Problem problem = OpenProblem();
  problem.chain.odometry = {0.2, 0.0};
  const RunResult run = Simulate(World{}, problem, script, 3, 160);
  const Pose2 start = run.seen.front().rakes.front();
  const Pose2 middle = *run.trace.frames[79].believed_head;
  const Pose2 end = *run.trace.frames.back().believed_head;
  EXPECT_GT(Distance(middle.position, run.trace.frames[79].rakes.front().position), 1e-3);
  EXPECT_NEAR(Distance(end.position, start.position), 0.0, 1e-9);
  EXPECT_NEAR(WrapAngle(end.heading - start.heading), 0.0, 1e-9);
}

// Sample standard deviation and mean of `values`.
struct Spread {
  double mean = 0.0;
  double stddev = 0.0;
};
Spread SpreadOf(const std::vector<double>& values) {
  Spread s;
  for (double v : values) s.mean += v;
  s.mean /= static_cast<double>(values.size());
  for (double v : values) s.stddev += (v - s.mean) * (v - s.mean);
  s.stddev = std::sqrt(s.stddev / static_cast<double>(values.size() - 1));
  return s;
}

// The sample std of n normal values is within 20 % of sigma by a wide margin (its relative
// error has std 1 / sqrt(2 (n - 1)), 3.5 % for n = 400: 20 % is more than 5 sigma).
void ExpectSpread(const std::vector<double>& values, double sigma) {
  const Spread s = SpreadOf(values);
  EXPECT_NEAR(s.stddev, sigma, 0.2 * sigma);
  EXPECT_NEAR(s.mean, 0.0, 5.0 * sigma / std::sqrt(static_cast<double>(values.size())));
}

TEST(OdometryDrift, ErrorAfterLMetresStraightMatchesTheModel) {
  // docs/noise.md: after L metres straight the along-track error has std per_metre * L,
  // the heading error per_metre * L rad and the lateral error per_metre * L^2 / 2.
  const double per_metre = 0.05;
  const double length = 2.0;
  std::vector<MotionCommand> script;
  Repeat(script, CommandType::kForward, 10.0, 200);  // 200 x 0.01 m
  Problem problem = OpenProblem(1);
  problem.chain.odometry = {per_metre, 0.0};
  std::vector<double> along, lateral, heading;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const RunResult run = Simulate(World{}, problem, script, seed, 200);
    const Frame& last = run.trace.frames.back();
    ASSERT_NEAR(last.rakes.front().position.x, length, 1e-9);
    const Pose2& believed = *last.believed_head;
    along.push_back(believed.position.x - length);
    lateral.push_back(believed.position.y);
    heading.push_back(believed.heading);
  }
  ExpectSpread(along, per_metre * length);
  ExpectSpread(heading, per_metre * length);
  ExpectSpread(lateral, per_metre * length * length / 2.0);
}

TEST(OdometryDrift, HeadingErrorAfterATurnMatchesTheModel) {
  // Turning in place a radians: heading error std per_radian * a, no position error.
  const double per_radian = 0.05;
  std::vector<MotionCommand> script;
  Repeat(script, CommandType::kTurn, 100.0, 60);  // 60 x 0.05 rad = 3 rad
  Problem problem = OpenProblem(1);
  problem.chain.odometry = {0.0, per_radian};
  std::vector<double> heading;
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    const RunResult run = Simulate(World{}, problem, script, seed, 60);
    const Frame& last = run.trace.frames.back();
    ASSERT_NEAR(last.rakes.front().heading, 3.0, 1e-9);
    EXPECT_NEAR(Distance(last.believed_head->position, {0.0, 0.0}), 0.0, 1e-12);
    heading.push_back(WrapAngle(last.believed_head->heading - 3.0));
  }
  ExpectSpread(heading, per_radian * 3.0);
}

TEST(OdometryDrift, CollisionsAndTheGoalAreJudgedOnTheTrueChain) {
  World world;
  world.AddStatic(Polygon{{{1.0, -1.0}, {1.1, -1.0}, {1.1, 1.0}, {1.0, 1.0}}});
  std::vector<MotionCommand> script;
  Repeat(script, CommandType::kForward, 10.0, 300);
  Problem problem = OpenProblem();
  problem.goal = {5.0, 0.0};
  const RunResult truth = Simulate(world, problem, script);
  problem.chain.odometry = {0.5, 0.5};  // a wildly wrong belief
  const RunResult drift = Simulate(world, problem, script);
  ASSERT_EQ(truth.trace.outcome, Outcome::kCollision);
  EXPECT_EQ(drift.trace.outcome, Outcome::kCollision);
  ASSERT_EQ(drift.trace.frames.size(), truth.trace.frames.size());
  EXPECT_EQ(drift.trace.collisions.front().time, truth.trace.collisions.front().time);
  const Frame& hit = drift.trace.frames.back();
  EXPECT_GT(Distance(hit.believed_head->position, hit.rakes.front().position), 1e-3);

  // The same drive with the goal before the wall: reached where the true head is.
  problem.goal = {0.5, 0.0};
  const RunResult reached = Simulate(world, problem, script);
  problem.chain.odometry = {};
  const RunResult reached_truth = Simulate(world, problem, script);
  EXPECT_EQ(reached.trace.outcome, Outcome::kReached);
  EXPECT_EQ(reached.trace.frames.size(), reached_truth.trace.frames.size());
}

TEST(OdometryDrift, SameSeedSameDriftOtherSeedOther) {
  Problem problem = OpenProblem();
  problem.chain.odometry = {0.02, 0.01};
  const RunResult a = Simulate(World{}, problem, Tour(), 5);
  const RunResult b = Simulate(World{}, problem, Tour(), 5);
  const RunResult c = Simulate(World{}, problem, Tour(), 6);
  EXPECT_EQ(TraceHash(a.trace), TraceHash(b.trace));
  EXPECT_NE(TraceHash(a.trace), TraceHash(c.trace));
}

// --- loader -----------------------------------------------------------------------------

const std::string kTask = "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n";

ScenarioDef Parse(const std::string& text) { return ParseScenario(text, "test.yaml", "."); }

TEST(NoiseFields, DefaultsAreOffAndValuesAreRead) {
  const ScenarioDef plain = Parse(kTask);
  EXPECT_EQ(plain.sensor.dropout, 0.0);
  EXPECT_EQ(plain.sensor.spurious, 0.0);
  EXPECT_EQ(plain.robot.odometry.per_metre, 0.0);
  EXPECT_EQ(plain.robot.odometry.per_radian, 0.0);
  const ScenarioDef noisy =
      Parse(kTask + "sensor: {dropout: 0.05, spurious: 0.02}\n"
                    "robot:\n  odometry: {per_metre: 0.02, per_radian: 0.01}\n");
  EXPECT_EQ(noisy.sensor.dropout, 0.05);
  EXPECT_EQ(noisy.sensor.spurious, 0.02);
  EXPECT_EQ(noisy.robot.odometry.per_metre, 0.02);
  EXPECT_EQ(noisy.robot.odometry.per_radian, 0.01);
  EXPECT_EQ(BuildProblem(noisy).chain.odometry.per_metre, 0.02);
  EXPECT_EQ(BuildProblem(noisy).sensor.spurious, 0.02);
  // The limits themselves are allowed.
  const ScenarioDef edges = Parse(kTask + "sensor: {dropout: 0.4, spurious: 0.6}\n"
                                          "robot: {odometry: {per_metre: 1, per_radian: 0}}\n");
  EXPECT_EQ(edges.sensor.dropout + edges.sensor.spurious, 1.0);
}

TEST(NoiseFields, BadValuesNameTheirLineAndField) {
  struct Bad {
    std::string text;
    int line;
    std::string field;
    std::string message;
  };
  const std::vector<Bad> cases = {
      {"sensor:\n  dropout: -0.1\n", 3, "sensor.dropout", "must be in [0, 1], got -0.1"},
      {"sensor:\n  dropout: 1.5\n", 3, "sensor.dropout", "must be in [0, 1], got 1.5"},
      {"sensor:\n  spurious: 2\n", 3, "sensor.spurious", "must be in [0, 1], got 2"},
      {"sensor:\n  spurious: lots\n", 3, "sensor.spurious", "expected a number"},
      {"sensor:\n  dropout: \"0.1\"\n", 3, "sensor.dropout", "got the string '0.1'"},
      {"sensor:\n  dropout: .nan\n", 3, "sensor.dropout", "expected a number"},
      {"sensor:\n  dropout: 0.7\n  spurious: 0.4\n", 4, "sensor.spurious",
       "dropout + spurious must be <= 1, got 0.7 + 0.4"},
      {"robot:\n  odometry: {per_metre: -0.02}\n", 3, "robot.odometry.per_metre",
       "must be in [0, 1], got -0.02"},
      {"robot:\n  odometry:\n    per_radian: 1.01\n", 4, "robot.odometry.per_radian",
       "must be in [0, 1], got 1.01"},
      {"robot:\n  odometry: {per_metre: x}\n", 3, "robot.odometry.per_metre",
       "expected a number"},
      {"robot:\n  odometry: {per_meter: 0.02}\n", 3, "robot.odometry.per_meter",
       "unknown key 'per_meter'"},
      {"robot:\n  odometry: 0.02\n", 3, "robot.odometry", "expected a mapping"},
  };
  for (const Bad& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      Parse(kTask + c.text);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_EQ(error.file(), "test.yaml");
      EXPECT_EQ(error.line(), c.line) << error.what();
      EXPECT_EQ(error.field(), c.field) << error.what();
      EXPECT_NE(error.message().find(c.message), std::string::npos) << error.what();
    }
  }
}

TEST(NoiseFields, AScenarioWithEveryNoiseRunsTheSameTwice) {
  const std::string text = std::string(CENTIBUG_SOURCE_DIR) + "/scenarios/long_wall.yaml";
  ScenarioDef scenario = LoadScenario(text);
  scenario.sensor.noise_stddev = 0.01;
  scenario.sensor.dropout = 0.05;
  scenario.sensor.spurious = 0.01;
  scenario.robot.odometry = {0.02, 0.01};
  scenario.sim.max_time = 20.0;  // whatever the planner makes of it: deterministic
  const World world = BuildWorld(scenario);
  const Trace a = RunScenario(scenario, world);
  const Trace b = RunScenario(scenario, world);
  EXPECT_EQ(TraceHash(a), TraceHash(b));
  ASSERT_FALSE(a.frames.empty());
  EXPECT_TRUE(a.frames.back().believed_head.has_value());
}

}  // namespace
}  // namespace centibug
