// Scenario loader: every shipped scenario loads, every malformed file fails with the right
// file, line and field, defaults round-trip, and paths resolve as documented.
#include "centibug/scenario.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "centibug/errors.h"
#include "centibug/robot.h"

namespace centibug {
namespace {

namespace fs = std::filesystem;

const fs::path kSource = CENTIBUG_SOURCE_DIR;

LoadOptions Options() {
  LoadOptions options;
  if (const char* data = std::getenv("CENTIBUG_DATA")) options.data_dir = data;
  return options;
}

std::vector<fs::path> YamlFilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Runs `load` and returns the InputError it throws (fails the test if none).
template <typename Load>
InputError ExpectInputError(Load load) {
  try {
    load();
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", 0, "", "");
}

ScenarioDef Parse(const std::string& text) { return ParseScenario(text, "test.yaml", "."); }

InputError ParseError(const std::string& text) {
  return ExpectInputError([&] { Parse(text); });
}

// A malformed scenario text and the error it must give.
struct BadText {
  std::string text;
  int line;
  std::string field;
  std::string message;
};

void ExpectParseErrors(const std::vector<BadText>& cases) {
  for (const BadText& c : cases) {
    SCOPED_TRACE(c.text);
    const InputError error = ParseError(c.text);
    EXPECT_EQ(error.file(), "test.yaml");
    EXPECT_EQ(error.line(), c.line) << error.what();
    EXPECT_EQ(error.field(), c.field) << error.what();
    EXPECT_NE(error.message().find(c.message), std::string::npos) << error.what();
  }
}

const char* const kMinimal = "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n";

// --- shipped scenarios --------------------------------------------------------

TEST(ScenarioFiles, EveryShippedScenarioLoads) {
  const std::vector<fs::path> files = YamlFilesIn(kSource / "scenarios");
  std::vector<std::string> names;
  for (const fs::path& file : files) names.push_back(file.stem().string());
  for (const char* expected :
       {"static_field", "open_field", "long_wall", "u_trap", "u_trap_inside", "narrow_gap", "wide_gap",
        "small_maze", "enclosed_goal", "movingai_random", "moving_cross", "moving_head_on",
        "moving_overtake", "moving_tail", "moving_several", "moving_stop_turn_go",
        "static_maze_fast", "crowd_eth", "figure12"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const ScenarioDef def = LoadScenario(file.string(), Options());
    EXPECT_EQ(def.name, file.stem().string());
    EXPECT_EQ(def.source, file.string());
    EXPECT_EQ(def.planner.type, "mcsb");
    EXPECT_EQ(def.sim.seed, 1u);
    const World world = BuildWorld(def);
    EXPECT_EQ(world.static_count(), def.obstacles.size());
    EXPECT_EQ(world.grids().size(), def.maps.size());
    EXPECT_EQ(world.moving_count(), def.moving.size());
    EXPECT_FALSE(world.ContainsPoint(def.start.position, 0.0));
  }
}

TEST(ScenarioFiles, StaticFieldBlocksTheStraightLineAndLeavesGaps) {
  const ScenarioDef def = LoadScenario((kSource / "scenarios/static_field.yaml").string());
  EXPECT_GE(def.obstacles.size(), 5u);
  EXPECT_LE(def.obstacles.size(), 7u);
  // Sample the straight line start -> goal and count the obstacles it crosses.
  int blocked = 0;
  for (const ObstacleDef& obstacle : def.obstacles) {
    bool hit = false;
    for (int i = 0; i <= 1000 && !hit; ++i) {
      const Vec2 p = def.start.position + (def.goal - def.start.position) * (i / 1000.0);
      hit = DistancePointShape(p, obstacle.shape) <= 0.0;
    }
    blocked += hit ? 1 : 0;
  }
  EXPECT_GE(blocked, 2);
  for (std::size_t i = 0; i < def.obstacles.size(); ++i) {
    for (std::size_t j = i + 1; j < def.obstacles.size(); ++j) {
      const auto& a = std::get<Polygon>(def.obstacles[i].shape);
      const auto& b = std::get<Polygon>(def.obstacles[j].shape);
      EXPECT_GE(DistancePolygonPolygon(a, b), 0.4) << "obstacles " << i << " and " << j;
    }
  }
}

TEST(ScenarioFiles, GapScenariosHaveTheStatedWidths) {
  const double r = VirtualRadius(RakeDef{});
  const auto gap = [](const ScenarioDef& def) {
    return DistancePolygonPolygon(std::get<Polygon>(def.obstacles[0].shape),
                                  std::get<Polygon>(def.obstacles[1].shape));
  };
  const double narrow = gap(LoadScenario((kSource / "scenarios/narrow_gap.yaml").string()));
  const double wide = gap(LoadScenario((kSource / "scenarios/wide_gap.yaml").string()));
  EXPECT_NEAR(narrow, 0.06, 1e-9);
  EXPECT_LT(narrow, 2.0 * r);
  EXPECT_NEAR(wide, 0.25, 1e-9);
  EXPECT_GT(wide, 2.0 * r);
}

TEST(ScenarioFiles, MovingAiScenarioStartsAndEndsInFreeCells) {
  const ScenarioDef def = LoadScenario((kSource / "scenarios/movingai_random.yaml").string());
  ASSERT_EQ(def.maps.size(), 1u);
  const OccupancyGrid& grid = def.maps[0].grid;
  EXPECT_EQ(grid.width(), 32);
  EXPECT_EQ(grid.height(), 32);
  EXPECT_DOUBLE_EQ(grid.cell_size(), 0.2);
  EXPECT_FALSE(grid.ContainsPoint(def.start.position));
  EXPECT_FALSE(grid.ContainsPoint(def.goal));
  const Chain chain(def.robot, def.start);
  for (int k = 0; k < chain.size(); ++k) EXPECT_FALSE(grid.Overlaps(chain.RakePolygon(k)));
}

TEST(ScenarioFiles, EnclosedGoalGetsALongerTimeLimit) {
  const ScenarioDef def = LoadScenario((kSource / "scenarios/enclosed_goal.yaml").string());
  EXPECT_DOUBLE_EQ(def.sim.max_time, 900.0);
  EXPECT_EQ(def.obstacles.size(), 4u);
}

TEST(ScenarioFiles, InvalidPlacementsAreRejected) {
  const InputError start = ExpectInputError(
      [] { LoadScenario((kSource / "scenarios/invalid/start_in_obstacle.yaml").string()); });
  EXPECT_EQ(start.line(), 7);
  EXPECT_EQ(start.field(), "task.start");
  // The box covers y <= 1.0; with the head at y = 1.1, rake 2 (0.13 m behind) is the first
  // that reaches into it.
  EXPECT_NE(start.message().find("overlaps an obstacle (rake 2)"), std::string::npos)
      << start.what();

  const InputError goal = ExpectInputError(
      [] { LoadScenario((kSource / "scenarios/invalid/goal_in_obstacle.yaml").string()); });
  EXPECT_EQ(goal.line(), 8);
  EXPECT_EQ(goal.field(), "task.goal");
  EXPECT_NE(std::string(goal.what()).find("goal_in_obstacle.yaml:8: task.goal:"), std::string::npos)
      << goal.what();
}

// --- moving-obstacle scenarios ------------------------------------------------------

// First contacts of a robot that ignores everything and drives its straight start -> goal
// line at its speed: for each rake, the first time [s] it touches a moving obstacle
// (negative = never), sampled every 0.01 s up to the time it would reach the goal.
std::vector<double> StraightRunContacts(const ScenarioDef& def) {
  const World world = BuildWorld(def);
  const Vec2 direction = Normalized(def.goal - def.start.position);
  const double duration = Distance(def.start.position, def.goal) / def.robot.speed;
  std::vector<double> first(static_cast<std::size_t>(def.robot.rakes), -1.0);
  for (int step = 0; step * 0.01 <= duration; ++step) {
    const double t = step * 0.01;
    const Chain chain(def.robot, Pose2{def.start.position + direction * (def.robot.speed * t),
                                       def.start.heading});
    for (int k = 0; k < chain.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(k);
      if (first[i] < 0.0 && world.MovingClearance(chain.RakePolygon(k), t, 1.0) <= 0.0) {
        first[i] = t;
      }
    }
  }
  return first;
}

ScenarioDef LoadShipped(const std::string& name) {
  return LoadScenario((kSource / "scenarios" / (name + ".yaml")).string(), Options());
}

TEST(MovingScenarios, CrossHitsTheHeadWhenIgnored) {
  const ScenarioDef def = LoadShipped("moving_cross");
  ASSERT_EQ(def.moving.size(), 1u);
  EXPECT_TRUE(def.obstacles.empty());
  const std::vector<double> contacts = StraightRunContacts(def);
  ASSERT_GE(contacts[0], 0.0) << "the head is never hit";
  // Centres meet at t = 10 s; the box front touches the head ~0.5 s earlier.
  EXPECT_NEAR(contacts[0], 10.0, 0.8);
  for (std::size_t k = 1; k < contacts.size(); ++k) {
    if (contacts[k] >= 0.0) {
      EXPECT_GE(contacts[k], contacts[0]);
    }
  }
}

TEST(MovingScenarios, HeadOnAndOvertakeHitTheHeadWhenIgnored) {
  const std::vector<double> head_on = StraightRunContacts(LoadShipped("moving_head_on"));
  ASSERT_GE(head_on[0], 0.0);
  EXPECT_NEAR(head_on[0], 14.3 - 0.5, 0.5);
  const std::vector<double> overtake = StraightRunContacts(LoadShipped("moving_overtake"));
  ASSERT_GE(overtake[0], 0.0);
  EXPECT_NEAR(overtake[0], 6.7, 0.2);
}

TEST(MovingScenarios, TailObstacleMissesTheHeadAndHitsTheRear) {
  const std::vector<double> contacts = StraightRunContacts(LoadShipped("moving_tail"));
  EXPECT_LT(contacts[0], 0.0) << "the head is hit at t = " << contacts[0];
  EXPECT_LT(contacts[1], 0.0) << "rake 1 is hit at t = " << contacts[1];
  EXPECT_GE(contacts.back(), 0.0) << "the last rake is never hit";
}

TEST(MovingScenarios, SeveralObstaclesEachCrossTheRoute) {
  const ScenarioDef def = LoadShipped("moving_several");
  ASSERT_GE(def.moving.size(), 3u);
  ASSERT_LE(def.moving.size(), 4u);
  // Each obstacle is on the route x = 2.5 at some time of the straight run, at a different
  // time from the others.
  std::vector<double> crossings;
  for (const MovingObstacleDef& moving : def.moving) {
    double when = -1.0;
    for (int step = 0; step <= 2000 && when < 0.0; ++step) {
      const std::optional<Pose2> pose = moving.motion->PoseAt(step * 0.01);
      if (pose && std::abs(pose->position.x - 2.5) < 0.005) when = step * 0.01;
    }
    ASSERT_GE(when, 0.0) << moving.description;
    for (const double other : crossings) {
      EXPECT_GT(std::abs(when - other), 1.5);
    }
    crossings.push_back(when);
  }
  EXPECT_GE(StraightRunContacts(def)[0], 0.0);
}

TEST(MovingScenarios, StopTurnGoObstacleDwellsThenCrossesTheHead) {
  const ScenarioDef def = LoadShipped("moving_stop_turn_go");
  ASSERT_EQ(def.moving.size(), 1u);
  EXPECT_EQ(def.moving[0].motion_type, "waypoints");
  const ObstacleMotion& motion = *def.moving[0].motion;
  // Waiting at P1 (1.8, 2.0) during t = 6 .. 7, then turning in place until t = 7.33.
  const Pose2 dwell_a = *motion.PoseAt(6.2);
  const Pose2 dwell_b = *motion.PoseAt(7.2);
  EXPECT_NEAR(Distance(dwell_a.position, Vec2{1.8, 2.0}), 0.0, 1e-9);
  EXPECT_NEAR(Distance(dwell_b.position, Vec2{1.8, 2.0}), 0.0, 1e-9);
  EXPECT_GT(dwell_b.heading, dwell_a.heading + 0.1);
  const Pose2 crossing = *motion.PoseAt(10.555);
  EXPECT_NEAR(crossing.position.x, 2.5, 0.01);
  EXPECT_NEAR(crossing.position.y, 2.4, 0.01);
  const std::vector<double> contacts = StraightRunContacts(def);
  ASSERT_GE(contacts[0], 0.0);
  EXPECT_NEAR(contacts[0], 9.5, 1.0);
}

TEST(MovingScenarios, StaticMazeFastHasNoMovingObstacles) {
  const ScenarioDef fast = LoadShipped("static_maze_fast");
  const ScenarioDef slow = LoadShipped("small_maze");
  EXPECT_TRUE(fast.moving.empty());
  EXPECT_DOUBLE_EQ(fast.robot.speed, 1.0);
  ASSERT_EQ(fast.obstacles.size(), slow.obstacles.size());
  for (std::size_t i = 0; i < fast.obstacles.size(); ++i) {
    EXPECT_DOUBLE_EQ(
        DistanceShapePolygon(fast.obstacles[i].shape, std::get<Polygon>(slow.obstacles[i].shape)),
        0.0);
  }
}

TEST(MovingScenarios, EthCrowdCrossesTheRoute) {
  const ScenarioDef def = LoadShipped("crowd_eth");
  ASSERT_EQ(def.crowds.size(), 1u);
  EXPECT_EQ(def.crowds[0].pedestrians, 60);
  ASSERT_EQ(def.moving.size(), 60u);
  // Pedestrians on the route (x = 5, 1 < y < 9) during the run.
  int on_route = 0;
  for (const MovingObstacleDef& pedestrian : def.moving) {
    EXPECT_EQ(pedestrian.motion_type, "eth");
    bool crossed = false;
    for (int step = 0; step <= 1000 && !crossed; ++step) {
      const std::optional<Pose2> pose = pedestrian.motion->PoseAt(step * 0.1);
      crossed = pose && std::abs(pose->position.x - 5.0) < 0.25 && pose->position.y > 1.0 &&
                pose->position.y < 9.0;
    }
    on_route += crossed ? 1 : 0;
  }
  EXPECT_GE(on_route, 20);
  // The arena is never empty for long during the first 70 s (the comment says <= 4.4 s).
  const World world = BuildWorld(def);
  int empty_run = 0;
  int longest_empty = 0;
  for (int step = 0; step < 700; ++step) {
    int inside = 0;
    for (const PlacedObstacle& obstacle : world.ObstaclesAt(step * 0.1)) {
      if (!obstacle.moving) continue;
      const Vec2 c = std::get<Circle>(obstacle.shape).center;
      inside += (c.x >= 0.0 && c.x <= 10.0 && c.y >= 0.0 && c.y <= 10.0) ? 1 : 0;
    }
    empty_run = inside == 0 ? empty_run + 1 : 0;
    longest_empty = std::max(longest_empty, empty_run);
  }
  EXPECT_LE(longest_empty, 50) << "0.1 s steps";
}

TEST(MovingScenarios, Figure12HasGreenRectanglesAndOneGreyCrossingMidRun) {
  const ScenarioDef def = LoadShipped("figure12");
  EXPECT_GE(def.obstacles.size(), 4u);
  EXPECT_LE(def.obstacles.size(), 6u);
  ASSERT_EQ(def.moving.size(), 1u);
  EXPECT_EQ(def.moving[0].type, "rectangle");
  EXPECT_NEAR(def.start.position.x, 2.5, 1e-12);
  EXPECT_NEAR(def.start.position.y, 0.4, 1e-12);
  EXPECT_NEAR(def.goal.y, 5.6, 1e-12);
  // Where MCSB without its moving-obstacle logic crosses its line (x ~ 3.43 at t = 14.3 s).
  const Pose2 at_14 = *def.moving[0].motion->PoseAt(14.3);
  EXPECT_NEAR(at_14.position.x, 3.46, 1e-9);
  // Its swept band never touches a static rectangle.
  const World world = BuildWorld(def);
  for (int step = 0; step <= 600; ++step) {
    const double t = step * 0.1;
    const Pose2 pose = *def.moving[0].motion->PoseAt(t);
    EXPECT_GT(world.StaticClearance(
                  std::get<Polygon>(TransformShape(def.moving[0].local_shape, pose)), 1.0),
              0.0)
        << "t = " << t;
  }
}

TEST(MovingObstacles, ParsedIntoTheWorld) {
  const ScenarioDef def = Parse(std::string(kMinimal) +
                                "world:\n"
                                "  moving:\n"
                                "    - shape: {type: rectangle, size: [0.4, 0.2]}\n"
                                "      motion: {type: constant, start: [5, 5], velocity: [0, 1]}\n"
                                "    - shape: {type: circle, radius: 0.1}\n"
                                "      motion: {type: bounce, a: [5, 0], b: [7, 0], speed: 0.5}\n"
                                "    - shape: {type: polygon, vertices: [[0, 0], [0, 1], [1, 0]]}\n"
                                "      motion:\n"
                                "        type: waypoints\n"
                                "        points: [[5, 5], [6, 5]]\n"
                                "        speed: 0.5\n"
                                "        dwell: [1, 0]\n"
                                "    - shape: {type: circle, radius: 0.2}\n"
                                "      motion: {type: track, samples: [[1, 5, 8], [2, 6, 8]]}\n");
  ASSERT_EQ(def.moving.size(), 4u);
  EXPECT_EQ(def.moving[0].motion_type, "constant");
  EXPECT_EQ(def.moving[3].motion_type, "track");
  EXPECT_EQ(def.moving[2].type, "polygon");
  EXPECT_FALSE(def.moving[0].description.empty());
  // Constant: heading defaults to the velocity's direction, so the 0.4 m side runs along y.
  const Pose2 pose = *def.moving[0].motion->PoseAt(2.0);
  EXPECT_NEAR(pose.position.y, 7.0, 1e-12);
  EXPECT_NEAR(pose.heading, kPi / 2.0, 1e-12);
  const World world = BuildWorld(def);
  EXPECT_EQ(world.moving_count(), 4u);
  EXPECT_TRUE(world.ContainsPoint({5.0, 7.19}, 2.0));
  EXPECT_FALSE(world.ContainsPoint({5.15, 7.0}, 2.0));
  EXPECT_FALSE(world.ContainsPoint({5.5, 8.0}, 0.5));  // the track is absent before t = 1
  EXPECT_TRUE(world.ContainsPoint({5.5, 8.0}, 1.5));
  EXPECT_FALSE(world.ContainsPoint({6.0, 8.0}, 2.5));  // and after t = 2
  // The polygon's clockwise-or-not vertices come out counter-clockwise.
  EXPECT_GT(SignedArea(std::get<Polygon>(def.moving[2].local_shape)), 0.0);
}

TEST(MovingObstacles, StartCheckIncludesMovingObstaclesAtTimeZeroGoalCheckDoesNot) {
  const std::string task = "task: {start: {x: 0, y: 0}, goal: [3, 0]}\n";
  // A box over the start at t = 0 that moves away: rejected.
  const InputError error = ParseError(
      task +
      "world:\n  moving:\n    - shape: {type: rectangle, size: [0.4, 0.4]}\n"
      "      motion: {type: constant, start: [0, 0], velocity: [0, 1], start_time: 2}\n");
  EXPECT_EQ(error.field(), "task.start");
  EXPECT_EQ(error.line(), 1);
  EXPECT_NE(error.message().find("moving obstacle at t = 0"), std::string::npos) << error.what();
  // The same box 1 m away at t = 0 is fine even though it crosses the start later.
  EXPECT_NO_THROW(Parse(task +
                        "world:\n  moving:\n    - shape: {type: rectangle, size: [0.4, 0.4]}\n"
                        "      motion: {type: constant, start: [0, -1], velocity: [0, 1]}\n"));
  // A moving box over the goal at t = 0 is not a goal inside an obstacle.
  EXPECT_NO_THROW(Parse(task + "world:\n  moving:\n    - shape: {type: circle, radius: 0.3}\n"
                               "      motion: {type: bounce, a: [3, 0], b: [3, 2], speed: 0.1}\n"));
}

TEST(MovingObstacles, MalformedEntriesNameLineAndField) {
  const std::string head = std::string(kMinimal) + "world:\n  moving:\n    - shape: ";
  const std::string box = head + "{type: rectangle, size: [0.2, 0.2]}\n      motion: ";
  const std::string crowd = std::string(kMinimal) + "world:\n  crowds:\n    - ";
  const std::vector<BadText> cases = {
      {head + "{type: hexagon}\n      motion: {type: bounce}\n", 4, "world.moving[0].shape.type",
       "unknown shape type 'hexagon'"},
      {head + "{type: rectangle, size: [0.2, 0.2], center: [1, 1]}\n      motion: {}\n", 4,
       "world.moving[0].shape.center", "unknown key 'center'"},
      {head + "{type: circle, radius: 0}\n      motion: {type: bounce}\n", 4,
       "world.moving[0].shape.radius", "must be in (0, 10000], got 0"},
      {head + "{type: circle, radius: 1}\n", 4, "world.moving[0].motion",
       "missing required key 'motion'"},
      {box + "{type: teleport}\n", 5, "world.moving[0].motion.type",
       "unknown motion type 'teleport'"},
      {box + "{type: constant, start: [5, 5], velocity: [1, 0], speed: 1}\n", 5,
       "world.moving[0].motion.speed", "unknown key 'speed'"},
      {box + "{type: constant, start: [5, 5]}\n", 5, "world.moving[0].motion.velocity",
       "missing required key 'velocity'"},
      {box + "{type: constant, start: [5, 5], velocity: [1, 0], start_time: 3, end_time: 2}\n", 5,
       "world.moving[0].motion.end_time", "must be >= start_time"},
      {box + "{type: constant, start: [5, 5], velocity: [1, 0], heading: 1}\n", 5,
       "world.moving[0].motion.heading", "unknown key 'heading'"},
      {box + "{type: bounce, a: [5, 5], b: [6, 5], speed: 0}\n", 5, "world.moving[0].motion.speed",
       "must be in (0, 100], got 0"},
      {box + "{type: bounce, a: [5, 5], b: [5, 5], speed: 1}\n", 5, "world.moving[0].motion.b",
       "must differ from a"},
      {box + "{type: waypoints, points: [[5, 5]], speed: 1}\n", 5, "world.moving[0].motion.points",
       "at least 2 points"},
      {box + "\n        type: waypoints\n        points: [[5, 5], [5, 5]]\n        speed: 1\n", 7,
       "world.moving[0].motion.points[1]", "repeats the previous point"},
      {box + "{type: waypoints, points: [[5, 5], [6, 5]], speed: 1, dwell: [1]}\n", 5,
       "world.moving[0].motion.dwell", "one dwell time per point"},
      {box + "{type: waypoints, points: [[5, 5], [6, 5]], speed: 1, dwell: [1, -1]}\n", 5,
       "world.moving[0].motion.dwell[1]", "must be in [0, 1e+06], got -1"},
      {box + "{type: waypoints, points: [[5, 5], [6, 5]], speed: 1, turn_rate_deg: 0}\n", 5,
       "world.moving[0].motion.turn_rate_deg", "must be in (0, 36000], got 0"},
      {box + "{type: waypoints, points: [[5, 5], [6, 5], [5, 5]], speed: 1, loop: true}\n", 5,
       "world.moving[0].motion.points[2]", "must differ from the first"},
      {box + "{type: waypoints, points: [[5, 5], [6, 5]], speed: 1, loop: yes}\n", 5,
       "world.moving[0].motion.loop", "true or false"},
      {box + "{type: track, samples: [[0, 5, 5]]}\n", 5, "world.moving[0].motion.samples",
       "at least 2 samples"},
      {box + "\n        type: track\n        samples:\n          - [0, 5, 5]\n"
             "          - [2, 6, 5]\n          - [2, 7, 5]\n",
       10, "world.moving[0].motion.samples[2][0]", "must increase strictly"},
      {box + "{type: track, samples: [[0, 5], [1, 6, 5]]}\n", 5,
       "world.moving[0].motion.samples[0]", "3 numbers [t, x, y]"},
      {crowd + "{type: ucy, file: x.txt}\n", 4, "world.crowds[0].type", "unknown crowd type"},
      {crowd + "{type: eth, file: no_such_file.txt}\n", 4, "world.crowds[0].file",
       "pedestrian track file not found"},
      {crowd + "{type: eth}\n", 4, "world.crowds[0].file", "missing required key 'file'"},
      {crowd + "{type: eth, file: x.txt, density: 1}\n", 4, "world.crowds[0].density",
       "unknown key 'density'"},
  };
  ExpectParseErrors(cases);
}

TEST(MovingObstacles, CrowdKeysAreCheckedAgainstARealFile) {
  struct Case {
    std::string entry;
    int line;
    std::string field;
    std::string message;
  };
  const std::string prefix =
      std::string(kMinimal) +
      "world:\n  crowds:\n    - {type: eth, file: data:pedestrians/biwi_eth.txt, ";
  const std::vector<Case> cases = {
      {"radius: 0}", 4, "world.crowds[0].radius", "must be in (0, 10], got 0"},
      {"region: [0, 0, 10]}", 4, "world.crowds[0].region", "4 numbers"},
      {"region: [10, 0, 0, 10]}", 4, "world.crowds[0].region", "xmin < xmax"},
      {"region: [100, 100, 110, 110]}", 4, "world.crowds[0].region", "no pedestrian"},
      {"max_pedestrians: 0}", 4, "world.crowds[0].max_pedestrians", "must be in [1, "},
      {"max_pedestrians: 2.5}", 4, "world.crowds[0].max_pedestrians", "expected an integer"},
      {"time_offset: 100000}", 4, "world.crowds[0]", "no pedestrian"},
      {"translate: [1]}", 4, "world.crowds[0].translate", "2 numbers"},
      {"entry_margin: 1}", 4, "world.crowds[0].entry_margin", "needs a `region`"},
      {"region: [0, 0, 10, 10], entry_margin: -1}", 4, "world.crowds[0].entry_margin",
       "must be in [0, 10]"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.entry);
    const InputError error = ExpectInputError(
        [&] { ParseScenario(prefix + c.entry + "\n", "test.yaml", ".", Options()); });
    EXPECT_EQ(error.line(), c.line) << error.what();
    EXPECT_EQ(error.field(), c.field) << error.what();
    EXPECT_NE(error.message().find(c.message), std::string::npos) << error.what();
  }
  // Far from the start: 5 pedestrians, moved by translate and rotate about the region centre.
  const ScenarioDef def = ParseScenario(
      std::string("task: {start: {x: -50, y: -50}, goal: [-49, -50]}\n") +
          "world:\n  crowds:\n    - {type: eth, file: data:pedestrians/biwi_eth.txt, "
          "region: [0, 0, 10, 10], max_pedestrians: 5, translate: [100, 0], rotate_deg: 90}\n",
      "test.yaml", ".", Options());
  ASSERT_EQ(def.moving.size(), 5u);
  EXPECT_EQ(def.crowds[0].pedestrians, 5);
}

TEST(MovingObstacles, ErrorInsideTheTrackFileNamesThatFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "centibug_scenario_test_eth";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.txt") << "10\t1.0\t0\t0\n20\t1.0\tx\t0\n";
  const InputError error = ExpectInputError([&] {
    ParseScenario(std::string(kMinimal) + "world:\n  crowds:\n    - {type: eth, file: bad.txt}\n",
                  "test.yaml", dir.string());
  });
  EXPECT_EQ(fs::path(error.file()).filename(), "bad.txt");
  EXPECT_EQ(error.line(), 2);
  EXPECT_EQ(error.field(), "world.crowds[0]");
  EXPECT_NE(error.message().find("x: expected a finite number"), std::string::npos) << error.what();
  fs::remove_all(dir);
}

// --- malformed files ------------------------------------------------------------

struct BadFile {
  const char* file;
  int line;
  const char* field;
  const char* message;  ///< a part of the message
};

void PrintTo(const BadFile& bad, std::ostream* os) { *os << bad.file << ":" << bad.line; }

class BadFiles : public testing::TestWithParam<BadFile> {};

TEST_P(BadFiles, ReportLineAndField) {
  const BadFile& bad = GetParam();
  const std::string path = (kSource / "tests/data/bad" / bad.file).string();
  const InputError error = ExpectInputError([&] { LoadScenario(path, Options()); });
  const std::string what = error.what();
  EXPECT_EQ(error.line(), bad.line) << what;
  EXPECT_EQ(error.field(), bad.field) << what;
  EXPECT_NE(what.find(":" + std::to_string(bad.line) + ": "), std::string::npos) << what;
  if (*bad.field) {
    EXPECT_NE(what.find(bad.field), std::string::npos) << what;
  }
  EXPECT_NE(error.message().find(bad.message), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(
    Scenario, BadFiles,
    testing::Values(
        BadFile{"unknown_key.yaml", 6, "world.obstacles[1].sise",
                "unknown key 'sise' (expected one of: type, center, size, heading_deg)"},
        BadFile{"negative_size.yaml", 5, "world.obstacles[0].size", "must be > 0"},
        BadFile{"wrong_type.yaml", 4, "robot.speed", "expected a number, got 'abc'"},
        BadFile{"bad_syntax.yaml", 5, "", "YAML syntax error"},
        BadFile{"unknown_planner.yaml", 6, "planner.type", "unknown planner 'no_such_planner'"},
        BadFile{"missing_map.yaml", 5, "world.maps[0].file", "map file not found"},
        BadFile{"unknown_param.yaml", 7, "planner.params.no_such_param", "no_such_param"},
        BadFile{"missing_goal.yaml", 3, "task.goal", "missing required key 'goal'"},
        BadFile{"angle_without_deg.yaml", 3, "task.start.heading", "unknown key 'heading'"},
        BadFile{"fractional_rakes.yaml", 3, "robot.rakes", "expected an integer, got '6.5'"},
        BadFile{"non_simple_polygon.yaml", 5, "world.obstacles[0].vertices", "not simple"},
        BadFile{"negative_seed.yaml", 6, "sim.seed", "non-negative integer"},
        BadFile{"width_below_track.yaml", 3, "robot.rake.width",
                "width must be >= 2 * half_track"}),
    [](const testing::TestParamInfo<BadFile>& param_info) {
      return fs::path(param_info.param.file).stem().string();
    });

TEST(BadMapFile, ErrorNamesTheMapFileLineAndTheScenarioEntry) {
  const std::string path = (kSource / "tests/data/bad/bad_map_line.yaml").string();
  const InputError error = ExpectInputError([&] { LoadScenario(path); });
  EXPECT_EQ(fs::path(error.file()).filename(), "bad_map_line.map") << error.what();
  EXPECT_EQ(error.line(), 7) << error.what();  // the third row, after 4 header lines
  EXPECT_EQ(error.field(), "world.maps[0]");
  EXPECT_NE(std::string(error.what()).find("bad_map_line.map:7: "), std::string::npos);
}

TEST(ParseErrors, TypesAndRangesAreStrict) {
  const std::string task = "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n";
  const std::vector<BadText> cases = {
      {task + "sim:\n  seed: 1\n  seed: 2\n", 4, "sim.seed", "duplicate key 'seed'"},
      {task + "sim:\n  stop_on_collision: yes\n", 3, "sim.stop_on_collision", "true or false"},
      {task + "robot:\n  speed: \"0.3\"\n", 3, "robot.speed", "got the string '0.3'"},
      {task + "robot:\n  speed: .inf\n", 3, "robot.speed", "expected a number"},
      {task + "robot:\n  speed: 0\n", 3, "robot.speed", "must be in (0, 100], got 0"},
      {task + "robot:\n  rakes: 201\n", 3, "robot.rakes", "must be in [1, 200]"},
      {task + "robot:\n  rake: {lambda: 0.9}\n", 3, "robot.rake.lambda", "must be in [1, 1000], got 0.9"},
      {task + "robot:\n  max_joint_angle_deg: 0\n", 3, "robot.max_joint_angle_deg",
       "must be in (0, 90]"},
      // Beyond 90 degrees a rigid hitch pushes its follower back (docs/robot.md).
      {task + "robot:\n  max_joint_angle_deg: 120\n", 3, "robot.max_joint_angle_deg",
       "must be in (0, 90]"},
      {task + "robot:\n  hitch_spacing: 0.05\n", 3, "robot.hitch_spacing",
       "hitch_spacing must be > the rake's front + rear"},
      // Longer bodies at the default hitch: rakes one apart would meet at 90 degrees.
      {task + "robot:\n  rake: {front: 0.03, rear: 0.03}\n  hitch_spacing: 0.07\n", 4,
       "robot.hitch_spacing", "is more than this chain's rakes allow: beyond"},
      {task + "robot:\n", 2, "robot", "expected a mapping (key: value), got nothing"},
      {task + "sensor:\n  fov_deg: 400\n", 3, "sensor.fov_deg", "must be in (0, 360]"},
      {task + "sensor:\n  range_min: 3\n  range_max: 2\n", 3, "sensor.range_min",
       "range_min must be < range_max"},
      {task + "sensor:\n  fov_deg: 0.5\n", 3, "sensor.fov_deg",
       "angle_increment_deg must be <= fov_deg"},
      {task + "planner:\n  params:\n    margin: 1\n    margin: 2\n", 5, "planner.params.margin",
       "duplicate key 'margin'"},
      {task + "sensor:\n  noise_stddev: -0.1\n", 3, "sensor.noise_stddev", "must be in [0, 10], got -0.1"},
      {task + "sim:\n  max_steps: 0\n", 3, "sim.max_steps", "must be in [1, 10000000000], got 0"},
      {task + "sim:\n  dt: -1\n", 3, "sim.dt", "must be in (0, 0.25], got -1"},
      {task + "world:\n  obstacles:\n    - {type: circle, center: [1, 2, 3], radius: 1}\n", 4,
       "world.obstacles[0].center", "expected a list of 2 numbers"},
      {task + "world:\n  obstacles:\n    - {type: circle, center: [3, 3], radius: -1}\n", 4,
       "world.obstacles[0].radius", "must be in (0, 10000], got -1"},
      {task + "world:\n  obstacles:\n    - {type: hexagon}\n", 4, "world.obstacles[0].type",
       "unknown obstacle type 'hexagon'"},
      {task + "world:\n  maps:\n    - {type: movingai, file: x.map}\n", 4, "world.maps[0].file",
       "map file not found"},
      {"task:\n  start: {x: 0, y: 0}\n  goal: [1, 0]\n  goal_tolerance: 0\n", 4,
       "task.goal_tolerance", "must be in (0, 100], got 0"},
      {"task:\n  start: {y: 0}\n  goal: [1, 0]\n", 2, "task.start.x", "missing required key"},
      {"name: x\n", 1, "task", "missing required key 'task'"},
      {"- 1\n- 2\n", 1, "", "expected a mapping"},
      {"task: [1, 2]\n", 1, "task", "expected a mapping"},
      {task + "extra: 1\n", 2, "extra", "unknown key 'extra'"},
  };
  ExpectParseErrors(cases);
}

TEST(ParseErrors, EmptyTextIsAnError) {
  const InputError error = ParseError("");
  EXPECT_NE(error.message().find("empty"), std::string::npos);
}

TEST(ParseErrors, MissingFileIsAnInputError) {
  const InputError error = ExpectInputError([] { LoadScenario("/nonexistent/dir/x.yaml"); });
  EXPECT_EQ(error.file(), "/nonexistent/dir/x.yaml");
}

// --- defaults and values ------------------------------------------------------

void ExpectSameChain(const ChainDef& a, const ChainDef& b) {
  EXPECT_EQ(a.rakes, b.rakes);
  EXPECT_DOUBLE_EQ(a.rake.front, b.rake.front);
  EXPECT_DOUBLE_EQ(a.rake.rear, b.rake.rear);
  EXPECT_DOUBLE_EQ(a.rake.half_track, b.rake.half_track);
  EXPECT_DOUBLE_EQ(a.rake.width, b.rake.width);
  EXPECT_DOUBLE_EQ(a.rake.lambda, b.rake.lambda);
  EXPECT_DOUBLE_EQ(a.hitch_spacing, b.hitch_spacing);
  EXPECT_DOUBLE_EQ(a.speed, b.speed);
  EXPECT_NEAR(a.turn_rate, b.turn_rate, 1e-12);
  EXPECT_NEAR(a.max_joint_angle, b.max_joint_angle, 1e-12);
  EXPECT_DOUBLE_EQ(a.odometry.per_metre, b.odometry.per_metre);
  EXPECT_DOUBLE_EQ(a.odometry.per_radian, b.odometry.per_radian);
}

void ExpectSameSensor(const RangeSensorDef& a, const RangeSensorDef& b) {
  EXPECT_NEAR(a.fov, b.fov, 1e-12);
  EXPECT_NEAR(a.angle_increment, b.angle_increment, 1e-12);
  EXPECT_DOUBLE_EQ(a.range_min, b.range_min);
  EXPECT_DOUBLE_EQ(a.range_max, b.range_max);
  EXPECT_DOUBLE_EQ(a.noise_stddev, b.noise_stddev);
  EXPECT_DOUBLE_EQ(a.dropout, b.dropout);
  EXPECT_DOUBLE_EQ(a.spurious, b.spurious);
  EXPECT_NEAR(a.pan_limit, b.pan_limit, 1e-12);
}

void ExpectSameSim(const ScenarioDef& a, const ScenarioDef& b) {
  EXPECT_DOUBLE_EQ(a.dt, b.dt);
  EXPECT_DOUBLE_EQ(a.goal_tolerance, b.goal_tolerance);
  EXPECT_DOUBLE_EQ(a.sim.max_time, b.sim.max_time);
  EXPECT_EQ(a.sim.max_steps, b.sim.max_steps);
  EXPECT_EQ(a.sim.seed, b.sim.seed);
  EXPECT_EQ(a.sim.stop_on_collision, b.sim.stop_on_collision);
  EXPECT_EQ(a.sim.scan_record_every, b.sim.scan_record_every);
}

TEST(Defaults, MissingSectionsTakeTheHeaderDefaults) {
  const ScenarioDef def = Parse(kMinimal);
  ScenarioDef expected;  // the struct defaults of the headers
  ExpectSameChain(def.robot, ChainDef{});
  ExpectSameSensor(def.sensor, RangeSensorDef{});
  ExpectSameSim(def, expected);
  EXPECT_EQ(def.name, "test");  // the source's stem
  EXPECT_EQ(def.planner.type, "mcsb");
  const PlannerInfo* mcsb = FindPlanner("mcsb");
  ASSERT_NE(mcsb, nullptr);
  EXPECT_EQ(def.planner.params, ResolveParams(*mcsb, {}));
  EXPECT_DOUBLE_EQ(def.start.heading, 0.0);
  EXPECT_TRUE(def.obstacles.empty());
  EXPECT_TRUE(def.maps.empty());
}

TEST(Defaults, DocumentedDefaultsWrittenOutGiveTheSameScenario) {
  // Every key of docs/scenario-format.md, spelled out with its documented default.
  const std::string text = R"(
name: test
description: ""
world: {obstacles: [], maps: []}
robot:
  rakes: 6
  rake: {front: 0.025, rear: 0.025, half_track: 0.03, width: 0.06, lambda: 1.1}
  hitch_spacing: 0.065
  speed: 0.2
  turn_rate_deg: 57.29577951308232
  max_joint_angle_deg: 90
  odometry: {per_metre: 0.0, per_radian: 0.0}
sensor:
  fov_deg: 180
  angle_increment_deg: 1
  range_min: 0.0
  range_max: 3.0
  noise_stddev: 0.0
  dropout: 0.0
  spurious: 0.0
  pan_limit_deg: 90
task:
  start: {x: 0, y: 0, heading_deg: 0}
  goal: [1, 0]
  goal_tolerance: 0.05
planner:
  type: mcsb
  params: {}
sim:
  dt: 0.05
  max_time: 600
  max_steps: 200000
  seed: 1
  stop_on_collision: true
  scan_record_every: 1
)";
  const ScenarioDef full = Parse(text);
  const ScenarioDef minimal = Parse(kMinimal);
  ExpectSameChain(full.robot, minimal.robot);
  ExpectSameSensor(full.sensor, minimal.sensor);
  ExpectSameSim(full, minimal);
  EXPECT_EQ(full.planner.params, minimal.planner.params);
  EXPECT_EQ(full.name, minimal.name);
}

TEST(Values, AnglesAreDegreesInFilesAndRadiansInside) {
  const ScenarioDef def = Parse(
      "task: {start: {x: 1, y: 2, heading_deg: 90}, goal: [1, 0]}\n"
      "robot: {turn_rate_deg: 180, max_joint_angle_deg: 45}\n"
      "sensor: {fov_deg: 270, angle_increment_deg: 0.5, pan_limit_deg: 30}\n");
  EXPECT_NEAR(def.start.heading, kPi / 2.0, 1e-12);
  EXPECT_NEAR(def.robot.turn_rate, kPi, 1e-12);
  EXPECT_NEAR(def.robot.max_joint_angle, kPi / 4.0, 1e-12);
  EXPECT_NEAR(def.sensor.fov, 1.5 * kPi, 1e-12);
  EXPECT_NEAR(def.sensor.angle_increment, kPi / 360.0, 1e-12);
  EXPECT_NEAR(def.sensor.pan_limit, kPi / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(def.start.position.x, 1.0);
  EXPECT_DOUBLE_EQ(def.start.position.y, 2.0);
}

TEST(Values, ObstaclesBecomeWorldShapes) {
  const ScenarioDef def = Parse(std::string(kMinimal) + R"(
world:
  obstacles:
    - {type: rectangle, center: [3, 3], size: [2, 0.5], heading_deg: 90}
    - {type: polygon, vertices: [[5, 5], [5, 6], [6, 6], [6, 5]]}
    - {type: circle, center: [8, 8], radius: 0.5}
)");
  ASSERT_EQ(def.obstacles.size(), 3u);
  EXPECT_EQ(def.obstacles[0].type, "rectangle");
  const Aabb box = BoundsOf(def.obstacles[0].shape);  // rotated: 0.5 wide, 2 tall
  EXPECT_NEAR(box.max.x - box.min.x, 0.5, 1e-9);
  EXPECT_NEAR(box.max.y - box.min.y, 2.0, 1e-9);
  // The polygon was given clockwise and is stored counter-clockwise.
  EXPECT_EQ(def.obstacles[1].type, "polygon");
  EXPECT_GT(SignedArea(std::get<Polygon>(def.obstacles[1].shape)), 0.0);
  EXPECT_EQ(def.obstacles[2].type, "circle");
  EXPECT_DOUBLE_EQ(std::get<Circle>(def.obstacles[2].shape).radius, 0.5);
  const World world = BuildWorld(def);
  EXPECT_TRUE(world.ContainsPoint({3.0, 3.9}, 0.0));
  EXPECT_FALSE(world.ContainsPoint({3.9, 3.0}, 0.0));
}

TEST(Values, BuildProblemCopiesTheTask) {
  const ScenarioDef def = Parse(
      "task: {start: {x: 1, y: 2, heading_deg: 30}, goal: [4, 5], goal_tolerance: 0.1}\n"
      "robot: {rakes: 3, speed: 0.4}\nsensor: {range_max: 5}\nsim: {dt: 0.02}\n");
  const Problem problem = BuildProblem(def);
  EXPECT_DOUBLE_EQ(problem.start.x, 1.0);
  EXPECT_DOUBLE_EQ(problem.start.y, 2.0);
  EXPECT_NEAR(problem.start_heading, kPi / 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(problem.goal.x, 4.0);
  EXPECT_DOUBLE_EQ(problem.goal.y, 5.0);
  EXPECT_DOUBLE_EQ(problem.goal_tolerance, 0.1);
  EXPECT_EQ(problem.chain.rakes, 3);
  EXPECT_DOUBLE_EQ(problem.chain.speed, 0.4);
  EXPECT_DOUBLE_EQ(problem.sensor.range_max, 5.0);
  EXPECT_DOUBLE_EQ(problem.dt, 0.02);
}

TEST(Values, LargeSeedsAndBooleansAreRead) {
  const ScenarioDef def = Parse(std::string(kMinimal) +
                                "sim: {seed: 18446744073709551615, stop_on_collision: false, "
                                "scan_record_every: 0}\n");
  EXPECT_EQ(def.sim.seed, 18446744073709551615u);
  EXPECT_FALSE(def.sim.stop_on_collision);
  EXPECT_EQ(def.sim.scan_record_every, 0);
}

TEST(DefaultScenario, IsTheEmbeddedFigure12Yaml) {
  const ScenarioDef builtin = DefaultScenario();
  const ScenarioDef file = LoadScenario((kSource / "scenarios/figure12.yaml").string());
  EXPECT_EQ(builtin.source, "<built-in default>");
  EXPECT_EQ(builtin.name, "figure12");
  EXPECT_EQ(builtin.moving.size(), 1u);
  ASSERT_EQ(builtin.obstacles.size(), file.obstacles.size());
  EXPECT_DOUBLE_EQ(builtin.start.position.x, 2.5);
  EXPECT_DOUBLE_EQ(builtin.start.position.y, 0.4);
  EXPECT_NEAR(builtin.start.heading, kPi / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(builtin.goal.x, 2.5);
  EXPECT_DOUBLE_EQ(builtin.goal.y, 5.6);
  std::ifstream in(kSource / "scenarios/figure12.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(DefaultScenarioYaml(), text);
}

// --- planner parameters -------------------------------------------------------

TEST(PlannerParams, UnknownParameterIsNamed) {
  const InputError error =
      ParseError(std::string(kMinimal) + "planner:\n  type: mcsb\n  params:\n    bogus_knob: 2\n");
  EXPECT_EQ(error.line(), 5);
  EXPECT_EQ(error.field(), "planner.params.bogus_knob");
  EXPECT_NE(error.message().find("bogus_knob"), std::string::npos) << error.what();
}

TEST(PlannerParams, GivenValuesOverrideDefaultsAndRangesAreChecked) {
  const PlannerInfo* mcsb = FindPlanner("mcsb");
  ASSERT_NE(mcsb, nullptr);
  ASSERT_FALSE(mcsb->params.empty());
  const ParamSpec& spec = mcsb->params.front();
  const double value = spec.max_value;  // in range, and different from most defaults
  const ScenarioDef def = Parse(std::string(kMinimal) + "planner:\n  params:\n    " + spec.name +
                                ": " + std::to_string(value) + "\n");
  EXPECT_NEAR(def.planner.params.at(spec.name), value, 1e-6);
  EXPECT_EQ(def.planner.params.size(), mcsb->params.size());

  const double too_big = spec.max_value + 1.0 + std::abs(spec.max_value);
  const InputError error = ParseError(std::string(kMinimal) + "planner:\n  params:\n    " +
                                      spec.name + ": " + std::to_string(too_big) + "\n");
  EXPECT_EQ(error.line(), 4);
  EXPECT_EQ(error.field(), "planner.params." + spec.name);
}

// --- paths --------------------------------------------------------------------

class DataPaths : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("centibug_scenario_test_" +
            std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "data/grids");
    fs::create_directories(dir_ / "case");
    std::ofstream(dir_ / "data/grids/tiny.map")
        << "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n";
    std::ofstream(dir_ / "case/local.map") << "type octile\nheight 1\nwidth 2\nmap\n.@\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Scenario(const std::string& file) const {
    return "task: {start: {x: -1, y: -1}, goal: [-2, -2]}\n"
           "world:\n  maps:\n    - {type: movingai, file: '" +
           file + "', cell_size: 0.5, origin: [1, 2]}\n";
  }

  fs::path dir_;
};

TEST_F(DataPaths, DataPrefixResolvesAgainstDataDir) {
  LoadOptions options;
  options.data_dir = (dir_ / "data").string();
  const ScenarioDef def =
      ParseScenario(Scenario("data:grids/tiny.map"), "s.yaml", (dir_ / "case").string(), options);
  ASSERT_EQ(def.maps.size(), 1u);
  EXPECT_EQ(def.maps[0].file, "data:grids/tiny.map");
  EXPECT_TRUE(fs::equivalent(def.maps[0].resolved, dir_ / "data/grids/tiny.map"));
  EXPECT_EQ(def.maps[0].grid.width(), 3);
  EXPECT_EQ(def.maps[0].grid.height(), 2);
  EXPECT_DOUBLE_EQ(def.maps[0].grid.origin().x, 1.0);
  EXPECT_DOUBLE_EQ(def.maps[0].grid.origin().y, 2.0);
}

TEST_F(DataPaths, RelativeDataDirResolvesAgainstTheCurrentDirectory) {
  LoadOptions options;
  options.data_dir = fs::relative(dir_ / "data", fs::current_path()).string();
  ASSERT_TRUE(fs::path(options.data_dir).is_relative());
  const ScenarioDef def = ParseScenario(Scenario("data:grids/tiny.map"), "s.yaml", "/", options);
  EXPECT_TRUE(fs::equivalent(def.maps[0].resolved, dir_ / "data/grids/tiny.map"));
}

TEST_F(DataPaths, PlainRelativePathsResolveAgainstTheScenarioFolder) {
  std::ofstream(dir_ / "case/s.yaml") << Scenario("local.map");
  const ScenarioDef def = LoadScenario((dir_ / "case/s.yaml").string());
  EXPECT_TRUE(fs::equivalent(def.maps[0].resolved, dir_ / "case/local.map"));
  EXPECT_EQ(def.maps[0].grid.width(), 2);
}

TEST_F(DataPaths, MissingDataFileNamesTheResolvedPath) {
  LoadOptions options;
  options.data_dir = (dir_ / "data").string();
  const InputError error = ExpectInputError(
      [&] { ParseScenario(Scenario("data:grids/none.map"), "s.yaml", ".", options); });
  EXPECT_EQ(error.field(), "world.maps[0].file");
  EXPECT_EQ(error.line(), 4);
  EXPECT_NE(error.message().find((dir_ / "data/grids/none.map").string()), std::string::npos)
      << error.what();
}

TEST(RosMap, LoadsThroughTheDataDirectory) {
  const LoadOptions options = Options();
  // The shared data must be there (CMake points CENTIBUG_DATA at ../shared/data): fail, not skip.
  ASSERT_TRUE(fs::exists(fs::path(options.data_dir) / "rosmaps/turtlebot3/map.yaml"))
      << "no shared data at " << options.data_dir << " (set CENTIBUG_DATA)";
  const ScenarioDef def = ParseScenario(
      "task: {start: {x: -30, y: -30}, goal: [-31, -30]}\n"
      "world:\n  maps:\n    - {type: ros, file: 'data:rosmaps/turtlebot3/map.yaml', "
      "unknown_is_occupied: false}\n",
      "ros.yaml", ".", options);
  ASSERT_EQ(def.maps.size(), 1u);
  EXPECT_EQ(def.maps[0].type, "ros");
  EXPECT_EQ(def.maps[0].grid.width(), 384);
  EXPECT_DOUBLE_EQ(def.maps[0].grid.cell_size(), 0.05);
}

// --- running ------------------------------------------------------------------

TEST(RunScenario, RunsTheScenarioWithItsPlanner) {
  ScenarioDef def = LoadScenario((kSource / "scenarios/open_field.yaml").string());
  def.sim.max_time = 1.0;  // a short run: this checks the wiring, not the planner
  const World world = BuildWorld(def);
  const Trace trace = RunScenario(def, world);
  EXPECT_DOUBLE_EQ(trace.problem.goal.x, def.goal.x);
  EXPECT_DOUBLE_EQ(trace.problem.goal.y, def.goal.y);
  EXPECT_EQ(trace.initial_rakes.size(), static_cast<std::size_t>(def.robot.rakes));
  EXPECT_FALSE(trace.frames.empty());
  EXPECT_LE(trace.frames.back().time, def.sim.max_time + def.dt + 1e-9);
}

}  // namespace
}  // namespace centibug
