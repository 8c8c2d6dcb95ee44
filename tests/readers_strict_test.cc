// Hostile input for the external-file readers (ROS map.yaml + PGM, MovingAI .map and .scen,
// ETH pedestrian tracks): no crash, no silent change, every error with its place
// (FILE:LINE: FIELD: MESSAGE, values clipped). The formats and limits: docs/input-formats.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "test_temp_dir.h"
#include "centibug/errors.h"
#include "centibug/motion_models.h"
#include "centibug/occupancy_grid.h"
#include "centibug/reference.h"
#include "world/pgm_image.h"

namespace centibug {
namespace {

namespace fs = std::filesystem;
using namespace std::string_literals;

fs::path TempDir() { return centibug_test::TestTempDir(); }

std::string WriteTemp(const std::string& name, const std::string& bytes) {
  const fs::path path = TempDir() / name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path.string();
}

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

fs::path DataDir() {
  const char* dir = std::getenv("CENTIBUG_DATA");
  return dir == nullptr ? fs::path() : fs::path(dir);
}

std::string WithLineEnds(const std::string& text, const std::string& line_end) {
  std::string out;
  for (const char c : text) {
    if (c == '\n') {
      out += line_end;
    } else {
      out += c;
    }
  }
  return out;
}

// Runs `load` expecting an InputError; returns it.
template <typename Load>
InputError ExpectInputError(const Load& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("", 0, "", "none");
}

// The error's text is `file:line: field: message`, one short terminal line.
void ExpectPlaced(const InputError& e, const std::string& file, int line,
                  const std::string& field) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.field(), field) << e.what();
  const std::string prefix =
      file + ":" + std::to_string(line) + ": " + (field.empty() ? "" : field + ": ");
  EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
}

// No raw control character and no value echoed whole.
void ExpectShortAndPrintable(const InputError& e, std::size_t max_message = 240) {
  EXPECT_LE(e.message().size(), max_message) << e.what();
  for (const char c : e.message()) {
    EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
        << "raw control byte " << static_cast<int>(c) << " in: " << ClipValue(e.message());
  }
}

bool Contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// --- ROS map.yaml -------------------------------------------------------------------

constexpr const char* kTinyP2 = "P2\n2 1\n255\n0 255\n";

std::string RosYaml(const std::string& extra = "") {
  return "image: strict_tiny.pgm\nresolution: 0.5\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n" +
         extra;
}

InputError RosError(const std::string& name, const std::string& yaml) {
  WriteTemp("strict_tiny.pgm", kTinyP2);
  const std::string path = WriteTemp(name, yaml);
  return ExpectInputError([&] { LoadRosMap(path, false); });
}

std::string TempPath(const std::string& name) { return (TempDir() / name).string(); }

TEST(RosMapYamlStrict, TheValidDescriptionLoads) {
  WriteTemp("strict_tiny.pgm", kTinyP2);
  const OccupancyGrid grid = LoadRosMap(WriteTemp("ok.yaml", RosYaml("mode: trinary\n")), false);
  EXPECT_EQ(grid.width(), 2);
  EXPECT_TRUE(grid.Occupied(0, 0));
  EXPECT_FALSE(grid.Occupied(1, 0));
}

TEST(RosMapYamlStrict, DuplicateKeyIsRejectedAtItsSecondLine) {
  const InputError e = RosError("dup.yaml", RosYaml("resolution: 0.1\n"));
  ExpectPlaced(e, TempPath("dup.yaml"), 7, "resolution");
  EXPECT_TRUE(Contains(e.message(), "duplicate")) << e.what();
}

TEST(RosMapYamlStrict, UnknownKeyIsRejected) {
  const InputError e = RosError("unknown.yaml", RosYaml("extra_key: 1\n"));
  ExpectPlaced(e, TempPath("unknown.yaml"), 7, "extra_key");
  EXPECT_TRUE(Contains(e.message(), "unknown key")) << e.what();
}

TEST(RosMapYamlStrict, QuotedNumbersAreRejected) {
  const InputError resolution = RosError(
      "quoted_resolution.yaml",
      "image: strict_tiny.pgm\nresolution: \"0.05\"\norigin: [1.0, 2.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(resolution, TempPath("quoted_resolution.yaml"), 2, "resolution");

  const InputError origin = RosError(
      "quoted_origin.yaml",
      "image: strict_tiny.pgm\nresolution: 0.05\norigin: ['1.0', 2.0, 0.0]\nnegate: 0\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(origin, TempPath("quoted_origin.yaml"), 3, "origin[0]");

  const InputError negate = RosError(
      "quoted_negate.yaml",
      "image: strict_tiny.pgm\nresolution: 0.05\norigin: [1.0, 2.0, 0.0]\nnegate: \"0\"\n"
      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(negate, TempPath("quoted_negate.yaml"), 4, "negate");
}

TEST(RosMapYamlStrict, MissingKeyNamesLineOne) {
  const InputError e = RosError("missing.yaml",
                                "image: strict_tiny.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(e, TempPath("missing.yaml"), 1, "negate");
  EXPECT_TRUE(Contains(e.message(), "missing")) << e.what();
}

TEST(RosMapYamlStrict, SecondDocumentIsRejected) {
  const InputError e = RosError("two_docs.yaml", RosYaml("---\nresolution: 9\n"));
  EXPECT_EQ(e.file(), TempPath("two_docs.yaml"));
  EXPECT_EQ(e.line(), 7) << e.what();
  EXPECT_TRUE(Contains(e.message(), "more than one YAML document")) << e.what();
}

TEST(RosMapYamlStrict, NegateTakesZeroOneAndBooleans) {
  WriteTemp("strict_tiny.pgm", kTinyP2);
  for (const char* value : {"0", "1", "true", "false"}) {
    const std::string yaml = "image: strict_tiny.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"
                             "negate: " + std::string(value) +
                             "\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    const bool negated = std::string(value) == "1" || std::string(value) == "true";
    const OccupancyGrid grid = LoadRosMap(WriteTemp("negate.yaml", yaml), false);
    EXPECT_EQ(grid.Occupied(0, 0), !negated) << value;
  }
  const InputError two = RosError("negate2.yaml",
                                  "image: strict_tiny.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"
                                  "negate: 2\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(two, TempPath("negate2.yaml"), 4, "negate");
}

TEST(RosMapYamlStrict, NonFiniteAndAbsurdNumbersAreRejected) {
  for (const char* value : {".inf", "-.inf", ".nan", "1e999", "1e300"}) {
    const InputError e =
        RosError("nonfinite.yaml", "image: strict_tiny.pgm\nresolution: " + std::string(value) +
                                       "\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                                       "free_thresh: 0.196\n");
    ExpectPlaced(e, TempPath("nonfinite.yaml"), 2, "resolution");
  }
  const InputError origin = RosError(
      "nan_origin.yaml", "image: strict_tiny.pgm\nresolution: 0.5\norigin: [0, .nan, 0]\n"
                         "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(origin, TempPath("nan_origin.yaml"), 3, "origin[1]");
}

TEST(RosMapYamlStrict, EchoedValuesAreClipped) {
  const std::string long_mode(5000, 'x');
  const InputError mode = RosError("long_mode.yaml", RosYaml("mode: " + long_mode + "\n"));
  ExpectPlaced(mode, TempPath("long_mode.yaml"), 7, "mode");
  ExpectShortAndPrintable(mode);

  const std::string long_image(3000, 'i');
  const InputError image =
      RosError("long_image.yaml", "image: " + long_image +
                                      "\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(image, TempPath("long_image.yaml"), 1, "image");
  ExpectShortAndPrintable(image);
}

TEST(RosMapYamlStrict, ControlCharactersInTheImagePathAreRejected) {
  // A NUL inside a quoted path would cut the name short at the operating system.
  const InputError e = RosError("nul_image.yaml",
                                "image: \"strict_tiny.pgm\\0.png\"\nresolution: 0.5\n"
                                "origin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                                "free_thresh: 0.196\n");
  ExpectPlaced(e, TempPath("nul_image.yaml"), 1, "image");
  ExpectShortAndPrintable(e);
}

TEST(RosMapYamlStrict, NulByteAndEmptyFileNameALine) {
  const InputError nul = RosError("nul.yaml", RosYaml("mode: tri\0nary\n"s));
  EXPECT_EQ(nul.file(), TempPath("nul.yaml"));
  EXPECT_EQ(nul.line(), 7) << nul.what();
  ExpectShortAndPrintable(nul);

  const InputError empty = RosError("empty.yaml", "");
  EXPECT_EQ(empty.line(), 1) << empty.what();
}

TEST(RosMapYamlStrict, WindowsAndOldMacLineEndsCountLines) {
  WriteTemp("strict_tiny.pgm", kTinyP2);
  EXPECT_EQ(LoadRosMap(WriteTemp("crlf.yaml", WithLineEnds(RosYaml(), "\r\n")), false).width(), 2);
  EXPECT_EQ(LoadRosMap(WriteTemp("cr.yaml", WithLineEnds(RosYaml(), "\r")), false).width(), 2);
  const InputError e = RosError("cr_bad.yaml", WithLineEnds(RosYaml("mode: raw\n"), "\r"));
  ExpectPlaced(e, TempPath("cr_bad.yaml"), 7, "mode");
}

// --- PGM ----------------------------------------------------------------------------

InputError PgmError(const std::string& name, const std::string& bytes) {
  const std::string path = WriteTemp(name, bytes);
  return ExpectInputError([&] { ReadPgm(path); });
}

TEST(PgmStrict, ShearedTurtlebotHeaderIsRejected) {
  // The case: the header says 383 x 384 over a body of 384 x 384 bytes.
  const fs::path data = DataDir();
  ASSERT_FALSE(data.empty()) << "CENTIBUG_DATA is not set";
  std::string bytes = ReadBytes(data / "rosmaps" / "turtlebot3" / "map.pgm");
  const std::size_t size_at = bytes.find("384 384\n");
  ASSERT_NE(size_at, std::string::npos);
  bytes.replace(size_at, 3, "383");
  const std::string pgm = WriteTemp("sheared.pgm", bytes);
  const std::string yaml =
      WriteTemp("sheared.yaml",
                "image: sheared.pgm\nresolution: 0.05\norigin: [-10.0, -10.0, 0.0]\nnegate: 0\n"
                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const InputError e = ExpectInputError([&] { LoadRosMap(yaml, false); });
  EXPECT_EQ(e.file(), pgm) << e.what();
  EXPECT_EQ(e.field(), "pixels") << e.what();
  EXPECT_GE(e.line(), 1) << e.what();
  EXPECT_TRUE(Contains(e.message(), "383 x 384")) << e.what();
}

TEST(PgmStrict, P5BodyMustBeExactlyWidthTimesHeightBytes) {
  const std::string header = "P5\n4 2\n255\n";
  const PgmImage ok = ReadPgm(WriteTemp("exact.pgm", header + std::string(8, '\x7f')));
  EXPECT_EQ(ok.pixels.size(), 8u);
  for (const std::string& tail : {std::string("\n"), std::string(1, '\0'), std::string(8, 'x')}) {
    const InputError e = PgmError("trailing.pgm", header + std::string(8, '\x7f') + tail);
    ExpectPlaced(e, TempPath("trailing.pgm"), 4, "pixels");
    EXPECT_TRUE(Contains(e.message(), "after the 4 x 2 pixels")) << e.what();
  }
  // After the max value exactly one whitespace byte: of a CRLF there, the LF is a pixel.
  const InputError crlf = PgmError("crlf.pgm", "P5\r\n4 2\r\n255\r\n" + std::string(8, '\x7f'));
  ExpectPlaced(crlf, TempPath("crlf.pgm"), 4, "pixels");
  EXPECT_TRUE(Contains(crlf.message(), "1 byte after the 4 x 2 pixels")) << crlf.what();
  const InputError truncated = PgmError("short.pgm", header + std::string(7, '\x7f'));
  ExpectPlaced(truncated, TempPath("short.pgm"), 4, "pixels");
}

TEST(PgmStrict, P2MustHaveExactlyWidthTimesHeightValues) {
  const PgmImage ok = ReadPgm(WriteTemp("p2ok.pgm", "P2\n2 2\n9\n1 2\n3 4\n  # end\n\n"));
  EXPECT_EQ(ok.pixels.size(), 4u);
  EXPECT_EQ(ok.pixels[3], 4);
  const InputError extra = PgmError("p2extra.pgm", "P2\n2 2\n9\n1 2\n3 4\n5\n");
  ExpectPlaced(extra, TempPath("p2extra.pgm"), 6, "pixels");
  const InputError junk = PgmError("p2junk.pgm", "P2\n2 2\n9\n1 2\n3 4 end\n");
  ExpectPlaced(junk, TempPath("p2junk.pgm"), 5, "pixels");
  // The end of the file is on the line after the last line break, where a value is missing.
  const InputError few = PgmError("p2few.pgm", "P2\n2 2\n9\n1 2\n3\n");
  ExpectPlaced(few, TempPath("p2few.pgm"), 6, "pixels");
  const InputError few_unterminated = PgmError("p2few2.pgm", "P2\n2 2\n9\n1 2\n3");
  ExpectPlaced(few_unterminated, TempPath("p2few2.pgm"), 5, "pixels");
}

TEST(PgmStrict, AbsurdSizesAreRefusedBeforeReadingThePixels) {
  const InputError huge = PgmError("huge.pgm", "P5\n100000 100000\n255\n");
  ExpectPlaced(huge, TempPath("huge.pgm"), 2, "height");
  // Within the cell limit but far beyond the bytes there: refused from the file size.
  const InputError big_p2 = PgmError("big_p2.pgm", "P2\n10000 10000\n255\n0 0 0\n");
  ExpectPlaced(big_p2, TempPath("big_p2.pgm"), 5, "pixels");
  const InputError big_p5 = PgmError("big_p5.pgm", "P5\n10000 10000\n255\nabc");
  ExpectPlaced(big_p5, TempPath("big_p5.pgm"), 4, "pixels");
  const InputError digits = PgmError("digits.pgm", "P5\n" + std::string(500, '9') + " 1\n255\n");
  ExpectPlaced(digits, TempPath("digits.pgm"), 2, "width");
  ExpectShortAndPrintable(digits);
}

TEST(PgmStrict, MagicMustOpenTheFileAndIsClipped) {
  const InputError png = PgmError("png.pgm", "\x89PNG\r\n\x1a\n" + std::string(400, 'z'));
  ExpectPlaced(png, TempPath("png.pgm"), 1, "magic");
  ExpectShortAndPrintable(png);
  const InputError late = PgmError("late.pgm", "\n# comment\nP5\n1 1\n255\n\x01");
  ExpectPlaced(late, TempPath("late.pgm"), 1, "magic");
  const InputError empty = PgmError("empty.pgm", "");
  ExpectPlaced(empty, TempPath("empty.pgm"), 1, "magic");
}

TEST(PgmStrict, OldMacLineEndsCountLinesInTheHeader) {
  const PgmImage ok = ReadPgm(WriteTemp("cr.pgm", "P2\r# comment\r2 1\r255\r0 255\r"));
  EXPECT_EQ(ok.width, 2);
  EXPECT_EQ(ok.pixels[1], 255);
  const InputError e = PgmError("cr_bad.pgm", "P2\r# comment\r2 1\r255\r0 256\r");
  ExpectPlaced(e, TempPath("cr_bad.pgm"), 5, "pixels");
  const InputError crlf = PgmError("crlf_bad.pgm", "P2\r\n# comment\r\n2 x\r\n");
  ExpectPlaced(crlf, TempPath("crlf_bad.pgm"), 3, "height");
}

// --- MovingAI .map ------------------------------------------------------------------

constexpr const char* kMap =
    "type octile\n"
    "height 3\n"
    "width 4\n"
    "map\n"
    ".@..\n"
    "..T.\n"
    "G..W\n";

InputError MapError(const std::string& name, const std::string& text) {
  const std::string path = WriteTemp(name, text);
  return ExpectInputError([&] { LoadMovingAiMap(path, 1.0, {}); });
}

TEST(MovingAiMapStrict, OldMacLineEndsLoadAndCountLines) {
  const OccupancyGrid grid = LoadMovingAiMap(WriteTemp("cr.map", WithLineEnds(kMap, "\r")), 1.0, {});
  EXPECT_EQ(grid.height(), 3);
  EXPECT_TRUE(grid.Occupied(3, 2));
  const std::string bad = "type octile\nheight 3\nwidth 4\nmap\n.@..\n..X.\nG..W\n";
  const InputError cr = MapError("cr_bad.map", WithLineEnds(bad, "\r"));
  ExpectPlaced(cr, TempPath("cr_bad.map"), 6, "map row 1");
  const InputError crlf = MapError("crlf_bad.map", WithLineEnds(bad, "\r\n"));
  ExpectPlaced(crlf, TempPath("crlf_bad.map"), 6, "map row 1");
}

TEST(MovingAiMapStrict, HeaderSizesMustMatchTheBody) {
  // height 3 over 2 rows, and over 4 rows; a row one cell short and one too long.
  ExpectPlaced(MapError("rows2.map", "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T.\n"),
               TempPath("rows2.map"), 7, "map row 2");
  ExpectPlaced(MapError("rows4.map", std::string(kMap) + "....\n"), TempPath("rows4.map"), 8,
               "height");
  ExpectPlaced(MapError("narrow.map", "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T\nG..W\n"),
               TempPath("narrow.map"), 6, "map row 1");
  ExpectPlaced(MapError("wide.map", "type octile\nheight 3\nwidth 4\nmap\n.@..\n..T..\nG..W\n"),
               TempPath("wide.map"), 6, "map row 1");
}

TEST(MovingAiMapStrict, DuplicateAndMissingHeaderKeys) {
  const InputError dup =
      MapError("dup.map", "type octile\nheight 3\nheight 3\nwidth 4\nmap\n.@..\n..T.\nG..W\n");
  ExpectPlaced(dup, TempPath("dup.map"), 3, "height");
  EXPECT_TRUE(Contains(dup.message(), "duplicate")) << dup.what();
  const InputError missing = MapError("no_width.map", "type octile\nheight 3\nmap\n.@..\n");
  ExpectPlaced(missing, TempPath("no_width.map"), 3, "width");
  const InputError empty = MapError("empty.map", "");
  ExpectPlaced(empty, TempPath("empty.map"), 1, "type");
}

TEST(MovingAiMapStrict, BadSizesAreRejectedAndClipped) {
  for (const char* height : {"0", "-3", "1e3", "nan", "inf", "3.0", "100001"}) {
    const InputError e = MapError("bad_height.map", "type octile\nheight " + std::string(height) +
                                                        "\nwidth 4\nmap\n");
    ExpectPlaced(e, TempPath("bad_height.map"), 2, "height");
  }
  const InputError huge =
      MapError("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n");
  ExpectPlaced(huge, TempPath("huge.map"), 3, "width");
  const InputError digits =
      MapError("digits.map", "type octile\nheight " + std::string(2000, '9') + "\nwidth 4\n");
  ExpectPlaced(digits, TempPath("digits.map"), 2, "height");
  ExpectShortAndPrintable(digits);
  const InputError long_line =
      MapError("long_type.map", "type " + std::string(3000, 'o') + "\nheight 1\n");
  ExpectPlaced(long_line, TempPath("long_type.map"), 1, "type");
  ExpectShortAndPrintable(long_line);
}

TEST(MovingAiMapStrict, NulAndControlBytesAreShownEscaped) {
  const InputError nul = MapError(
      "nul.map", "type octile\nheight 3\nwidth 4\nmap\n.@..\n.\0T.\nG..W\n"s);
  EXPECT_EQ(nul.file(), TempPath("nul.map"));
  EXPECT_EQ(nul.line(), 6) << nul.what();
  ExpectShortAndPrintable(nul);
  EXPECT_TRUE(Contains(nul.message(), "NUL byte at column 2")) << nul.what();
  const InputError control = MapError(
      "control.map", "type octile\nheight 3\nwidth 4\nmap\n.@..\n.\x01T.\nG..W\n"s);
  ExpectPlaced(control, TempPath("control.map"), 6, "map row 1");
  ExpectShortAndPrintable(control);
  EXPECT_TRUE(Contains(control.message(), "'\\x01' at column 1")) << control.what();
}

// --- MovingAI .scen -----------------------------------------------------------------

constexpr const char* kScen =
    "version 1\n"
    "0\tm.map\t4\t3\t0\t1\t3\t2\t3.41421356\n"
    "1\tm.map\t4\t3\t0\t0\t1\t0\t1\n";

InputError ScenError(const std::string& name, const std::string& text) {
  const std::string path = WriteTemp(name, text);
  return ExpectInputError([&] { LoadMovingAiScen(path); });
}

TEST(MovingAiScenStrict, WindowsAndOldMacLineEndsLoadWithTheirLineNumbers) {
  for (const char* line_end : {"\r\n", "\r"}) {
    const std::vector<MovingAiScenRow> rows =
        LoadMovingAiScen(WriteTemp("ends.scen", WithLineEnds(kScen, line_end)));
    ASSERT_EQ(rows.size(), 2u) << ClipValue(line_end);
    EXPECT_EQ(rows[1].line, 3);
    EXPECT_EQ(rows[1].goal_x, 1);
    EXPECT_EQ(rows[1].optimal_length, 1.0);
  }
  const InputError e =
      ScenError("cr_bad.scen", WithLineEnds(std::string(kScen) + "0\tm.map\t4\t3\tx\t0\t0\t0\t0\n",
                                            "\r"));
  ExpectPlaced(e, TempPath("cr_bad.scen"), 4, "start_x");
}

TEST(MovingAiScenStrict, NonFiniteAndAbsurdNumbersAreRejected) {
  for (const char* length : {"nan", "inf", "-inf", "1e999", "0x10", "+1", " 1", ""}) {
    const InputError e =
        ScenError("length.scen", "version 1\n0\tm.map\t4\t3\t0\t1\t3\t2\t" + std::string(length) + "\n");
    ExpectPlaced(e, TempPath("length.scen"), 2, "optimal_length");
  }
  const InputError wide =
      ScenError("wide.scen", "version 1\n0\tm.map\t100001\t3\t0\t1\t3\t2\t1\n");
  ExpectPlaced(wide, TempPath("wide.scen"), 2, "width");
  const InputError big =
      ScenError("big.scen", "version 1\n0\tm.map\t4\t3\t0\t1\t99999999999999999999\t2\t1\n");
  ExpectPlaced(big, TempPath("big.scen"), 2, "goal_x");
}

TEST(MovingAiScenStrict, EchoedValuesAreClippedAndNulIsRejected) {
  const InputError version = ScenError("version.scen", "version " + std::string(4000, '1') + "\n");
  ExpectPlaced(version, TempPath("version.scen"), 1, "version");
  ExpectShortAndPrintable(version);
  const InputError field = ScenError(
      "long_field.scen", "version 1\n0\tm.map\t4\t3\t" + std::string(4000, '7') + "\t1\t3\t2\t1\n");
  ExpectPlaced(field, TempPath("long_field.scen"), 2, "start_x");
  ExpectShortAndPrintable(field);
  const InputError nul =
      ScenError("nul.scen", "version 1\n0\tm.map\t4\t3\t0\t1\t3\t2\t1\0\n"s);
  EXPECT_EQ(nul.line(), 2) << nul.what();
  ExpectShortAndPrintable(nul);
  const InputError empty = ScenError("empty.scen", "");
  ExpectPlaced(empty, TempPath("empty.scen"), 1, "version");
}

// --- ETH pedestrian tracks ----------------------------------------------------------

constexpr const char* kTracks =
    "100\t1.0\t0.0\t0.0\n"
    "110\t1.0\t0.4\t0.0\n"
    "110\t2.0\t5.0\t5.0\n"
    "120\t2.0\t5.0\t4.0\n";

InputError TracksError(const std::string& name, const std::string& text) {
  const std::string path = WriteTemp(name, text);
  return ExpectInputError([&] { LoadEthTracks(path); });
}

TEST(EthTracksStrict, WindowsAndOldMacLineEndsLoad) {
  for (const char* line_end : {"\r\n", "\r"}) {
    const std::vector<Track> tracks =
        LoadEthTracks(WriteTemp("ends.txt", WithLineEnds(kTracks, line_end)));
    ASSERT_EQ(tracks.size(), 2u) << ClipValue(line_end);
    EXPECT_EQ(tracks[1].samples.size(), 2u);
  }
  const InputError e =
      TracksError("cr_bad.txt", WithLineEnds(std::string(kTracks) + "130\t2.0\tx\t4.0\n", "\r"));
  ExpectPlaced(e, TempPath("cr_bad.txt"), 5, "x");
}

TEST(EthTracksStrict, NonFiniteNumbersAreRejectedWithTheirLine) {
  for (const char* value : {"nan", "inf", "-inf", "1e999", "0x1p3", "infinity"}) {
    const InputError e =
        TracksError("nonfinite.txt", "100\t1.0\t0.0\t0.0\n110\t1.0\t" + std::string(value) + "\t0\n");
    ExpectPlaced(e, TempPath("nonfinite.txt"), 2, "x");
  }
  const InputError frame = TracksError("frame.txt", "1e999\t1.0\t0.0\t0.0\n");
  ExpectPlaced(frame, TempPath("frame.txt"), 1, "frame");
}

TEST(EthTracksStrict, EchoedValuesAreClippedAndNulIsRejected) {
  const InputError e = TracksError("long.txt", "100\t1.0\t" + std::string(5000, '5') + "x\t0\n");
  ExpectPlaced(e, TempPath("long.txt"), 1, "x");
  ExpectShortAndPrintable(e);
  const InputError nul = TracksError("nul.txt", "100\t1.0\t0.0\t0.0\n110\t1.0\t0.4\0\t0\n"s);
  EXPECT_EQ(nul.line(), 2) << nul.what();
  ExpectShortAndPrintable(nul);
}

TEST(EthTracksStrict, EmptyFileNamesLineOne) {
  const InputError empty = TracksError("empty.txt", "");
  EXPECT_EQ(empty.line(), 1) << empty.what();
  EXPECT_TRUE(Contains(empty.message(), "no samples")) << empty.what();
}

// --- .scen rows against their map (the bench and `centibug optimal` share the check) --

OccupancyGrid SmallGrid() {
  return ParseMovingAiMap(kMap, "m.map", 1.0, {});
}

TEST(ScenMatchesMap, RowsForAnotherMapNameTheRow) {
  const std::vector<MovingAiScenRow> rows = ParseMovingAiScen(kScen, "m.scen");
  CheckScenRowsMatchMap(rows, "m.scen", "/data/maps/m.map", SmallGrid());

  const std::string other = std::string(kScen) + "0\tother.map\t4\t3\t0\t1\t3\t2\t1\n";
  const InputError name = ExpectInputError([&] {
    CheckScenRowsMatchMap(ParseMovingAiScen(other, "m.scen"), "m.scen", "maps/m.map",
                          SmallGrid());
  });
  ExpectPlaced(name, "m.scen", 4, "map");
  EXPECT_TRUE(Contains(name.message(), "'other.map', not 'm.map'")) << name.what();

  const std::string resized = std::string(kScen) + "0\tm.map\t5\t3\t0\t1\t3\t2\t1\n";
  const InputError size = ExpectInputError([&] {
    CheckScenRowsMatchMap(ParseMovingAiScen(resized, "m.scen"), "m.scen", "m.map", SmallGrid());
  });
  ExpectPlaced(size, "m.scen", 4, "width");
  EXPECT_TRUE(Contains(size.message(), "5 x 3")) << size.what();
}

// `centibug optimal --octile` used to check only the size: a row for another map of the
// same size passed. Runs the binary when it has been built (the full build builds it).
TEST(ScenMatchesMap, OptimalCommandRejectsARowForAnotherMap) {
  const fs::path binary = fs::path(CENTIBUG_BINARY_DIR) / "centibug";
  if (!fs::exists(binary)) GTEST_SKIP() << binary << " is not built";
  const std::string map = WriteTemp("m.map", kMap);
  const std::string scen =
      WriteTemp("other.scen", "version 1\n0\tother.map\t4\t3\t0\t0\t1\t0\t1\n");
  const std::string command = "'" + binary.string() + "' optimal --octile --map '" + map +
                              "' --scen '" + scen + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buffer[4096];
  for (std::size_t n = 0; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
    output.append(buffer, n);
  }
  const int status = pclose(pipe);
  EXPECT_NE(status, 0) << output;
  EXPECT_TRUE(Contains(output, "error: " + scen + ":2: map: row is for map 'other.map'"))
      << output;
}

// --- the text entry points (for fuzzing) give what the file loaders give ------------

TEST(TextEntryPoints, MatchTheFileLoaders) {
  const OccupancyGrid grid = ParseMovingAiMap(kMap, "in-memory.map", 0.5, {1.0, 2.0});
  EXPECT_EQ(grid.width(), 4);
  EXPECT_TRUE(grid.Occupied(1, 0));
  const InputError map_error =
      ExpectInputError([] { ParseMovingAiMap("type octile\nheight 0\n", "in-memory.map", 1, {}); });
  ExpectPlaced(map_error, "in-memory.map", 2, "height");

  EXPECT_EQ(ParseMovingAiScen(kScen, "s.scen").size(), 2u);
  EXPECT_EQ(ParseEthTracks(kTracks, "t.txt").size(), 2u);
  ExpectPlaced(ExpectInputError([] { ParseEthTracks("1 2 3\n", "t.txt"); }), "t.txt", 1, "");

  const RosMapYaml yaml = ParseRosMapYaml(RosYaml(), "m.yaml");
  EXPECT_EQ(yaml.image, "strict_tiny.pgm");
  EXPECT_EQ(yaml.image_line, 1);
  EXPECT_DOUBLE_EQ(yaml.resolution, 0.5);
  EXPECT_DOUBLE_EQ(yaml.origin.y, 2.0);
  const OccupancyGrid ros = RosMapFromPgm(yaml, kTinyP2, "tiny.pgm", false);
  EXPECT_EQ(ros.width(), 2);
  EXPECT_TRUE(ros.Occupied(0, 0));
  ExpectPlaced(ExpectInputError([&] { RosMapFromPgm(yaml, "P5\n1 1\n255\n", "t.pgm", false); }),
               "t.pgm", 4, "pixels");
  ExpectPlaced(ExpectInputError([] { ParseRosMapYaml("image: [", "m.yaml"); }), "m.yaml", 1, "");
}

TEST(TextEntryPoints, RealDataLoadsFromText) {
  const fs::path data = DataDir();
  ASSERT_FALSE(data.empty()) << "CENTIBUG_DATA is not set";
  const fs::path turtlebot = data / "rosmaps" / "turtlebot3";
  const RosMapYaml yaml = ParseRosMapYaml(ReadBytes(turtlebot / "map.yaml"), "map.yaml");
  const OccupancyGrid grid =
      RosMapFromPgm(yaml, ReadBytes(turtlebot / "map.pgm"), "map.pgm", false);
  EXPECT_EQ(grid.width(), 384);
  EXPECT_EQ(grid.height(), 384);
  EXPECT_FALSE(ParseEthTracks(ReadBytes(data / "pedestrians" / "biwi_hotel.txt"), "hotel")
                   .empty());
  const std::vector<MovingAiScenRow> rows = ParseMovingAiScen(
      ReadBytes(data / "movingai" / "scen" / "room-32-32-4-random-1.scen"), "room.scen");
  const fs::path map_path = data / "movingai" / "maps" / "room-32-32-4.map";
  const OccupancyGrid room = ParseMovingAiMap(ReadBytes(map_path), "room.map", 1.0, {});
  CheckScenRowsMatchMap(rows, "room.scen", map_path.string(), room);
}

// --- files that are not regular files, and the fixtures -----------------------------

TEST(HostileFiles, DevicesAndFoldersAreNotRead) {
  // /dev/zero would never end; a folder reads as empty on some systems.
  for (const std::string& path : {std::string("/dev/zero"), TempDir().string()}) {
    EXPECT_EQ(ExpectInputError([&] { LoadMovingAiMap(path, 1.0, {}); }).message(),
              "cannot open file");
    EXPECT_EQ(ExpectInputError([&] { LoadMovingAiScen(path); }).message(), "cannot open file");
    EXPECT_EQ(ExpectInputError([&] { LoadEthTracks(path); }).message(), "cannot open file");
    EXPECT_EQ(ExpectInputError([&] { LoadRosMap(path, false); }).message(), "cannot open file");
    EXPECT_EQ(ExpectInputError([&] { ReadPgm(path); }).message(), "cannot open file");
  }
  const std::string yaml = WriteTemp("dev_image.yaml",
                                     "image: /dev/zero\nresolution: 0.5\norigin: [0, 0, 0]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  ExpectPlaced(ExpectInputError([&] { LoadRosMap(yaml, false); }), yaml, 1, "image");
}

TEST(HostileFiles, OversizedYamlIsRefusedUnread) {
  const std::string yaml = WriteTemp("big.yaml", RosYaml() + "# " + std::string(2 << 20, 'c'));
  const InputError e = ExpectInputError([&] { LoadRosMap(yaml, false); });
  EXPECT_TRUE(Contains(e.message(), "file too large")) << e.what();
}

void LoadByExtension(const fs::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".yaml") {
    LoadRosMap(path.string(), false);
  } else if (ext == ".pgm") {
    ReadPgm(path.string());
  } else if (ext == ".map") {
    LoadMovingAiMap(path.string(), 1.0, {});
  } else if (ext == ".scen") {
    LoadMovingAiScen(path.string());
  } else if (ext == ".txt") {
    LoadEthTracks(path.string());
  } else {
    FAIL() << "no reader for " << path;
  }
}

TEST(HostileFixtures, EachBadFileFailsAtItsPlaceAndEachGoodFileLoads) {
  const fs::path dir = fs::path(CENTIBUG_SOURCE_DIR) / "tests" / "data" / "hostile" / "readers";
  std::ifstream expected_file(dir / "expected_errors.txt");
  ASSERT_TRUE(expected_file) << dir;
  std::vector<std::string> listed;
  for (std::string row; std::getline(expected_file, row);) {
    if (row.empty() || row[0] == '#') continue;
    std::istringstream fields(row);
    std::string name;
    int line = 0;
    std::string field;
    fields >> name >> line >> std::ws;
    std::getline(fields, field);
    if (field == "-") field.clear();
    listed.push_back(name);
    const fs::path path = dir / name;
    ASSERT_TRUE(fs::exists(path)) << path;
    SCOPED_TRACE(name);
    const InputError e = ExpectInputError([&] { LoadByExtension(path); });
    ExpectPlaced(e, path.string(), line, field);
    ExpectShortAndPrintable(e);
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("ok_", 0) == 0) {
      EXPECT_NO_THROW(LoadByExtension(entry.path())) << name;
    } else if (name.rfind("bad_", 0) == 0) {
      EXPECT_NE(std::find(listed.begin(), listed.end(), name), listed.end())
          << name << " is not in expected_errors.txt";
    }
  }
}

}  // namespace
}  // namespace centibug
