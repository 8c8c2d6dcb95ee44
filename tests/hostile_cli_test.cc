// Hostile input at the command line (issue 14, row 14 and the validate/run contract): short,
// placed errors and exit code 1, never a 309-digit number or a misleading message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "cli_runner.h"

namespace centibug_test {
namespace {

class HostileCli : public CliFixture {};

TEST_F(HostileCli, UnknownSubcommandIsNamed) {
  const CliResult result = Run("frobnicate");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("unknown subcommand 'frobnicate'"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("run, validate"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("A subcommand is required"), std::string::npos) << result.err;
}

TEST_F(HostileCli, JobsZeroGivesTheRealRange) {
  const CliResult result = Run("bench suites/quick.yaml --jobs 0");
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.err.find("not in range 1 to 2147483647"), std::string::npos) << result.err;
  EXPECT_LT(result.err.size(), 200u) << result.err;  // was DBL_MAX in 309 digits
}

TEST_F(HostileCli, DryRunDoesNotPointAtASummaryItNeverWrites) {
  ASSERT_NE(std::getenv("CENTIBUG_DATA"), nullptr);
  const fs::path suite = dir_ / "tight.yaml";
  std::ofstream(suite) << "planners: [mcsb]\nmovingai:\n"
                          "  - {map: movingai/maps/room-32-32-4.map, cell_size: 0.1, rows: 5, "
                          "robot: {rakes: 20}}\n";
  const fs::path out = dir_ / "out";
  const CliResult result =
      Run("bench " + Quote(suite.string()) + " --dry-run --out " + Quote(out.string()) +
          " --data-dir " + Quote(std::getenv("CENTIBUG_DATA")));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.err.find("skipped"), std::string::npos) << result.err;
  EXPECT_EQ(result.err.find("see summary.md"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(out / "summary.md"));
}

// Row 7 and the contract: what validate accepts, run can run; what run refuses, validate
// refuses first, at the same place.
TEST_F(HostileCli, ValidateRefusesWhatRunCannotRun) {
  const fs::path scenario = dir_ / "beams.yaml";
  std::ofstream(scenario) << "task: {start: {x: 0, y: 0}, goal: [1, 0]}\n"
                             "sensor:\n  angle_increment_deg: 1e-4\n";
  const CliResult validate = Run("validate " + Quote(scenario.string()));
  EXPECT_EQ(validate.exit_code, 1);
  EXPECT_NE(validate.err.find("beams.yaml:3: sensor.angle_increment_deg:"), std::string::npos)
      << validate.err;
  const CliResult run =
      Run("run " + Quote(scenario.string()) + " --quiet --out " + Quote((dir_ / "o").string()));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("beams.yaml:3: sensor.angle_increment_deg:"), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "result.json"));  // nothing half-written
}

// Row 1 end to end: the heading that crashed `run` (exit 139) is refused with its line.
TEST_F(HostileCli, HugeHeadingNeverReachesTheSimulator) {
  const fs::path scenario = dir_ / "heading.yaml";
  std::ofstream(scenario) << "task:\n  start: {x: 0, y: 0, heading_deg: 1e308}\n  goal: [1, 0]\n";
  const CliResult run =
      Run("run " + Quote(scenario.string()) + " --quiet --out " + Quote((dir_ / "o").string()));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("heading.yaml:2: task.start.heading_deg: must be in [-360, 360]"),
            std::string::npos)
      << run.err;
}

}  // namespace
}  // namespace centibug_test
