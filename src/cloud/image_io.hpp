#pragma once
// PNG files of the RGB-D images (TUM RGB-D conventions), written atomically.
#include <string>

#include "cloud/rgbd.hpp"

namespace pcavr::cloud {

inline constexpr double kTumDepthScale = 5000.0;  // TUM RGB-D: 16-bit depth, 5000 per metre

void write_rgb_png(const std::string& path, const RgbImage& img);
// 16-bit depth, round(z * 5000); 0 = no reading; depths beyond 13.1 m saturate to 0 (no reading).
void write_depth_png(const std::string& path, const DepthImage& img);
// 16-bit labels (label + 1, 0 = background label -1); labels above 65534 are an error.
void write_label_png(const std::string& path, const LabelImage& img);

// Readers throw InputError naming the file if it is missing or of the wrong kind.
RgbImage read_rgb_png(const std::string& path);
DepthImage read_depth_png(const std::string& path);
LabelImage read_label_png(const std::string& path);

}  // namespace pcavr::cloud
