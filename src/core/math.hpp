#pragma once
// Small Eigen aliases used across modules. Names of variables carry frame and unit
// (p_base_m: a position in the robot base frame, in metres).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pcavr {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Iso3 = Eigen::Isometry3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

}  // namespace pcavr
