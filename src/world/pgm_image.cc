#include "world/pgm_image.h"

#include <algorithm>
#include <charconv>
#include <string>
#include <string_view>

#include "centibug/errors.h"
#include "world/text_input.h"

namespace centibug {
namespace {

// Walks the file's bytes, skipping whitespace and '#' comments between tokens and counting
// lines (1-based; LF, CRLF and a lone CR each end a line) for error messages.
class PgmTokenizer {
 public:
  PgmTokenizer(const std::string& source, std::string_view data) : source_(source), data_(data) {}

  int line() const { return line_; }
  std::size_t pos() const { return pos_; }
  bool AtEnd() const { return pos_ >= data_.size(); }

  // The next whitespace-separated token, or an error naming `what`.
  std::string_view Token(const char* what) {
    SkipSpaceAndComments();
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !IsSpace(data_[pos_]) && data_[pos_] != '#') ++pos_;
    if (pos_ == start) throw InputError(source_, line_, what, "unexpected end of file");
    return data_.substr(start, pos_ - start);
  }

  int Integer(const char* what, int lo, int hi) {
    SkipSpaceAndComments();
    const int token_line = line_;
    const std::string_view token = Token(what);
    int value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || value < lo || value > hi) {
      throw InputError(source_, token_line, what,
                       "expected an integer in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "], got '" + ClipValue(token) + "'");
    }
    return value;
  }

  // After the max value, P5 data starts after exactly one whitespace byte.
  void SkipOneSpace(const char* what) {
    if (pos_ >= data_.size() || !IsSpace(data_[pos_])) {
      throw InputError(source_, line_, what, "expected one whitespace byte before the pixels");
    }
    if (data_[pos_] == '\n' || data_[pos_] == '\r') ++line_;
    ++pos_;
  }

  void SkipSpaceAndComments() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n' && data_[pos_] != '\r') ++pos_;
      } else if (c == '\r' || c == '\n') {
        // CRLF is one line break.
        pos_ += c == '\r' && pos_ + 1 < data_.size() && data_[pos_ + 1] == '\n' ? 2 : 1;
        ++line_;
      } else if (IsSpace(c)) {
        ++pos_;
      } else {
        return;
      }
    }
  }

 private:
  // The PGM specification's whitespace (not the locale's).
  static bool IsSpace(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }

  const std::string& source_;
  std::string_view data_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

std::string Bytes(std::size_t n) { return std::to_string(n) + (n == 1 ? " byte" : " bytes"); }

std::string SizeText(const PgmImage& image) {
  return std::to_string(image.width) + " x " + std::to_string(image.height);
}

void ReadBinaryPixels(std::string_view data, PgmTokenizer& tokens, const std::string& source,
                      PgmImage* image, std::size_t count) {
  tokens.SkipOneSpace("max value");
  const std::size_t body = data.size() - tokens.pos();
  // A body of the wrong length would still fill the grid, sheared or cut: the header's size
  // must account for every byte.
  if (body < count) {
    throw InputError(source, tokens.line(), "pixels",
                     "truncated: " + std::to_string(body) + " of " + Bytes(count) + " for the " +
                         SizeText(*image) + " pixels");
  }
  if (body > count) {
    throw InputError(source, tokens.line(), "pixels",
                     Bytes(body - count) + " after the " + SizeText(*image) + " pixels (" +
                         Bytes(body) + " of pixel data; is the size in the header wrong?)");
  }
  image->pixels.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto value = static_cast<unsigned char>(data[tokens.pos() + i]);
    if (value > image->max_value) {
      throw InputError(source, tokens.line(), "pixels",
                       "pixel " + std::to_string(i) + " is " + std::to_string(value) +
                           ", above the max value " + std::to_string(image->max_value));
    }
    image->pixels[i] = value;
  }
}

void ReadAsciiPixels(std::string_view data, PgmTokenizer& tokens, const std::string& source,
                     PgmImage* image, std::size_t count) {
  // Each value takes at least two bytes (a digit and a separator) but the last; this bounds
  // the allocation by the file, not by the header.
  image->pixels.reserve(std::min(count, data.size() / 2 + 1));
  for (std::size_t i = 0; i < count; ++i) {
    tokens.SkipSpaceAndComments();
    if (tokens.AtEnd()) {
      throw InputError(source, tokens.line(), "pixels",
                       "file ends after " + std::to_string(i) + " of " + std::to_string(count) +
                           " values for the " + SizeText(*image) + " pixels");
    }
    image->pixels.push_back(static_cast<std::uint16_t>(tokens.Integer("pixels", 0, image->max_value)));
  }
  tokens.SkipSpaceAndComments();
  if (!tokens.AtEnd()) {
    throw InputError(source, tokens.line(), "pixels",
                     "more than the " + SizeText(*image) + " = " + std::to_string(count) +
                         " values the header announces");
  }
}

}  // namespace

PgmImage ParsePgm(std::string_view data, const std::string& source_name) {
  // The magic number opens the file: no space or comment before it.
  const std::string_view magic = data.substr(0, 2);
  const bool binary = magic == "P5";
  if ((!binary && magic != "P2") || data.size() < 3) {
    throw InputError(source_name, 1, "magic",
                     "not a PGM image (want P5 or P2 and a space), starts with '" +
                         ClipValue(data.substr(0, 16), 16) + "'");
  }
  PgmTokenizer tokens(source_name, data);
  tokens.Token("magic");
  if (tokens.pos() != 2) {
    throw InputError(source_name, 1, "magic", "expected whitespace after '" + std::string(magic) + "'");
  }
  PgmImage image;
  image.width = tokens.Integer("width", 1, kMaxPgmSide);
  image.height = tokens.Integer("height", 1, kMaxPgmSide);
  if (static_cast<long long>(image.width) * image.height > kMaxPgmPixels) {
    throw InputError(source_name, tokens.line(), "height",
                     "image too large: " + SizeText(image) + " pixels (at most " +
                         std::to_string(kMaxPgmPixels) + ")");
  }
  // 16-bit P5 exists but map_server maps are 8-bit; reject rather than misread it.
  image.max_value = tokens.Integer("max value", 1, binary ? 255 : 65535);
  const std::size_t count =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (binary) {
    ReadBinaryPixels(data, tokens, source_name, &image, count);
  } else {
    ReadAsciiPixels(data, tokens, source_name, &image, count);
  }
  return image;
}

PgmImage ReadPgm(const std::string& path) {
  return ParsePgm(text_input::ReadInputFile(path, text_input::kMaxDataFileBytes), path);
}

}  // namespace centibug
