#pragma once
// PCD files (PCL's format) for clouds with optional colour and label fields.
#include <string>

#include "cloud/point_cloud.hpp"

namespace pcavr::cloud {

// Reads x y z and, when present, rgb/rgba and label fields. NaN points (organised clouds keep
// them as holes) are dropped and counted in *dropped_nan. Throws InputError naming the file if
// it is missing or not a readable PCD with x, y, z.
PointCloud read_pcd(const std::string& path, std::size_t* dropped_nan = nullptr);

// Writes a binary PCD (x y z rgb label when present), atomically. An empty cloud writes a
// valid file with zero points.
void write_pcd(const std::string& path, const PointCloud& cloud);

}  // namespace pcavr::cloud
