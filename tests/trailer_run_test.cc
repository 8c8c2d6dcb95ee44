// Whole runs under robot.kinematics: trailer: the loader's key, MCSB rounding the long wall
// with its tail clear of it (where, with the trailers' corner cut ignored, it used to drag a
// rake into the wall's end), the joint limit in every frame, and bit-identical repeats.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "centibug/errors.h"
#include "centibug/scenario.h"
#include "centibug/simulator.h"
#include "robot/trailer.h"
#include "scene_runner.h"

namespace centibug {
namespace {

ScenarioDef AsTrailer(const std::string& scene) {
  ScenarioDef scenario = centibug_test::LoadScene(scene);
  scenario.robot.kinematics = Kinematics::kTrailer;
  return scenario;
}

TEST(TrailerScenario, TheKeyIsReadAndABadValueNamesLineAndField) {
  const std::string task = "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n";
  EXPECT_EQ(ParseScenario(task + "robot:\n  kinematics: trailer\n", "t.yaml", ".")
                .robot.kinematics,
            Kinematics::kTrailer);
  EXPECT_EQ(ParseScenario(task, "t.yaml", ".").robot.kinematics, Kinematics::kFollowTheLeader);
  try {
    ParseScenario(task + "robot:\n  kinematics: tractor\n", "t.yaml", ".");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.line(), 3);
    EXPECT_EQ(error.field(), "robot.kinematics");
    EXPECT_NE(error.message().find("unknown kinematics 'tractor'"), std::string::npos);
  }
}

TEST(TrailerRun, McsbRoundsTheLongWallWithItsTailClear) {
  const ScenarioDef scenario = AsTrailer("long_wall");
  const World world = BuildWorld(scenario);
  const Trace trace = RunScenario(scenario, world);
  EXPECT_EQ(trace.outcome, Outcome::kReached) << trace.reason;
  EXPECT_TRUE(trace.collisions.empty());
  for (const Frame& frame : trace.frames) {
    ASSERT_LE(robot_detail::HeadingSpread(frame.rakes),
              scenario.robot.max_joint_angle + 1e-9)
        << "step " << frame.step;
    for (std::size_t i = 1; i < frame.rakes.size(); ++i) {
      ASSERT_NEAR(Distance(frame.rakes[i].position, frame.rakes[i - 1].position),
                  scenario.robot.hitch_spacing, 1e-12);
    }
  }
  // Same scenario and seed, same bits.
  EXPECT_EQ(TraceHash(RunScenario(scenario, world)), TraceHash(trace));
}

TEST(TrailerRun, TheTrailerTraceDiffersFromTheLeadersOnTheSameScene) {
  const ScenarioDef trailer = AsTrailer("u_trap");
  const ScenarioDef leader = centibug_test::LoadScene("u_trap");
  EXPECT_NE(TraceHash(RunScenario(trailer, BuildWorld(trailer))),
            TraceHash(RunScenario(leader, BuildWorld(leader))));
}

}  // namespace
}  // namespace centibug
