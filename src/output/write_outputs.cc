// Writes result.json, trace.csv, snapshots.svg and player.html atomically per file.
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "centibug/output.h"

namespace centibug {

namespace fs = std::filesystem;

void WriteFileAtomically(const std::string& path_text, const std::string& content) {
  const fs::path path(path_text);
  fs::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot open " + temporary.string() + " for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      std::error_code ignored;
      fs::remove(temporary, ignored);
      throw std::runtime_error("cannot write " + temporary.string());
    }
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw std::runtime_error("cannot rename " + temporary.string() + " to " + path.string() + ": " +
                             error.message());
  }
}

void WriteRunOutputs(const std::string& out_dir, const ScenarioDef& scenario, const World& world,
                     const Trace& trace, const Metrics& metrics, const OutputOptions& options) {
  if (options.trace_stride < 1) throw std::invalid_argument("trace stride must be >= 1");
  const fs::path dir(out_dir);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error || !fs::is_directory(dir)) {
    throw std::runtime_error("cannot create output directory " + dir.string() +
                             (error ? ": " + error.message() : std::string()));
  }
  // Render everything before touching the disk: a rendering failure leaves no files.
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("result.json", ResultJson(scenario, metrics));
  files.emplace_back("trace.csv", TraceCsv(trace, options.trace_stride));
  files.emplace_back("snapshots.svg", SnapshotsSvg(scenario, world, trace));
  files.emplace_back("player.html", PlayerHtml(scenario, world, trace, metrics));
  for (const auto& [name, content] : files) WriteFileAtomically((dir / name).string(), content);
}

}  // namespace centibug
