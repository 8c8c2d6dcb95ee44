#include "yaml/strict_yaml.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "centibug/errors.h"

namespace centibug::strict_yaml {
std::string FormatNumber(double value) {
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

namespace {

// std::from_chars is locale-independent (strtod is not) and rejects hex, so "0x10" is not
// silently a number. It does not take a leading '+', which YAML allows.
std::string_view StripPlus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  return text;
}

std::optional<double> ParseDouble(std::string_view text) {
  text = StripPlus(text);
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
    return std::nullopt;
  }
  return value;
}

template <typename Int>
std::optional<Int> ParseInt(std::string_view text, bool* out_of_range) {
  text = StripPlus(text);
  Int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  *out_of_range = ec == std::errc::result_out_of_range;
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) {
    return std::nullopt;
  }
  return value;
}

std::string DescribeLimits(const Limits& limits) {
  if (limits.min && limits.max) {
    return "must be in " + std::string(limits.min_inclusive ? "[" : "(") +
           FormatNumber(*limits.min) + ", " + FormatNumber(*limits.max) +
           (limits.max_inclusive ? "]" : ")");
  }
  if (limits.min) {
    return std::string("must be ") + (limits.min_inclusive ? ">= " : "> ") +
           FormatNumber(*limits.min);
  }
  if (limits.max) {
    return std::string("must be ") + (limits.max_inclusive ? "<= " : "< ") +
           FormatNumber(*limits.max);
  }
  return "";
}

bool WithinLimits(double value, const Limits& limits) {
  if (limits.min && (limits.min_inclusive ? value < *limits.min : value <= *limits.min)) {
    return false;
  }
  if (limits.max && (limits.max_inclusive ? value > *limits.max : value >= *limits.max)) {
    return false;
  }
  return true;
}

// yaml-cpp tags a plain scalar "?", a quoted one "!", and an explicitly tagged one with the
// resolved tag. A number or a boolean must be written plain (or with its own core-schema
// tag): `!!str 5` and `"5"` are strings, whatever they look like.
constexpr const char* kStrTag = "tag:yaml.org,2002:str";
constexpr const char* kFloatTag = "tag:yaml.org,2002:float";
constexpr const char* kIntTag = "tag:yaml.org,2002:int";
constexpr const char* kBoolTag = "tag:yaml.org,2002:bool";

bool IsUntagged(const YAML::Node& node) { return node.Tag() == "?" || node.Tag().empty(); }

bool HasTag(const YAML::Node& node, std::initializer_list<const char*> allowed) {
  if (IsUntagged(node)) return true;
  for (const char* tag : allowed) {
    if (node.Tag() == tag) return true;
  }
  return false;
}

int LineOf(const YAML::Node& node, int fallback) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

}  // namespace

Limits Positive() { return Limits{0.0, false, std::nullopt, true}; }
Limits AtLeast(double min) { return Limits{min, true, std::nullopt, true}; }
Limits Between(double lo, bool lo_inclusive, double hi, bool hi_inclusive) {
  return Limits{lo, lo_inclusive, hi, hi_inclusive};
}

Field::Field(YAML::Node node, std::string path, std::string file, int fallback_line)
    : node_(std::move(node)),
      path_(std::move(path)),
      file_(std::move(file)),
      fallback_line_(fallback_line) {}

int Field::line() const {
  // yaml-cpp marks an empty value (`key:` and nothing) at the next token, often on a later
  // line; the key's own line is the useful one.
  if (node_.IsNull()) return fallback_line_;
  return LineOf(node_, fallback_line_);
}

void Field::Fail(const std::string& message) const {
  throw InputError(file_, line(), path_, message);
}

std::string Field::KindName() const {
  if (node_.IsNull()) return "nothing";
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a mapping";
  // yaml-cpp tags quoted scalars "!" and plain ones "?".
  if (node_.Tag() == "!") return "the string '" + ClipValue(node_.Scalar()) + "'";
  if (!IsUntagged(node_)) return "'" + ClipValue(node_.Scalar()) + "' tagged " + node_.Tag();
  return "'" + ClipValue(node_.Scalar()) + "'";
}

Field Field::Child(const YAML::Node& key, const YAML::Node& value) const {
  // A key is part of every later message's field path: cut like any echoed value.
  const std::string name = ClipValue(key.Scalar());
  return Field(value, path_.empty() ? name : path_ + "." + name, file_, LineOf(key, line()));
}

std::vector<std::pair<std::string, Field>> Field::Entries() const {
  if (!node_.IsMap()) Fail("expected a mapping (key: value), got " + KindName());
  std::vector<std::pair<std::string, Field>> entries;
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      throw InputError(file_, LineOf(it->first, line()), path_, "keys must be plain names");
    }
    // yaml-cpp keeps both entries of a repeated key; which one wins would be arbitrary.
    Field value = Child(it->first, it->second);
    if (!seen.insert(it->first.Scalar()).second) {
      throw InputError(file_, value.fallback_line_, value.path(),
                       "duplicate key '" + ClipValue(it->first.Scalar()) + "'");
    }
    entries.emplace_back(it->first.Scalar(), std::move(value));
  }
  return entries;
}

void Field::ExpectKeys(std::initializer_list<const char*> allowed) const {
  for (const auto& [key, value] : Entries()) {
    bool known = false;
    for (const char* name : allowed) known = known || key == name;
    // The key's own line: the value may sit on a later line or have no position.
    const int key_line = value.fallback_line_;
    if (!known) {
      std::string expected;
      for (const char* name : allowed) {
        expected += (expected.empty() ? "" : ", ") + std::string(name);
      }
      throw InputError(file_, key_line, value.path(),
                       "unknown key '" + ClipValue(key) + "' (expected one of: " + expected + ")");
    }
  }
}

std::optional<Field> Field::Optional(const std::string& key) const {
  for (auto& [name, value] : Entries()) {
    if (name == key) return value;
  }
  return std::nullopt;
}

Field Field::Required(const std::string& key) const {
  std::optional<Field> value = Optional(key);
  if (!value) {
    // At the line of this mapping's key (a block mapping's own mark is its first entry).
    throw InputError(file_, fallback_line_, path_.empty() ? key : path_ + "." + key,
                     "missing required key '" + key + "'");
  }
  return *value;
}

std::vector<Field> Field::Items() const {
  if (!node_.IsSequence()) Fail("expected a list, got " + KindName());
  std::vector<Field> items;
  std::size_t index = 0;
  for (const YAML::Node& item : node_) {
    items.emplace_back(item, path_ + "[" + std::to_string(index) + "]", file_,
                       LineOf(item, line()));
    ++index;
  }
  return items;
}

std::string Field::String() const {
  if (!node_.IsScalar() || !(IsUntagged(node_) || node_.Tag() == "!" || node_.Tag() == kStrTag)) {
    Fail("expected a string, got " + KindName());
  }
  return node_.Scalar();
}

double Field::Number() const {
  if (!node_.IsScalar() || !HasTag(node_, {kFloatTag, kIntTag})) {
    Fail("expected a number, got " + KindName());
  }
  const std::optional<double> value = ParseDouble(node_.Scalar());
  if (!value) Fail("expected a number, got " + KindName());
  if (!std::isfinite(*value)) Fail("expected a finite number, got " + KindName());
  return *value;
}

double Field::Number(const Limits& limits) const {
  const double value = Number();
  if (!WithinLimits(value, limits)) {
    Fail(DescribeLimits(limits) + ", got " + ClipValue(node_.Scalar()));
  }
  return value;
}

std::int64_t Field::Integer(std::int64_t min, std::int64_t max) const {
  if (!node_.IsScalar() || !HasTag(node_, {kIntTag}))
    Fail("expected an integer, got " + KindName());
  bool out_of_range = false;
  const std::optional<std::int64_t> value = ParseInt<std::int64_t>(node_.Scalar(), &out_of_range);
  if (!value && !out_of_range) Fail("expected an integer, got " + KindName());
  const bool has_max = max != std::numeric_limits<std::int64_t>::max();
  const std::string range =
      has_max ? "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "]"
              : "must be >= " + std::to_string(min);
  if (!value || *value < min || *value > max) Fail(range + ", got " + ClipValue(node_.Scalar()));
  return *value;
}

std::uint64_t Field::NonNegativeInteger() const {
  if (!node_.IsScalar() || !HasTag(node_, {kIntTag})) {
    Fail("expected a non-negative integer, got " + KindName());
  }
  bool out_of_range = false;
  const std::optional<std::uint64_t> value = ParseInt<std::uint64_t>(node_.Scalar(), &out_of_range);
  if (out_of_range) {
    Fail("is out of range (at most 18446744073709551615), got " + ClipValue(node_.Scalar()));
  }
  if (!value) Fail("expected a non-negative integer, got " + KindName());
  return *value;
}

bool Field::IsBoolLiteral() const {
  if (!node_.IsScalar() || !HasTag(node_, {kBoolTag})) return false;
  const std::string& s = node_.Scalar();
  return s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE";
}

bool Field::Bool() const {
  // Only YAML 1.2 core-schema booleans: "yes"/"on" are too easy to write by mistake.
  if (!IsBoolLiteral()) Fail("expected true or false, got " + KindName());
  const char first = node_.Scalar().front();
  return first == 't' || first == 'T';
}

Vec2 Field::Point() const { return Point(Limits{}); }

Vec2 Field::Point(const Limits& each) const {
  if (!node_.IsSequence() || node_.size() != 2) {
    Fail("expected a list of 2 numbers [x, y], got " +
         (node_.IsSequence() ? "a list of " + std::to_string(node_.size()) : KindName()));
  }
  const std::vector<Field> items = Items();
  return Vec2{items[0].Number(each), items[1].Number(each)};
}

Field RootField(const YAML::Node& root, const std::string& file) {
  return Field(root, "", file, 1);
}

namespace {

// YAML counts CR, LF and CRLF as line breaks; yaml-cpp counts only LF, so a file saved with
// old Mac line ends would be one long line in every message.
std::string WithLfLineEnds(const std::string& text) {
  if (text.find('\r') == std::string::npos) return text;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else if (i + 1 >= text.size() || text[i + 1] != '\n') {
      out += '\n';
    }
  }
  return out;
}

// A first pass over the parser's events: counts documents and finds aliases, which the
// node API hides (an alias is the same node as its anchor).
class StructureCheck : public YAML::EventHandler {
 public:
  int documents = 0;
  int second_document_line = 0;
  int alias_line = 0;

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_document_line = mark.line + 1;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    if (alias_line == 0) alias_line = mark.line + 1;
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YAML::Node LoadYamlText(const std::string& yaml_text, const std::string& source_name) {
  if (yaml_text.size() > kMaxYamlBytes) {
    throw InputError(source_name, 0, "",
                     "the file is " + std::to_string(yaml_text.size()) + " bytes, more than the " +
                         std::to_string(kMaxYamlBytes) + " a YAML input may have");
  }
  if (yaml_text.find('\0') != std::string::npos) {
    throw InputError(
        source_name,
        1 + static_cast<int>(std::count(
                yaml_text.begin(),
                yaml_text.begin() + static_cast<std::ptrdiff_t>(yaml_text.find('\0')), '\n')),
        "", "the file holds a NUL byte (not a text file)");
  }
  const std::string text = WithLfLineEnds(yaml_text);
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    StructureCheck check;
    // Two documents are enough to know; the bound also stops yaml-cpp 0.7, which reports a
    // document without end for a stray ',' at the top (jbeder/yaml-cpp#1040).
    while (check.documents < 2 && parser.HandleNextDocument(check)) {
    }
    if (check.documents > 1) {
      // Everything after the first document would otherwise be ignored unchecked.
      throw InputError(source_name, check.second_document_line, "",
                       "the file holds more than one YAML document (a second '---'); put "
                       "everything in one document");
    }
    if (check.alias_line > 0) {
      // An alias repeats a whole subtree without its text: work would no longer follow the
      // size of the file, and the error lines would point at the anchor.
      throw InputError(source_name, check.alias_line, "",
                       "YAML aliases (*name) are not supported; write the value out");
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& error) {
    throw InputError(source_name, error.mark.is_null() ? 0 : error.mark.line + 1, "",
                     "YAML syntax error: " + error.msg);
  }
  return root;
}

double NumberOr(const Field& map, const std::string& key, double fallback, const Limits& limits) {
  const std::optional<Field> field = map.Optional(key);
  return field ? field->Number(limits) : fallback;
}

double DegreesOr(const Field& map, const std::string& key, double fallback_rad,
                 const Limits& limits_deg) {
  const std::optional<Field> field = map.Optional(key);
  return field ? DegToRad(field->Number(limits_deg)) : fallback_rad;
}

}  // namespace centibug::strict_yaml
