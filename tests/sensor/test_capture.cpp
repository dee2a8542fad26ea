// `pcavr capture`: the TUM RGB-D layout and extras, readable back; bad output folders refused
// without leaving anything behind.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cloud/image_io.hpp"
#include "cloud/pcd_io.hpp"
#include "core/files.hpp"

namespace pcavr {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const std::string cmd = std::string(PCAVR_EXE) + " " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

std::vector<std::string> data_lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);)
    if (!l.empty() && l[0] != '#') out.push_back(l);
  return out;
}

TEST(Capture, WritesTheTumLayoutAndExtrasThatReadBack) {
  const fs::path out = fs::temp_directory_path() / ("pcavr_capture_test_" + std::to_string(::getpid()));
  fs::remove_all(out);
  ASSERT_EQ(run("capture scenes/workcell.xml --out " + out.string() + " --frames 2 --seed 4"), 0);
  const auto rgb = data_lines(out / "rgb.txt"), depth = data_lines(out / "depth.txt");
  const auto assoc = data_lines(out / "associations.txt"), gt = data_lines(out / "groundtruth.txt");
  ASSERT_EQ(rgb.size(), 2u);
  ASSERT_EQ(depth.size(), 2u);
  ASSERT_EQ(assoc.size(), 2u);
  ASSERT_EQ(gt.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    std::istringstream a(assoc[k]);
    std::string t1, f1, t2, f2;
    a >> t1 >> f1 >> t2 >> f2;
    EXPECT_EQ(rgb[k], t1 + " " + f1);
    EXPECT_EQ(depth[k], t2 + " " + f2);
    const cloud::RgbImage im = cloud::read_rgb_png((out / f1).string());
    const cloud::DepthImage d = cloud::read_depth_png((out / f2).string());
    EXPECT_EQ(im.width, 640);
    EXPECT_EQ(d.height, 480);
    const cloud::DepthImage dc = cloud::read_depth_png((out / "depth_clean" / (t1 + ".png")).string());
    EXPECT_EQ(dc.width, 640);
    EXPECT_EQ(cloud::read_label_png((out / "labels" / (t1 + ".png")).string()).width, 640);
    const cloud::PointCloud pc = cloud::read_pcd((out / "clouds" / (t1 + ".pcd")).string());
    EXPECT_GT(pc.size(), 10000u);
    EXPECT_TRUE(pc.has_labels());
    // Ground truth line: timestamp tx ty tz qx qy qz qw, the scene's camera position, unit quaternion.
    std::istringstream g(gt[k]);
    std::string ts;
    double tx, ty, tz, qx, qy, qz, qw;
    g >> ts >> tx >> ty >> tz >> qx >> qy >> qz >> qw;
    EXPECT_EQ(ts, t1);
    EXPECT_NEAR(tx, -0.05, 1e-6);
    EXPECT_NEAR(ty, -1.55, 1e-6);
    EXPECT_NEAR(tz, 0.62, 1e-6);
    EXPECT_NEAR(qx * qx + qy * qy + qz * qz + qw * qw, 1.0, 1e-5);
  }
  const std::string meta = read_text_file(out / "metadata.json");
  for (const char* key : {"\"seed\": 4", "\"registration_error\"", "\"mean_iou\"", "\"target_T3\"", "\"mujoco\""})
    EXPECT_NE(meta.find(key), std::string::npos) << key;
  const std::string cam = read_text_file(out / "camera.yaml");
  EXPECT_NE(cam.find("fx_px: 579.41"), std::string::npos);
  fs::remove_all(out);
}

TEST(Capture, RefusesANonEmptyOutputFolderWithExitCode2AndLeavesNothing) {
  const fs::path out = fs::temp_directory_path() / ("pcavr_capture_busy_" + std::to_string(::getpid()));
  fs::remove_all(out);
  fs::create_directories(out);
  std::ofstream(out / "keep.txt") << "x";
  EXPECT_EQ(run("capture scenes/workcell.xml --out " + out.string()), 2);
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator{}), 1);
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".partial"), std::string::npos);
  EXPECT_EQ(run("capture no_such_scene.xml --out " + (out / "x").string()), 2);
  EXPECT_EQ(run("capture scenes/workcell.xml"), 2);  // --out missing
  fs::remove_all(out);
}

}  // namespace
}  // namespace pcavr
