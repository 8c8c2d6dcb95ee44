// MovingAI .map loader (N. Sturtevant, "Benchmarks for Grid-Based Pathfinding", IEEE Trans.
// on Computational Intelligence and AI in Games 4(2), 2012). Accepted and rejected input:
// docs/input-formats.md.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "centibug/errors.h"
#include "centibug/occupancy_grid.h"
#include "world/text_input.h"

namespace centibug {
namespace {

using text_input::Line;
using text_input::LineReader;

// Large enough for every published map (the biggest is a few thousand cells a side), small
// enough that a corrupt header cannot ask for gigabytes.
constexpr int kMaxSide = 100000;
constexpr long long kMaxCells = 100'000'000;

std::string Quoted(std::string_view text) { return "'" + ClipValue(text) + "'"; }

// Splits "key value" on spaces and tabs; false unless there are exactly two tokens.
bool SplitKeyValue(std::string_view line, std::string_view* key, std::string_view* value) {
  std::string_view tokens[3];
  int count = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i == begin) break;
    if (count == 3) return false;
    tokens[count++] = line.substr(begin, i - begin);
  }
  if (count != 2) return false;
  *key = tokens[0];
  *value = tokens[1];
  return true;
}

class MapHeader {
 public:
  MapHeader(LineReader& lines, const std::string& source) : lines_(lines), source_(source) {}

  // The header line for `key`: `<key> <value>`, in the fixed order type, height, width.
  std::string_view Value(const char* key, const char* example) {
    Line line;
    if (!lines_.Next(&line)) {
      throw InputError(source_, lines_.next_number(), key,
                       std::string("missing header line '") + example + "'");
    }
    std::string_view k;
    std::string_view v;
    const bool two_tokens = SplitKeyValue(line.text, &k, &v);
    if (two_tokens && k != key && Seen(k)) {
      throw InputError(source_, line.number, std::string(k),
                       "duplicate header key " + Quoted(k) + " (expected '" + example + "')");
    }
    if (!two_tokens || k != key) {
      throw InputError(source_, line.number, key,
                       std::string("expected '") + example + "', got " + Quoted(line.text));
    }
    seen_.push_back(key);
    return v;
  }

  int Dimension(const char* key) {
    const int line_number = lines_.next_number();
    const std::string_view v = Value(key, key[0] == 'h' ? "height N" : "width N");
    int n = 0;
    const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
    if (ec != std::errc() || end != v.data() + v.size() || n <= 0 || n > kMaxSide) {
      throw InputError(source_, line_number, key,
                       "must be an integer in [1, " + std::to_string(kMaxSide) + "], got " +
                           Quoted(v));
    }
    return n;
  }

 private:
  bool Seen(std::string_view key) const {
    for (const std::string& k : seen_) {
      if (k == key) return true;
    }
    return false;
  }

  LineReader& lines_;
  const std::string& source_;
  std::vector<std::string> seen_;
};

bool Blocked(char c, bool* known) {
  *known = true;
  switch (c) {
    case '.':
    case 'G':
      return false;
    case '@':
    case 'O':
    case 'T':
    case 'S':  // swamp: passable at a cost in the benchmark, blocked for a wheeled robot
    case 'W':  // water
      return true;
    default:
      *known = false;
      return false;
  }
}

void CheckPlacement(const std::string& source, double cell_size, Vec2 origin) {
  if (!(cell_size > 0.0) || !std::isfinite(cell_size)) {
    throw InputError(source, 0, "cell_size", "must be finite and > 0");
  }
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y)) {
    throw InputError(source, 0, "origin", "must be finite");
  }
}

}  // namespace

OccupancyGrid ParseMovingAiMap(std::string_view text, const std::string& source_name,
                               double cell_size, Vec2 origin) {
  CheckPlacement(source_name, cell_size, origin);
  LineReader lines(text, source_name);
  MapHeader header(lines, source_name);
  const std::string_view type = header.Value("type", "type octile");
  if (type != "octile") {
    throw InputError(source_name, 1, "type",
                     "unsupported map type " + Quoted(type) + " (want octile)");
  }
  const int height = header.Dimension("height");
  const int width = header.Dimension("width");
  if (static_cast<long long>(width) * height > kMaxCells) {
    throw InputError(source_name, 3, "width",
                     "map too large: " + std::to_string(width) + " x " + std::to_string(height) +
                         " cells (at most " + std::to_string(kMaxCells) + ")");
  }
  Line line;
  if (!lines.Next(&line) || line.text != "map") {
    throw InputError(source_name, 4, "map", "expected 'map' on line 4");
  }

  // Every cell is one byte of the text, so the grid never outgrows the input.
  const auto row_length = static_cast<std::size_t>(width);
  std::vector<std::uint8_t> occupied;
  occupied.reserve(std::min(row_length * static_cast<std::size_t>(height), text.size()));
  for (int row = 0; row < height; ++row) {
    const std::string field = "map row " + std::to_string(row);
    if (!lines.Next(&line)) {
      throw InputError(
          source_name, lines.next_number(), field,
          "file ends after " + std::to_string(row) + " of " + std::to_string(height) + " rows");
    }
    if (line.text.size() != row_length) {
      throw InputError(source_name, line.number, field,
                       "row has " + std::to_string(line.text.size()) + " cells, expected " +
                           std::to_string(width));
    }
    for (std::size_t col = 0; col < row_length; ++col) {
      const char c = line.text[col];
      bool known = false;
      const bool blocked = Blocked(c, &known);
      if (!known) {
        throw InputError(source_name, line.number, field,
                         "unknown cell character " + Quoted(std::string_view(&c, 1)) +
                             " at column " + std::to_string(col));
      }
      occupied.push_back(blocked ? 1 : 0);
    }
  }
  // Only blank lines may follow: anything else means the height in the header is wrong.
  while (lines.Next(&line)) {
    if (line.text.find_first_not_of(" \t") != std::string_view::npos) {
      throw InputError(source_name, line.number, "height",
                       "more rows than the header's height " + std::to_string(height));
    }
  }
  return OccupancyGrid(width, height, cell_size, origin, std::move(occupied));
}

OccupancyGrid LoadMovingAiMap(const std::string& path, double cell_size, Vec2 origin) {
  CheckPlacement(path, cell_size, origin);
  const std::string text = text_input::ReadInputFile(path, text_input::kMaxDataFileBytes);
  return ParseMovingAiMap(text, path, cell_size, origin);
}

}  // namespace centibug
