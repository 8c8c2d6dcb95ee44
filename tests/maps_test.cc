// Tests for the map loaders: MovingAI .map and ROS map_server YAML + PGM.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "test_temp_dir.h"
#include "centibug/errors.h"
#include "centibug/occupancy_grid.h"

namespace centibug {
namespace {

namespace fs = std::filesystem;

std::string WriteTemp(const std::string& name, const std::string& text) {
  const fs::path path = centibug_test::TestTempDir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

fs::path DataDir() {
  const char* dir = std::getenv("CENTIBUG_DATA");
  if (dir == nullptr || *dir == '\0') return {};
  return fs::path(dir);
}

// Loads the map expecting an InputError; returns it for inspection.
template <typename Load>
InputError ExpectInputError(const Load& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", 0, "", "none");
}

constexpr const char* kSmallMap =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".@..\n"
    "..T.\n"
    "G..W\n";

TEST(MovingAiMapTest, ParsesCellsWithRowZeroAtTheTop) {
  const std::string path = WriteTemp("small.map", kSmallMap);
  const OccupancyGrid grid = LoadMovingAiMap(path, 0.5, {1.0, 2.0});
  EXPECT_EQ(grid.width(), 4);
  EXPECT_EQ(grid.height(), 3);
  EXPECT_EQ(grid.cell_size(), 0.5);
  const std::vector<std::string> rows = {".@..", "..T.", "G..W"};
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      const char c = rows[row][col];
      EXPECT_EQ(grid.Occupied(col, row), c != '.' && c != 'G') << col << "," << row;
    }
  }
  // '@' at (col 1, row 0) is in the TOP row: y in [2 + 2 * 0.5, 2 + 3 * 0.5] = [3, 3.5].
  const Vec2 at = grid.CellCenter(1, 0);
  EXPECT_DOUBLE_EQ(at.x, 1.75);
  EXPECT_DOUBLE_EQ(at.y, 3.25);
  EXPECT_TRUE(grid.ContainsPoint({1.75, 3.25}));
  EXPECT_FALSE(grid.ContainsPoint({1.75, 2.25}));  // bottom row, same column: free
  EXPECT_TRUE(grid.ContainsPoint({2.75, 2.25}));   // 'W' at the bottom right
  const Aabb bounds = grid.Bounds();
  EXPECT_DOUBLE_EQ(bounds.min.x, 1.0);
  EXPECT_DOUBLE_EQ(bounds.min.y, 2.0);
  EXPECT_DOUBLE_EQ(bounds.max.x, 3.0);
  EXPECT_DOUBLE_EQ(bounds.max.y, 3.5);
}

TEST(MovingAiMapTest, AcceptsWindowsLineEndsAndTrailingBlankLine) {
  std::string text = kSmallMap;
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const OccupancyGrid grid = LoadMovingAiMap(WriteTemp("crlf.map", crlf + "\r\n"), 1.0, {});
  EXPECT_EQ(grid.width(), 4);
  EXPECT_TRUE(grid.Occupied(3, 2));
}

struct BadMap {
  const char* name;
  std::string text;
  int line;
  std::string field;
};

TEST(MovingAiMapTest, MalformedFilesNameTheLine) {
  const std::vector<BadMap> cases = {
      {"bad_char", "type octile\nheight 3\nwidth 4\nmap\n.@..\n..X.\nG..W\n", 6, "map row 1"},
      {"short_row", "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T.\nG..\n", 7, "map row 2"},
      {"missing_type", "height 3\nwidth 4\nmap\n.@..\n..T.\nG..W\n", 1, "type"},
      {"bad_height", "type octile\nheight three\nwidth 4\nmap\n", 2, "height"},
      {"missing_map", "type octile\nheight 3\nwidth 4\n.@..\n..T.\nG..W\n", 4, "map"},
      {"too_few_rows", "type octile\nheight 4\nwidth 4\nmap\n.@..\n..T.\nG..W\n", 8, "map row 3"},
      {"too_many_rows", "type octile\nheight 2\nwidth 4\nmap\n.@..\n..T.\nG..W\n", 7, "height"},
      {"empty", "", 1, "type"},
  };
  for (const BadMap& bad : cases) {
    const std::string path = WriteTemp(std::string(bad.name) + ".map", bad.text);
    const InputError e = ExpectInputError([&] { LoadMovingAiMap(path, 1.0, {}); });
    EXPECT_EQ(e.line(), bad.line) << bad.name << ": " << e.what();
    EXPECT_EQ(e.field(), bad.field) << bad.name << ": " << e.what();
    EXPECT_EQ(e.file(), path) << bad.name;
    EXPECT_NE(std::string(e.what()).find(path + ":" + std::to_string(bad.line) + ":"),
              std::string::npos)
        << bad.name << ": " << e.what();
  }
}

TEST(MovingAiMapTest, MissingFileAndBadCellSize) {
  const InputError missing =
      ExpectInputError([] { LoadMovingAiMap("/nonexistent/x.map", 1.0, {}); });
  EXPECT_EQ(ExpectInputError([] { LoadMovingAiMap(::testing::TempDir(), 1.0, {}); }).message(),
            "cannot open file");
  EXPECT_EQ(missing.line(), 0);
  EXPECT_EQ(missing.message(), "cannot open file");
  const std::string path = WriteTemp("ok.map", kSmallMap);
  EXPECT_THROW(LoadMovingAiMap(path, 0.0, {}), InputError);
  EXPECT_THROW(LoadMovingAiMap(path, -1.0, {}), InputError);
}

TEST(MovingAiMapTest, LoadsEveryBenchmarkMap) {
  const fs::path data = DataDir();
  ASSERT_FALSE(data.empty()) << "CENTIBUG_DATA is not set";
  const fs::path dir = data / "movingai" / "maps";
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  std::vector<fs::path> maps;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".map") maps.push_back(entry.path());
  }
  ASSERT_FALSE(maps.empty());
  for (const fs::path& path : maps) {
    // Read the header and count blocked characters independently of the loader.
    std::ifstream in(path);
    std::string word;
    std::string type;
    int height = 0;
    int width = 0;
    in >> word >> type >> word >> height >> word >> width >> word;
    std::string row;
    long blocked = 0;
    while (in >> row) {
      for (char c : row) blocked += std::string("@OTSW").find(c) != std::string::npos ? 1 : 0;
    }
    const OccupancyGrid grid = LoadMovingAiMap(path.string(), 1.0, {});
    EXPECT_EQ(grid.width(), width) << path;
    EXPECT_EQ(grid.height(), height) << path;
    long occupied = 0;
    for (int r = 0; r < grid.height(); ++r) {
      for (int c = 0; c < grid.width(); ++c) occupied += grid.Occupied(c, r) ? 1 : 0;
    }
    EXPECT_EQ(occupied, blocked) << path;
  }
}

// The turtlebot3 PGM's pixel values, read straight from the end of the file.
std::vector<std::uint8_t> RawTurtlebotPixels(const fs::path& pgm, std::size_t count) {
  std::ifstream in(pgm, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < count) return {};
  return std::vector<std::uint8_t>(bytes.end() - static_cast<long>(count), bytes.end());
}

TEST(RosMapTest, LoadsTheTurtlebot3Map) {
  const fs::path data = DataDir();
  ASSERT_FALSE(data.empty()) << "CENTIBUG_DATA is not set";
  const fs::path yaml = data / "rosmaps" / "turtlebot3" / "map.yaml";
  ASSERT_TRUE(fs::exists(yaml)) << yaml;
  const OccupancyGrid grid = LoadRosMap(yaml.string(), false);
  ASSERT_EQ(grid.width(), 384);
  ASSERT_EQ(grid.height(), 384);
  EXPECT_DOUBLE_EQ(grid.cell_size(), 0.05);
  const Aabb bounds = grid.Bounds();
  EXPECT_DOUBLE_EQ(bounds.min.x, -10.0);
  EXPECT_DOUBLE_EQ(bounds.min.y, -10.0);
  EXPECT_NEAR(bounds.max.x, 9.2, 1e-9);
  EXPECT_NEAR(bounds.max.y, 9.2, 1e-9);

  // Independent classification by pixel value v, p = (255 - v) / 255: occupied for p > 0.65
  // (v <= 89), free for p < 0.196 (v >= 206), unknown between. The file's 205 is unknown
  // by a hair (p = 0.1961).
  const std::size_t n = 384 * 384;
  const std::vector<std::uint8_t> pixels = RawTurtlebotPixels(yaml.parent_path() / "map.pgm", n);
  ASSERT_EQ(pixels.size(), n);
  long dark = 0;
  long unknown = 0;
  long occupied = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int col = static_cast<int>(i % 384);
    const int row = static_cast<int>(i / 384);
    const bool is_dark = pixels[i] < 90;  // p > 0.65
    const bool is_unknown = !is_dark && pixels[i] <= 205;
    dark += is_dark ? 1 : 0;
    unknown += is_unknown ? 1 : 0;
    occupied += grid.Occupied(col, row) ? 1 : 0;
    ASSERT_EQ(grid.Occupied(col, row), is_dark) << col << "," << row;
  }
  EXPECT_EQ(occupied, dark);
  EXPECT_GT(dark, 100);
  EXPECT_GT(unknown, 1000);
  EXPECT_LT(dark + unknown, static_cast<long>(n));  // some free cells too

  // A known wall pixel (col 184, row 132) and its free neighbour, in world coordinates.
  EXPECT_TRUE(grid.Occupied(184, 132));
  EXPECT_FALSE(grid.Occupied(185, 132));
  EXPECT_TRUE(grid.ContainsPoint({-10.0 + 184.5 * 0.05, -10.0 + (383 - 132 + 0.5) * 0.05}));
  EXPECT_FALSE(grid.ContainsPoint({0.0, 0.0}));  // the map centre is free floor

  const OccupancyGrid pessimistic = LoadRosMap(yaml.string(), true);
  long pessimistic_occupied = 0;
  for (int r = 0; r < 384; ++r) {
    for (int c = 0; c < 384; ++c) pessimistic_occupied += pessimistic.Occupied(c, r) ? 1 : 0;
  }
  EXPECT_EQ(pessimistic_occupied, dark + unknown);
}

std::string RosYaml(const std::string& image, const std::string& extra = "",
                    const std::string& origin = "[1.0, 2.0, 0.0]") {
  return "image: " + image + "\nresolution: 0.5\norigin: " + origin +
         "\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + extra;
}

TEST(RosMapTest, ReadsAsciiPgmWithCommentsAndNegate) {
  // 3 x 2 image, max 255: black, white, mid-grey / white, black, white.
  WriteTemp("tiny.pgm", "P2\n# a comment\n3 2 # trailing comment\n255\n0 255 128\n255 0 255\n");
  const std::string yaml =
      WriteTemp("tiny.yaml", RosYaml("tiny.pgm", "mode: trinary\n"));
  const OccupancyGrid grid = LoadRosMap(yaml, false);
  ASSERT_EQ(grid.width(), 3);
  ASSERT_EQ(grid.height(), 2);
  EXPECT_TRUE(grid.Occupied(0, 0));
  EXPECT_FALSE(grid.Occupied(1, 0));
  EXPECT_FALSE(grid.Occupied(2, 0));  // p = 0.498: unknown, counted free
  EXPECT_TRUE(LoadRosMap(yaml, true).Occupied(2, 0));
  EXPECT_TRUE(grid.Occupied(1, 1));
  EXPECT_DOUBLE_EQ(grid.origin().x, 1.0);
  EXPECT_DOUBLE_EQ(grid.origin().y, 2.0);
  // Row 0 is the top: cell (0, 0) is centred at y = 2 + 1.5 * 0.5.
  EXPECT_TRUE(grid.ContainsPoint({1.25, 2.75}));

  const std::string negated =
      WriteTemp("tiny_neg.yaml",
                "image: tiny.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 1\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const OccupancyGrid inverted = LoadRosMap(negated, false);
  EXPECT_FALSE(inverted.Occupied(0, 0));
  EXPECT_TRUE(inverted.Occupied(1, 0));
}

TEST(RosMapTest, MalformedInputsNameFileAndLine) {
  WriteTemp("img.pgm", "P2\n2 1\n255\n0 255\n");
  struct BadYaml {
    const char* name;
    std::string text;
    int line;
    std::string field;
  };
  const std::vector<BadYaml> cases = {
      {"rotated", RosYaml("img.pgm", "", "[1.0, 2.0, 0.5]"), 3, "origin[2]"},
      {"short_origin", RosYaml("img.pgm", "", "[1.0, 2.0]"), 3, "origin"},
      {"bad_resolution",
       "image: img.pgm\nresolution: fine\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
       "free_thresh: 0.196\n",
       2, "resolution"},
      {"missing_negate",
       "image: img.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\n"
       "free_thresh: 0.196\n",
       1, "negate"},
      {"bad_mode", RosYaml("img.pgm", "mode: raw\n"), 7, "mode"},
      {"missing_image", RosYaml("nothere.pgm"), 1, "image"},
      {"syntax", "image: [unclosed\n", -1, ""},  // any line: yaml-cpp picks it
  };
  for (const BadYaml& bad : cases) {
    const std::string path = WriteTemp(std::string(bad.name) + ".yaml", bad.text);
    const InputError e = ExpectInputError([&] { LoadRosMap(path, false); });
    EXPECT_EQ(e.file(), path) << bad.name << ": " << e.what();
    EXPECT_EQ(e.field(), bad.field) << bad.name << ": " << e.what();
    if (bad.line >= 0) {
      EXPECT_EQ(e.line(), bad.line) << bad.name << ": " << e.what();
    } else {
      EXPECT_GE(e.line(), 1) << bad.name << ": " << e.what();
    }
  }

  // A truncated binary PGM: the error names the image file.
  WriteTemp("short.pgm", std::string("P5\n4 4\n255\n") + std::string(10, '\x00'));
  const std::string yaml = WriteTemp("short.yaml", RosYaml("short.pgm"));
  const InputError truncated = ExpectInputError([&] { LoadRosMap(yaml, false); });
  EXPECT_NE(truncated.file().find("short.pgm"), std::string::npos) << truncated.what();
  EXPECT_EQ(truncated.field(), "pixels");

  const InputError missing = ExpectInputError([] { LoadRosMap("/nonexistent/map.yaml", false); });
  EXPECT_EQ(missing.message(), "cannot open file");
}

}  // namespace
}  // namespace centibug
