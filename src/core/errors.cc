// InputError message formatting: "file:line: field: message".
#include "centibug/errors.h"

#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

namespace centibug {
namespace {

std::string Compose(const std::string& file, int line, const std::string& field,
                    const std::string& message) {
  std::string text;
  if (!file.empty() || line > 0) {
    text = file.empty() ? std::string("<input>") : file;
    if (line > 0) text += ":" + std::to_string(line);
    text += ": ";
  }
  if (!field.empty()) text += field + ": ";
  text += message;
  return text;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string message)
    : std::runtime_error(Compose(file, line, field, message)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      message_(std::move(message)) {}

std::string ClipValue(std::string_view value, std::size_t max_chars) {
  std::string text;
  std::size_t shown = 0;
  for (const char c : value) {
    if (shown == max_chars) break;
    ++shown;
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      text += "\\n";
    } else if (c == '\r') {
      text += "\\r";
    } else if (c == '\t') {
      text += "\\t";
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      text += escaped;
    } else {
      text += c;
    }
  }
  if (shown < value.size()) {
    text += "... (" + std::to_string(value.size()) + " characters)";
  }
  return text;
}

}  // namespace centibug
