// The one error type for bad input (scenario files, maps, command-line values).
// Outcomes of a simulation are values (see simulator.h), never exceptions.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace centibug {

/// Bad input: names the file, the 1-based line (0 = unknown) and the field path,
/// e.g. `scenarios/u.yaml:12: world.obstacles[2].size: must be > 0`.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, std::string message);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string message_;
};

/// A value from a file as it should appear in an error message: at most `max_chars`
/// characters (cut with "..." and the full length), control characters shown as `\n`,
/// `\t`, `\xNN`, so that one bad value never floods a terminal or breaks a line.
std::string ClipValue(std::string_view value, std::size_t max_chars = 80);

}  // namespace centibug
