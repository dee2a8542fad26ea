#pragma once
// The arm's padded volume as one point test: the model self-filter's, and the seen-free view's
// for the readings the filters removed. Built once per frame (the arm moves), it holds what the
// test needs per primitive (bounding sphere, the box around them, the inverse pose), so testing a
// point allocates nothing and gives the same answer as cloud::inside on each primitive.
#include <vector>

#include <Eigen/Geometry>

#include "cloud/rgbd.hpp"
#include "cloud/self_filter.hpp"

namespace pcavr::cloud {

class ArmVolume {
 public:
  explicit ArmVolume(const std::vector<Primitive>& robot);

  // True if p (base frame, m) lies inside any padded primitive.
  bool contains(const Eigen::Vector3f& p_base_m) const;
  bool empty() const { return shapes_.empty(); }

  // Per row of camera K's image (at T_cam_base, optical frame), the columns lo..hi (inclusive;
  // lo > hi: none) outside which no pixel's ray meets the volume: a point it contains, seen by
  // that camera, lies on the ray of a pixel in them. Each bounding sphere is bounded in the
  // image with a pixel of margin; a sphere reaching the camera's plane takes every pixel.
  struct ImageRows {
    std::vector<int> lo, hi;
  };
  ImageRows image_rows(const Intrinsics& K, const Eigen::Isometry3d& T_cam_base) const;

 private:
  struct Shape {
    Primitive primitive;
    Eigen::Isometry3d T_shape_base;  // primitive.T_base_shape.inverse(), the same doubles
    Eigen::Vector3f centre_base_m;
    float bound2_m2 = 0;  // squared bounding radius with float slack; inside() decides
  };
  std::vector<Shape> shapes_;
  Eigen::Vector3f lo_base_m_, hi_base_m_;  // the box around every bounding sphere
};

}  // namespace pcavr::cloud
