#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app/cli_runner.hpp"

namespace pcavr::test {
namespace {

std::string out_dir(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("pcavr_cli_" + std::to_string(::getpid()) + "_" + name)).string();
}

TEST(RunCli, WritesMetricsTrajectoryAndASummary) {
  const std::string dir = out_dir("run");
  const CliResult r = run_pcavr("run config/scenarios/paper000_T1_env2.yaml --no-plots --out " + dir);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("Reached the target"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/metrics.json"));
  std::ifstream traj(dir + "/trajectory.csv");
  std::string header;
  std::getline(traj, header);
  EXPECT_EQ(header.rfind("t,hip_x,hip_y,hip_z,proxy_x", 0), 0u) << header;
  std::filesystem::remove_all(dir);
}

TEST(RunCli, SigtermMidRunExitsWith130AndLeavesNoHalfWrittenFile) {
  const std::string dir = out_dir("sigterm");
  std::filesystem::remove_all(dir);
  const std::string exe = PCAVR_EXE;
  std::vector<std::string> args = {exe, "run", "config/scenarios/paper000_T2_env2.yaml", "--no-plots", "--out", dir,
                                   "--set", "duration_s=60", "--set", "stop_when_done=false"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  // Wait until the trajectory is being streamed (its first piece is on disk), then stop it.
  const auto partial = std::filesystem::path(dir) / "trajectory.csv.partial";
  const auto t0 = std::chrono::steady_clock::now();
  while (!(std::filesystem::exists(partial) && std::filesystem::file_size(partial) > 0) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(partial)) << "the run never started streaming";
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by a signal, not by the handler";
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_FALSE(std::filesystem::exists(partial));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir) / "trajectory.csv"));
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::path(dir) / "metrics.json"));
  std::filesystem::remove_all(dir);
}

TEST(RunCli, BadScenarioFilesExitWith2NamingFileLineAndKey) {
  const std::string dir = out_dir("bad");
  struct Case {
    const char* file;
    const char* expect;
  } cases[] = {
      {"tests/teleop/data/unknown_key.yaml", "unknown_key.yaml:5"},
      {"tests/teleop/data/wrong_type.yaml", "duration_s"},
      {"tests/teleop/data/missing_scene.yaml", "scenes/no_such_scene.xml"},
      {"tests/teleop/data/unknown_target.yaml", "target_T9"},
      {"tests/teleop/data/no_such_file.yaml", "no_such_file.yaml"},
  };
  for (const auto& c : cases) {
    const CliResult r = run_pcavr(std::string("run ") + c.file + " --no-plots --out " + dir);
    EXPECT_EQ(r.exit_code, 2) << c.file << ": " << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.file << ": " << r.out;
  }
  std::filesystem::remove_all(dir);
}

TEST(CheckCli, FailingExpectationExitsWith1AndWritesJunit) {
  const std::string junit = out_dir("junit.xml");
  const CliResult r = run_pcavr("check tests/teleop/data/failing_expectation.yaml --junit " + junit);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("FAIL failing_expectation"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 passed, 1 failed"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(junit));
  std::filesystem::remove(junit);
}

TEST(RunCli, SetOverridesScenarioKeys) {
  const std::string dir = out_dir("set");
  const CliResult r = run_pcavr("run config/scenarios/paper000_T1_env2.yaml --no-plots --set environment=I --out " + dir);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("environment I"), std::string::npos) << r.out;
  const CliResult bad = run_pcavr("run config/scenarios/paper000_T1_env2.yaml --no-plots --set environment=III --out " + dir);
  EXPECT_EQ(bad.exit_code, 2);
  std::filesystem::remove_all(dir);
}

TEST(RunCli, VideoIsRenderedHeadlessAndBadNamesAreRejected) {
  const std::string dir = out_dir("video");
  const CliResult r = run_pcavr("run config/scenarios/paper000_T1_env2.yaml --no-plots --set duration_s=0.5 --set "
                                "stop_when_done=false --out " + dir + " --video " + dir + "/run.mp4");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  ASSERT_TRUE(std::filesystem::exists(dir + "/run.mp4")) << r.out;
  EXPECT_GT(std::filesystem::file_size(dir + "/run.mp4"), 10000u);
  EXPECT_FALSE(std::filesystem::exists(dir + "/.run.partial.mp4"));
  const CliResult bad = run_pcavr("run config/scenarios/paper000_T1_env2.yaml --no-plots --out " + dir + " --video " + dir + "/run.avi");
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pcavr::test
