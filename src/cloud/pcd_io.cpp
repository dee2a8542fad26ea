#include "cloud/pcd_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

namespace pcavr::cloud {

namespace {

bool has_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return true;
  return false;
}

// PCL's reader trusts the header; check that it is one before handing the file over.
bool looks_like_pcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  bool fields = false, data = false;
  for (int n = 0; n < 32 && std::getline(in, line); ++n) {
    if (line.empty() || line[0] == '#') continue;
    const std::string key = line.substr(0, line.find(' '));
    static const char* known[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    if (std::find(std::begin(known), std::end(known), key) == std::end(known)) return false;
    fields |= key == "FIELDS";
    if (key == "DATA") {
      data = true;
      break;
    }
  }
  return fields && data;
}

}  // namespace

PointCloud read_pcd(const std::string& path, std::size_t* dropped_nan) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": PCD file not found");
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (!looks_like_pcd(path) || reader.read(path, blob) < 0) throw InputError(path + ": not a readable PCD file");
  if (!has_field(blob, "x") || !has_field(blob, "y") || !has_field(blob, "z"))
    throw InputError(path + ": PCD has no x, y, z fields");
  const bool rgb = has_field(blob, "rgb") || has_field(blob, "rgba");
  const bool label = has_field(blob, "label");

  pcl::PointCloud<pcl::PointXYZRGBL> pts;
  pcl::fromPCLPointCloud2(blob, pts);
  PointCloud out;
  out.p_m.reserve(pts.size());
  std::size_t nan = 0;
  for (const auto& p : pts) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++nan;
      continue;
    }
    out.p_m.emplace_back(p.x, p.y, p.z);
    if (rgb) out.rgb.push_back(p.rgba & 0x00FFFFFFu);
    if (label) out.label.push_back(static_cast<std::int32_t>(p.label));
  }
  if (dropped_nan) *dropped_nan = nan;
  return out;
}

void write_pcd(const std::string& path, const PointCloud& cloud) {
  const std::string tmp = path + ".partial";
  int rc = 0;
  if (cloud.has_labels() || cloud.has_rgb()) {
    pcl::PointCloud<pcl::PointXYZRGBL> pts;
    pts.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      auto& p = pts[i];
      p.x = cloud.p_m[i].x();
      p.y = cloud.p_m[i].y();
      p.z = cloud.p_m[i].z();
      p.rgba = cloud.has_rgb() ? (cloud.rgb[i] | 0xFF000000u) : 0xFFFFFFFFu;
      p.label = cloud.has_labels() ? static_cast<std::uint32_t>(cloud.label[i]) : 0u;
    }
    pts.width = static_cast<std::uint32_t>(pts.size());
    pts.height = 1;
    rc = pts.empty() ? pcl::io::savePCDFile(tmp, pts, false) : pcl::io::savePCDFileBinary(tmp, pts);
  } else {
    pcl::PointCloud<pcl::PointXYZ> pts;
    pts.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) pts[i] = pcl::PointXYZ(cloud.p_m[i].x(), cloud.p_m[i].y(), cloud.p_m[i].z());
    pts.width = static_cast<std::uint32_t>(pts.size());
    pts.height = 1;
    rc = pts.empty() ? pcl::io::savePCDFile(tmp, pts, false) : pcl::io::savePCDFileBinary(tmp, pts);
  }
  if (rc < 0) {
    std::filesystem::remove(tmp);
    throw RuntimeError(path + ": cannot write PCD");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace pcavr::cloud
