// Hostile input (issue 14): every row of the table as a regression test. Each test
// fails on the code before the fix: the value was accepted, crashed, was silently changed,
// or its error had no place.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "centibug/bench.h"
#include "centibug/errors.h"
#include "centibug/scenario.h"
#include "centibug/world.h"
#include "world/static_index.h"

namespace centibug {
namespace {

namespace fs = std::filesystem;

const char* const kTask = "task: {start: {x: 0, y: 0}, goal: [3, 0]}\n";

InputError ParseError(const std::string& text) {
  try {
    ParseScenario(text, "hostile.yaml", ".");
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return InputError("", 0, "", "");
}

void ExpectError(const std::string& text, int line, const std::string& field,
                 const std::string& message) {
  SCOPED_TRACE(text);
  const InputError error = ParseError(text);
  EXPECT_EQ(error.file(), "hostile.yaml");
  EXPECT_EQ(error.line(), line) << error.what();
  EXPECT_EQ(error.field(), field) << error.what();
  EXPECT_NE(error.message().find(message), std::string::npos) << error.what();
}

// Row 1: a start heading of 1e308 degrees overflowed DegToRad to inf; `run` then crashed in
// Path::PointAt. Headings are bounded and reduced.
TEST(HostileInput, HugeStartHeadingIsAnErrorAtItsLine) {
  ExpectError("task:\n  start: {x: 0, y: 0, heading_deg: 1e308}\n  goal: [3, 0]\n", 2,
              "task.start.heading_deg", "must be in [-360, 360]");
  const ScenarioDef def = ParseScenario(
      "task:\n  start: {x: 0, y: 0, heading_deg: 270}\n  goal: [3, 0]\n", "h.yaml", ".");
  EXPECT_DOUBLE_EQ(def.start.heading, -kPi / 2.0);  // reduced, not wrapped around twice
  const ScenarioDef same = ParseScenario(
      "task:\n  start: {x: 0, y: 0, heading_deg: 90}\n  goal: [3, 0]\n", "h.yaml", ".");
  EXPECT_EQ(same.start.heading, DegToRad(90.0));  // in-range values bit for bit as before
}

// Row 2: an obstacle with heading_deg 1e308 became a box of NaN corners that the index
// dropped: it silently vanished from the world, the optimum and the sensor.
TEST(HostileInput, HugeObstacleHeadingIsAnErrorNotAVanishingObstacle) {
  ExpectError(std::string(kTask) +
                  "world:\n  obstacles:\n"
                  "    - {type: rectangle, center: [1.5, 2], size: [1, 1], heading_deg: 1e308}\n",
              4, "world.obstacles[0].heading_deg", "must be in [-360, 360]");
}

TEST(HostileInput, WorldRefusesNonFiniteShapesInsteadOfDroppingThem) {
  World world;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(world.AddStatic(Polygon{{{0, 0}, {1, 0}, {nan, 1}}}), std::logic_error);
  EXPECT_THROW(world.AddStatic(Circle{{0, 0}, std::numeric_limits<double>::infinity()}),
               std::logic_error);
  EXPECT_THROW(world.AddMoving(Circle{{nan, 0}, 0.1}, nullptr), std::logic_error);
  EXPECT_NO_THROW(world.AddStatic(Circle{{0, 0}, 1.0}));
}

// Row 3: near-overflow sizes and coordinates were accepted (rake 1e300 m, vertices at
// +-1e308, a goal at 1e308).
TEST(HostileInput, NearOverflowValuesAreRejected) {
  ExpectError(std::string(kTask) + "robot:\n  rake: {front: 1e300}\n", 3, "robot.rake.front",
              "must be in (0, 10]");
  ExpectError(std::string(kTask) +
                  "world:\n  obstacles:\n"
                  "    - {type: polygon, vertices: [[1, 1], [1e308, 1], [1, 1e308]]}\n",
              4, "world.obstacles[0].vertices[1][0]", "must be in [-1e+05, 1e+05]");
  ExpectError("task:\n  start: {x: 0, y: 0}\n  goal: [1e308, 0]\n", 3, "task.goal[0]",
              "must be in [-1e+05, 1e+05]");
  ExpectError(std::string(kTask) +
                  "world:\n  obstacles:\n"
                  "    - {type: circle, center: [5, 5], radius: 1e300}\n",
              4, "world.obstacles[0].radius", "must be in (0, 10000]");
  ExpectError(std::string(kTask) +
                  "world:\n  moving:\n    - shape: {type: circle, radius: 0.1}\n"
                  "      motion: {type: constant, start: [5, 5], velocity: [1e300, 0]}\n",
              5, "world.moving[0].motion.velocity[0]", "must be in [-100, 100]");
  ExpectError(std::string(kTask) + "sim:\n  max_time: 1e300\n", 3, "sim.max_time",
              "must be in (0, 1e+06]");
}

// Row 4: everything after a second `---` was ignored unchecked.
TEST(HostileInput, MultiDocumentFilesAreRejectedAtTheSecondDocument) {
  ExpectError(std::string(kTask) + "---\nrobot: {speed: -1, no_such_key: 1}\n", 2, "",
              "more than one YAML document");
  ExpectError(std::string(kTask) + "---\n", 2, "", "more than one YAML document");
  // A leading marker starts the one document: fine.
  EXPECT_NO_THROW(ParseScenario(std::string("---\n") + kTask, "one.yaml", "."));
}

// Row 7: `angle_increment_deg: 1e-4` passed validate; run failed with no file or line.
TEST(HostileInput, TooManyBeamsIsAnErrorAtValidateTime) {
  ExpectError(std::string(kTask) + "sensor:\n  angle_increment_deg: 1e-4\n", 3,
              "sensor.angle_increment_deg", "beams per scan");
}

// Row 9: coincident obstacles made the static index quadratic in time and memory
// (8,000 copies of one rectangle: 3 s and 316 MB), and every copy was cast against again.
TEST(HostileInput, StaticIndexStaysLinearForCoincidentBoxes) {
  for (const std::size_t n : {1000u, 8000u}) {
    internal::StaticIndex index;
    index.Build(std::vector<Aabb>(n, Aabb{{5.0, 5.0}, {6.0, 6.0}}));
    EXPECT_EQ(index.size(), n);
    EXPECT_LE(index.entries(), 8 * n) << n << " coincident boxes";
    std::vector<int> candidates;
    index.Candidates(Aabb{{5.5, 5.5}, {5.6, 5.6}}, &candidates);
    EXPECT_EQ(candidates.size(), n);  // still found, every one
  }
  // One huge box over many small ones: the small ones still get their own cells.
  std::vector<Aabb> boxes;
  for (int i = 0; i < 4000; ++i) {
    boxes.push_back(Aabb{{i * 0.5, 0.0}, {i * 0.5 + 0.1, 0.1}});
  }
  boxes.push_back(Aabb{{0.0, 0.0}, {2000.0, 0.1}});
  internal::StaticIndex index;
  index.Build(boxes);
  EXPECT_LE(index.entries(), 8 * boxes.size());
}

TEST(HostileInput, ExactDuplicateObstaclesAreMergedOnce) {
  std::string text = std::string(kTask) + "world:\n  obstacles:\n";
  for (int i = 0; i < 300; ++i) {
    text += "    - {type: rectangle, center: [1.5, 2], size: [3, 0.1]}\n";
  }
  text += "    - {type: rectangle, center: [1.5, 2], size: [3, 0.2]}\n";  // differs: kept
  const ScenarioDef def = ParseScenario(text, "dup.yaml", ".");
  EXPECT_EQ(def.obstacles.size(), 301u);  // the file as written
  EXPECT_EQ(DistinctStaticShapes(def).size(), 2u);
  EXPECT_EQ(BuildWorld(def).ObstaclesAt(0.0).size(), 2u);
}

// Row 10: errors without FILE:LINE.
TEST(HostileInput, EveryScenarioErrorHasAPlace) {
  ExpectError("", 1, "", "the scenario is empty");
  ExpectError("# only a comment\n", 1, "", "the scenario is empty");
  const fs::path dir = fs::temp_directory_path() / "centibug_hostile_dir.yaml";
  fs::create_directories(dir);
  try {
    LoadScenario(dir.string());
    ADD_FAILURE() << "a directory loaded";
  } catch (const InputError& error) {
    EXPECT_NE(error.message().find("is a directory"), std::string::npos) << error.what();
  }
  fs::remove_all(dir);
}

TEST(HostileInput, CrOnlyAndCrLfLineEndsCountLines) {
  ExpectError("task: {start: {x: 0, y: 0}, goal: [3, 0]}\rrobot:\r  speed: -1\r", 3, "robot.speed",
              "must be in (0, 100]");
  ExpectError("task: {start: {x: 0, y: 0}, goal: [3, 0]}\r\nrobot:\r\n  speed: -1\r\n", 3,
              "robot.speed", "must be in (0, 100]");
}

// Row 11: errors echoed the bad value whole (a 1 MB value gave a 1 MB line).
TEST(HostileInput, ErrorsCutTheValueTheyEcho) {
  const std::string huge(1 << 20, 'x');
  const InputError number = ParseError(std::string(kTask) + "robot:\n  speed: " + huge + "\n");
  EXPECT_LT(std::string(number.what()).size(), 300u) << number.what();
  EXPECT_NE(number.message().find("1048576 characters"), std::string::npos);
  const InputError key = ParseError(std::string(kTask) + huge + ": 1\n");
  EXPECT_LT(std::string(key.what()).size(), 600u);
  const InputError name = ParseError(std::string(kTask) + "name: \"a\\nb\"\n");
  EXPECT_EQ(name.field(), "name");
  EXPECT_NE(std::string(name.what()).find("a\\nb"), std::string::npos) << name.what();
  EXPECT_EQ(std::string(name.what()).find('\n'), std::string::npos);
}

TEST(HostileInput, ClipValueEscapesAndCuts) {
  EXPECT_EQ(ClipValue("plain"), "plain");
  EXPECT_EQ(ClipValue("a\nb\tc\x01"), "a\\nb\\tc\\x01");
  EXPECT_EQ(ClipValue(std::string(100, 'y'), 10), std::string(10, 'y') + "... (100 characters)");
}

// Row 12: `!!str 5` was accepted as a number while `"5"` was rejected.
TEST(HostileInput, TaggedStringsAreNotNumbers) {
  ExpectError(std::string(kTask) + "robot:\n  speed: !!str 0.5\n", 3, "robot.speed",
              "expected a number");
  ExpectError(std::string(kTask) + "robot:\n  rakes: !!str 4\n", 3, "robot.rakes",
              "expected an integer");
  ExpectError(std::string(kTask) + "sim:\n  stop_on_collision: !!str true\n", 3,
              "sim.stop_on_collision", "expected true or false");
  ExpectError(std::string(kTask) + "robot:\n  speed: !custom 0.5\n", 3, "robot.speed",
              "expected a number");
  // The core schema's own tags still mean what they say.
  EXPECT_DOUBLE_EQ(
      ParseScenario(std::string(kTask) + "robot:\n  speed: !!float 0.5\n", "t.yaml", ".")
          .robot.speed,
      0.5);
}

TEST(HostileInput, AliasesAreRejected) {
  ExpectError(std::string(kTask) +
                  "world:\n  obstacles:\n    - &wall {type: circle, center: [5, 5], radius: 1}\n"
                  "    - *wall\n",
              5, "", "aliases");
}

TEST(HostileInput, NulBytesAreRejected) {
  ExpectError(std::string(kTask) + std::string("name: a\0b\n", 10), 2, "", "NUL byte");
}

// Row 10 (suites): "the suite is empty" and "two scenarios are both named" had no line.
TEST(HostileInput, SuiteErrorsHaveAPlace) {
  const auto suite_error = [](const std::string& text) {
    try {
      bench::ParseSuite(text, "hostile_suite.yaml", CENTIBUG_SOURCE_DIR "/suites");
    } catch (const InputError& error) {
      return error;
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return InputError("", 0, "", "");
  };
  EXPECT_EQ(suite_error("").line(), 1);
  EXPECT_EQ(suite_error("# nothing\n").line(), 1);
  const InputError twice = suite_error(
      "planners: [mcsb]\nscenarios:\n  - ../scenarios/open_field.yaml\n"
      "  - ../scenarios/open_field.yaml\n");
  EXPECT_EQ(twice.file(), "hostile_suite.yaml");
  EXPECT_EQ(twice.line(), 4) << twice.what();
  EXPECT_EQ(twice.field(), "scenarios[1]") << twice.what();
  EXPECT_NE(twice.message().find("both named 'open_field'"), std::string::npos);
}

// Row 11: a suite listing a file that is no scenario (/etc/passwd) printed that file whole.
TEST(HostileInput, ASuiteNamingANonScenarioFileDoesNotPrintIt) {
  const fs::path dir = fs::temp_directory_path() / "centibug_hostile_text";
  fs::create_directories(dir);
  std::string text;
  for (int i = 0; i < 200; ++i)
    text += "root:x:0:0:root:/root:/bin/bash line " + std::to_string(i) + "\n";
  std::ofstream(dir / "passwd") << text;
  try {
    bench::ParseSuite("planners: [mcsb]\nscenarios: [\"" + (dir / "passwd").string() + "\"]\n",
                      "s.yaml", ".");
    ADD_FAILURE() << "a text file was taken as a scenario";
  } catch (const InputError& error) {
    EXPECT_LT(std::string(error.what()).size(), 400u) << error.what();
    EXPECT_EQ(error.file(), (dir / "passwd").string());
  }
  fs::remove_all(dir);
}

// Found by fuzzing the ROS map reader: yaml-cpp 0.7 reports document after document for a
// stray ',' at the top of a file and never ends.
TEST(HostileInput, StrayCommaAtTheTopEnds) {
  const InputError error = ParseError(", a\n");
  EXPECT_GE(error.line(), 1) << error.what();
  ParseError(", 0.0]\ntask: {start: {x: 0, y: 0}, goal: [3, 0]}\n");
}

}  // namespace
}  // namespace centibug
