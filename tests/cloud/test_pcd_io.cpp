#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "cloud/pcd_io.hpp"
#include "core/error.hpp"

namespace pcavr::cloud {
namespace {

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("pcavr_test_" + std::to_string(::getpid()) + "_" + name);
}

TEST(PcdIo, RoundTripKeepsPointsColoursAndLabels) {
  PointCloud c;
  for (int i = 0; i < 100; ++i) {
    c.p_m.emplace_back(0.01f * i, -0.02f * i, 0.5f + 0.001f * i);
    c.rgb.push_back(static_cast<std::uint32_t>(0x102030 + i));
    c.label.push_back(i % 4);
  }
  const auto path = temp_file("rt.pcd");
  write_pcd(path.string(), c);
  const PointCloud r = read_pcd(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(r.size(), c.size());
  ASSERT_TRUE(r.has_rgb());
  ASSERT_TRUE(r.has_labels());
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_EQ(r.p_m[i], c.p_m[i]);
    EXPECT_EQ(r.rgb[i], c.rgb[i]);
    EXPECT_EQ(r.label[i], c.label[i]);
  }
}

TEST(PcdIo, PlainXyzCloudHasNoLabels) {
  PointCloud c;
  c.p_m = {{1, 2, 3}, {4, 5, 6}};
  const auto path = temp_file("xyz.pcd");
  write_pcd(path.string(), c);
  const PointCloud r = read_pcd(path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(r.size(), 2u);
  EXPECT_FALSE(r.has_labels());
  EXPECT_FALSE(r.has_rgb());
}

TEST(PcdIo, NanPointsAreDroppedAndCounted) {
  const auto path = temp_file("nan.pcd");
  {
    std::ofstream f(path);
    f << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
         "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n1 2 3\nnan nan nan\n4 5 6\n";
  }
  std::size_t dropped = 0;
  const PointCloud r = read_pcd(path.string(), &dropped);
  std::filesystem::remove(path);
  EXPECT_EQ(r.size(), 2u);
  EXPECT_EQ(dropped, 1u);
}

TEST(PcdIo, EmptyCloudRoundTrips) {
  const auto path = temp_file("empty.pcd");
  write_pcd(path.string(), PointCloud{});
  EXPECT_TRUE(read_pcd(path.string()).empty());
  std::filesystem::remove(path);
}

TEST(PcdIo, MissingOrMalformedFileIsAnInputErrorNamingIt) {
  try {
    read_pcd("/nonexistent/cloud.pcd");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/cloud.pcd"), std::string::npos);
  }
  const auto path = temp_file("bad.pcd");
  { std::ofstream(path) << "this is not a pcd file\n"; }
  EXPECT_THROW(read_pcd(path.string()), InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace pcavr::cloud
