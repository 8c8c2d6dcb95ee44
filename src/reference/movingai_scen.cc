// MovingAI .scen reader (Sturtevant 2012): `version 1`, then one tab-separated row per
// problem: bucket, map, width, height, start x, start y, goal x, goal y, optimal length.
// Accepted and rejected input: docs/input-formats.md.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "centibug/errors.h"
#include "centibug/reference.h"
#include "world/text_input.h"

namespace centibug {
namespace {

using text_input::Line;

constexpr const char* kFieldNames[9] = {"bucket",  "map",     "width",  "height", "start_x",
                                        "start_y", "goal_x",  "goal_y", "optimal_length"};
// The same bound as the .map reader's: a row for a larger map names no loadable map.
constexpr int kMaxSide = 100000;

std::string Quoted(std::string_view text) { return "'" + ClipValue(text) + "'"; }

std::vector<std::string_view> SplitTabs(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t begin = 0;
  while (true) {
    const std::size_t tab = line.find('\t', begin);
    fields.push_back(line.substr(begin, tab == std::string_view::npos ? std::string_view::npos
                                                                      : tab - begin));
    if (tab == std::string_view::npos) return fields;
    begin = tab + 1;
  }
}

int ParseInt(std::string_view text, const std::string& source, int line, int field, int lo,
             int hi) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || value < lo || value > hi) {
    throw InputError(source, line, kFieldNames[field],
                     "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                         "], got " + Quoted(text));
  }
  return value;
}

double ParseLength(std::string_view text, const std::string& source, int line) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || value < 0.0) {
    throw InputError(source, line, kFieldNames[8],
                     "must be a finite number >= 0, got " + Quoted(text));
  }
  return value;
}

MovingAiScenRow ParseRow(const Line& line, const std::string& source) {
  const std::vector<std::string_view> fields = SplitTabs(line.text);
  if (fields.size() != 9) {
    throw InputError(source, line.number, "row",
                     "expected 9 tab-separated fields, got " + std::to_string(fields.size()));
  }
  constexpr int kMaxInt = std::numeric_limits<int>::max();
  MovingAiScenRow row;
  row.line = line.number;
  row.bucket = ParseInt(fields[0], source, line.number, 0, 0, kMaxInt);
  row.map = std::string(fields[1]);
  if (row.map.empty()) throw InputError(source, line.number, kFieldNames[1], "must not be empty");
  row.map_width = ParseInt(fields[2], source, line.number, 2, 1, kMaxSide);
  row.map_height = ParseInt(fields[3], source, line.number, 3, 1, kMaxSide);
  row.start_x = ParseInt(fields[4], source, line.number, 4, 0, kMaxInt);
  row.start_y = ParseInt(fields[5], source, line.number, 5, 0, kMaxInt);
  row.goal_x = ParseInt(fields[6], source, line.number, 6, 0, kMaxInt);
  row.goal_y = ParseInt(fields[7], source, line.number, 7, 0, kMaxInt);
  row.optimal_length = ParseLength(fields[8], source, line.number);
  // Cells inside the stated size.
  const int xs[2] = {row.start_x, row.goal_x};
  const int ys[2] = {row.start_y, row.goal_y};
  for (int i = 0; i < 2; ++i) {
    if (xs[i] >= row.map_width) {
      throw InputError(source, line.number, kFieldNames[4 + 2 * i],
                       "must be < the map width " + std::to_string(row.map_width));
    }
    if (ys[i] >= row.map_height) {
      throw InputError(source, line.number, kFieldNames[5 + 2 * i],
                       "must be < the map height " + std::to_string(row.map_height));
    }
  }
  return row;
}

}  // namespace

std::vector<MovingAiScenRow> ParseMovingAiScen(std::string_view text,
                                               const std::string& source_name) {
  text_input::LineReader lines(text, source_name);
  Line line;
  if (!lines.Next(&line)) throw InputError(source_name, 1, "version", "empty file");
  if (line.text != "version 1" && line.text != "version 1.0") {
    throw InputError(source_name, 1, "version",
                     "expected 'version 1', got " + Quoted(line.text));
  }
  std::vector<MovingAiScenRow> rows;
  while (lines.Next(&line)) {
    if (line.text.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank line
    rows.push_back(ParseRow(line, source_name));
  }
  return rows;
}

std::vector<MovingAiScenRow> LoadMovingAiScen(const std::string& path) {
  return ParseMovingAiScen(text_input::ReadInputFile(path, text_input::kMaxDataFileBytes), path);
}

void CheckScenRowsMatchMap(const std::vector<MovingAiScenRow>& rows, const std::string& scen_path,
                           const std::string& map_path, const OccupancyGrid& grid) {
  const std::string map_name = std::filesystem::path(map_path).filename().string();
  for (const MovingAiScenRow& row : rows) {
    // By file name: .scen files name their map without a folder (or with the publisher's).
    if (std::filesystem::path(row.map).filename().string() != map_name) {
      throw InputError(scen_path, row.line, "map",
                       "row is for map " + Quoted(row.map) + ", not " + Quoted(map_name));
    }
    if (row.map_width != grid.width() || row.map_height != grid.height()) {
      throw InputError(scen_path, row.line, "width",
                       "row is for a " + std::to_string(row.map_width) + " x " +
                           std::to_string(row.map_height) + " map, " + Quoted(map_name) +
                           " is " + std::to_string(grid.width()) + " x " +
                           std::to_string(grid.height()));
    }
  }
}

}  // namespace centibug
