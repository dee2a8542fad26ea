#pragma once
// The arm's padded volume as one point test: the model self-filter's, and the seen-free view's
// for the readings the filters removed. Built once per frame (the arm moves), it holds what the
// test needs per primitive (bounding sphere, the box around them, the inverse pose), so testing a
// point allocates nothing and gives the same answer as cloud::inside on each primitive.
#include <vector>

#include <Eigen/Geometry>

#include "cloud/self_filter.hpp"

namespace pcavr::cloud {

class ArmVolume {
 public:
  explicit ArmVolume(const std::vector<Primitive>& robot);

  // True if p (base frame, m) lies inside any padded primitive.
  bool contains(const Eigen::Vector3f& p_base_m) const;
  bool empty() const { return shapes_.empty(); }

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
