// `pcavr probe` end to end: outputs, their header, and exit code 2 without outputs on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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

// An organised capture in the camera's frame (VIEWPOINT identity): a wall at 0.8 m with a 6 cm
// hole in its reading (NaN points). The HIP is pushed through the hole: with the points alone the
// proxy passes behind the wall; with the seen free space it stays in front of the measured surface.
void write_organised_wall_with_hole(const fs::path& file) {
  const int W = 160, H = 120;
  const double f = 130, cx = (W - 1) / 2.0, cy = (H - 1) / 2.0;
  std::ofstream out(file);
  out << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " << W << "\nHEIGHT " << H
      << "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << W * H << "\nDATA ascii\n";
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const double x = (u - cx) / f * 0.8, y = (v - cy) / f * 0.8;
      if (std::abs(x) < 0.03 && std::abs(y) < 0.03) out << "nan nan nan\n";
      else out << x << ' ' << y << " 0.8\n";
    }
}

TEST(ProbeCommand, AnOrganisedCaptureForbidsWhatTheCameraDidNotSee) {
  ProbeDir d;
  write_organised_wall_with_hole(d.dir / "capture.pcd");
  std::ofstream(d.dir / "hip.csv") << "t,x,y,z\n0,0,0,0.6\n0.5,0,0,1.0\n";
  const std::string common = (d.dir / "capture.pcd").string() + " --path " + (d.dir / "hip.csv").string();
  ASSERT_EQ(run(common + " --out " + (d.dir / "seen").string()), 0);
  const std::string seen = read(d.dir / "seen" / "summary.json");
  EXPECT_NE(seen.find("\"seen_free_space\": \"points + depth map\""), std::string::npos) << seen;
  const std::string csv = read(d.dir / "seen" / "probe.csv");
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  double v[7];
  ASSERT_EQ(std::sscanf(last.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]), 7);
  EXPECT_LT(v[6], 0.8 - 0.005);  // the proxy's z: in front of the wall, at the hole's rim
  EXPECT_NE(seen.find("\"max_penetration_m\": 0,"), std::string::npos) << seen;
  const std::size_t at = seen.find("\"max_behind_measured_m\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_LE(std::stod(seen.substr(at + 24)), 0.0);
  // The points alone (the papers' preset has no seen free space): the proxy passes through the hole.
  ASSERT_EQ(run(common + " --out " + (d.dir / "off").string() + " --config config/haptics_paper.yaml"), 0);
  const std::string off_csv = read(d.dir / "off" / "probe.csv");
  const std::string off_last = off_csv.substr(off_csv.rfind('\n', off_csv.size() - 2) + 1);
  ASSERT_EQ(std::sscanf(off_last.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6]), 7);
  EXPECT_GT(v[6], 0.9);
}

TEST(ProbeCommand, AnUnorganisedCloudGetsThePointConstraintAndSaysSo) {
  ProbeDir d;
  auto c = testing::plane_cloud(0.003, 0.1, 0.0, 0);
  cloud::write_pcd((d.dir / "cloud.pcd").string(), c);
  std::ofstream(d.dir / "hip.csv") << "t,x,y,z\n0,0,0,0.05\n0.1,0,0,0.02\n";
  ASSERT_EQ(run((d.dir / "cloud.pcd").string() + " --path " + (d.dir / "hip.csv").string() + " --out " + (d.dir / "out").string()), 0);
  const std::string summary = read(d.dir / "out" / "summary.json");
  EXPECT_NE(summary.find("\"seen_free_space\": \"points (no depth map: the cloud is not organised (HEIGHT 1))\""), std::string::npos)
      << summary;
  EXPECT_EQ(summary.find("max_behind_measured_m"), std::string::npos);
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
