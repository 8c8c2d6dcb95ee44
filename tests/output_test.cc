// Tests for result.json, trace.csv, snapshots.svg, player.html and WriteRunOutputs, on a
// small hand-made run (3 rakes, a static rectangle, a circle, a grid and a moving disc).
#include "centibug/output.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "output/player_data.h"
#include "output/render_common.h"

namespace centibug {
namespace {

using nlohmann::json;

/// Moves a local shape along +x at a constant speed.
class LinearMotion : public ObstacleMotion {
 public:
  LinearMotion(Vec2 start, Vec2 velocity) : start_(start), velocity_(velocity) {}
  std::optional<Pose2> PoseAt(double t) const override {
    return Pose2{start_ + velocity_ * t, 0.0};
  }
  void AppendPieces(double t0, double t1, std::vector<MotionPiece>* out) const override {
    out->push_back(MotionPiece{t0, t1, true, *PoseAt(t0), velocity_, 0.0, 0.0});
  }
  double MaxSpeed() const override { return Norm(velocity_); }
  std::string Name() const override { return "linear"; }

 private:
  Vec2 start_;
  Vec2 velocity_;
};

ScenarioDef MakeScenario() {
  ScenarioDef scenario;
  scenario.name = "hand <made> & \"quoted\" </script>";
  scenario.description = "output test";
  scenario.source = "tests/output_test.cc";
  scenario.robot.rakes = 3;
  scenario.start = Pose2{{0.0, 0.0}, kPi / 2.0};
  scenario.goal = Vec2{0.0, 2.0};
  scenario.planner.type = "mcsb";
  scenario.planner.params = {{"delta_d", 0.3}, {"lambda", 1.1}};
  return scenario;
}

World MakeWorld() {
  World world;
  world.AddStatic(MakeRectangle(Pose2{{0.5, 1.0}, 0.0}, 0.6, 0.2));
  world.AddStatic(Circle{{-0.6, 1.2}, 0.15});
  // 4 x 2 grid, 0.1 m cells, lower-left at (1, 0): row 0 has one run of 3, row 1 two runs.
  world.AddGrid(OccupancyGrid(4, 2, 0.1, Vec2{1.0, 0.0}, {1, 1, 1, 0, 1, 0, 0, 1}));
  world.AddMoving(Circle{{0.0, 0.0}, 0.1},
                  std::make_shared<LinearMotion>(Vec2{-1.0, 1.6}, Vec2{0.5, 0.0}));
  return world;
}

Trace MakeTrace(const ScenarioDef& scenario, int frame_count) {
  Trace trace;
  trace.problem.start = scenario.start.position;
  trace.problem.start_heading = scenario.start.heading;
  trace.problem.goal = scenario.goal;
  trace.problem.chain = scenario.robot;
  trace.problem.sensor = scenario.sensor;
  const double spacing = scenario.robot.hitch_spacing;
  for (int k = 0; k < 3; ++k) {
    trace.initial_rakes.push_back(Pose2{{0.0, -k * spacing}, kPi / 2.0});
  }
  for (int i = 0; i < frame_count; ++i) {
    Frame frame;
    frame.step = i + 1;
    frame.time = 0.05 * (i + 1);
    const double y = 0.01 * (i + 1) + 0.1 / 3.0;  // not exactly representable in short form
    for (int k = 0; k < 3; ++k) {
      frame.rakes.push_back(Pose2{{0.001 * i, y - k * spacing}, kPi / 2.0 + 0.01 * i});
    }
    frame.command = MotionCommand{CommandType::kForward, 1.5};
    frame.moved = 0.01;
    frame.min_clearance = 0.7 - 0.01 * i;
    frame.min_clearance_moving = std::numeric_limits<double>::infinity();
    frame.overlay.mode = "to-goal";
    frame.overlay.d_min = 2.0 - y;
    frame.overlay.open_points = {{0.3, 1.0}, {-0.3, 1.0}};
    frame.overlay.sub_goals = {{0.35, 1.05}};
    frame.overlay.critical_point = Vec2{0.35, 1.05};
    frame.overlay.target = Vec2{0.35, 1.05};
    frame.overlay.virtual_obstacles = {Circle{{-0.5, 1.6}, 0.2}};
    if (i % 2 == 0) {
      frame.scan_pose = Pose2{frame.rakes[0].position, frame.rakes[0].heading};
      frame.scan_ranges.assign(static_cast<std::size_t>(BeamCount(scenario.sensor)),
                               std::numeric_limits<double>::infinity());
      frame.scan_ranges[90] = 0.9;  // straight ahead
      frame.scan_ranges[10] = 1.5;
    }
    trace.frames.push_back(frame);
  }
  trace.frames.back().collisions = 1;
  trace.collisions.push_back(CollisionEvent{trace.frames.back().time, 1, 0, false});
  trace.outcome = Outcome::kCollision;
  trace.reason = "rake 1 hit obstacle 0";
  return trace;
}

Metrics MakeMetrics() {
  Metrics m;
  m.outcome = "collision";
  m.reason = "rake 1 hit obstacle 0";
  m.sim_time_s = 0.2;
  m.time_cost_tc_s = 1.25;
  m.head_path_length_m = 0.04;
  m.link_path_length_m = {0.04, 0.039, 0.038};
  m.min_clearance_m = 0.66;
  m.clearance_capped = false;
  m.min_clearance_moving_m = kClearanceCap;
  m.moving_clearance_capped = true;
  m.collisions = 1;
  m.collisions_static = 1;
  m.collisions_moving = 0;
  m.first_collision_time_s = 0.2;
  m.steps = 4;
  m.planner_us_per_step = 12.5;
  m.planner = "mcsb";
  m.seed = 7;
  m.max_off_tracking_m = 0.0;
  m.trace_hash = 0xdeadbeefULL;
  return m;
}

int Count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + needle.size())) {
    ++n;
  }
  return n;
}

std::vector<std::string> Split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.emplace_back();
  return parts;
}

/// Checks that every element is closed in order (a small well-formedness test).
::testing::AssertionResult TagsBalanced(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unterminated tag";
    const std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag";
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag.find('<') != std::string::npos)
      return ::testing::AssertionFailure() << "raw < in " << tag;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) {
        return ::testing::AssertionFailure() << "unexpected </" << name << ">";
      }
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
  }
  if (!open.empty()) return ::testing::AssertionFailure() << "unclosed <" << open.back() << ">";
  return ::testing::AssertionSuccess();
}

/// The cy of every <circle> filled with `fill`, in document order.
std::vector<double> CircleYs(const std::string& svg, const std::string& fill) {
  const std::regex circle("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\"[^>]*fill=\"" + fill + "\"");
  std::vector<double> ys;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), circle); it != std::sregex_iterator();
       ++it) {
    ys.push_back(std::stod((*it)[2]));
  }
  return ys;
}

/// The value of attribute `name` in every element that has it, in document order.
std::vector<std::string> Attributes(const std::string& text, const std::string& name) {
  const std::regex attribute(" " + name + "=\"([^\"]*)\"");
  std::vector<std::string> values;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), attribute);
       it != std::sregex_iterator(); ++it) {
    values.push_back((*it)[1]);
  }
  return values;
}

/// The same run moved by `shift` [m] (a different path).
Trace Shifted(Trace trace, Vec2 shift) {
  for (Pose2& pose : trace.initial_rakes) pose.position = pose.position + shift;
  for (Frame& frame : trace.frames) {
    for (Pose2& pose : frame.rakes) pose.position = pose.position + shift;
  }
  return trace;
}

TEST(GridRunsTest, MergesRunsAcrossRowsAndKeepsTheCellGeometry) {
  // Rows top to bottom: "##.#", "##..", "..##". Lower-left corner at (1, 2), 0.5 m cells.
  const OccupancyGrid grid(4, 3, 0.5, Vec2{1.0, 2.0}, {1, 1, 0, 1, 1, 1, 0, 0, 0, 0, 1, 1});
  const std::vector<Aabb> runs = output_detail::GridRuns(grid);
  ASSERT_EQ(runs.size(), 3u);
  // The two-cell run of rows 0 and 1 becomes one 1 x 1 m box.
  EXPECT_DOUBLE_EQ(runs[0].min.x, 1.0);
  EXPECT_DOUBLE_EQ(runs[0].max.x, 2.0);
  EXPECT_DOUBLE_EQ(runs[0].min.y, 2.5);
  EXPECT_DOUBLE_EQ(runs[0].max.y, 3.5);
  // The lone cell (3, 0) at the top right.
  EXPECT_DOUBLE_EQ(runs[1].min.x, 2.5);
  EXPECT_DOUBLE_EQ(runs[1].min.y, 3.0);
  EXPECT_DOUBLE_EQ(runs[1].max.y, 3.5);
  // The bottom row's run.
  EXPECT_DOUBLE_EQ(runs[2].min.x, 2.0);
  EXPECT_DOUBLE_EQ(runs[2].max.x, 3.0);
  EXPECT_DOUBLE_EQ(runs[2].min.y, 2.0);
  EXPECT_DOUBLE_EQ(runs[2].max.y, 2.5);
  double area = 0.0;
  for (const Aabb& run : runs) area += (run.max.x - run.min.x) * (run.max.y - run.min.y);
  EXPECT_DOUBLE_EQ(area, 7 * 0.25);  // every occupied cell, once
}

TEST(ResultJsonTest, HasEveryKeyWithItsValue) {
  const ScenarioDef scenario = MakeScenario();
  const json j = json::parse(ResultJson(scenario, MakeMetrics()));
  for (const char* key : {"outcome",
                          "reason",
                          "sim_time_s",
                          "time_cost_tc_s",
                          "head_path_length_m",
                          "link_path_length_m",
                          "min_clearance_m",
                          "min_clearance_moving_m",
                          "collisions",
                          "collisions_static",
                          "collisions_moving",
                          "first_collision_time_s",
                          "steps",
                          "planner_us_per_step",
                          "planner",
                          "planner_params",
                          "seed",
                          "scenario",
                          "scenario_source",
                          "max_off_tracking_m",
                          "trace_hash",
                          "robot"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["outcome"], "collision");
  EXPECT_EQ(j["reason"], "rake 1 hit obstacle 0");
  EXPECT_DOUBLE_EQ(j["sim_time_s"].get<double>(), 0.2);
  EXPECT_DOUBLE_EQ(j["time_cost_tc_s"].get<double>(), 1.25);
  EXPECT_DOUBLE_EQ(j["head_path_length_m"].get<double>(), 0.04);
  ASSERT_EQ(j["link_path_length_m"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["link_path_length_m"][1].get<double>(), 0.039);
  EXPECT_DOUBLE_EQ(j["min_clearance_m"].get<double>(), 0.66);
  EXPECT_TRUE(j["min_clearance_moving_m"].is_null());
  EXPECT_EQ(j["collisions"], 1);
  EXPECT_EQ(j["collisions_static"], 1);
  EXPECT_EQ(j["collisions_moving"], 0);
  EXPECT_DOUBLE_EQ(j["first_collision_time_s"].get<double>(), 0.2);
  EXPECT_EQ(j["steps"], 4);
  EXPECT_DOUBLE_EQ(j["planner_us_per_step"].get<double>(), 12.5);
  EXPECT_EQ(j["planner"], "mcsb");
  ASSERT_TRUE(j["planner_params"].is_object());
  EXPECT_DOUBLE_EQ(j["planner_params"]["delta_d"].get<double>(), 0.3);
  EXPECT_EQ(j["seed"], 7);
  EXPECT_EQ(j["scenario"], scenario.name);
  EXPECT_EQ(j["scenario_source"], "tests/output_test.cc");
  EXPECT_EQ(j["trace_hash"], "00000000deadbeef");
  EXPECT_EQ(j["robot"]["rakes"], 3);
  EXPECT_DOUBLE_EQ(j["robot"]["virtual_radius_m"].get<double>(),
                   VirtualRadius(scenario.robot.rake));
  EXPECT_DOUBLE_EQ(j["robot"]["chain_length_m"].get<double>(), ChainLength(scenario.robot));
  EXPECT_EQ(j["robot"]["kinematics"].get<std::string>(), "follow_the_leader");
  EXPECT_DOUBLE_EQ(j["robot"]["speed"].get<double>(), scenario.robot.speed);
  EXPECT_DOUBLE_EQ(j["robot"]["turn_rate"].get<double>(), scenario.robot.turn_rate);
}

TEST(ResultJsonTest, NonFiniteValuesAndNoCollisionBecomeNull) {
  Metrics m = MakeMetrics();
  m.first_collision_time_s = -1.0;
  m.min_clearance_moving_m = 0.25;
  m.moving_clearance_capped = false;
  m.sim_time_s = std::numeric_limits<double>::quiet_NaN();
  m.link_path_length_m = {std::numeric_limits<double>::infinity()};
  const std::string text = ResultJson(MakeScenario(), m);
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  const json j = json::parse(text);
  EXPECT_TRUE(j["first_collision_time_s"].is_null());
  EXPECT_TRUE(j["sim_time_s"].is_null());
  EXPECT_TRUE(j["link_path_length_m"][0].is_null());
  EXPECT_DOUBLE_EQ(j["min_clearance_moving_m"].get<double>(), 0.25);
}

TEST(ResultJsonTest, ClearanceAtTheCapIsNullNotTheCap) {
  Metrics m = MakeMetrics();
  m.min_clearance_m = kClearanceCap;
  m.clearance_capped = true;
  json j = json::parse(ResultJson(MakeScenario(), m));
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  EXPECT_TRUE(j["min_clearance_moving_m"].is_null());

  // A measured clearance is written even when it is large, and independently per field.
  m.min_clearance_m = 9.5;
  m.clearance_capped = false;
  j = json::parse(ResultJson(MakeScenario(), m));
  EXPECT_DOUBLE_EQ(j["min_clearance_m"].get<double>(), 9.5);
  EXPECT_TRUE(j["min_clearance_moving_m"].is_null());
}

// End to end: metrics of a simulated run in an empty world say "capped", and result.json
// writes null for both clearances.
TEST(ResultJsonTest, EmptyWorldRunHasNullClearances) {
  ScenarioDef scenario = MakeScenario();
  scenario.obstacles.clear();
  scenario.moving.clear();
  scenario.maps.clear();
  scenario.planner.params.clear();
  scenario.sim.max_steps = 40;
  const World world = BuildWorld(scenario);
  const Trace trace = RunScenario(scenario, world);
  ASSERT_FALSE(trace.frames.empty());
  const Metrics m = ComputeMetrics(scenario, trace);
  EXPECT_TRUE(m.clearance_capped);
  EXPECT_TRUE(m.moving_clearance_capped);
  const json j = json::parse(ResultJson(scenario, m));
  EXPECT_TRUE(j["min_clearance_m"].is_null());
  EXPECT_TRUE(j["min_clearance_moving_m"].is_null());
}

TEST(TraceCsvTest, HeaderAndOneRoundTrippingRowPerFrame) {
  const ScenarioDef scenario = MakeScenario();
  const Trace trace = MakeTrace(scenario, 4);
  const std::vector<std::string> lines = Split(TraceCsv(trace), '\n');
  ASSERT_EQ(lines.size(), 1 + trace.frames.size() + 1);  // header, rows, final empty
  EXPECT_TRUE(lines.back().empty());
  EXPECT_EQ(lines[0],
            "step,time_s,command,amount,moved_m,turned_rad,min_clearance_m,collisions,"
            "x0,y0,heading0,x1,y1,heading1,x2,y2,heading2");
  for (std::size_t i = 0; i < trace.frames.size(); ++i) {
    const std::vector<std::string> cells = Split(lines[i + 1], ',');
    ASSERT_EQ(cells.size(), 8u + 3u * 3u) << lines[i + 1];
    const Frame& frame = trace.frames[i];
    EXPECT_EQ(std::stoll(cells[0]), frame.step);
    EXPECT_EQ(std::stod(cells[1]), frame.time);
    EXPECT_EQ(cells[2], "forward");
    EXPECT_EQ(std::stod(cells[6]), frame.min_clearance);
    EXPECT_EQ(std::stoi(cells[7]), frame.collisions);
    // Exact equality: the numbers must round-trip.
    EXPECT_EQ(std::stod(cells[9]), frame.rakes[0].position.y);
    EXPECT_EQ(std::stod(cells[12]), frame.rakes[1].position.y);
    EXPECT_EQ(std::stod(cells[16]), frame.rakes[2].heading);
  }
}

TEST(SnapshotsSvgTest, PanelsColoursAndStructure) {
  const ScenarioDef scenario = MakeScenario();
  const World world = MakeWorld();
  const Trace trace = MakeTrace(scenario, 4);
  for (const int panels : {12, 5, 1}) {
    const std::string svg = SnapshotsSvg(scenario, world, trace, panels);
    EXPECT_EQ(svg.rfind("<svg", 0), 0u);
    EXPECT_EQ(Count(svg, "class=\"panel\""), panels);
    EXPECT_TRUE(TagsBalanced(svg));
    EXPECT_NE(svg.find("fill=\"#2e9e44\""), std::string::npos);  // static obstacles
    EXPECT_NE(svg.find("fill=\"#9e9e9e\""), std::string::npos);  // the moving disc
    // Start (yellow) and goal (red) in every panel, in different colours.
    EXPECT_GE(Count(svg, "fill=\"#ffc400\""), panels);
    EXPECT_GE(Count(svg, "fill=\"#d62728\""), panels);
    // The name is escaped, never raw.
    EXPECT_EQ(svg.find("<made>"), std::string::npos);
    EXPECT_NE(svg.find("hand &lt;made&gt; &amp; &quot;quoted&quot;"), std::string::npos);
  }
}

TEST(CompareSvgTest, OnePathAndLegendLinePerRunAndTheReferenceDashed) {
  const ScenarioDef scenario = MakeScenario();
  const World world = MakeWorld();
  const Trace short_run = MakeTrace(scenario, 2);
  const Trace long_run = MakeTrace(scenario, 4);
  Metrics reached = MakeMetrics();
  reached.outcome = "reached";
  reached.head_path_length_m = 3.0;
  Metrics collided = MakeMetrics();
  collided.outcome = "collision";
  collided.collisions = 2;
  const std::vector<ComparedRun> runs = {{"alpha", &short_run, reached},
                                         {"beta", &long_run, collided}};
  const std::string svg = CompareSvg(scenario, world, runs, {{0, 0}, {1, 1}, {2, 0}}, 2.5);
  EXPECT_TRUE(TagsBalanced(svg));
  EXPECT_EQ(Count(svg, "class=\"run\""), 2);
  EXPECT_NE(svg.find("data-planner=\"alpha\""), std::string::npos);
  // The ratio is the run's own length over the reference's, only for a reached goal.
  EXPECT_NE(svg.find("alpha: reached, path 3.00 m (1.20 x optimal)"), std::string::npos) << svg;
  EXPECT_NE(svg.find("beta: collision"), std::string::npos);
  EXPECT_NE(svg.find("2 collision(s)"), std::string::npos);
  EXPECT_EQ(svg.find("beta: collision, path 0.04 m ("), std::string::npos);
  EXPECT_NE(svg.find("beta: collision, path 0.04 m, TC"), std::string::npos);
  EXPECT_NE(svg.find("optimal reference"), std::string::npos);
  EXPECT_NE(svg.find("stroke-dasharray=\"5 4\""), std::string::npos);
  // Without a reference neither the dashed line nor ratios appear.
  const std::string bare = CompareSvg(scenario, world, runs, {}, 0.0);
  EXPECT_EQ(bare.find("optimal"), std::string::npos);
}

TEST(CompareSvgTest, RejectsNoRuns) {
  EXPECT_THROW(CompareSvg(MakeScenario(), MakeWorld(), {}, {}, 0.0), std::invalid_argument);
}

TEST(SnapshotsSvgTest, FirstPanelIsStartLastIsFinalFrame) {
  const ScenarioDef scenario = MakeScenario();
  const Trace trace = MakeTrace(scenario, 4);
  const std::string svg = SnapshotsSvg(scenario, MakeWorld(), trace, 3);
  EXPECT_NE(svg.find(">t = 0.0 s<"), std::string::npos);
  EXPECT_NE(svg.find(">t = 0.1 s<"), std::string::npos);
  EXPECT_NE(svg.find(">t = 0.2 s<"), std::string::npos);
}

TEST(SnapshotsSvgTest, YAxisPointsUp) {
  const ScenarioDef scenario = MakeScenario();
  const std::string svg = SnapshotsSvg(scenario, MakeWorld(), MakeTrace(scenario, 4), 1);
  // Start (y = 0) is the yellow circle, the goal (y = 2) the red one; the panel's come before
  // the legend's.
  const std::vector<double> start = CircleYs(svg, "#ffc400");
  const std::vector<double> goal = CircleYs(svg, "#d62728");
  ASSERT_GE(start.size(), 1u);
  ASSERT_GE(goal.size(), 1u);
  EXPECT_LT(goal[0], start[0]);  // the goal is higher up, so nearer the top of the image
}

TEST(SnapshotsSvgTest, RejectsZeroPanels) {
  const ScenarioDef scenario = MakeScenario();
  EXPECT_THROW(SnapshotsSvg(scenario, MakeWorld(), MakeTrace(scenario, 2), 0),
               std::invalid_argument);
}

/// The text of <script type="application/json" id="run-data">.
std::string EmbeddedJson(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"run-data\">";
  const std::size_t begin = html.find(open);
  if (begin == std::string::npos) return "";
  const std::size_t start = begin + open.size();
  return html.substr(start, html.find("</script>", start) - start);
}

TEST(PlayerHtmlTest, SelfContainedWithParsableData) {
  const ScenarioDef scenario = MakeScenario();
  const World world = MakeWorld();
  const Trace trace = MakeTrace(scenario, 4);
  const std::string html = PlayerHtml(scenario, world, trace, MakeMetrics());
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // The scenario name holds "</script>": only the three real script elements may close.
  EXPECT_EQ(Count(html, "</script>"), 3);
  for (const char* control :
       {"id=\"play\"", "id=\"speed\"", "type=\"range\"", "id=\"back\"", "id=\"fwd\"", "show-scan",
        "show-open", "show-subgoals", "show-critical", "show-dmin", "show-virtual", "show-path"}) {
    EXPECT_NE(html.find(control), std::string::npos) << control;
  }

  const json data = json::parse(EmbeddedJson(html));
  EXPECT_EQ(data["scenario"], scenario.name);
  EXPECT_EQ(data["frame_stride"], 1);
  ASSERT_EQ(data["frames"].size(), trace.frames.size() + 1);  // the start, then every frame
  EXPECT_DOUBLE_EQ(data["frames"][0]["t"].get<double>(), 0.0);
  const json& first = data["frames"][1];
  EXPECT_EQ(first["r"].size(), 3u);
  EXPECT_EQ(first["mode"], "to-goal");
  EXPECT_EQ(first["op"].size(), 2u);
  EXPECT_EQ(first["sg"].size(), 1u);
  EXPECT_EQ(first["vo"].size(), 1u);
  EXPECT_EQ(first["mo"].size(), 1u);  // the moving disc, placed at the frame's time
  EXPECT_NEAR(first["mo"][0]["circle"][0].get<double>(), -1.0 + 0.5 * 0.05, 1e-4);
  // Two returns, the one straight ahead 0.9 m in front of the head (heading ~ +y).
  ASSERT_EQ(first["scan"]["h"].size(), 2u);
  const Vec2 head = trace.frames[0].rakes[0].position;
  EXPECT_NEAR(first["scan"]["h"][1][0].get<double>(), head.x, 1e-3);
  EXPECT_NEAR(first["scan"]["h"][1][1].get<double>(), head.y + 0.9, 1e-3);
  EXPECT_FALSE(data["frames"][2].contains("scan"));
  // Grid: 3 runs (one in the bottom row, two in the top row).
  EXPECT_EQ(data["grid"].size(), 3u);
  EXPECT_EQ(data["static"].size(), 2u);
  EXPECT_EQ(data["collisions"].size(), 1u);
  EXPECT_EQ(data["metrics"]["outcome"], "collision");
}

TEST(PlayerHtmlTest, LongRunsAreSubsampledKeepingTheLastFrame) {
  const ScenarioDef scenario = MakeScenario();
  const Trace trace = MakeTrace(scenario, 101);
  constexpr std::size_t kBudget = 5'000;
  const json data = output_detail::PlayerData(scenario, MakeWorld(), trace, MakeMetrics(), kBudget);
  EXPECT_GT(data["frame_stride"].get<int>(), 1);
  const json& frames = data["frames"];
  EXPECT_LT(frames.size(), trace.frames.size() / 2);
  // The budget is approximate, but must hold within a small factor.
  EXPECT_LT(frames.dump().size(), 3 * kBudget);
  EXPECT_DOUBLE_EQ(frames.back()["t"].get<double>(), trace.frames.back().time);
  EXPECT_EQ(frames.back()["step"], trace.frames.back().step);
  // The path is not subsampled with the frames.
  EXPECT_GT(data["path"].size(), frames.size());
  // A generous budget keeps every frame.
  const json all = output_detail::PlayerData(scenario, MakeWorld(), trace, MakeMetrics());
  EXPECT_EQ(all["frame_stride"], 1);
  EXPECT_EQ(all["frames"].size(), trace.frames.size() + 1);
}

TEST(OutputsTest, EmptyTraceStillRenders) {
  const ScenarioDef scenario = MakeScenario();
  const World world;
  Trace trace;
  trace.problem.goal = Vec2{1.0, 1.0};
  EXPECT_EQ(Split(TraceCsv(trace), '\n').size(), 2u);  // the header, then nothing
  const std::string svg = SnapshotsSvg(scenario, world, trace, 4);
  EXPECT_EQ(Count(svg, "class=\"panel\""), 4);
  EXPECT_TRUE(TagsBalanced(svg));
  const json data = json::parse(EmbeddedJson(PlayerHtml(scenario, world, trace, Metrics{})));
  EXPECT_EQ(data["frames"].size(), 1u);
}

TEST(TraceCsvTest, StrideKeepsEveryNthStepAndTheLastAndAggregatesTheSkippedOnes) {
  const ScenarioDef scenario = MakeScenario();
  Trace trace = MakeTrace(scenario, 10);
  for (Frame& frame : trace.frames) frame.turned = 0.1;
  trace.frames[3].collisions = 2;        // a collision in a skipped frame (the last has 1)
  trace.frames[4].min_clearance = 0.01;  // a close call in a skipped frame
  const std::vector<std::string> lines = Split(TraceCsv(trace, 3), '\n');
  // Header, frames 3, 6, 9 (steps 3, 6, 9) and the last (step 10), final empty.
  ASSERT_EQ(lines.size(), 1u + 4u + 1u);
  EXPECT_EQ(lines[0], Split(TraceCsv(trace), '\n')[0]);
  const std::vector<std::size_t> kept = {2, 5, 8, 9};
  for (std::size_t r = 0; r < kept.size(); ++r) {
    const std::vector<std::string> cells = Split(lines[r + 1], ',');
    ASSERT_EQ(cells.size(), 17u);
    const Frame& frame = trace.frames[kept[r]];
    EXPECT_EQ(std::stoll(cells[0]), frame.step) << lines[r + 1];
    EXPECT_EQ(std::stod(cells[1]), frame.time);
    EXPECT_EQ(std::stod(cells[9]), frame.rakes[0].position.y);  // the kept frame's pose
    const double covered = r + 1 < kept.size() ? 3.0 : 1.0;
    EXPECT_NEAR(std::stod(cells[4]), 0.01 * covered, 1e-12);  // moved_m: a sum
    EXPECT_NEAR(std::stod(cells[5]), 0.1 * covered, 1e-12);   // turned_rad: a sum
  }
  // Frames 3..5 hold the collision and the close call; the last row holds frame 9's.
  EXPECT_EQ(Split(lines[2], ',')[7], "2");
  EXPECT_EQ(std::stod(Split(lines[2], ',')[6]), 0.01);
  EXPECT_EQ(Split(lines[1], ',')[7], "0");
  EXPECT_EQ(Split(lines[4], ',')[7], "1");
  // Stride 1 is the full trace, unchanged; a stride beyond the run keeps the last row only.
  EXPECT_EQ(TraceCsv(trace, 1), TraceCsv(trace));
  EXPECT_EQ(Split(TraceCsv(trace, 1), '\n').size(), 1u + 10u + 1u);
  const std::vector<std::string> last_only = Split(TraceCsv(trace, 1000), '\n');
  ASSERT_EQ(last_only.size(), 3u);
  EXPECT_EQ(std::stoll(Split(last_only[1], ',')[0]), trace.frames.back().step);
  EXPECT_EQ(Split(last_only[1], ',')[7], "3");  // every collision of the run
  EXPECT_THROW(TraceCsv(trace, 0), std::invalid_argument);
}

TEST(SnapshotsSvgTest, LegendScaleBarAndMovingIds) {
  const ScenarioDef scenario = MakeScenario();
  const Trace trace = MakeTrace(scenario, 4);
  for (const int panels : {12, 1}) {
    const std::string svg = SnapshotsSvg(scenario, MakeWorld(), trace, panels);
    ASSERT_TRUE(TagsBalanced(svg));
    EXPECT_EQ(Count(svg, "class=\"legend\""), 1);
    const std::string legend = svg.substr(svg.find("class=\"legend\""));
    for (const char* entry : {">static obstacle<", ">moving obstacle, id<", ">start<", ">goal<",
                              ">virtual circle<", ">virtual obstacle<", ">head rake<",
                              ">critical point<", ">collision<", ">velocity (2 s ahead)<"}) {
      EXPECT_NE(legend.find(entry), std::string::npos) << entry;
    }
    // One scale bar per panel, as long as its label says: the panel's metres per pixel are
    // the start-to-goal distance (2 m, vertical) over its length in pixels.
    EXPECT_EQ(Count(svg, "class=\"scale-bar\""), panels);
    const std::vector<std::string> metres = Attributes(svg, "data-metres");
    const std::vector<std::string> px = Attributes(svg, "data-px");
    ASSERT_EQ(metres.size(), static_cast<std::size_t>(panels));
    ASSERT_EQ(px.size(), metres.size());
    const double scale = std::abs(CircleYs(svg, "#ffc400")[0] - CircleYs(svg, "#d62728")[0]) / 2.0;
    EXPECT_NEAR(std::stod(px[0]) / std::stod(metres[0]), scale, 0.02 * scale);
    EXPECT_NE(svg.find(">" + metres[0] + " m<"), std::string::npos);
    // The moving disc (the world's third obstacle: id 2) carries its id, in every panel.
    EXPECT_EQ(Count(svg, "class=\"moving\" data-id=\"2\""), panels);
  }
  // Without moving obstacles the legend does not list them.
  World still;
  still.AddStatic(MakeRectangle(Pose2{{0.5, 1.0}, 0.0}, 0.6, 0.2));
  const std::string svg = SnapshotsSvg(scenario, still, trace, 2);
  EXPECT_EQ(svg.find("moving obstacle"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"moving\""), 0);
}

TEST(SnapshotsSvgTest, SmallRobotGetsAMagnifiedInsetBigOneDoesNot) {
  const ScenarioDef scenario = MakeScenario();
  const Trace trace = MakeTrace(scenario, 4);
  // A far obstacle makes the scene large, so that the robot is a few pixels long.
  World large = MakeWorld();
  large.AddStatic(Circle{{30.0, 30.0}, 0.5});
  const std::string svg = SnapshotsSvg(scenario, large, trace, 4);
  ASSERT_TRUE(TagsBalanced(svg));
  EXPECT_EQ(Count(svg, "class=\"inset\""), 4);
  EXPECT_EQ(Count(svg, "class=\"robot\""), 2 * 4);  // in the panel and in its inset
  for (const std::string& magnification : Attributes(svg, "data-magnification")) {
    EXPECT_GT(std::stod(magnification), 5.0);
  }
  EXPECT_NE(svg.find(">inset: robot magnified<"), std::string::npos);
  // In an empty world with the goal close by, the robot fills the panel: no inset.
  ScenarioDef near = scenario;
  Trace near_trace = MakeTrace(near, 4);
  near_trace.problem.goal = Vec2{0.0, 0.3};
  const std::string plain = SnapshotsSvg(near, World{}, near_trace, 4);
  EXPECT_EQ(Count(plain, "class=\"inset\""), 0);
  EXPECT_EQ(plain.find("inset: robot"), std::string::npos);
}

TEST(CompareSvgTest, CoincidingPathsAreNestedAndNamedInTheLegend) {
  const ScenarioDef scenario = MakeScenario();
  const World world = MakeWorld();
  const Trace run = MakeTrace(scenario, 40);
  const Trace copy = run;
  const Trace apart = Shifted(run, Vec2{0.8, 0.0});
  Metrics m = MakeMetrics();
  const std::vector<ComparedRun> runs = {
      {"alpha", &run, m}, {"beta", &copy, m}, {"gamma", &apart, m}};
  const std::string svg = CompareSvg(scenario, world, runs, {}, 0.0);
  ASSERT_TRUE(TagsBalanced(svg));
  EXPECT_NE(svg.find("alpha: collision"), std::string::npos);
  EXPECT_NE(svg.find("; same path as beta"), std::string::npos) << svg;
  EXPECT_NE(svg.find("; same path as alpha"), std::string::npos);
  EXPECT_EQ(svg.find("same path as gamma"), std::string::npos);
  EXPECT_EQ(Count(svg, "class=\"coincide-note\""), 1);
  // alpha is drawn first and wider, beta on top of it, gamma (apart) at the plain width.
  const std::vector<std::string> planners = Attributes(svg, "data-planner");
  const std::vector<std::string> widths = Attributes(svg, "data-width");
  ASSERT_EQ(planners, (std::vector<std::string>{"alpha", "beta", "gamma"}));
  ASSERT_EQ(widths.size(), 3u);
  EXPECT_GT(std::stod(widths[0]), std::stod(widths[1]));
  EXPECT_EQ(std::stod(widths[1]), std::stod(widths[2]));

  // Apart paths: no note, every path at the plain width.
  const std::vector<ComparedRun> distinct = {{"alpha", &run, m}, {"gamma", &apart, m}};
  const std::string plain = CompareSvg(scenario, world, distinct, {}, 0.0);
  EXPECT_EQ(plain.find("same path"), std::string::npos);
  EXPECT_EQ(plain.find("coincide-note"), std::string::npos);
  const std::vector<std::string> plain_widths = Attributes(plain, "data-width");
  ASSERT_EQ(plain_widths.size(), 2u);
  EXPECT_EQ(plain_widths[0], plain_widths[1]);
}

TEST(PlayerHtmlTest, ObstacleIdsVelocitiesAndCollisionsUseTheSimulatorsIds) {
  const ScenarioDef scenario = MakeScenario();
  World world;
  const int rect = world.AddStatic(MakeRectangle(Pose2{{0.5, 1.0}, 0.0}, 0.6, 0.2));
  const int disc = world.AddMoving(
      Circle{{0.0, 0.0}, 0.1}, std::make_shared<LinearMotion>(Vec2{-1.0, 1.6}, Vec2{0.5, -0.25}));
  const int circle = world.AddStatic(Circle{{-0.6, 1.2}, 0.15});
  ASSERT_EQ(std::vector<int>({rect, disc, circle}), std::vector<int>({0, 1, 2}));
  Trace trace = MakeTrace(scenario, 4);
  trace.collisions = {CollisionEvent{trace.frames.back().time, 1, disc, true}};
  const json data = json::parse(EmbeddedJson(PlayerHtml(scenario, world, trace, MakeMetrics())));
  ASSERT_EQ(data["static"].size(), 2u);
  EXPECT_EQ(data["static"][0]["id"], rect);
  EXPECT_EQ(data["static"][1]["id"], circle);
  const json& moving = data["frames"][2]["mo"];
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_EQ(moving[0]["id"], disc);
  // Centre and velocity [m/s] of the disc at the frame's time.
  const double t = data["frames"][2]["t"].get<double>();
  EXPECT_NEAR(moving[0]["c"][0].get<double>(), -1.0 + 0.5 * t, 1e-4);
  EXPECT_NEAR(moving[0]["c"][1].get<double>(), 1.6 - 0.25 * t, 1e-4);
  EXPECT_NEAR(moving[0]["v"][0].get<double>(), 0.5, 1e-3);
  EXPECT_NEAR(moving[0]["v"][1].get<double>(), -0.25, 1e-3);
  // At t = 0 there is no earlier position: a forward difference.
  EXPECT_NEAR(data["frames"][0]["mo"][0]["v"][0].get<double>(), 0.5, 1e-3);
  ASSERT_EQ(data["collisions"].size(), 1u);
  EXPECT_EQ(data["collisions"][0]["id"], disc);
  EXPECT_EQ(data["collisions"][0]["moving"], true);
  EXPECT_EQ(data["collisions"][0]["rake"], 1);
  // Start and goal in different colours.
  EXPECT_NE(data["colors"]["start"], data["colors"]["goal"]);
}

// End to end: the obstacle a simulated run's reason names ("moving obstacle N") is the one
// the player and the snapshots label N.
TEST(PlayerHtmlTest, TheObstacleTheReasonNamesCarriesThatIdInThePictures) {
  ScenarioDef scenario = MakeScenario();
  scenario.planner.params.clear();
  scenario.maps.clear();
  scenario.obstacles = {ObstacleDef{"circle", Circle{{-3.0, 5.0}, 0.2}},
                        ObstacleDef{"circle", Circle{{3.0, 5.0}, 0.2}}};
  // A wall 6 m wide coming down at 2 m/s: no way round it.
  MovingObstacleDef wall;
  wall.type = "rectangle";
  wall.local_shape = MakeRectangle(Pose2{{0.0, 0.0}, 0.0}, 6.0, 0.3);
  wall.motion_type = "constant";
  wall.motion = std::make_shared<LinearMotion>(Vec2{0.0, 3.0}, Vec2{0.0, -2.0});
  scenario.moving = {wall};
  scenario.sim.max_steps = 200;
  const World world = BuildWorld(scenario);
  const Trace trace = RunScenario(scenario, world);
  const Metrics metrics = ComputeMetrics(scenario, trace);
  const std::smatch named = [&] {
    std::smatch match;
    std::regex_search(trace.reason, match, std::regex("moving obstacle (-?[0-9]+)"));
    return match;
  }();
  ASSERT_EQ(named.size(), 2u) << trace.reason;
  const int id = std::stoi(named[1]);
  EXPECT_EQ(id, 2);  // after the two static circles
  const json data = json::parse(EmbeddedJson(PlayerHtml(scenario, world, trace, metrics)));
  ASSERT_FALSE(data["collisions"].empty());
  EXPECT_EQ(data["collisions"][0]["id"], id);
  EXPECT_EQ(data["frames"][1]["mo"][0]["id"], id);
  EXPECT_EQ(data["static"][0]["id"], 0);
  EXPECT_EQ(data["static"][1]["id"], 1);
  const std::string svg = SnapshotsSvg(scenario, world, trace, 4);
  EXPECT_GE(Count(svg, "class=\"moving\" data-id=\"" + std::to_string(id) + "\""), 1);
}

TEST(PlayerHtmlTest, ZoomFollowInsetLegendAndTestHooks) {
  const ScenarioDef scenario = MakeScenario();
  const std::string html = PlayerHtml(scenario, MakeWorld(), MakeTrace(scenario, 4), MakeMetrics());
  for (const char* control :
       {"id=\"zoom-in\"", "id=\"zoom-out\"", "id=\"zoom-robot\"", "id=\"follow\"",
        "id=\"inset-mode\"", "id=\"inset\"", "id=\"legend\"", "id=\"find-id\"",
        "<details id=\"legend-box\" open>", "<details id=\"result-box\" open>"}) {
    EXPECT_NE(html.find(control), std::string::npos) << control;
  }
  // The legend lists the d_min line and the virtual circles, each with its layer toggle.
  const std::string legend = html.substr(html.find("id=\"legend\""));
  for (const char* entry :
       {"</svg>d_min line to goal<", "</svg>virtual circles<", "</svg>velocity, trail<",
        "</svg>obstacle ids<", "</svg>start<", "</svg>goal<", "</svg>collision<"}) {
    EXPECT_NE(legend.find(entry), std::string::npos) << entry;
  }
  // Start and goal swatches in their own colours.
  EXPECT_NE(legend.find("fill=\"#ffc400\""), std::string::npos);
  EXPECT_NE(legend.find("fill=\"#d62728\""), std::string::npos);
  for (const char* layer :
       {"id=\"show-dmin\"", "id=\"show-virtual\"", "id=\"show-trails\"", "id=\"show-ids\""}) {
    EXPECT_EQ(Count(html, layer), 1) << layer;
  }
  // Test hooks: the error recorder runs first (in <head>, before the data and the player),
  // the address keys, window.centibugPlayer and the state attributes.
  const std::size_t recorder = html.find("data-errors");
  ASSERT_NE(recorder, std::string::npos);
  EXPECT_LT(recorder, html.find("<body>"));
  EXPECT_LT(html.find("console.error = function"), html.find("id=\"run-data\""));
  for (const char* hook :
       {"window.centibugPlayer = {", "seek: (t) =>", "'data-frame'", "'data-time'", "'data-ready'",
        "q.follow", "q.zoom", "q.inset", "q.frame", "q.t", "hashchange"}) {
    EXPECT_NE(html.find(hook), std::string::npos) << hook;
  }
  // Still self-contained: three scripts (recorder, data, player), nothing loaded.
  EXPECT_EQ(Count(html, "</script>"), 3);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
}

class WriteRunOutputsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("centibug_output_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(WriteRunOutputsTest, WritesFourFilesAndNoTemporaries) {
  const ScenarioDef scenario = MakeScenario();
  const World world = MakeWorld();
  const Trace trace = MakeTrace(scenario, 4);
  const std::filesystem::path out = dir_ / "nested" / "run";
  WriteRunOutputs(out.string(), scenario, world, trace, MakeMetrics());
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    names.push_back(entry.path().filename().string());
    EXPECT_GT(std::filesystem::file_size(entry.path()), 0u) << entry.path();
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{"player.html", "result.json", "snapshots.svg", "trace.csv"}));
  std::ifstream in(out / "trace.csv", std::ios::binary);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), TraceCsv(trace));
}

TEST_F(WriteRunOutputsTest, TraceStrideThinsOnlyTheCsv) {
  const ScenarioDef scenario = MakeScenario();
  const World world = MakeWorld();
  const Trace trace = MakeTrace(scenario, 9);
  OutputOptions options;
  options.trace_stride = 4;
  WriteRunOutputs((dir_ / "thin").string(), scenario, world, trace, MakeMetrics(), options);
  WriteRunOutputs((dir_ / "full").string(), scenario, world, trace, MakeMetrics());
  const auto read = [](const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream content;
    content << in.rdbuf();
    return content.str();
  };
  EXPECT_EQ(read(dir_ / "thin" / "trace.csv"), TraceCsv(trace, 4));
  EXPECT_EQ(Split(read(dir_ / "thin" / "trace.csv"), '\n').size(), 1u + 3u + 1u);  // 4, 8, 9
  EXPECT_EQ(read(dir_ / "full" / "trace.csv"), TraceCsv(trace));
  for (const char* name : {"result.json", "snapshots.svg", "player.html"}) {
    EXPECT_EQ(read(dir_ / "thin" / name), read(dir_ / "full" / name)) << name;
  }
  options.trace_stride = 0;
  EXPECT_THROW(
      WriteRunOutputs((dir_ / "zero").string(), scenario, world, trace, MakeMetrics(), options),
      std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "zero" / "trace.csv"));
}

TEST_F(WriteRunOutputsTest, ThrowsNamingThePathWhenTheDirectoryIsAFile) {
  std::filesystem::create_directories(dir_);
  const std::filesystem::path blocker = dir_ / "not_a_dir";
  std::ofstream(blocker) << "x";
  const ScenarioDef scenario = MakeScenario();
  try {
    WriteRunOutputs(blocker.string(), scenario, MakeWorld(), MakeTrace(scenario, 2), MakeMetrics());
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(blocker.string()), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace centibug
