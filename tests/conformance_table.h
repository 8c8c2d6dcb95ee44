// The conformance table, tests/golden/conformance.txt: one row per (planner, scene), its
// outcome and golden trace hash. Read by tests/conformance_test.cc; written by the same test
// when CENTIBUG_UPDATE_GOLDEN is set.
#pragma once

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "centibug/simulator.h"

namespace centibug_test {

inline std::string ConformanceTablePath() {
  return std::string(CENTIBUG_SOURCE_DIR) + "/tests/golden/conformance.txt";
}

inline bool UpdatingGolden() { return std::getenv("CENTIBUG_UPDATE_GOLDEN") != nullptr; }

/// What a failure says to do when a change is intended.
inline constexpr const char* kRemakeHint =
    "if the change is intended, re-make the table: CENTIBUG_UPDATE_GOLDEN=1 ctest --test-dir "
    "build -R Conformance (or run build/conformance_test with CENTIBUG_UPDATE_GOLDEN=1), then "
    "review the diff of tests/golden/conformance.txt and commit it";

/// Written at the top of the file on every re-make.
inline constexpr const char* kConformanceHeader =
    "# Conformance table of tests/conformance_test.cc: every registered planner x every shipped\n"
    "# scene (scenarios/*.yaml), run as the scene is shipped but with that planner at its\n"
    "# default parameters. One row per run: planner, scene, outcome, trace hash (16 hex digits).\n"
    "# The outcome is what the planner does now, not what it ought to do; a changed outcome in\n"
    "# the diff is a changed behaviour. Re-make it after an intended change with\n"
    "#   CENTIBUG_UPDATE_GOLDEN=1 ctest --test-dir build -R Conformance -j2\n"
    "# (or CENTIBUG_UPDATE_GOLDEN=1 build/conformance_test), which adds missing rows, drops rows\n"
    "# of planners and scenes that are gone and rewrites the others.\n"
    "# planner scene outcome trace_hash\n";

using RunKey = std::pair<std::string, std::string>;  ///< planner, scene

struct ConformanceRow {
  std::string outcome;  ///< OutcomeName
  std::string hash;     ///< TraceHash, 16 hex digits
};

struct ConformanceTable {
  std::map<RunKey, ConformanceRow> rows;
  std::vector<std::string> errors;  ///< "line N: what is wrong"
};

inline std::string HashHex(std::uint64_t value) {
  std::ostringstream out;
  out << std::hex;
  out.width(16);
  out.fill('0');
  out << value;
  return out.str();
}

inline bool IsOutcomeName(const std::string& name) {
  for (const centibug::Outcome outcome :
       {centibug::Outcome::kReached, centibug::Outcome::kUnreachable, centibug::Outcome::kStuck,
        centibug::Outcome::kCollision, centibug::Outcome::kTimeout, centibug::Outcome::kError}) {
    if (name == centibug::OutcomeName(outcome)) return true;
  }
  return false;
}

inline bool IsHashHex(const std::string& text) {
  return text.size() == 16 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

/// Blank lines and lines starting with '#' are comments. A missing file is an empty table.
inline ConformanceTable ReadConformanceTable(const std::string& path) {
  ConformanceTable table;
  std::ifstream in(path);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    std::string planner, scene, outcome, hash, extra;
    const std::string where = "line " + std::to_string(number) + ": ";
    if (!(fields >> planner >> scene >> outcome >> hash) || (fields >> extra)) {
      table.errors.push_back(where + "want 'planner scene outcome trace_hash': " + line);
    } else if (!IsOutcomeName(outcome)) {
      table.errors.push_back(where + "unknown outcome '" + outcome + "'");
    } else if (!IsHashHex(hash)) {
      table.errors.push_back(where + "the hash is not 16 lower-case hex digits: " + hash);
    } else if (!table.rows.emplace(RunKey{planner, scene}, ConformanceRow{outcome, hash}).second) {
      table.errors.push_back(where + "a second row for " + planner + " x " + scene);
    }
  }
  return table;
}

inline void WriteConformanceTable(const std::string& path, const ConformanceTable& table) {
  std::ofstream out(path);
  out << kConformanceHeader;
  for (const auto& [key, row] : table.rows) {
    out << key.first << " " << key.second << " " << row.outcome << " " << row.hash << "\n";
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

/// Read, edit, write under an exclusive lock on the file: ctest runs each row's test in a
/// process of its own, in parallel, and unlocked rewrites would lose each other's rows. The
/// file is rewritten in place (a rename would give later processes another file to lock).
inline void EditConformanceTable(const std::string& path,
                                 const std::function<void(ConformanceTable&)>& edit) {
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0 || ::flock(fd, LOCK_EX) != 0) {
    if (fd >= 0) ::close(fd);
    throw std::runtime_error("cannot lock " + path);
  }
  try {
    ConformanceTable table = ReadConformanceTable(path);
    edit(table);
    WriteConformanceTable(path, table);
  } catch (...) {
    ::close(fd);  // closing releases the lock
    throw;
  }
  ::close(fd);
}

}  // namespace centibug_test
