// Replays every input kept from fuzzing (tests/data/fuzz-regressions/<target>/*) and every
// seed of the fuzz corpora (fuzz/corpus/<target>/*) through the fuzz targets' own code paths
// (fuzz/fuzz_entry.h) in the normal build: an input may be accepted or rejected with an
// InputError, nothing else (docs/fuzzing.md). Each input runs in a child process, so a
// crash or a hang (> 10 s; CENTIBUG_FUZZ_REPLAY_TIMEOUT overrides) fails that input alone
// and names it.
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "../fuzz/fuzz_entry.h"

namespace centibug {
namespace {

namespace fs = std::filesystem;

std::string ReadBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<fs::path> FilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code error;
  if (!fs::is_directory(dir, error)) return files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().filename().string().rfind('.', 0) != 0 &&
        entry.path().filename() != "README.md") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

double TimeoutSeconds() {
  if (const char* text = std::getenv("CENTIBUG_FUZZ_REPLAY_TIMEOUT")) {
    const double value = std::atof(text);
    if (value > 0.0) return value;
  }
  return 10.0;
}

/// Runs one input in a child process; "" when it was accepted or rejected with an InputError,
/// else what happened (the escaping exception, the signal that killed it, or the hang).
std::string ReplayIsolated(fuzz::InputFunction run, const std::string& bytes) {
  static_cast<void>(fuzz::Scratch());  // created once here, shared with every child
  int fds[2];
  if (pipe(fds) != 0) return std::string("pipe failed: ") + std::strerror(errno);
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return std::string("fork failed: ") + std::strerror(errno);
  if (pid == 0) {
    close(fds[0]);
    std::string verdict = fuzz::Verdict(run, bytes);
    if (verdict.size() > 2000) verdict.resize(2000);
    std::size_t written = 0;
    while (written < verdict.size()) {
      const ssize_t n = write(fds[1], verdict.data() + written, verdict.size() - written);
      if (n <= 0) break;
      written += static_cast<std::size_t>(n);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(TimeoutSeconds());
  std::string verdict;
  bool open = true;
  int status = 0;
  bool exited = false;
  while (!exited) {
    if (open) {
      pollfd poll_fd{fds[0], POLLIN, 0};
      if (poll(&poll_fd, 1, 20) > 0) {
        char buffer[512];
        const ssize_t n = read(fds[0], buffer, sizeof buffer);
        if (n > 0) {
          verdict.append(buffer, static_cast<std::size_t>(n));
        } else {
          open = false;
        }
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    exited = waitpid(pid, &status, WNOHANG) == pid;
    if (!exited && std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      close(fds[0]);
      char limit[32];
      std::snprintf(limit, sizeof limit, "%g", TimeoutSeconds());
      return std::string("hang: still running after ") + limit + " s (killed)";
    }
  }
  while (open) {
    char buffer[512];
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    verdict.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (WIFSIGNALED(status)) {
    return "crash: killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return "crash: exit status " + std::to_string(WEXITSTATUS(status)) +
           " (a sanitizer report is on stderr)";
  }
  return verdict;
}

class FuzzReplay : public ::testing::TestWithParam<std::string> {};

TEST_P(FuzzReplay, EveryKeptInputIsAcceptedOrRejectedWithInputError) {
  const fuzz::TargetInfo* target = fuzz::FindTarget(GetParam());
  ASSERT_NE(target, nullptr);
  const fs::path source(CENTIBUG_SOURCE_DIR);
  int replayed = 0;
  for (const fs::path& dir :
       {source / "tests/data/fuzz-regressions" / GetParam(), source / "fuzz/corpus" / GetParam()}) {
    for (const fs::path& file : FilesIn(dir)) {
      const std::string verdict = ReplayIsolated(target->run, ReadBytes(file));
      EXPECT_EQ(verdict, "") << GetParam() << ": " << file.string();
      ++replayed;
    }
  }
  // Every target has seeds: an empty folder would make this test pass vacuously.
  EXPECT_GT(replayed, 0) << "no inputs for " << GetParam();
}

std::vector<std::string> TargetNames() {
  std::vector<std::string> names;
  for (const fuzz::TargetInfo& target : fuzz::Targets()) names.emplace_back(target.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, ::testing::ValuesIn(TargetNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                           return param.param;
                         });

// Every folder under tests/data/fuzz-regressions is a target's: a misnamed folder would
// never be replayed.
TEST(FuzzRegressions, FoldersNameTargets) {
  const fs::path root = fs::path(CENTIBUG_SOURCE_DIR) / "tests/data/fuzz-regressions";
  std::error_code error;
  if (!fs::is_directory(root, error)) GTEST_SKIP() << "no regressions kept yet";
  for (const fs::directory_entry& entry : fs::directory_iterator(root)) {
    if (!entry.is_directory()) continue;
    EXPECT_NE(fuzz::FindTarget(entry.path().filename().string()), nullptr)
        << entry.path().string() << " is not a fuzz target (see fuzz/fuzz_entry.h)";
  }
}

// The harness itself: a good seed of each target goes all the way through (no exception at
// all), so the fixtures (fuzz/data, base folders) still match what the readers expect and
// the fuzzers do not spend their time on "file not found".
TEST(FuzzHarness, GoodSeedsAreAccepted) {
  const fs::path corpus = fs::path(CENTIBUG_SOURCE_DIR) / "fuzz/corpus";
  const std::vector<std::pair<std::string, std::string>> seeds = {
      {"scenario", "open_field.yaml"},
      {"scenario", "movingai_random.yaml"},
      {"scenario", "crowd_eth.yaml"},
      {"scenario", "ros_map.yaml"},
      {"scenario", "every_motion.yaml"},
      {"suite", "small.yaml"},
      {"suite", "quick.yaml"},
      {"ros_map", "map.yaml"},
      {"pgm", "synthetic_p5.pgm"},
      {"pgm", "small_p2.pgm"},
      {"movingai_map", "room-32-32-4.map"},
      {"movingai_scen", "room-32-32-4-random-1.scen"},
      {"eth_tracks", "synthetic_head.txt"},
      {"runs_csv", "runs.csv"},
      {"simulate", "figure12.yaml"},
      {"simulate", "every_motion.yaml"},
  };
  for (const auto& [target_name, file] : seeds) {
    const fuzz::TargetInfo* target = fuzz::FindTarget(target_name);
    ASSERT_NE(target, nullptr) << target_name;
    const std::string bytes = ReadBytes(corpus / target_name / file);
    ASSERT_FALSE(bytes.empty()) << target_name << "/" << file;
    try {
      target->run(bytes);
    } catch (const std::exception& e) {
      ADD_FAILURE() << target_name << "/" << file << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace centibug
