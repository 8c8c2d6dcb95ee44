// Shared by the external-file readers (map.yaml, PGM, MovingAI .map and .scen, ETH tracks):
// reading one bounded input file, and splitting text into numbered lines the same way in
// every reader. Internal to the library; formats and limits: docs/input-formats.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace centibug::text_input {

/// The largest data file a reader accepts (a map.yaml has its own, smaller limit).
inline constexpr std::uintmax_t kMaxDataFileBytes = 256u << 20;

/// The bytes of the regular file at `path`. Throws InputError(path, 0, "", ...) when it
/// cannot be opened (or is a directory, a pipe, a device) and when it has more than
/// `max_bytes` bytes.
std::string ReadInputFile(const std::string& path, std::uintmax_t max_bytes);

/// One line of text without its line break, with its 1-based number.
struct Line {
  int number = 0;
  std::string_view text;
};

/// Reads `text` line by line (no copy: the text must outlive the reader). LF, CRLF and a
/// lone CR each end one line (a file saved with old Mac line ends must not read as one
/// line); a final line break adds no empty line. A NUL byte throws
/// InputError(source_name, line, "", ...): these formats are text.
class LineReader {
 public:
  LineReader(std::string_view text, const std::string& source_name)
      : text_(text), source_name_(source_name) {}

  /// The next line; false at the end of the text.
  bool Next(Line* line);
  /// The number the next line has (one past the last line at the end of the text): the
  /// place to report a line that is missing.
  int next_number() const { return number_; }

 private:
  std::string_view text_;
  const std::string& source_name_;
  std::size_t pos_ = 0;
  int number_ = 1;
};

/// Throws InputError(source_name, line, "", ...) at the first NUL byte (for text that is
/// handed to another parser whole).
void RejectNulBytes(std::string_view text, const std::string& source_name);

}  // namespace centibug::text_input
