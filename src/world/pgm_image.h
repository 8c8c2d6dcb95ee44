// Minimal reader for binary (P5, 8-bit) and ASCII (P2) portable graymaps, the image formats
// ROS map_server writes. Internal to centibug_world. Accepted and rejected input:
// docs/input-formats.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace centibug {

struct PgmImage {
  int width = 0;
  int height = 0;
  int max_value = 255;
  /// Row-major, row 0 = top row of the image, values in [0, max_value].
  std::vector<std::uint16_t> pixels;
};

/// At most this many pixels (and at most kMaxPgmSide a side).
inline constexpr long long kMaxPgmPixels = 100'000'000;
inline constexpr int kMaxPgmSide = 100000;

/// Parses the bytes of a P5 (max value <= 255) or P2 file; '#' comments are allowed in the
/// header. The body must hold exactly width x height pixels: a P5 body exactly that many
/// bytes (not one more, not even a newline), a P2 body exactly that many values followed by
/// nothing but whitespace and comments. Throws InputError(source_name, line, field, ...).
PgmImage ParsePgm(std::string_view bytes, const std::string& source_name);

/// ParsePgm on the file at `path` (a regular file, at most text_input::kMaxDataFileBytes).
PgmImage ReadPgm(const std::string& path);

}  // namespace centibug
