// `pcavr probe` end to end: outputs, their header, and exit code 2 without outputs on bad input.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cloud/pcd_io.hpp"
#include "haptics/procedural_cloud.hpp"

namespace pcavr::haptics {
namespace {

namespace fs = std::filesystem;

struct ProbeDir {
  fs::path dir = fs::temp_directory_path() / ("pcavr_probe_test_" + std::to_string(::getpid()));
  ProbeDir() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~ProbeDir() { fs::remove_all(dir); }
};

int run(const std::string& args) {
  const std::string cmd = std::string(PCAVR_EXECUTABLE) + " probe " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ProbeCommand, WritesPerTickCsvAndSummaryWithoutPenetration) {
  ProbeDir d;
  auto c = testing::merge({testing::plane_cloud(0.003, 0.1, 0.0, 0), testing::box_cloud(Vec3(0.02, -0.03, 0), Vec3(0.08, 0.03, 0.06), 0.003, 1)});
  cloud::write_pcd((d.dir / "cloud.pcd").string(), c);
  std::ofstream(d.dir / "hip.csv") << "t,x,y,z\n0,-0.05,0,0.05\n0.2,-0.05,0,-0.01\n0.4,0.05,0,-0.01\n0.5,0.05,0,0.1\n";
  const fs::path out = d.dir / "out";
  ASSERT_EQ(run((d.dir / "cloud.pcd").string() + " --path " + (d.dir / "hip.csv").string() + " --out " + out.string() +
                " --target 0.09,0.05,0.01"),
            0);
  const std::string csv = read(out / "probe.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,hip_x,hip_y,hip_z,proxy_x,proxy_y,proxy_z,f_regional_x,f_regional_y,f_regional_z,"
            "f_attractive_x,f_attractive_y,f_attractive_z,f_repulsive_x,f_repulsive_y,f_repulsive_z,"
            "f_total_x,f_total_y,f_total_z");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 501);  // header + 0.5 s at 1 kHz
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"ticks\": 501"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"max_penetration_m\": 0,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"tick_p99_us\""), std::string::npos);
  EXPECT_NE(summary.find("\"obstacle_clusters\": 1"), std::string::npos);  // label 0 is the table
  // Same inputs: the per-tick CSV is byte-identical (the summary holds timings).
  const fs::path out2 = d.dir / "out2";
  ASSERT_EQ(run((d.dir / "cloud.pcd").string() + " --path " + (d.dir / "hip.csv").string() + " --out " + out2.string() +
                " --target 0.09,0.05,0.01"),
            0);
  EXPECT_EQ(read(out2 / "probe.csv"), csv);
}

TEST(ProbeCommand, BadInputExitsWithTwoAndWritesNothing) {
  ProbeDir d;
  auto plain = testing::plane_cloud(0.003, 0.05);
  plain.label.clear();  // x y z only
  cloud::write_pcd((d.dir / "cloud.pcd").string(), plain);
  std::ofstream(d.dir / "hip.csv") << "t,x,y,z\n0,0,0,0.05\n1,0,0,0.0\n";
  std::ofstream(d.dir / "back.csv") << "t,x,y,z\n0,0,0,0.05\n0,0,0,0.0\n";
  std::ofstream(d.dir / "bad.yaml") << "regional:\n  stiffnes_N_per_m: 5\n";
  const std::string cloud = (d.dir / "cloud.pcd").string(), hip = (d.dir / "hip.csv").string();
  const fs::path out = d.dir / "out";
  EXPECT_EQ(run((d.dir / "missing.pcd").string() + " --path " + hip + " --out " + out.string()), 2);
  EXPECT_EQ(run(cloud + " --path " + (d.dir / "missing.csv").string() + " --out " + out.string()), 2);
  EXPECT_EQ(run(cloud + " --path " + (d.dir / "back.csv").string() + " --out " + out.string()), 2);
  EXPECT_EQ(run(cloud + " --path " + hip + " --out " + out.string() + " --config " + (d.dir / "bad.yaml").string()), 2);
  EXPECT_EQ(run(cloud + " --path " + hip + " --out " + out.string() + " --target 1,2"), 2);
  EXPECT_EQ(run(cloud + " --path " + hip + " --out " + out.string() + " --target-label 3"), 2);  // no labels
  EXPECT_EQ(run(cloud + " --out " + out.string()), 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace pcavr::haptics
