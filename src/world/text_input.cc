#include "world/text_input.h"

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "centibug/errors.h"

namespace centibug::text_input {

std::string ReadInputFile(const std::string& path, std::uintmax_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code error;
  // Not a regular file: a directory reads as empty, /dev/zero never ends.
  if (!fs::is_regular_file(path, error)) throw InputError(path, 0, "", "cannot open file");
  const std::uintmax_t size = fs::file_size(path, error);
  if (error) throw InputError(path, 0, "", "cannot open file");
  if (size > max_bytes) {
    throw InputError(path, 0, "",
                     "file too large: " + std::to_string(size) + " bytes (at most " +
                         std::to_string(max_bytes) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open file");
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(size));
  // To the end, not to the size seen above: the file may have grown since.
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    bytes.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes) {
      throw InputError(path, 0, "",
                       "file too large (at most " + std::to_string(max_bytes) + " bytes)");
    }
  }
  if (in.bad()) throw InputError(path, 0, "", "cannot read file");
  return bytes;
}

bool LineReader::Next(Line* line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t begin = pos_;
  std::size_t end = begin;
  while (end < text_.size() && text_[end] != '\n' && text_[end] != '\r') {
    if (text_[end] == '\0') {
      throw InputError(source_name_, number_, "",
                       "NUL byte at column " + std::to_string(end - begin + 1) +
                           " (binary data in a text file)");
    }
    ++end;
  }
  *line = Line{number_, text_.substr(begin, end - begin)};
  pos_ = end;
  if (pos_ < text_.size()) {
    // CRLF is one line break.
    pos_ += text_[pos_] == '\r' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '\n' ? 2 : 1;
  }
  ++number_;
  return true;
}

void RejectNulBytes(std::string_view text, const std::string& source_name) {
  if (text.find('\0') == std::string_view::npos) return;
  LineReader lines(text, source_name);
  for (Line line; lines.Next(&line);) {
  }
}

}  // namespace centibug::text_input
