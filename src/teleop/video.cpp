#include "teleop/video.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "sensor/renderer.hpp"

namespace pcavr::teleop {

namespace {

// ".NAME.partial.mp4" beside the target: hidden, and still an .mp4 for the writer's backend.
std::string partial_path(const std::string& p) {
  const std::filesystem::path path(p);
  std::string name = ".";
  name += path.stem().string();
  name += ".partial.mp4";
  return (path.parent_path() / name).string();
}

}  // namespace

struct RunVideo::Impl {
  sensor::OffscreenRenderer renderer;
  cv::VideoWriter writer;
  std::string path, tmp;
  sensor::RenderedFrame frame;
  cv::Mat bgr;
  bool done = false;
  Impl(const sim::World& w, const std::string& camera, const std::string& p)
      : renderer(w.model(), camera, 640, 480), path(p), tmp(partial_path(p)) {}
};

RunVideo::RunVideo(const sim::World& world, const std::string& path, double fps, const std::string& camera)
    : impl_(std::make_unique<Impl>(world, camera, path)), fps_(fps) {
  impl_->writer.open(impl_->tmp, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(640, 480));
  if (!impl_->writer.isOpened()) throw InputError(path + ": cannot open the video for writing (expected a writable .mp4 path)");
}

RunVideo::~RunVideo() {
  if (impl_ && !impl_->done) {
    impl_->writer.release();
    std::error_code ec;
    std::filesystem::remove(impl_->tmp, ec);
  }
}

void RunVideo::frame(sim::World& world, const cloud::PointCloud& cloud, const Vec3& hip, const Vec3& proxy,
                     const Vec3& f_device_N, double t_s) {
  Impl& im = *impl_;
  im.renderer.render(world.model(), world.data(), im.frame);
  const auto& rgb = im.frame.rgb;
  cv::Mat view(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.rgb.data()));
  cv::cvtColor(view, im.bgr, cv::COLOR_RGB2BGR);

  const Iso3 T_cam_base = sensor::camera_pose_base(world.model(), world.data(), im.renderer.camera_id()).inverse();
  const cloud::Intrinsics& K = im.renderer.intrinsics();
  auto project = [&](const Vec3& p_base, cv::Point* px) {
    const Vec3 c = T_cam_base * p_base;
    if (c.z() <= 0.05) return false;
    *px = cv::Point(static_cast<int>(std::lround(K.fx_px * c.x() / c.z() + K.cx_px)),
                    static_cast<int>(std::lround(K.fy_px * c.y() / c.z() + K.cy_px)));
    return px->x >= 0 && px->y >= 0 && px->x < im.bgr.cols && px->y < im.bgr.rows;
  };
  cv::Point px;
  for (std::size_t i = 0; i < cloud.size(); i += 5) {
    if (!project(cloud.p_m[i].cast<double>(), &px)) continue;
    const bool object = cloud.has_labels() && cloud.label[i] != cloud::kLabelNone;
    im.bgr.at<cv::Vec3b>(px) = object ? cv::Vec3b(255, 255, 0) : cv::Vec3b(170, 170, 170);
  }
  cv::Point p_proxy, p_hip, p_tip;
  if (project(hip, &p_hip)) cv::circle(im.bgr, p_hip, 7, cv::Scalar(0, 140, 255), 2);
  if (project(proxy, &p_proxy)) {
    cv::circle(im.bgr, p_proxy, 6, cv::Scalar(255, 80, 0), cv::FILLED);
    if (f_device_N.norm() > 1e-3 && project(proxy + 0.03 * f_device_N, &p_tip))
      cv::arrowedLine(im.bgr, p_proxy, p_tip, cv::Scalar(0, 0, 255), 2);
  }
  char text[96];
  std::snprintf(text, sizeof text, "t %.2f s   |F| %.2f N", t_s, f_device_N.norm());
  cv::putText(im.bgr, text, cv::Point(12, 24), cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 2);
  im.writer.write(im.bgr);
}

void RunVideo::finish() {
  Impl& im = *impl_;
  im.writer.release();
  std::error_code ec;
  std::filesystem::rename(im.tmp, im.path, ec);
  if (ec) throw RuntimeError(im.path + ": cannot move the video into place: " + ec.message());
  im.done = true;
}

}  // namespace pcavr::teleop
