// Step-by-step simulation (Reset / Step / Done): the same trace as Run bit for bit, an
// observation to inspect between steps, decisions from outside, a planner swapped in.
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "centibug/planner.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"

namespace centibug {
namespace {

const std::string kScenarios = std::string(CENTIBUG_SOURCE_DIR) + "/scenarios/";

// A temporary world would dangle inside the simulator: that constructor does not exist.
static_assert(!std::is_constructible_v<Simulator, World&&, Problem, SimConfig,
                                       std::unique_ptr<Planner>>);
static_assert(std::is_constructible_v<Simulator, const World&, Problem, SimConfig,
                                      std::unique_ptr<Planner>>);

Simulator MakeSimulator(const ScenarioDef& scenario, const World& world) {
  return Simulator(world, BuildProblem(scenario), scenario.sim,
                   MakePlanner(scenario.planner.type, scenario.planner.params));
}

TEST(SimulatorStep, StepByStepIsRunBitForBit) {
  for (const char* scene : {"u_trap", "figure12", "static_field"}) {
    SCOPED_TRACE(scene);
    const ScenarioDef scenario = LoadScenario(kScenarios + scene + ".yaml");
    const World world = BuildWorld(scenario);
    const Trace whole = RunScenario(scenario, world);

    Simulator simulator = MakeSimulator(scenario, world);
    simulator.Reset();
    std::size_t steps = 0;
    while (!simulator.Done()) {
      // The observation is there to look at before the step that uses it.
      EXPECT_EQ(simulator.observation().time, static_cast<double>(steps) * scenario.dt);
      EXPECT_EQ(simulator.observation().rakes.size(),
                static_cast<std::size_t>(scenario.robot.rakes));
      simulator.Step();
      ++steps;
      ASSERT_EQ(simulator.trace().frames.size(), steps);
    }
    EXPECT_FALSE(simulator.Step());  // nothing happens after the end
    const Trace stepped = simulator.TakeTrace();
    EXPECT_EQ(stepped.outcome, whole.outcome);
    EXPECT_EQ(stepped.reason, whole.reason);
    EXPECT_EQ(TraceHash(stepped), TraceHash(whole));

    // Reset starts the same run again (same seed, same planner state).
    simulator.Reset();
    while (simulator.Step()) {
    }
    EXPECT_EQ(TraceHash(simulator.trace()), TraceHash(whole));
  }
}

// Observation::allowed_turn is worked out from the chain when asked: a copy kept past its
// step, past the run's end or past the simulator answers what it was asked in its step and
// throws for the rest, never asking a chain that moved on or is gone.
TEST(SimulatorStep, KeptObservationsNeverAskAChainThatMovedOn) {
  const ScenarioDef scenario = LoadScenario(kScenarios + "u_trap.yaml");
  const World world = BuildWorld(scenario);
  Observation asked;
  Observation unasked;
  {
    Simulator simulator = MakeSimulator(scenario, world);
    simulator.Reset();
    asked = simulator.observation();
    unasked = simulator.observation();  // shares the answers of `asked`
    const double ccw = asked.allowed_turn.ccw();
    simulator.Step();
    EXPECT_EQ(asked.allowed_turn.ccw(), ccw);
    EXPECT_THROW((void)asked.allowed_turn.cw(), std::logic_error);
    EXPECT_THROW((void)unasked.allowed_turn.cw(), std::logic_error);
    while (simulator.Step()) {
    }
    unasked = simulator.observation();  // the last one, its chain gone with the run's end
  }
  EXPECT_THROW((void)unasked.allowed_turn.Toward(-1.0), std::logic_error);
}

TEST(SimulatorStep, DecisionsFromOutsideDriveTheChain) {
  const ScenarioDef scenario = LoadScenario(kScenarios + "open_field.yaml");
  const World world = BuildWorld(scenario);
  Simulator simulator = MakeSimulator(scenario, world);
  simulator.Reset();
  const Pose2 start = simulator.observation().rakes.front();
  Decision forward;
  forward.command = {CommandType::kForward, 1.0};
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(simulator.Step(forward));
  const Pose2 head = simulator.observation().rakes.front();
  // Ten steps of v * dt along the start heading.
  const double expected = 10 * scenario.robot.speed * scenario.dt;
  EXPECT_NEAR(Distance(start.position, head.position), expected, 1e-9);
  Decision give_up;
  give_up.status = PlannerStatus::kStuck;
  give_up.reason = "user stopped";
  EXPECT_FALSE(simulator.Step(give_up));
  EXPECT_TRUE(simulator.Done());
  EXPECT_EQ(simulator.trace().outcome, Outcome::kStuck);
  EXPECT_EQ(simulator.trace().reason, "user stopped");
}

// A chain told from outside to keep turning left and driving curls into a ring: the simulator
// judges the head meeting its own rake as a self-collision (issue 10), with the rakes named.
TEST(SimulatorStep, ACurlingChainCollidesWithItself) {
  ScenarioDef scenario = LoadScenario(kScenarios + "open_field.yaml");
  scenario.robot.rakes = 10;
  const World world = BuildWorld(scenario);
  Simulator simulator = MakeSimulator(scenario, world);
  simulator.Reset();
  int steps = 0;
  while (!simulator.Done() && steps < 20000) {
    const Observation& seen = simulator.observation();
    Decision decision;
    // Turn as far as the joints allow, then a short drive: a tight spiral.
    decision.command = seen.allowed_turn.ccw() > 1e-3 && steps % 4 != 3
                           ? MotionCommand{CommandType::kTurn, seen.allowed_turn.ccw()}
                           : MotionCommand{CommandType::kForward, 0.01};
    simulator.Step(decision);
    ++steps;
  }
  const Trace& trace = simulator.trace();
  ASSERT_EQ(trace.outcome, Outcome::kCollision) << trace.reason;
  ASSERT_FALSE(trace.collisions.empty());
  const CollisionEvent& hit = trace.collisions.back();
  EXPECT_TRUE(hit.self);
  EXPECT_EQ(hit.obstacle_id, -1);
  EXPECT_GE(hit.other_rake - hit.rake, 2);  // neighbours are kept apart by their hitch
  EXPECT_NE(trace.reason.find("of its own chain (self-collision)"), std::string::npos)
      << trace.reason;
  // Before the last step the bodies were apart: the event is the contact's start.
  const std::vector<Pose2>& before = trace.frames[trace.frames.size() - 2].rakes;
  const auto body = [&](int i) {
    return MakeRectangle(before[static_cast<std::size_t>(i)], RakeLength(scenario.robot.rake),
                         scenario.robot.rake.width);
  };
  EXPECT_FALSE(PolygonsOverlap(body(hit.rake), body(hit.other_rake)));
}

TEST(SimulatorStep, APlannerSwappedInTakesOverAtReset) {
  const ScenarioDef scenario = LoadScenario(kScenarios + "long_wall.yaml");
  const World world = BuildWorld(scenario);
  Simulator simulator = MakeSimulator(scenario, world);
  simulator.SetPlanner(MakePlanner("bug2", {}));
  const Trace swapped = simulator.Run();
  ScenarioDef as_bug2 = scenario;
  as_bug2.planner = PlannerSpec{"bug2", ResolveParams(*FindPlanner("bug2"), {})};
  EXPECT_EQ(TraceHash(swapped), TraceHash(RunScenario(as_bug2, world)));
  EXPECT_NE(TraceHash(swapped), TraceHash(RunScenario(scenario, world)));
}

}  // namespace
}  // namespace centibug
