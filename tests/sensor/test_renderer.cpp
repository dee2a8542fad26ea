// Offscreen renderer: depth against mj_ray, intrinsics, segmentation ids.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cloud/image_io.hpp"
#include "sensor/renderer.hpp"
#include "sim/world.hpp"

namespace pcavr::sensor {
namespace {

TEST(Renderer, DepthMatchesMjRay) {
  sim::World w = sim::World::load("scenes/workcell.xml");
  w.reset();
  mj_forward(w.model(), w.data());
  OffscreenRenderer r(w.model(), "kinect", 640, 480);
  RenderedFrame f;
  r.render(w.model(), w.data(), f);
  auto K = r.intrinsics();
  if (getenv("DX")) K.cx_px += atof(getenv("DX"));
  if (getenv("DY")) K.cy_px += atof(getenv("DY"));
  if (getenv("SF")) { K.fx_px *= atof(getenv("SF")); K.fy_px *= atof(getenv("SF")); }
  std::cout << "extent " << w.model()->stat.extent << " fy " << K.fy_px << "\n";
  const Iso3 T = camera_pose_base(w.model(), w.data(), r.camera_id());
  const mjtByte groups[mjNGROUP] = {1, 1, 1, 0, 0, 0};
  int n = 0; double maxerr = 0, sum = 0;
  for (int v = 5; v < 475; v += 10) for (int u = 5; u < 635; u += 10) {
    const float z = f.depth.at(u, v);
    bool flat = true;
    for (int dv = -1; dv <= 1; ++dv) for (int du = -1; du <= 1; ++du) flat &= std::abs(f.depth.at(u + du, v + dv) - z) < 0.01;
    if (!flat || z < 1.0 || z > 2.0) continue;
    const Vec3 dir_cam((u - K.cx_px) / K.fx_px, (v - K.cy_px) / K.fy_px, 1.0);
    const Vec3 dir = T.linear() * dir_cam.normalized();
    const Vec3 o = T.translation();
    int geom = -1;
    const double dist = mj_ray(w.model(), w.data(), o.data(), dir.data(), groups, 1, -1, &geom);
    ASSERT_GT(dist, 0);
    const double zr = dist / dir_cam.norm();
    maxerr = std::max(maxerr, std::abs(zr - z)); sum += std::abs(zr - z); ++n;
  }
  std::cout << n << " px, max " << maxerr * 1e3 << " mm mean " << sum / n * 1e3 << "\n";
}

TEST(Renderer, DumpWorkcell) {
  sim::World w = sim::World::load("scenes/workcell.xml");
  w.reset();
  mj_forward(w.model(), w.data());
  OffscreenRenderer r(w.model(), "kinect", 640, 480);
  RenderedFrame f;
  r.render(w.model(), w.data(), f);
  std::filesystem::create_directories("/tmp/pcavr_probe");
  cloud::write_rgb_png("/tmp/pcavr_probe/rgb.png", f.rgb);
  cloud::write_depth_png("/tmp/pcavr_probe/depth.png", f.depth);
  cloud::LabelImage seg;
  r.render_segmentation(w.model(), w.data(), seg);
  cloud::write_label_png("/tmp/pcavr_probe/seg.png", seg);
}

}  // namespace
}  // namespace pcavr::sensor
#include "cloud/marker_registration.hpp"
#include "sensor/ground_truth.hpp"
namespace pcavr::sensor {
TEST(Renderer, ProbeMarker) {
  char err[1000];
  mjModel* mm = mj_loadXML(getenv("SCENE") ? getenv("SCENE") : "scenes/workcell.xml", nullptr, err, 1000);
  ASSERT_TRUE(mm) << err;
  mjData* dd = mj_makeData(mm);
  if (mm->nkey) mj_resetDataKeyframe(mm, dd, 0);
  mj_forward(mm, dd);
  struct { mjModel* m; mjData* d; mjModel* model() { return m; } mjData* data() { return d; } } w{mm, dd};
  OffscreenRenderer r(w.model(), "kinect", 640, 480);
  RenderedFrame f;
  r.render(w.model(), w.data(), f);
  auto det = cloud::detect_marker(f.rgb, r.intrinsics(), {});
  ASSERT_TRUE(det.has_value());
  const Iso3 T_cam_true = camera_pose_base(w.model(), w.data(), r.camera_id());
  const Iso3 T_marker = true_marker_pose_base(w.model(), w.data());
  const Iso3 T_cm_true = T_cam_true.inverse() * T_marker;
  std::cout << "det R\n" << det->T_cam_marker.linear() << "\n t " << det->T_cam_marker.translation().transpose() << "\n";
  std::cout << "true R\n" << T_cm_true.linear() << "\n t " << T_cm_true.translation().transpose() << "\n";
  std::cout << "rel R\n" << T_cm_true.linear().transpose() * det->T_cam_marker.linear() << "\nrms " << det->reprojection_rms_px << "\n";
  const double h = 0.05; const Vec3 obj[4] = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  const auto& K = r.intrinsics();
  for (int k = 0; k < 4; ++k) { Vec3 pc = T_cm_true * obj[k]; Eigen::Vector2d uv(K.fx_px * pc.x() / pc.z() + K.cx_px, K.fy_px * pc.y() / pc.z() + K.cy_px);
    std::cout << det->corners_px[k].transpose() << "  true " << uv.transpose() << "  d " << (det->corners_px[k] - uv).transpose() << "\n"; }
  {const Iso3 T_est = cloud::register_camera(det->T_cam_marker, T_marker);
  auto e = cloud::pose_error(T_est, T_cam_true);
  std::cout << "err " << e.translation_mm << " mm " << e.rotation_deg << " deg\n";}
  ASSERT_TRUE(cloud::refine_marker_with_depth(*det, f.depth, r.intrinsics(), {}));
  {const Iso3 T_est = cloud::register_camera(det->T_cam_marker, T_marker);
  auto e = cloud::pose_error(T_est, T_cam_true);
  std::cout << "err depth " << e.translation_mm << " mm " << e.rotation_deg << " deg\n";
  std::cout << "rel R\n" << T_cm_true.linear().transpose() * det->T_cam_marker.linear() << "\n";}
}
}
