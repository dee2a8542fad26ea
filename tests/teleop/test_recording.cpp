// The trajectory streamed to its file (pcavr run: memory flat over a long run) is the same
// bytes as the trajectory kept in memory, and a run that does not finish leaves no file.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/files.hpp"
#include "teleop/loop.hpp"
#include "teleop/outputs.hpp"

namespace pcavr::teleop {
namespace {

std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("pcavr_test_recording_" + name);
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

TEST(Recording, StreamedTrajectoryIsByteIdenticalToTheKeptOne) {
  // 1.5 s: more rows than one flush piece (256 KiB is about 1,000 rows), so the file is
  // written in several pieces.
  const Scenario sc = load_scenario("config/scenarios/paper000_T2_env2.yaml", {"duration_s=1.5", "stop_when_done=false"});
  const RunResult kept = run_scenario(sc);
  const auto dir = fresh_dir("streamed");
  RunOptions opt;
  opt.trajectory_path = (dir / "trajectory.csv").string();
  const RunResult streamed = run_scenario(sc, opt);
  EXPECT_TRUE(streamed.trajectory.empty());
  EXPECT_EQ(streamed.trajectory_file, opt.trajectory_path);
  ASSERT_EQ(kept.trajectory.size(), 1500u);
  EXPECT_EQ(read_text_file(dir / "trajectory.csv"), trajectory_csv(kept));
  EXPECT_FALSE(std::filesystem::exists(dir / "trajectory.csv.partial"));
  // write_run_outputs leaves the streamed file as it is and adds metrics.json.
  write_run_outputs(dir, sc, streamed, false);
  EXPECT_EQ(read_text_file(dir / "trajectory.csv"), trajectory_csv(kept));
  EXPECT_EQ(read_text_file(dir / "metrics.json"), metrics_json(sc, kept).dump());
  std::filesystem::remove_all(dir);
}

TEST(Recording, ARunThatDoesNotFinishLeavesNoTrajectoryFile) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T2_env2.yaml", {"duration_s=1.5", "stop_when_done=false"});
  const auto dir = fresh_dir("unfinished");
  RunOptions opt;
  opt.trajectory_path = (dir / "trajectory.csv").string();
  {
    Loop loop = make_loop(sc, opt);
    for (int k = 0; k < 1200; ++k) step(loop.model, loop.state);  // past the first flush
    EXPECT_TRUE(std::filesystem::exists(dir / "trajectory.csv.partial"));
  }  // the loop is dropped without finish_run, as when a step throws
  EXPECT_FALSE(std::filesystem::exists(dir / "trajectory.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "trajectory.csv.partial"));
  std::filesystem::remove_all(dir);
}

TEST(Recording, AnUnwritableTrajectoryPathIsAnErrorNamingIt) {
  const Scenario sc = load_scenario("config/scenarios/paper000_T1_env2.yaml", {"duration_s=0.1"});
  RunOptions opt;
  opt.trajectory_path = "/nonexistent_dir_pcavr/trajectory.csv";
  try {
    run_scenario(sc, opt);
    FAIL() << "expected an error";
  } catch (const RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_pcavr/trajectory.csv"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pcavr::teleop
