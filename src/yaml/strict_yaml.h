// Typed, strict access to a parsed YAML tree for every YAML input (scenarios, suites, ROS
// map descriptions). Every accessor knows
// the file, the 1-based line and the field path (`world.obstacles[2].size`) of its node, so
// that every complaint becomes an InputError pointing at the exact place.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "centibug/geometry.h"

namespace centibug::strict_yaml {

/// Allowed interval for a number; an empty bound is unbounded.
struct Limits {
  std::optional<double> min;
  bool min_inclusive = true;
  std::optional<double> max;
  bool max_inclusive = true;
};
Limits Positive();           ///< > 0
Limits AtLeast(double min);  ///< >= min
/// (lo, hi] or [lo, hi] etc. as given by the flags.
Limits Between(double lo, bool lo_inclusive, double hi, bool hi_inclusive);

class Field {
 public:
  /// `fallback_line` (1-based) is used when the node carries no position of its own.
  Field(YAML::Node node, std::string path, std::string file, int fallback_line);

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  /// 1-based line of the node (0 if unknown).
  int line() const;
  const YAML::Node& node() const { return node_; }

  /// Throws InputError(file, line, path, message).
  [[noreturn]] void Fail(const std::string& message) const;

  // --- mappings ---------------------------------------------------------------
  /// Requires a mapping whose keys are all in `allowed` (no duplicates).
  void ExpectKeys(std::initializer_list<const char*> allowed) const;
  std::optional<Field> Optional(const std::string& key) const;
  /// Fails at this node with "missing required key '<key>'" when absent.
  Field Required(const std::string& key) const;
  /// Keys in file order with their values (requires a mapping).
  std::vector<std::pair<std::string, Field>> Entries() const;

  // --- sequences --------------------------------------------------------------
  std::vector<Field> Items() const;

  // --- scalars ----------------------------------------------------------------
  std::string String() const;
  double Number() const;
  double Number(const Limits& limits) const;
  std::int64_t Integer(std::int64_t min, std::int64_t max) const;
  std::uint64_t NonNegativeInteger() const;
  bool Bool() const;
  /// A list of exactly two numbers [x, y].
  Vec2 Point() const;
  /// The same with each coordinate checked against `each` (reported at its own item).
  Vec2 Point(const Limits& each) const;
  /// Whether this scalar is the literal true/false.
  bool IsBoolLiteral() const;

 private:
  Field Child(const YAML::Node& key, const YAML::Node& value) const;
  std::string KindName() const;  ///< "nothing", "a list", "a mapping", "'text'"

  YAML::Node node_;
  std::string path_;
  std::string file_;
  int fallback_line_;
};

/// Shortest text that reads back as `value` (for messages).
std::string FormatNumber(double value);

/// The largest YAML input read (64 MiB): scenarios and suites are small; bulk data such as
/// pedestrian tracks and maps live in their own files.
inline constexpr std::size_t kMaxYamlBytes = std::size_t{64} << 20;

/// Parses one YAML document; a syntax error, a second document, an alias, a NUL byte or an
/// input over kMaxYamlBytes becomes InputError(source_name, line, "", message). CR and CRLF
/// line ends count as line breaks.
YAML::Node LoadYamlText(const std::string& yaml_text, const std::string& source_name);

/// Root field of a document.
Field RootField(const YAML::Node& root, const std::string& file);

/// Optional number under `key` with a default; checked against `limits` when present.
double NumberOr(const Field& map, const std::string& key, double fallback, const Limits& limits);
/// The same for an angle given in degrees (`key` must end in `_deg`); returns radians.
double DegreesOr(const Field& map, const std::string& key, double fallback_rad,
                 const Limits& limits_deg);

}  // namespace centibug::strict_yaml
