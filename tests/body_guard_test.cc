// The body guard (issue 10): a step that would bring the head within 5 mm of its own rakes
// is found, from the observed poses alone, and a wrapped planner asking for it stops.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "centibug/planner.h"
#include "centibug/robot.h"
#include "planners/common/body_guard.h"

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

}  // namespace
}  // namespace centibug::planner_common
