#pragma once
// PCD files (PCL's format) for clouds with optional colour and label fields.
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "cloud/point_cloud.hpp"

namespace pcavr::cloud {

// An organised PCD's grid (HEIGHT > 1): every pixel's point in the file's frame (NaN where the
// sensor had no reading) and the sensor pose of its VIEWPOINT header (the sensor in the cloud's
// frame: identity for a capture in the camera's own frame).
struct PcdGrid {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> p_m;
  std::vector<std::int32_t> label;  // empty without a label field
  Eigen::Isometry3d T_cloud_sensor = Eigen::Isometry3d::Identity();
};

// Reads x y z and, when present, rgb/rgba and label fields. NaN points (organised clouds keep
// them as holes) are dropped and counted in *dropped_nan; `grid` (when given) receives the
// organisation of an organised file (width 0 otherwise). Throws InputError naming the file if it
// is missing or not a readable PCD with x, y, z.
PointCloud read_pcd(const std::string& path, std::size_t* dropped_nan = nullptr, PcdGrid* grid = nullptr);

// Writes a binary PCD (x y z rgb label when present), atomically. An empty cloud writes a
// valid file with zero points.
void write_pcd(const std::string& path, const PointCloud& cloud);

}  // namespace pcavr::cloud
