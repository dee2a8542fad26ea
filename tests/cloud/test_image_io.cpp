// PNG round trips of RGB, 16-bit TUM depth (5000 per metre) and labels.
#include <gtest/gtest.h>

#include <filesystem>

#include "cloud/image_io.hpp"
#include "core/error.hpp"

namespace pcavr::cloud {
namespace {

std::string tmp(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

TEST(ImageIo, RgbRoundTripIsExact) {
  RgbImage a;
  a.width = 7;
  a.height = 5;
  for (int i = 0; i < 7 * 5 * 3; ++i) a.rgb.push_back(static_cast<std::uint8_t>(i * 37));
  write_rgb_png(tmp("pcavr_rgb.png"), a);
  const RgbImage b = read_rgb_png(tmp("pcavr_rgb.png"));
  EXPECT_EQ(b.width, 7);
  EXPECT_EQ(b.height, 5);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(ImageIo, DepthRoundTripWithinHalfTumStepAndZeroStaysNoReading) {
  DepthImage a;
  a.width = 6;
  a.height = 4;
  for (int i = 0; i < 24; ++i) a.z_m.push_back(i == 3 ? 0.0f : 0.5f + 0.1371f * i);
  write_depth_png(tmp("pcavr_depth.png"), a);
  const DepthImage b = read_depth_png(tmp("pcavr_depth.png"));
  ASSERT_EQ(b.z_m.size(), a.z_m.size());
  for (std::size_t i = 0; i < a.z_m.size(); ++i) EXPECT_NEAR(b.z_m[i], a.z_m[i], 0.5 / kTumDepthScale + 1e-7);
  EXPECT_EQ(b.z_m[3], 0.0f);
}

TEST(ImageIo, LabelRoundTripKeepsBackground) {
  LabelImage a;
  a.width = 3;
  a.height = 2;
  a.id = {-1, 0, 1, 17, 300, 65534};
  write_label_png(tmp("pcavr_label.png"), a);
  EXPECT_EQ(read_label_png(tmp("pcavr_label.png")).id, a.id);
}

TEST(ImageIo, MissingOrWrongKindOfFileIsAnInputError) {
  EXPECT_THROW(read_rgb_png(tmp("pcavr_no_such.png")), InputError);
  EXPECT_THROW(read_depth_png(tmp("pcavr_rgb.png")), InputError);  // 8-bit colour, not 16-bit depth
}

}  // namespace
}  // namespace pcavr::cloud
