#pragma once
// Seen free space as a second forbidden region of the regional constraint. A depth camera proves
// space free only along each pixel's ray, from the camera up to the surface it measured; the
// points alone leave the space behind them (the back of an obstacle, its shadow on the table,
// a hole in the cloud) open to the tool. Unseen space is modelled as half-lines:
//  - depth map: one per pixel, from its measured point away from the camera (from the camera
//    itself where the pixel has no reading, or from max_range_m);
//  - support: one per column cell, straight down (-z of the cloud frame) from the highest object
//    point seen there: a seen object occupies its column down to the table;
//  - outside_frustum_forbidden: the four side planes of the camera's view.
// The tool sphere must keep the contact radius from every half-line and plane. Each is, like a
// point, a configuration-space obstacle with an exact time of impact, so the engine's sweep +
// slide treats points and unseen space alike: no tunnelling at any step size, one force law.
// Rays pass through pixel centres (1.9 mm apart at 1 m), far closer than the tool's diameter.
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "cloud/depth_view.hpp"
#include "core/math.hpp"
#include "haptics/settings.hpp"

namespace pcavr::haptics {

struct HalfLine {
  Vec3 start_m;      // where unseen space begins
  Vec3 dir;          // unit, away from the seen side
  bool cap = true;   // false: the start is a cloud point, whose ball the point constraint holds
};

// First t in [0, 1] at which a sphere of radius r_m moving p0 -> p0 + d comes within r_m of the
// half-line (a start inside and moving closer gives 0); 2 when it never does. Without its cap,
// only the side of the half-line's cylinder counts.
double half_line_impact(const HalfLine& h, const Vec3& p0_m, const Vec3& d_m, double r_m);
Vec3 closest_on_half_line(const HalfLine& h, const Vec3& q_m);

// A contact with unseen space: the closest unseen point (cloud frame) at the sweep's t.
struct UnseenHit {
  double t = 2.0;           // 2: none within the sweep
  Vec3 point_m = Vec3::Zero();
  double start_clearance_m = 0;  // distance from p0 to unseen space (capped, see sweep())
};

class SeenFreeSpace {
 public:
  // Per frame. `forbidden_label(label)`: pixels and points of that label are a forbidden region
  // (others, e.g. the target, impose nothing). Without a view (null or empty: no camera) nothing
  // applies; the support columns come from `cloud`'s object points and need it in the robot base
  // frame (z up), as a camera's registered cloud is.
  void build(const SeenFreeSpaceSettings& s, const cloud::DepthView* view, const cloud::PointCloud& cloud,
             const std::function<bool(std::int32_t)>& forbidden_label);
  bool active() const { return depth_active_ || support_active_; }
  bool uses_depth_map() const { return depth_active_; }
  bool uses_support() const { return support_active_; }

  // Sphere sweep against unseen space, like sweep_sphere() for points; with want_clearance,
  // start_clearance_m is the distance from p0 to the nearest unseen element the sweep looked at
  // (r_m + 1 when none; negative outside a forbidden frustum).
  UnseenHit sweep(const Vec3& p0_m, const Vec3& d_m, double r_m, bool want_clearance = true) const;
  // Distance from q to unseen space within max_m (max_m + 1 when none) and the closest unseen
  // point; negative outside the frustum when that is forbidden (*push_dir: the way out).
  double nearest(const Vec3& q_m, double max_m, Vec3* closest_m, Vec3* push_dir) const;

 private:
  template <class F>
  void for_each_pixel_line(const Vec3& c0_cam, const Vec3& c1_cam, double R, F&& f) const;
  template <class F>
  void for_each_column(const Vec3& c0, const Vec3& c1, double R, F&& f) const;
  template <class F>
  void for_each_element(const Vec3& c0_m, const Vec3& c1_m, double R, F&& on_line) const;

  bool depth_active_ = false, support_active_ = false, frustum_ = false;
  // Depth map, camera frame.
  cloud::Intrinsics K_;
  Eigen::Isometry3d T_cam_cloud_ = Eigen::Isometry3d::Identity(), T_cloud_cam_ = Eigen::Isometry3d::Identity();
  std::vector<float> range_m_;    // kHole / measured range / +inf (imposes nothing)
  std::vector<Eigen::Vector3f> ray_;  // unit ray of each pixel centre (camera frame)
  std::vector<std::uint8_t> covered_;  // the half-line starts at a point of the cloud
  static constexpr int kTile = 8;
  int tiles_x_ = 0, tiles_y_ = 0;
  std::vector<float> tile_min_m_;  // smallest range in each kTile x kTile tile
  std::array<Vec3, 4> frustum_n_;  // inward unit normals of the side planes through the camera centre
  // Support columns, cloud frame.
  double cell_m_ = 0.002;
  Eigen::Vector2d grid_min_m_ = Eigen::Vector2d::Zero();
  int nx_ = 0, ny_ = 0;
  std::vector<Eigen::Vector3f> top_m_;  // highest object point per cell (z = -inf: none)
};

// How far q lies behind the surface the camera measured along q's own ray (m; <= 0 in front of
// it, 0 where its pixel has no reading or q is outside the image): the oracle of the tests and
// `pcavr probe`'s summary.
double behind_measured_m(const cloud::DepthView& view, const Vec3& q_m);

}  // namespace pcavr::haptics
