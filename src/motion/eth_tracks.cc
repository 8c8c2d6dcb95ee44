// ETH BIWI pedestrian files: rows `frame id x y`, one sample per pedestrian per 10 frames.
// Accepted and rejected input: docs/input-formats.md.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "centibug/errors.h"
#include "centibug/motion_models.h"
#include "world/text_input.h"

namespace centibug {
namespace {

// Far beyond any recording (ETH spans about 22 x 16 m), near enough that positions, speeds
// and distances stay exact enough in double.
constexpr double kMaxCoordinate = 1e6;  // [m]
constexpr double kMaxWhole = 2e9;       // frames and ids fit an int

struct Row {
  long frame = 0;
  Vec2 position;
  int line = 0;
};

std::vector<std::string_view> SplitFields(std::string_view text) {
  std::vector<std::string_view> fields;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > begin) fields.push_back(text.substr(begin, i - begin));
  }
  return fields;
}

// from_chars: locale-independent and strict (no hex, no trailing junk).
double ParseNumber(std::string_view text, const std::string& path, int line, const char* field) {
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(value)) {
    throw InputError(path, line, field, "expected a finite number, got '" + ClipValue(text) + "'");
  }
  return value;
}

double ParseCoordinate(std::string_view text, const std::string& path, int line,
                       const char* field) {
  const double value = ParseNumber(text, path, line, field);
  if (std::abs(value) > kMaxCoordinate) {
    throw InputError(path, line, field,
                     "must be within +-1e6 m, got '" + ClipValue(text) + "'");
  }
  return value;
}

// Frames and ids are written as "780" or "1.0": whole numbers in floating-point form.
long ParseWhole(std::string_view text, const std::string& path, int line, const char* field) {
  const double value = ParseNumber(text, path, line, field);
  if (value != std::floor(value) || value < 0.0 || value > kMaxWhole) {
    throw InputError(path, line, field,
                     "expected a whole number in [0, 2e9], got '" + ClipValue(text) + "'");
  }
  return static_cast<long>(value);
}

}  // namespace

std::vector<Track> ParseEthTracks(std::string_view text, const std::string& source_name) {
  // Per pedestrian id (ordered map: deterministic), rows in file order.
  std::map<long, std::vector<Row>> by_id;
  std::optional<long> first_frame;
  text_input::LineReader lines(text, source_name);
  text_input::Line line;
  while (lines.Next(&line)) {
    const std::vector<std::string_view> fields = SplitFields(line.text);
    if (fields.empty()) continue;
    if (fields.size() != 4) {
      throw InputError(
          source_name, line.number, "",
          "expected 4 columns (frame, id, x, y), got " + std::to_string(fields.size()));
    }
    Row row;
    row.frame = ParseWhole(fields[0], source_name, line.number, "frame");
    const long id = ParseWhole(fields[1], source_name, line.number, "id");
    row.position = Vec2{ParseCoordinate(fields[2], source_name, line.number, "x"),
                        ParseCoordinate(fields[3], source_name, line.number, "y")};
    row.line = line.number;
    first_frame = first_frame ? std::min(*first_frame, row.frame) : row.frame;
    by_id[id].push_back(row);
  }
  // Line 1: where the first sample should have been.
  if (!first_frame) throw InputError(source_name, 1, "", "the pedestrian track file has no samples");

  std::vector<Track> tracks;
  for (auto& [id, rows] : by_id) {
    std::stable_sort(rows.begin(), rows.end(),
                     [](const Row& a, const Row& b) { return a.frame < b.frame; });
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i > 0 && rows[i].frame == rows[i - 1].frame) {
        throw InputError(source_name, rows[i].line, "frame",
                         "pedestrian " + std::to_string(id) + " appears twice in frame " +
                             std::to_string(rows[i].frame) + " (first on line " +
                             std::to_string(rows[i - 1].line) + ")");
      }
      // A step longer than one sample means missing samples: start a new track.
      if (i == 0 || rows[i].frame - rows[i - 1].frame > kEthSampleFrames) {
        tracks.push_back(Track{static_cast<int>(id), {}});
      }
      const double t = static_cast<double>(rows[i].frame - *first_frame) * kEthFrameSeconds;
      tracks.back().samples.push_back(TrackSample{t, rows[i].position});
    }
  }
  std::stable_sort(tracks.begin(), tracks.end(), [](const Track& a, const Track& b) {
    if (a.samples.front().t != b.samples.front().t)
      return a.samples.front().t < b.samples.front().t;
    return a.pedestrian_id < b.pedestrian_id;
  });
  return tracks;
}

std::vector<Track> LoadEthTracks(const std::string& path) {
  return ParseEthTracks(text_input::ReadInputFile(path, text_input::kMaxDataFileBytes), path);
}

}  // namespace centibug
