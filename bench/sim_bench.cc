// The planner and the simulator: one MCSB decision step early and late in a long patrol,
// the planner step of MCSB and CSB on the largest MovingAI maps, one full simulation step,
// and whole-run throughput on the canonical scenes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_worlds.h"
#include "centibug/bench.h"
#include "centibug/errors.h"
#include "centibug/planner.h"
#include "centibug/random.h"
#include "centibug/range_sensor.h"
#include "centibug/robot.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "planners/mcsb.h"

namespace centibug {
namespace {

// --- a long patrol ------------------------------------------------------------
// A 2 km strip, 20 m wide, of seeded rectangles at a tenth of the scan benchmarks' density;
// the goal at the far end keeps MCSB deciding for well over 100,000 steps.
constexpr double kPatrolLength = 2000.0;   // [m]
constexpr double kPatrolHalfWidth = 10.0;  // [m]
constexpr double kPatrolDensity = 0.025;   // rectangles per m^2

World PatrolWorld() {
  World world;
  Rng rng(424242);
  const int count = static_cast<int>(kPatrolLength * 2.0 * kPatrolHalfWidth * kPatrolDensity);
  for (int i = 0; i < count; ++i) {
    const Vec2 c{rng.Uniform(3.0, kPatrolLength), rng.Uniform(-kPatrolHalfWidth, kPatrolHalfWidth)};
    world.AddStatic(MakeRectangle(Pose2{c, rng.Uniform(-kPi, kPi)}, rng.Uniform(0.2, 1.0),
                                  rng.Uniform(0.2, 1.0)));
  }
  return world;
}

Problem PatrolProblem() {
  Problem problem;
  problem.start = {0.5, 0.0};
  problem.goal = {kPatrolLength + 2.0, 0.0};
  return problem;
}

// The simulator's step (Simulator::Run) without collision checks and recording: sense,
// decide, execute. The planner step is timed alone.
class Patrol {
 public:
  Patrol()
      : world_(PatrolWorld()),
        problem_(PatrolProblem()),
        chain_(problem_.chain, Pose2{problem_.start, problem_.start_heading}),
        planner_(MakePlanner("mcsb", {})) {
    planner_->Reset(problem_);
  }

  /// Runs one step; returns the wall time of Planner::Step [s], or a negative value once the
  /// planner has stopped.
  double Step() {
    Observation observation;
    observation.time = t_;
    observation.rakes = chain_.RakePoses();
    observation.sensor_pan = chain_.pan();
    observation.scan = Sense(world_, t_, chain_.SensorPose(), problem_.sensor, nullptr);
    observation.allowed_turn = TurnLimits(chain_.AllowedTurn(+1), chain_.AllowedTurn(-1));
    observation.reversible_distance = chain_.ReversibleDistance();
    returns_ = 0;
    for (std::size_t i = 0; i < observation.scan.size(); ++i) {
      if (observation.scan.HasReturn(i)) ++returns_;
    }
    const auto start = std::chrono::steady_clock::now();
    const Decision decision = planner_->Step(observation);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (decision.status != PlannerStatus::kRunning) {
      stopped_ = decision.reason.empty() ? "stopped" : decision.reason;
      return -1.0;
    }
    Execute(decision.command);
    ++step_;
    t_ = static_cast<double>(step_) * problem_.dt;
    return seconds;
  }
  std::int64_t step() const { return step_; }
  /// Beams of the last scan that returned.
  std::size_t returns() const { return returns_; }
  const std::string& stopped() const { return stopped_; }
  double progress() const { return chain_.Head().position.x; }
  planners::McsbPlanner::MemoryStats Memory() const {
    return dynamic_cast<const planners::McsbPlanner&>(*planner_).Memory();
  }

 private:
  void Execute(const MotionCommand& command) {
    const double max_turn = problem_.chain.turn_rate * problem_.dt;
    const double max_move = problem_.chain.speed * problem_.dt;
    if (!std::isfinite(command.amount)) return;
    switch (command.type) {
      case CommandType::kStop:
        break;
      case CommandType::kTurn:
        chain_.Turn(std::copysign(std::min(std::abs(command.amount), max_turn), command.amount));
        break;
      case CommandType::kForward:
        if (command.amount > 0.0) chain_.Forward(std::min(command.amount, max_move));
        break;
      case CommandType::kReverse:
        if (command.amount > 0.0) chain_.Reverse(std::min(command.amount, max_move), max_turn);
        break;
      case CommandType::kPan:
        chain_.Pan(std::clamp(command.amount - chain_.pan(), -max_turn, max_turn),
                   problem_.sensor.pan_limit);
        break;
    }
  }

  World world_;
  Problem problem_;
  Chain chain_;
  std::unique_ptr<Planner> planner_;
  double t_ = 0.0;
  std::int64_t step_ = 0;
  std::string stopped_;
  std::size_t returns_ = 0;
};

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
  std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
  return values[k];
}

// Times the planner over the `state.iterations()` steps that follow step `state.range(0)`.
void BM_McsbStep(benchmark::State& state) {
  const std::int64_t at = state.range(0);
  Patrol patrol;
  while (patrol.step() < at) {
    if (patrol.Step() < 0.0) {
      state.SkipWithError(("the patrol stopped early: " + patrol.stopped()).c_str());
      return;
    }
  }
  std::vector<double> micros;
  double returns = 0.0;
  for (auto _ : state) {
    const double seconds = patrol.Step();
    returns += static_cast<double>(patrol.returns());
    if (seconds < 0.0) {
      state.SkipWithError(("the patrol stopped: " + patrol.stopped()).c_str());
      return;
    }
    state.SetIterationTime(seconds);
    micros.push_back(seconds * 1e6);
  }
  const planners::McsbPlanner::MemoryStats memory = patrol.Memory();
  state.counters["median_us"] = Quantile(micros, 0.5);
  state.counters["p90_us"] = Quantile(micros, 0.9);
  state.counters["max_us"] = *std::max_element(micros.begin(), micros.end());
  state.counters["x_m"] = patrol.progress();
  // The planner's per-scan work grows with the beams that return (the scene, not the run).
  state.counters["returns"] = returns / static_cast<double>(std::max<std::size_t>(micros.size(), 1));
  state.counters["S_obs"] = static_cast<double>(memory.static_points);
  state.counters["T1"] = static_cast<double>(memory.visited);
  state.counters["SG"] = static_cast<double>(memory.sub_goals);
  state.counters["waypoints"] = static_cast<double>(memory.waypoints);
}
BENCHMARK(BM_McsbStep)
    ->Arg(100)
    ->Arg(10000)
    ->Arg(30000)
    ->Arg(100000)
    ->Iterations(2000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

// --- grid maps -------------------------------------------------------------------
// The planner step on the four largest MovingAI maps of the data folder (orz900d,
// w_woundedcoast, brc202d, den520d) at 0.2 m per cell, the scale of suites/full.yaml: two
// rows of each map's .scen file, picked as `centibug bench` picks them (rows: 2, every
// bucket, so long paths too), run by the full simulator. Grid maps give many more returns per
// scan than the patrol (walls everywhere within the 3 m range), hence a big S_obs. Time limit
// as in full.yaml but with the octile length for the optimal one: 10 x octile / speed, at
// least 60 s, at most 600 s. Only Planner::Step is timed (steady_clock per call).
const std::vector<std::string>& GridMaps() {
  static const std::vector<std::string> maps = {"orz900d", "w_woundedcoast", "brc202d",
                                                "den520d"};
  return maps;
}

struct GridCase {
  std::string name;
  ScenarioDef scenario;
  World world;
};

struct GridCases {
  std::vector<std::unique_ptr<GridCase>> cases;
  std::string missing;  ///< maps not found in the data folder ("" = none)
};

const GridCases& LoadGridCases() {
  static const GridCases loaded = [] {
    GridCases out;
    LoadOptions options;
    options.data_dir = bench_worlds::DataDir();
    std::string yaml = "name: sim_bench_grid\nmovingai:\n";
    for (const std::string& map : GridMaps()) {
      const std::string relative = "movingai/maps/" + map + ".map";
      if (!std::filesystem::is_regular_file(options.data_dir + "/" + relative)) {
        out.missing += (out.missing.empty() ? "" : ", ") + options.data_dir + "/" + relative;
        continue;
      }
      yaml += "  - {map: " + relative + ", cell_size: 0.2, rows: 2}\n";
    }
    if (yaml.find("map:") == std::string::npos) return out;  // none of them is there
    yaml += "planners: [mcsb]\n";
    const bench::Suite suite = bench::ParseSuite(yaml, "sim_bench_grid", ".", options);
    for (const bench::BenchCase& c : suite.cases) {
      auto grid_case = std::make_unique<GridCase>();
      grid_case->name = c.name;
      grid_case->scenario = ParseScenario(c.yaml, c.source, c.base_dir, options);
      const double scaled = 10.0 * c.octile_m.value_or(0.0) / grid_case->scenario.robot.speed;
      grid_case->scenario.sim.max_time =
          std::min(grid_case->scenario.sim.max_time, std::max(60.0, scaled));
      grid_case->world = BuildWorld(grid_case->scenario);
      out.cases.push_back(std::move(grid_case));
    }
    return out;
  }();
  return loaded;
}

// Times every Planner::Step of the planner it wraps.
class TimedPlanner : public Planner {
 public:
  TimedPlanner(std::unique_ptr<Planner> inner, std::vector<double>* micros)
      : inner_(std::move(inner)), micros_(micros) {}
  void Reset(const Problem& problem) override { inner_->Reset(problem); }
  Decision Step(const Observation& observation) override {
    const auto start = std::chrono::steady_clock::now();
    Decision decision = inner_->Step(observation);
    micros_->push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
            .count());
    return decision;
  }

 private:
  std::unique_ptr<Planner> inner_;
  std::vector<double>* micros_;
};

// Every grid case once per iteration with `planner` (its default parameters); the counters
// are over all planner steps of the iteration. Time = planner time only, per step.
void GridStep(benchmark::State& state, const std::string& planner) {
  const GridCases* cases = nullptr;
  try {
    cases = &LoadGridCases();
  } catch (const std::exception& error) {
    state.SkipWithError((std::string("grid maps could not be loaded: ") + error.what()).c_str());
    return;
  }
  if (cases->cases.empty()) {
    state.SkipWithError(("MovingAI maps not found (" + cases->missing +
                         "); set CENTIBUG_DATA to the data folder")
                            .c_str());
    return;
  }
  // Maps that are not there are left out of the set, and the label says so.
  if (!cases->missing.empty()) state.SetLabel("missing: " + cases->missing);
  std::vector<double> micros;
  double returns = 0.0;
  std::int64_t reached = 0;
  for (auto _ : state) {
    micros.clear();
    returns = 0.0;
    reached = 0;
    for (const std::unique_ptr<GridCase>& c : cases->cases) {
      Simulator simulator(c->world, BuildProblem(c->scenario), c->scenario.sim,
                          std::make_unique<TimedPlanner>(
                              MakePlanner(planner, {}), &micros));
      simulator.Reset();
      while (!simulator.Done()) {
        const Scan& scan = simulator.observation().scan;
        for (std::size_t i = 0; i < scan.size(); ++i) returns += scan.HasReturn(i) ? 1.0 : 0.0;
        simulator.Step();
      }
      reached += simulator.trace().outcome == Outcome::kReached ? 1 : 0;
    }
    double total = 0.0;
    for (const double us : micros) total += us;
    state.SetIterationTime(total * 1e-6 / static_cast<double>(std::max<std::size_t>(micros.size(), 1)));
  }
  const double steps = static_cast<double>(std::max<std::size_t>(micros.size(), 1));
  double total = 0.0;
  for (const double us : micros) total += us;
  state.counters["median_us"] = Quantile(micros, 0.5);
  state.counters["p90_us"] = Quantile(micros, 0.9);
  state.counters["mean_us"] = total / steps;
  state.counters["steps"] = static_cast<double>(micros.size());
  state.counters["runs"] = static_cast<double>(cases->cases.size());
  state.counters["reached"] = static_cast<double>(reached);
  state.counters["returns"] = returns / steps;
}

void RegisterGridSteps() {
  for (const std::string planner : {"mcsb", "csb"}) {
    benchmark::RegisterBenchmark(("BM_GridStep/" + planner).c_str(), GridStep, planner)
        ->Iterations(1)
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
  }
}

// --- whole runs -----------------------------------------------------------------

const std::vector<std::string>& CanonicalScenes() {
  // The static scenes of MCSB's promises in tests/conformance_test.cc (kMcsbPromises).
  static const std::vector<std::string> scenes = {
      "open_field", "long_wall",  "u_trap",        "u_trap_inside",   "narrow_gap",
      "wide_gap",   "small_maze", "enclosed_goal", "movingai_random", "static_field"};
  return scenes;
}

struct SceneCase {
  ScenarioDef scenario;
  World world;
};

SceneCase& SceneFor(const std::string& name) {
  static std::map<std::string, std::unique_ptr<SceneCase>> cases;
  std::unique_ptr<SceneCase>& c = cases[name];
  if (!c) {
    c = std::make_unique<SceneCase>();
    c->scenario = LoadScenario(std::string(CENTIBUG_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    c->world = BuildWorld(c->scenario);
  }
  return *c;
}

// A whole run (Simulator::Run: sense, plan, execute, continuous collision and clearance of
// every rake, one recorded frame) per iteration; steps_per_s is the throughput per core.
void WholeRun(benchmark::State& state, const std::string& scene) {
  SceneCase& c = SceneFor(scene);
  std::int64_t steps = 0;
  for (auto _ : state) {
    const Trace trace = RunScenario(c.scenario, c.world);
    steps += static_cast<std::int64_t>(trace.frames.size());
    benchmark::DoNotOptimize(trace.frames.data());
  }
  state.counters["steps_per_run"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Every canonical scene once per iteration: the throughput of the set.
void BM_WholeRun_AllCanonical(benchmark::State& state) {
  for (const std::string& scene : CanonicalScenes()) SceneFor(scene);
  std::int64_t steps = 0;
  for (auto _ : state) {
    for (const std::string& scene : CanonicalScenes()) {
      const SceneCase& c = SceneFor(scene);
      const Trace trace = RunScenario(c.scenario, c.world);
      steps += static_cast<std::int64_t>(trace.frames.size());
    }
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeRun_AllCanonical)->Unit(benchmark::kMillisecond);

// The shipped scenes with moving obstacles (no golden hashes), where World::SweptHit's
// moving-obstacle test runs every step; crowd_eth needs the data folder's ETH tracks.
const std::vector<std::string>& MovingScenes() {
  static const std::vector<std::string> scenes = {
      "figure12",       "moving_cross", "moving_head_on",      "moving_overtake",
      "moving_several", "moving_tail",  "moving_stop_turn_go", "crowd_eth"};
  return scenes;
}

void RegisterWholeRuns() {
  for (const std::string& scene : CanonicalScenes()) {
    benchmark::RegisterBenchmark(("BM_WholeRun/" + scene).c_str(), WholeRun, scene)
        ->Unit(benchmark::kMillisecond);
  }
  for (const std::string& scene : MovingScenes()) {
    benchmark::RegisterBenchmark(("BM_WholeRun/" + scene).c_str(), WholeRun, scene)
        ->Unit(benchmark::kMillisecond);
  }
}

// One full simulation step in the rectangle fields of the scan benchmarks: a Simulator run
// of a fixed number of steps through a field of K rectangles, per step.
void BM_SimStep(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  const bench_worlds::RectField field = bench_worlds::MakeRectField(count, 99);
  World world = bench_worlds::WorldOf(field);
  Problem problem;
  // The first free sensor pose where the whole chain (heading +x) is clear of obstacles.
  for (const Pose2& pose : bench_worlds::FreePoses(world, 200, 5.0, 3)) {
    const Chain chain(problem.chain, Pose2{pose.position, 0.0});
    bool clear = true;
    for (int i = 0; i < chain.size() && clear; ++i)
      clear = !world.Overlaps(chain.RakePolygon(i), 0.0);
    if (clear) {
      problem.start = pose.position;
      break;
    }
  }
  problem.start_heading = 0.0;
  problem.goal = problem.start + Vec2{0.9 * field.half_side, 0.0};
  SimConfig config;
  config.max_steps = 500;
  config.stop_on_collision = false;
  std::int64_t steps = 0;
  for (auto _ : state) {
    Simulator simulator(world, problem, config, MakePlanner("mcsb", {}));
    const Trace trace = simulator.Run();
    steps += static_cast<std::int64_t>(trace.frames.size());
  }
  state.counters["us_per_step"] = benchmark::Counter(
      static_cast<double>(steps) * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["steps_per_run"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_SimStep)->Arg(100)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace centibug

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  centibug::RegisterGridSteps();
  centibug::RegisterWholeRuns();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
