#include "cloud/image_io.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>

#include "core/error.hpp"
#include "core/files.hpp"

namespace pcavr::cloud {
namespace {

void write_mat(const std::string& path, const cv::Mat& m) {
  std::vector<uchar> buf;
  if (!cv::imencode(".png", m, buf)) throw RuntimeError(path + ": PNG encoding failed");
  write_file_atomic(path, std::string(buf.begin(), buf.end()));
}

cv::Mat read_mat(const std::string& path, int expected_type, const char* what) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": PNG file not found");
  cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw InputError(path + ": not a readable PNG");
  if (m.type() != expected_type) throw InputError(path + ": expected " + what);
  return m;
}

}  // namespace

void write_rgb_png(const std::string& path, const RgbImage& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<std::uint8_t*>(img.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  write_mat(path, bgr);
}

void write_depth_png(const std::string& path, const DepthImage& img) {
  cv::Mat m(img.height, img.width, CV_16UC1);
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const double z = img.at(u, v);
      const double s = std::isfinite(z) && z > 0 ? std::round(z * kTumDepthScale) : 0.0;
      m.at<std::uint16_t>(v, u) = s > 0 && s <= 65535 ? static_cast<std::uint16_t>(s) : 0;
    }
  write_mat(path, m);
}

void write_label_png(const std::string& path, const LabelImage& img) {
  cv::Mat m(img.height, img.width, CV_16UC1);
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      const std::int32_t l = img.id[static_cast<std::size_t>(v) * img.width + u];
      if (l < -1 || l > 65534) throw RuntimeError(path + ": label " + std::to_string(l) + " does not fit 16 bits");
      m.at<std::uint16_t>(v, u) = static_cast<std::uint16_t>(l + 1);
    }
  write_mat(path, m);
}

RgbImage read_rgb_png(const std::string& path) {
  const cv::Mat bgr = read_mat(path, CV_8UC3, "an 8-bit 3-channel image");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  RgbImage img;
  img.width = rgb.cols;
  img.height = rgb.rows;
  img.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return img;
}

DepthImage read_depth_png(const std::string& path) {
  const cv::Mat m = read_mat(path, CV_16UC1, "a 16-bit single-channel depth image");
  DepthImage img;
  img.width = m.cols;
  img.height = m.rows;
  img.z_m.resize(m.total());
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u)
      img.z_m[static_cast<std::size_t>(v) * m.cols + u] = static_cast<float>(m.at<std::uint16_t>(v, u) / kTumDepthScale);
  return img;
}

LabelImage read_label_png(const std::string& path) {
  const cv::Mat m = read_mat(path, CV_16UC1, "a 16-bit single-channel label image");
  LabelImage img;
  img.width = m.cols;
  img.height = m.rows;
  img.id.resize(m.total());
  for (int v = 0; v < m.rows; ++v)
    for (int u = 0; u < m.cols; ++u)
      img.id[static_cast<std::size_t>(v) * m.cols + u] = static_cast<std::int32_t>(m.at<std::uint16_t>(v, u)) - 1;
  return img;
}

}  // namespace pcavr::cloud
