// The depth view of an organised capture: intrinsics fitted back from the grid, holes, and the
// hole filling that adds the filled pixels' points to the cloud.
#include <gtest/gtest.h>

#include "cloud/depth_view.hpp"
#include "cloud/hole_fill.hpp"

namespace pcavr::cloud {
namespace {

// A plane z = 0.8 m seen by a pinhole (fx 130, fy 128, cx 79.5, cy 60); pixels in `holes` are NaN.
std::vector<Eigen::Vector3f> plane_grid(int W, int H, const std::vector<std::pair<int, int>>& holes) {
  std::vector<Eigen::Vector3f> p(static_cast<std::size_t>(W) * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) p[static_cast<std::size_t>(v) * W + u] = Eigen::Vector3f((u - 79.5f) / 130 * 0.8f, (v - 60.0f) / 128 * 0.8f, 0.8f);
  for (auto [u, v] : holes) p[static_cast<std::size_t>(v) * W + u] = Eigen::Vector3f::Constant(NAN);
  return p;
}

TEST(DepthView, FitsTheIntrinsicsOfAnOrganisedCaptureAndKeepsItsHoles) {
  std::string why;
  const auto view = view_from_organized(160, 120, plane_grid(160, 120, {{10, 10}}), {}, Eigen::Isometry3d::Identity(), &why);
  ASSERT_TRUE(view) << why;
  EXPECT_NEAR(view->K.fx_px, 130, 1e-3);
  EXPECT_NEAR(view->K.fy_px, 128, 1e-3);
  EXPECT_NEAR(view->K.cx_px, 79.5, 1e-3);
  EXPECT_NEAR(view->K.cy_px, 60, 1e-3);
  EXPECT_EQ(view->range_m[view->pixel(10, 10)], DepthView::kHole);
  EXPECT_NEAR(view->range_m[view->pixel(79, 60)], 0.8, 1e-5);
}

TEST(DepthView, ACloudThatIsNoPinholeProjectionOfItsGridGetsNoView) {
  auto p = plane_grid(160, 120, {});
  std::swap(p[100], p[5000]);  // two points out of their pixels... and many more
  for (std::size_t i = 0; i < p.size(); i += 7) p[i].x() += 0.05f;
  std::string why;
  EXPECT_FALSE(view_from_organized(160, 120, p, {}, Eigen::Isometry3d::Identity(), &why));
  EXPECT_NE(why.find("pinhole"), std::string::npos) << why;
}

TEST(DepthView, SmallHolesAreFilledAndTheirPointsJoinTheCloudWideOnesStay) {
  std::vector<std::pair<int, int>> holes{{40, 40}, {41, 40}};  // 2 px: filled
  for (int u = 100; u < 120; ++u)
    for (int v = 50; v < 70; ++v) holes.push_back({u, v});  // 20 px: stays
  auto view = view_from_organized(160, 120, plane_grid(160, 120, holes), {}, Eigen::Isometry3d::Identity(), nullptr);
  ASSERT_TRUE(view);
  PointCloud cloud;
  const std::size_t filled = fill_view_holes(*view, cloud, HoleFillSettings{});
  EXPECT_EQ(filled, 2u);
  ASSERT_EQ(cloud.size(), 2u);
  EXPECT_NEAR(cloud.p_m[0].z(), 0.8f, 1e-5);
  EXPECT_NEAR(view->range_m[view->pixel(40, 40)], Eigen::Vector3d((40 - 79.5) / 130 * 0.8, (40 - 60.0) / 128 * 0.8, 0.8).norm(), 1e-5);
  EXPECT_EQ(view->in_cloud[view->pixel(40, 40)], 1);
  EXPECT_EQ(view->range_m[view->pixel(110, 60)], DepthView::kHole);
}

}  // namespace
}  // namespace pcavr::cloud
