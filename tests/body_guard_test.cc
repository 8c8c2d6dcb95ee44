// The body guard (issue 10): a step that would bring the head within 5 mm of its own rakes
// is found, from the observed poses alone, and a wrapped planner asking for it stops.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "centibug/planner.h"
#include "centibug/random.h"
#include "centibug/robot.h"
#include "planners/common/body_guard.h"
#include "planners/common/own_path.h"
#include "scene_runner.h"

namespace centibug::planner_common {
namespace {

// A chain curled into a ring by turning left and driving: the observation of its poses.
Observation Curled(const ChainDef& def, int cycles) {
  Chain chain(def, {{0.0, 0.0}, 0.0});
  for (int k = 0; k < cycles; ++k) {
    chain.Turn(chain.AllowedTurn(+1));
    chain.Forward(0.01);
  }
  Observation observation;
  observation.rakes = chain.RakePoses();
  return observation;
}

Problem ProblemFor(const ChainDef& def) {
  Problem problem;
  problem.chain = def;
  return problem;
}

TEST(BodyGuard, FindsTheRakeAForwardStepWouldMeet) {
  ChainDef def;
  def.rakes = 10;
  const Problem problem = ProblemFor(def);
  const MotionCommand forward{CommandType::kForward, 1.0};
  // Straight, nothing is near the head.
  EXPECT_FALSE(StepMeetsOwnBody(Curled(def, 0), problem, forward));
  // Curl until the head's next step meets the chain: a rake from the second follower on.
  int cycles = 0;
  std::optional<int> meets;
  for (; cycles < 400 && !meets; ++cycles) meets = StepMeetsOwnBody(Curled(def, cycles), problem, forward);
  ASSERT_TRUE(meets.has_value());
  EXPECT_GE(*meets, 2);
  // One step before that, the body was still out of the way (the guard is not too eager).
  EXPECT_FALSE(StepMeetsOwnBody(Curled(def, cycles - 2), problem, forward));
  // Pans, stops and reverses are never stopped.
  EXPECT_FALSE(StepMeetsOwnBody(Curled(def, cycles - 1), problem, {CommandType::kPan, 1.0}));
  EXPECT_FALSE(StepMeetsOwnBody(Curled(def, cycles - 1), problem, {CommandType::kReverse, 1.0}));
}

// A planner that always asks to drive on.
class DriveOn final : public Planner {
 public:
  void Reset(const Problem&) override {}
  Decision Step(const Observation&) override {
    Decision decision;
    decision.command = {CommandType::kForward, 1.0};
    return decision;
  }
};

TEST(BodyGuard, AWrappedPlannerStopsStuckNamingTheRake) {
  ChainDef def;
  def.rakes = 10;
  const Problem problem = ProblemFor(def);
  std::unique_ptr<Planner> guarded = GuardBody(std::make_unique<DriveOn>());
  guarded->Reset(problem);
  EXPECT_EQ(guarded->Step(Curled(def, 0)).status, PlannerStatus::kRunning);
  Observation curled;
  for (int cycles = 0; cycles < 400; ++cycles) {
    curled = Curled(def, cycles);
    if (StepMeetsOwnBody(curled, problem, {CommandType::kForward, 1.0})) break;
  }
  const Decision stopped = guarded->Step(curled);
  EXPECT_EQ(stopped.status, PlannerStatus::kStuck);
  EXPECT_EQ(stopped.command.type, CommandType::kStop);
  EXPECT_NE(stopped.reason.find("of its own chain (body guard)"), std::string::npos)
      << stopped.reason;
}

Observation Seen(const Chain& chain) {
  Observation observation;
  observation.rakes = chain.RakePoses();
  observation.reversible_distance = chain.ReversibleDistance();
  return observation;
}

// The path rebuilt from the observed poses puts every follower where the chain does, after
// any drive from any place: through creep-and-turn curls (where followers outrun the head)
// and after reverses (the next drive cuts the path where the head stands).
TEST(OwnPath, PredictsWhereEveryFollowerGoesOnADrive) {
  Rng rng(5);
  ChainDef def;
  def.rakes = 6;
  def.hitch_spacing = 0.065;
  Chain chain(def, {{0.0, 0.0}, 0.3});
  OwnPath path;
  path.Reset(def);
  path.Observe(Seen(chain));
  double worst = 0.0;
  int checked = 0;
  for (int step = 0; step < 3000; ++step) {
    const double choice = rng.Uniform();
    if (choice < 0.45) {
      chain.Turn(rng.Uniform() < 0.7 ? 0.05 : -0.05);
    } else if (choice < 0.55) {
      chain.Reverse(0.01, 0.05);
    } else {
      const double distance = rng.Uniform(0.001, 0.01);
      const std::vector<Pose2> predicted = path.PosesAfterDrive(chain.Head().heading, distance);
      chain.Forward(distance);
      const std::vector<Pose2> actual = chain.RakePoses();
      ASSERT_EQ(predicted.size(), actual.size());
      for (std::size_t i = 0; i < actual.size(); ++i) {
        worst = std::max(worst, Distance(predicted[i].position, actual[i].position));
      }
      ++checked;
    }
    path.Observe(Seen(chain));
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(worst, 1e-9);
}

// MCSB's creep-and-turn in a MovingAI corner curled the chain until a forward step brought
// rake 3 (sliding 1.4 cm a step against the head's 1 cm, not along its heading) onto the
// head. With the path's prediction the step is a blocked leg, and the run reaches the goal.
TEST(BodyGuard, AChainCurledByCreepAndTurnDoesNotDriveIntoItself) {
  ScenarioDef scenario = LoadScenario(std::string(CENTIBUG_SOURCE_DIR) +
                                          "/tests/data/body/mcsb_curl_random-32-32-10-327.yaml",
                                      centibug_test::SceneLoadOptions());
  scenario.planner.params = ResolveParams(*FindPlanner("mcsb"), {});
  const centibug_test::SceneRun run = centibug_test::RunScene(scenario);
  EXPECT_EQ(run.metrics.collisions_self, 0);
  EXPECT_EQ(run.metrics.collisions, 0);
  EXPECT_EQ(run.metrics.outcome, "reached") << run.metrics.reason;
}

}  // namespace
}  // namespace centibug::planner_common
