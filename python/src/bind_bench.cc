// Benchmark suites from Python: the same loader and runner as `centibug bench`.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "centibug/bench.h"

namespace py = pybind11;

namespace centibug::python {

void BindBench(py::module_& m) {
  m.def(
      "bench_rows",
      [](const std::string& suite_path, int jobs, const std::optional<std::string>& data_dir,
         const std::string& git_revision) {
        LoadOptions load;
        if (data_dir) load.data_dir = *data_dir;
        if (jobs < 1) throw py::value_error("jobs must be >= 1");
        std::vector<bench::CsvRow> rows;
        bench::Suite suite;
        {
          // Python planners in the suite take the GIL per call from the worker threads.
          const py::gil_scoped_release release;
          suite = bench::LoadSuite(suite_path, load);
          bench::RunnerOptions options;
          options.jobs = jobs;
          options.load = load;
          options.git_revision = git_revision;
          rows = bench::RunSuite(suite, bench::PlanRuns(suite), options);
        }
        py::dict out;
        out["suite"] = suite.name;
        out["columns"] = bench::CsvColumns();
        out["rows"] = rows;
        out["csv"] = bench::FormatCsv(bench::RunTable{bench::CsvColumns(), rows, {}});
        out["summary_md"] = bench::SummaryMarkdown(
            suite.name, bench::RunTable{bench::CsvColumns(), rows, {}}, suite.skipped);
        out["skipped_csv"] = bench::SkippedCsv(suite.skipped);
        return out;
      },
      py::arg("suite_path"), py::arg("jobs") = 1, py::arg("data_dir") = py::none(),
      py::arg("git_revision") = "unknown");
}

}  // namespace centibug::python
