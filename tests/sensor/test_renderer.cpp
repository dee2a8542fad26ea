// Offscreen renderer: depth against mj_ray, intrinsics from fovy, segmentation ids, camera pose.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>

#include <algorithm>
#include <memory>
#include <string>
#include <fstream>
#include <filesystem>
#include <random>
#include <set>
#include <vector>

#include "cloud/marker_registration.hpp"
#include "core/error.hpp"
#include "sensor/ground_truth.hpp"
#include "sensor/model_textures.hpp"
#include "sensor/renderer.hpp"
#include "sim/world.hpp"

namespace pcavr::sensor {
namespace {

class WorkcellRender : public ::testing::Test {
 protected:
  void SetUp() override {
    world_ = std::make_unique<sim::World>(sim::World::load("scenes/workcell.xml"));
    world_->reset();
    mj_forward(world_->model(), world_->data());
    renderer_ = std::make_unique<OffscreenRenderer>(world_->model(), "kinect", 640, 480);
    renderer_->render(world_->model(), world_->data(), frame_);
  }
  std::unique_ptr<sim::World> world_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  RenderedFrame frame_;
};

TEST_F(WorkcellRender, IntrinsicsFollowFovyAndResolution) {
  const auto& K = renderer_->intrinsics();
  const double fovy = world_->model()->cam_fovy[renderer_->camera_id()] * M_PI / 180;
  EXPECT_NEAR(K.fy_px, 240.0 / std::tan(fovy / 2), 1e-9);
  EXPECT_NEAR(K.fx_px, K.fy_px, 1e-12);
  EXPECT_DOUBLE_EQ(K.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(K.cy_px, 239.5);
  EXPECT_NEAR(K.fy_px, 579.4, 0.1);  // the scene's fovy 45 deg gives the Kinect's ~580 px
}

TEST_F(WorkcellRender, CleanDepthMatchesMjRayWithin1mmAt1To2m) {
  const auto& K = renderer_->intrinsics();
  const Iso3 T = camera_pose_base(world_->model(), world_->data(), renderer_->camera_id());
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};  // the renderer's default visible groups
  int n = 0;
  double max_err = 0;
  for (int v = 5; v < 475; v += 10)
    for (int u = 5; u < 635; u += 10) {
      const float z = frame_.depth.at(u, v);
      if (z < 1.0 || z > 2.0) continue;
      // Skip pixels at depth edges, where the pixel's ray and its footprint disagree.
      bool flat = true;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) flat &= std::abs(frame_.depth.at(u + du, v + dv) - z) < 0.005;
      if (!flat) continue;
      const Vec3 dir_cam((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1.0);
      const Vec3 dir = T.linear() * dir_cam.normalized();
      int geom = -1;
      const double dist = mj_ray(world_->model(), world_->data(), T.translation().data(), dir.data(), groups, 1, -1, &geom);
      ASSERT_GT(dist, 0) << u << "," << v;
      const double z_ray = dist / dir_cam.norm();
      max_err = std::max(max_err, std::abs(z_ray - z));
      EXPECT_NEAR(z, z_ray, 1e-3) << "pixel " << u << "," << v;
      ++n;
    }
  EXPECT_GT(n, 1000);
  RecordProperty("max_error_mm", std::to_string(1e3 * max_err));
}

TEST_F(WorkcellRender, SegmentationIdsNameTheGeomSeenAtThePixel) {
  cloud::LabelImage geom;
  renderer_->render_segmentation(world_->model(), world_->data(), geom);
  const mjModel* m = world_->model();
  const auto& K = renderer_->intrinsics();
  const Iso3 T = camera_pose_base(m, world_->data(), renderer_->camera_id());
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};
  int n = 0, agree = 0;
  for (int v = 4; v < 480; v += 16)
    for (int u = 4; u < 640; u += 16) {
      const Vec3 dir_cam((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1.0);
      const Vec3 dir = T.linear() * dir_cam.normalized();
      int g = -1;
      mj_ray(m, world_->data(), T.translation().data(), dir.data(), groups, 1, -1, &g);
      const int id = geom.id[static_cast<std::size_t>(v) * 640 + u];
      // The marker's textured face and its plate are coplanar: either is right.
      const bool marker = g >= 0 && id >= 0 && m->geom_bodyid[g] == m->geom_bodyid[id];
      ++n;
      agree += (id == g) || marker;
    }
  EXPECT_GE(agree, n - 10) << agree << " of " << n;  // a few edge pixels may differ
  // Every body of interest is seen.
  const cloud::LabelImage body = geom_to_body(m, geom);
  for (const char* name : {"obstacle_red", "obstacle_green", "obstacle_blue", "target_T1", "target_T2", "target_T3", "marker"}) {
    const int b = world_->body_id(name);
    EXPECT_GT(std::count(body.id.begin(), body.id.end(), b), 200) << name;
  }
}

TEST_F(WorkcellRender, CameraPoseIsTheOpticalFrameOfTheMuJoCoCamera) {
  const Iso3 T = camera_pose_base(world_->model(), world_->data(), renderer_->camera_id());
  // The scene's camera: x axis ~(0.9992, 0.04, 0), looking down at the table (optical z has -z).
  EXPECT_NEAR(T.linear().col(0).x(), 0.9992, 1e-3);
  EXPECT_LT(T.linear().col(2).z(), -0.5);
  EXPECT_NEAR(T.linear().determinant(), 1.0, 1e-9);
  EXPECT_NEAR((T.translation() - Vec3(-0.05, -1.55, 0.62)).norm(), 0.0, 1e-9);
}

TEST(Renderer, MarkerCornersAndPoseMatchTheTruthOnATiltedView) {
  char err[1000] = "";
  mjModel* m = mj_loadXML("tests/sensor/scenes/marker_tilted.xml", nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  mjData* d = mj_makeData(m);
  mj_forward(m, d);
  {
    OffscreenRenderer r(m, "kinect", 640, 480);
    RenderedFrame f;
    r.render(m, d, f);
    const auto det = cloud::detect_marker(f.rgb, r.intrinsics(), {});
    ASSERT_TRUE(det.has_value());
    const Iso3 T_base_cam = camera_pose_base(m, d, r.camera_id());
    const Iso3 T_base_marker = true_marker_pose_base(m, d);
    const Iso3 T_cam_marker = T_base_cam.inverse() * T_base_marker;
    const auto& K = r.intrinsics();
    const double h = 0.05;
    const Vec3 corners[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = T_cam_marker * corners[k];
      const Eigen::Vector2d uv(K.fx_px * p.x() / p.z() + K.cx_px, K.fy_px * p.y() / p.z() + K.cy_px);
      EXPECT_LT((det->corners_px[k] - uv).norm(), 0.1) << "corner " << k;
    }
    const cloud::PoseError e = cloud::pose_error(cloud::register_camera(det->T_cam_marker, T_base_marker), T_base_cam);
    EXPECT_LT(e.translation_mm, 1.0);
    EXPECT_LT(e.rotation_deg, 0.05);
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

// A renderer whose textures are uploaded from another context's mip levels draws the same bytes
// as one whose GL context generated them (the floor's checker is minified across the image, the
// marker's 336-texel texture has odd-sized levels).
TEST(Renderer, ReusedMipLevelsRenderTheSameBytesAsGeneratedOnes) {
  sim::World world = sim::World::load("scenes/workcell.xml");
  world.reset();
  mj_forward(world.model(), world.data());
  const auto frame_of = [&world] {
    OffscreenRenderer r(world.model(), "kinect", 640, 480);
    RenderedFrame f;
    r.render(world.model(), world.data(), f);
    return f;
  };
  set_mip_level_reuse(false);
  const RenderedFrame generated = frame_of();
  set_mip_level_reuse(true);
  const RenderedFrame first = frame_of();  // generates the levels unless an earlier test did
  const long before = textures_uploaded_from_reused_levels();
  const RenderedFrame reused = frame_of();
  EXPECT_EQ(textures_uploaded_from_reused_levels() - before, world.model()->ntex);
  ASSERT_EQ(world.model()->ntex, 2);
  EXPECT_TRUE(first.rgb.rgb == generated.rgb.rgb);
  EXPECT_TRUE(reused.rgb.rgb == generated.rgb.rgb);
  EXPECT_TRUE(reused.depth.z_m == generated.depth.z_m);
  // The floor's checker is in view: its two shades (and their filtered mixes) differ.
  std::size_t distinct = 0;
  for (std::size_t i = 3; i < reused.rgb.rgb.size(); i += 3) distinct += reused.rgb.rgb[i] != reused.rgb.rgb[i - 3];
  EXPECT_GT(distinct, 10000u);
}

// An arm posture drawn within 0.6 of each joint's range (the arm over the table, in front of the
// floor, its links crossing the table's edge).
void set_random_posture(sim::World& world, std::mt19937_64& g) {
  VecX q(sim::kArmDof);
  for (int i = 0; i < sim::kArmDof; ++i) {
    const int j = world.arm().joint[i];
    q[i] = std::uniform_real_distribution<double>(0.6 * world.model()->jnt_range[2 * j], 0.6 * world.model()->jnt_range[2 * j + 1])(g);
  }
  world.set_arm_q(q);
}

// The floor drawn after every other geom: RGB, depth and geom ids are the bytes of the scene's
// own drawing order, at arm postures across the joint ranges (the arm over the table, in front of
// the floor, its links crossing the table's edge). The randomised worlds: test_world_gen.cpp.
TEST(Renderer, PlanesDrawnLastGiveTheSameBytesAsTheScenesOrder) {
  sim::World world = sim::World::load("scenes/workcell.xml");
  world.reset();
  OffscreenRenderer r(world.model(), "kinect", 640, 480);
  std::mt19937_64 g(11);
  for (int k = 0; k < 6; ++k) {
    set_random_posture(world, g);
    RenderedFrame first, last;
    cloud::LabelImage ids_first, ids_last;
    set_planes_drawn_last(false);
    r.render(world.model(), world.data(), first);
    r.render_segmentation(world.model(), world.data(), ids_first);
    set_planes_drawn_last(true);
    r.render(world.model(), world.data(), last);
    r.render_segmentation(world.model(), world.data(), ids_last);
    EXPECT_TRUE(last.rgb.rgb == first.rgb.rgb) << "posture " << k;
    EXPECT_TRUE(last.depth.z_m == first.depth.z_m) << "posture " << k;
    EXPECT_TRUE(ids_last.id == ids_first.id) << "posture " << k;
    const int floor = mj_name2id(world.model(), mjOBJ_GEOM, "floor");
    EXPECT_GT(std::count(ids_last.id.begin(), ids_last.id.end(), floor), 10000) << "the floor is in view";
  }
}

// The colour read as RGBA and repacked: the RGB and the geom ids MuJoCo's own RGB read gives, at
// arm postures across the joint ranges.
TEST(Renderer, RgbaReadGivesTheBytesOfMuJoCosRgbRead) {
  sim::World world = sim::World::load("scenes/workcell.xml");
  world.reset();
  OffscreenRenderer r(world.model(), "kinect", 640, 480);
  std::mt19937_64 g(12);
  for (int k = 0; k < 4; ++k) {
    set_random_posture(world, g);
    RenderedFrame mujoco, rgba;
    cloud::LabelImage ids_mujoco, ids_rgba;
    set_colour_read_as_rgba(false);
    r.render(world.model(), world.data(), mujoco);
    r.render_segmentation(world.model(), world.data(), ids_mujoco);
    set_colour_read_as_rgba(true);
    r.render(world.model(), world.data(), rgba);
    r.render_segmentation(world.model(), world.data(), ids_rgba);
    ASSERT_EQ(rgba.rgb.rgb.size(), 640u * 480u * 3u);
    EXPECT_TRUE(rgba.rgb.rgb == mujoco.rgb.rgb) << "posture " << k;
    EXPECT_TRUE(rgba.depth.z_m == mujoco.depth.z_m) << "posture " << k;
    EXPECT_TRUE(ids_rgba.id == ids_mujoco.id) << "posture " << k;
    EXPECT_GT(std::set<std::int32_t>(ids_rgba.id.begin(), ids_rgba.id.end()).size(), 10u) << "many geoms in view";
  }
}

TEST(Renderer, RgbaRowsToRgbFlipsTheRowsAndDropsAlpha) {
  const int W = 3, H = 2;
  std::vector<unsigned char> rgba(W * H * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<unsigned char>(i);
  std::vector<std::uint8_t> rgb(W * H * 3);
  rgba_rows_to_rgb(rgba.data(), W, H, rgb.data());
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(rgb[(v * W + u) * 3 + c], rgba[((H - 1 - v) * W + u) * 4 + c]) << u << "," << v << "," << c;
}

// The depth buffer's conversion against its formula, z = n / (1 - d (1 - n/f)) in double, 0 at the
// far plane, on every row width up to 9 (the lanes' rest) and the values near 0 and 1.
TEST(Renderer, DepthBufferToMetricIsTheFormulaOnEveryPixel) {
  const double n = 0.024, f = 48.0, k = 1.0 - n / f;
  std::mt19937 g(9);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (int width = 1; width <= 9; ++width) {
    const int height = 3;
    std::vector<float> buf(static_cast<std::size_t>(width) * height);
    for (auto& d : buf) d = u(g);
    buf[0] = 1.0f;
    if (buf.size() > 1) buf[1] = 0.0f;
    if (buf.size() > 2) buf[2] = std::nextafter(1.0f, 0.0f);
    cloud::DepthImage out;
    depth_buffer_to_metric(buf.data(), width, height, n, f, out);
    ASSERT_EQ(out.width, width);
    ASSERT_EQ(out.z_m.size(), buf.size());
    for (int v = 0; v < height; ++v)
      for (int x = 0; x < width; ++x) {
        const double d = buf[static_cast<std::size_t>(height - 1 - v) * width + x];
        const float expect = d >= 1.0 ? 0.0f : static_cast<float>(n / (1.0 - d * k));
        EXPECT_EQ(out.z_m[static_cast<std::size_t>(v) * width + x], expect) << "width " << width << " at " << x << "," << v;
      }
  }
}

TEST(Renderer, MissingCameraIsAnInputError) {
  sim::World w = sim::World::load("scenes/workcell.xml");
  EXPECT_THROW(OffscreenRenderer(w.model(), "no_such_camera", 640, 480), InputError);
  EXPECT_THROW(OffscreenRenderer(w.model(), "kinect", 1280, 960), InputError);  // beyond offwidth
}

// More textures than MuJoCo's render context holds: an InputError naming the count, before any
// GL context is made (the renderer uploads the textures itself).
TEST(Renderer, MoreTexturesThanMuJoCoRendersIsAnInputError) {
  std::string xml = "<mujoco><visual><global offwidth=\"64\" offheight=\"48\"/></visual><asset>";
  for (int i = 0; i <= mjMAXTEXTURE; ++i)
    xml += "<texture name=\"t" + std::to_string(i) + "\" type=\"2d\" builtin=\"flat\" rgb1=\"1 0 0\" width=\"2\" height=\"2\"/>";
  xml += "</asset><worldbody><camera name=\"c\" pos=\"0 0 1\"/><geom type=\"sphere\" size=\"0.1\"/></worldbody></mujoco>";
  const std::filesystem::path f = std::filesystem::temp_directory_path() / ("pcavr_textures_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(f) << xml;
  char err[1000] = "";
  mjModel* m = mj_loadXML(f.string().c_str(), nullptr, err, sizeof(err));
  std::filesystem::remove(f);
  ASSERT_NE(m, nullptr) << err;
  ASSERT_GT(m->ntex, mjMAXTEXTURE);
  try {
    OffscreenRenderer r(m, "c", 64, 48);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(m->ntex) + " textures"), std::string::npos) << e.what();
  }
  mj_deleteModel(m);
}

}  // namespace
}  // namespace pcavr::sensor
