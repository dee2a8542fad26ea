// pcavr dataset on the command line: three shards merged equal a single run byte for byte; a run
// killed part-way resumes with every episode exactly once; a folder of another dataset and bad
// specs exit 2 naming the folder, file and key; info and replay; the Python reader holds a file
// to the documented layout (with camera frames: depth back-projected onto the stored cloud).
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "app/cli_runner.hpp"

namespace pcavr::test {
namespace {

namespace fs = std::filesystem;

std::string out_dir(const std::string& name) {
  const auto d = fs::temp_directory_path() / ("pcavr_dataset_cli_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d.string();
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file below `dir` (relative path -> content).
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) t[fs::relative(e.path(), dir).string()] = bytes(e.path());
  return t;
}

const std::string kSpec = "config/dataset/example.yaml --episodes 10 --set tasks.reach.duration_s=1.5 --set tasks.free.duration_s=1.5";

TEST(DatasetCli, ThreeShardsMergedEqualASingleRunByteForByte) {
  const std::string one = out_dir("single");
  CliResult r = run_pcavr("dataset " + kSpec + " --out " + one + " --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("10 of 10 complete"), std::string::npos) << r.out;
  std::string merge_args;
  for (int k = 1; k <= 3; ++k) {
    const std::string d = out_dir("shard" + std::to_string(k));
    r = run_pcavr("dataset " + kSpec + " --out " + d + " --jobs 1 --quiet --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find((k == 1 ? "4" : "3") + std::string(" of 10 episodes selected")), std::string::npos) << r.out;
    merge_args += " " + d;
  }
  const std::string merged = out_dir("merged");
  r = run_pcavr("dataset merge" + merge_args + " --out " + merged);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const auto a = tree(one), b = tree(merged);
  ASSERT_EQ(a.size(), 13u);  // dataset.yaml, dataset.hdf5, summary.json, 10 episodes
  EXPECT_TRUE(a == b);
  for (const auto& [name, content] : a) EXPECT_TRUE(b.count(name) && b.at(name) == content) << name;

  r = run_pcavr("dataset info " + one + "/dataset.hdf5");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("10 episode(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obs/wrist_force_N"), std::string::npos) << r.out;
  // Every episode replays in MuJoCo from its states: tool pose within 1e-9 m, contact and wrist
  // force within 1e-6 N (the command's default tolerances, stated on its PASS line).
  for (int i = 0; i < 10; ++i) {
    r = run_pcavr("dataset replay " + one + "/dataset.hdf5 --demo " + std::to_string(i));
    EXPECT_EQ(r.exit_code, 0) << r.out;
    EXPECT_NE(r.out.find("PASS (tolerances 1e-09 m, 1e-06 N)"), std::string::npos) << r.out;
  }
  r = run_pcavr("dataset replay " + one + "/dataset.hdf5 --demo 12");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  const std::string py = "/usr/bin/python3 " + std::string(PCAVR_SOURCE_DIR) + "/scripts/dataset_reader.py " + one +
                         "/dataset.hdf5 --demo 2 --check 2>&1";
  EXPECT_EQ(std::system(py.c_str()), 0) << py;
  for (const auto& d : {one, merged}) fs::remove_all(d);
  for (int k = 1; k <= 3; ++k) fs::remove_all(out_dir("shard" + std::to_string(k)));
}

TEST(DatasetCli, PressEpisodesPassTheReaderAndReplay) {
  const std::string d = out_dir("press");
  CliResult r = run_pcavr("dataset config/dataset/press.yaml --episodes 2 --set tasks.press.duration_s=2 --out " + d + " --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("2 of 2 complete"), std::string::npos) << r.out;
  r = run_pcavr("dataset info " + d + "/dataset.hdf5");
  EXPECT_NE(r.out.find("obs/press_stiffness_hat_N_per_m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("press  plate"), std::string::npos) << r.out;
  for (int i = 0; i < 2; ++i) {
    r = run_pcavr("dataset replay " + d + "/dataset.hdf5 --demo " + std::to_string(i));
    EXPECT_EQ(r.exit_code, 0) << r.out;
  }
  const std::string py = "/usr/bin/python3 " + std::string(PCAVR_SOURCE_DIR) + "/scripts/dataset_reader.py " + d +
                         "/dataset.hdf5 --demo 1 --check 2>&1";
  EXPECT_EQ(std::system(py.c_str()), 0) << py;
  fs::remove_all(d);
}

TEST(DatasetCli, AKilledRunResumesWithEveryEpisodeExactlyOnce) {
  const std::string full = out_dir("full"), killed = out_dir("killed");
  const std::string kSpec = "config/dataset/example.yaml --episodes 10 --set tasks.reach.duration_s=1.5 --set tasks.free.duration_s=1.5";
  CliResult r = run_pcavr("dataset " + kSpec + " --out " + full + " --jobs 1 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // Start, kill while episodes are being written, restart.
  const std::string cmd = std::string(PCAVR_EXE) + " dataset " + kSpec + " --out " + killed + " --jobs 2 --quiet > /dev/null 2>&1 & echo $!";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  long pid = 0;
  ASSERT_EQ(std::fscanf(p, "%ld", &pid), 1);
  pclose(p);
  for (int i = 0; i < 200 && !fs::exists(fs::path(killed) / "episodes" / "demo_000001.hdf5"); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(static_cast<pid_t>(pid), SIGKILL);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_FALSE(fs::exists(fs::path(killed) / "summary.json"));
  r = run_pcavr("dataset " + kSpec + " --out " + killed + " --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("already done"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("10 of 10 complete"), std::string::npos) << r.out;
  EXPECT_TRUE(tree(full) == tree(killed));  // every episode once, nothing half-written left
  fs::remove_all(full);
  fs::remove_all(killed);
}

TEST(DatasetCli, AFolderOfAnotherDatasetIsRefused) {
  const std::string d = out_dir("other");
  CliResult r = run_pcavr("dataset config/dataset/example.yaml --episodes 1 --set tasks.reach.duration_s=0.3 --out " + d + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = run_pcavr("dataset config/dataset/example.yaml --episodes 1 --set tasks.reach.duration_s=0.4 --out " + d + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find(d + ": holds another dataset"), std::string::npos) << r.out;
  const std::string busy = out_dir("busy");
  fs::create_directories(busy);
  std::ofstream(fs::path(busy) / "notes.txt") << "mine\n";
  r = run_pcavr("dataset config/dataset/example.yaml --episodes 1 --out " + busy + " --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("not empty"), std::string::npos) << r.out;
  fs::remove_all(d);
  fs::remove_all(busy);
}

TEST(DatasetCli, BadSpecsExitTwoNamingFileAndKey) {
  const std::string d = out_dir("bad");
  CliResult r = run_pcavr("dataset config/dataset/example.yaml --out " + d + " --set randomize.obstacle_offset_m.min=0.1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("example.yaml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("obstacle_offset_m"), std::string::npos) << r.out;
  r = run_pcavr("dataset config/dataset/example.yaml --out " + d + " --set randomize.sky_colour=1");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("sky_colour"), std::string::npos) << r.out;
  r = run_pcavr("dataset config/dataset/example.yaml --out " + d + " --set operators.replay_dir=/nonexistent/recordings");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("operators.replay_dir"), std::string::npos) << r.out;
  r = run_pcavr("dataset config/dataset/example.yaml --out " + d + " --set set.operator.sped=3");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("sped"), std::string::npos) << r.out;
  r = run_pcavr("dataset config/dataset/example.yaml --out " + d + " --set scenario=config/scenarios/none.yaml");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_NE(r.out.find("none.yaml"), std::string::npos) << r.out;
  r = run_pcavr("dataset config/dataset/example.yaml --out " + d + " --shard 4/3");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  r = run_pcavr("dataset info /nonexistent.hdf5");
  EXPECT_EQ(r.exit_code, 2) << r.out;
  EXPECT_FALSE(fs::exists(d));
}

TEST(DatasetCli, RecordedHipPathsAreReplayedAsOperators) {
  const std::string hips = out_dir("hips"), d = out_dir("replayed");
  fs::create_directories(hips);
  {
    std::ofstream csv(fs::path(hips) / "straight.csv");
    csv << "t,x,y,z\n";
    for (int k = 0; k <= 20; ++k) csv << 0.05 * k << "," << 0.15 + 0.005 * k << "," << -0.35 - 0.005 * k << "," << 0.10 - 0.004 * k << "\n";
  }
  CliResult r = run_pcavr("dataset config/dataset/example.yaml --episodes 1 --set tasks.reach.duration_s=1.2 --set operators.replay_dir=" +
                          hips + " --out " + d + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  r = run_pcavr("dataset info " + d + "/dataset.hdf5");
  EXPECT_NE(r.out.find("replay"), std::string::npos) << r.out;
  const std::string py = "/usr/bin/python3 -c \"import h5py, numpy as np; g = h5py.File('" + d +
                         "/dataset.hdf5')['data/demo_0']; t = g['states'][:, 0]; h = g['obs/hip_pos_m'][:]; "
                         "k = np.searchsorted(t, 0.5); assert abs(h[k, 0] - (0.15 + 0.05)) < 2e-3, h[k]; "
                         "assert abs(h[k, 2] - (0.10 - 0.04)) < 2e-3, h[k]\"";
  EXPECT_EQ(std::system(py.c_str()), 0) << py;
  fs::remove_all(hips);
  fs::remove_all(d);
}

TEST(DatasetCli, CameraEpisodeHasFramesPreviewAndPassesTheReader) {
  const std::string d = out_dir("camera");
  CliResult r = run_pcavr("dataset config/dataset/example.yaml --episodes 1 --set tasks.reach.duration_s=0.6 --set record.camera.enabled=true "
                          "--set record.camera.rate_hz=10 --set record.camera.preview_mp4=true --layout tum --out " + d + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const fs::path tum = fs::path(d) / "tum" / "demo_0";
  for (const char* f : {"rgb.txt", "depth.txt", "associations.txt", "groundtruth.txt", "camera.yaml", "rgb/0.000000.png",
                        "depth/0.500000.png", "labels/0.000000.png", "clouds/0.000000.pcd"})
    EXPECT_TRUE(fs::exists(tum / f)) << f;
  EXPECT_TRUE(fs::file_size(fs::path(d) / "previews" / "demo_000000.mp4") > 1000);
  const std::string py = "/usr/bin/python3 " + std::string(PCAVR_SOURCE_DIR) + "/scripts/dataset_reader.py " + d +
                         "/episodes/demo_000000.hdf5 --check 2>&1";
  EXPECT_EQ(std::system(py.c_str()), 0) << py;
  r = run_pcavr("dataset info " + d + "/dataset.hdf5");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  fs::remove_all(d);
}

}  // namespace
}  // namespace pcavr::test
