/// \file
/// Crash safety and resume of `pantosim sweep --out DIR` (docs/robustness.md): a sweep killed
/// with SIGKILL part-way leaves only whole point files and no sweep.csv/sweep.json; rerun with
/// --resume it runs only the missing points, and its files equal those of a sweep that ran
/// straight through, byte for byte.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_process.hpp"
#include "support/source_tree.hpp"

namespace {

using namespace pantosim::test;

class Resume : public CliFixture {
 protected:
  /// Start `pantosim ARGS...` as a child process in the work directory (output to files).
  pid_t start(const std::vector<std::string>& args) const {
    const std::string out = (root_ / "child.out").string(), err = (root_ / "child.err").string();
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(work_.c_str()) != 0) ::_exit(127);
      const int o = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      std::vector<char*> argv;
      argv.push_back(const_cast<char*>(PANTOSIM_CLI));
      for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(PANTOSIM_CLI, argv.data());
      ::_exit(127);
    }
    return pid;
  }

  /// Whole point files in DIR/points (hidden temporary files are not results).
  std::vector<fs::path> point_files(const fs::path& dir) const {
    std::vector<fs::path> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir / "points", ec)) {
      if (e.path().filename().string().front() != '.') files.push_back(e.path());
    }
    std::sort(files.begin(), files.end());
    return files;
  }
};

// 40 points run one at a time; each a few tens of milliseconds at the finer step.
const std::vector<std::string> kSweepArgs = {
    "sweep", kProto1,  "--vary", "run.speed_kmh=150:228:2", "--set", "run.time_step_s=5e-4",
    "-j1",   "--quiet"};

TEST_F(Resume, AKilledSweepResumesToTheSameFiles) {
  constexpr int kPoints = 40;
  std::vector<std::string> args = kSweepArgs;
  args.insert(args.end(), {"--out", "killed"});
  const pid_t child = start(args);
  ASSERT_GT(child, 0);
  // Kill it once a few points are stored (and well before the end).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (point_files(work_ / "killed").size() < 5 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep ended before it was killed; make it longer";

  // Only whole results: every point file parses, and there is no sweep.csv or sweep.json.
  const std::vector<fs::path> done = point_files(work_ / "killed");
  ASSERT_GE(done.size(), 5u);
  ASSERT_LT(done.size(), static_cast<std::size_t>(kPoints));
  for (const fs::path& f : done) {
    nlohmann::json point;
    EXPECT_NO_THROW(point = nlohmann::json::parse(read_text(f))) << f;
    EXPECT_TRUE(point.contains("fingerprint")) << f;
  }
  EXPECT_FALSE(fs::exists(work_ / "killed" / "sweep.csv"));
  EXPECT_FALSE(fs::exists(work_ / "killed" / "sweep.json"));
  std::map<std::string, fs::file_time_type> written;
  for (const fs::path& f : done) written[f.filename().string()] = fs::last_write_time(f);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // distinct mtimes if rewritten

  // Resume: only the missing points run.
  std::string resume = "sweep " + shell_quote(kProto1) +
                       " --vary run.speed_kmh=150:228:2 --set run.time_step_s=5e-4 -j1"
                       " --out killed --resume";
  const CliOutput resumed = pantosim(resume);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find(fmt::format("resuming: {} of {} points already done, {} to run",
                                         done.size(), kPoints, kPoints - done.size())),
            std::string::npos)
      << resumed.err;
  for (const auto& [name, time] : written) {
    EXPECT_EQ(fs::last_write_time(work_ / "killed" / "points" / name), time) << name << " rerun";
  }

  // The same files as a sweep that ran straight through, no temporary file left.
  const CliOutput straight = pantosim("sweep " + shell_quote(kProto1) +
                                      " --vary run.speed_kmh=150:228:2 --set run.time_step_s=5e-4"
                                      " -j2 --quiet --out straight");
  ASSERT_EQ(straight.exit_code, 0) << straight.err;
  const auto a = tree_contents(work_ / "killed");
  EXPECT_EQ(a.size(), 2u + kPoints);
  EXPECT_EQ(a, tree_contents(work_ / "straight"));
  EXPECT_EQ(read_text(work_ / "killed" / "sweep.csv"), read_text(work_ / "straight" / "sweep.csv"));
  EXPECT_EQ(read_text(work_ / "killed" / "sweep.json"),
            read_text(work_ / "straight" / "sweep.json"));
}

TEST_F(Resume, AChangedCaseOrGridIsNotMixedIn) {
  const std::string base = "sweep " + shell_quote(kProto1) + " --vary run.speed_kmh=150,200";
  ASSERT_EQ(pantosim(base + " --quiet --out out").exit_code, 0);
  // The same grid and case: nothing to run.
  CliOutput o = pantosim(base + " --out out --resume");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("resuming: 2 of 2 points already done, 0 to run"), std::string::npos)
      << o.err;
  // Another case (a --set changes the resolved case): every point runs again.
  o = pantosim(base + " --set pantographs[0].static_uplift_n=100 --out out --resume");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("resuming: 0 of 2 points already done, 2 to run"), std::string::npos)
      << o.err;
  // Another grid: only the point with the same overrides at the same index is kept.
  o = pantosim("sweep " + shell_quote(kProto1) +
               " --set pantographs[0].static_uplift_n=100 --vary run.speed_kmh=150,175"
               " --out out --resume");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("resuming: 1 of 2 points already done, 1 to run"), std::string::npos)
      << o.err;
  // A corrupt point file is run again, not trusted.
  std::ofstream(work_ / "out" / "points" / "0000.json") << "{\"index\": 0, \"fingerp";
  o = pantosim("sweep " + shell_quote(kProto1) +
               " --set pantographs[0].static_uplift_n=100 --vary run.speed_kmh=150,175"
               " --out out --resume");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find("resuming: 1 of 2 points already done, 1 to run"), std::string::npos)
      << o.err;
}

}  // namespace
