#include "cloud/pcd_io.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>
#include <pcl/console/print.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/files.hpp"

namespace pcavr::cloud {

namespace {

bool has_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return true;
  return false;
}

// Whether `tok` is a non-negative integer of at most 9 digits (within int for PCL's parser).
bool small_count(const std::string& tok) {
  return !tok.empty() && tok.size() <= 9 && std::all_of(tok.begin(), tok.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// One header line's values, by its key: what PCL's parser will accept without trusting more
// than it should (`n_fields`: the FIELDS count, once seen).
bool header_values_ok(const std::string& key, const std::vector<std::string>& v, std::size_t& n_fields) {
  const auto all = [&](auto pred) { return std::all_of(v.begin(), v.end(), pred); };
  if (key == "FIELDS") {
    n_fields = v.size();
    return !v.empty() && all([](const std::string& t) {
      return std::all_of(t.begin(), t.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
    });
  }
  if (key == "SIZE")
    return n_fields && v.size() == n_fields && all([](const std::string& t) { return t == "1" || t == "2" || t == "4" || t == "8"; });
  if (key == "TYPE") return n_fields && v.size() == n_fields && all([](const std::string& t) { return t == "I" || t == "U" || t == "F"; });
  if (key == "COUNT") return n_fields && v.size() == n_fields && all([](const std::string& t) { return small_count(t) && t != "0"; });
  if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") return v.size() == 1 && small_count(v[0]);
  if (key == "VIEWPOINT") return v.size() == 7;
  if (key == "VERSION") return v.size() == 1;
  if (key == "DATA") return v.size() == 1 && (v[0] == "ascii" || v[0] == "binary" || v[0] == "binary_compressed");
  return false;  // a key PCL does not know
}

// PCL's reader trusts the header (a malformed one has made it read freed memory): check that it
// is a plain one before handing the file over. Printable ASCII only, every key known, each key's
// values of the right count and kind, FIELDS before SIZE/TYPE/COUNT, and a DATA line.
bool looks_like_pcd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t n_fields = 0;
  bool size = false, type = false;
  for (int n = 0; n < 32 && std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!std::all_of(line.begin(), line.end(), [](char c) { return (c >= 0x20 && c < 0x7f) || c == '\t'; })) return false;
    std::istringstream words(line);
    std::string key, tok;
    words >> key;
    std::vector<std::string> values;
    while (words >> tok) values.push_back(tok);
    if (!header_values_ok(key, values, n_fields)) return false;
    size |= key == "SIZE";
    type |= key == "TYPE";
    if (key == "DATA") return size && type;
  }
  return false;
}

// PCL's conversions copy each field from its offset without checking it against the point size
// or the data against WIDTH x HEIGHT (a header like SIZE 4 0 0 reads past the data).
bool fields_fit(const pcl::PCLPointCloud2& blob) {
  for (const auto& f : blob.fields) {
    const auto size = static_cast<std::size_t>(pcl::getFieldSize(f.datatype));
    if (size == 0 || f.offset + size * std::max<std::size_t>(f.count, 1) > blob.point_step) return false;
  }
  const std::size_t rows = blob.height, row = static_cast<std::size_t>(blob.width) * blob.point_step;
  return blob.row_step >= row && blob.data.size() >= static_cast<std::size_t>(blob.row_step) * rows;
}

}  // namespace

PointCloud read_pcd(const std::string& path, std::size_t* dropped_nan, PcdGrid* grid) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": PCD file not found");
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  if (!looks_like_pcd(path)) throw InputError(path + ": not a readable PCD file");
  try {
    if (reader.read(path, blob, origin, orientation, version) < 0) throw InputError(path + ": not a readable PCD file");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {  // PCL's header parser throws what its own parsing throws (std::out_of_range, ...)
    throw InputError(path + ": not a readable PCD file (" + e.what() + ")");
  }
  if (!has_field(blob, "x") || !has_field(blob, "y") || !has_field(blob, "z"))
    throw InputError(path + ": PCD has no x, y, z fields");
  if (!fields_fit(blob)) throw InputError(path + ": PCD header's SIZE/TYPE/COUNT do not fit its points or data");
  if (dropped_nan) *dropped_nan = 0;
  if (grid) *grid = PcdGrid{};
  if (static_cast<std::size_t>(blob.width) * blob.height == 0) return PointCloud{};  // PCL indexes [0] even when empty
  const bool rgb = has_field(blob, "rgb") || has_field(blob, "rgba");
  const bool label = has_field(blob, "label");

  // Convert through the richest point type only when the file has those fields (PCL warns for
  // every missing field otherwise).
  pcl::PointCloud<pcl::PointXYZRGBL> pts;
  if (rgb || label) {
    pcl::fromPCLPointCloud2(blob, pts);
  } else {
    pcl::PointCloud<pcl::PointXYZ> xyz;
    pcl::fromPCLPointCloud2(blob, xyz);
    pts.resize(xyz.size());
    for (std::size_t i = 0; i < xyz.size(); ++i) {
      pts[i].x = xyz[i].x;
      pts[i].y = xyz[i].y;
      pts[i].z = xyz[i].z;
    }
  }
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
  if (grid && blob.height > 1) {
    grid->width = static_cast<int>(blob.width);
    grid->height = static_cast<int>(blob.height);
    grid->p_m.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const bool finite = std::isfinite(pts[i].x) && std::isfinite(pts[i].y) && std::isfinite(pts[i].z);
      grid->p_m[i] = finite ? Eigen::Vector3f(pts[i].x, pts[i].y, pts[i].z) : Eigen::Vector3f::Constant(NAN);
    }
    if (label) {
      grid->label.resize(pts.size());
      for (std::size_t i = 0; i < pts.size(); ++i) grid->label[i] = static_cast<std::int32_t>(pts[i].label);
    }
    grid->T_cloud_sensor = Eigen::Isometry3d::Identity();
    grid->T_cloud_sensor.linear() = orientation.normalized().toRotationMatrix().cast<double>();
    grid->T_cloud_sensor.translation() = origin.head<3>().cast<double>();
  }
  return out;
}

namespace {

// PCL indexes element 0 of the points when saving, even for an empty cloud: write that header here.
std::string empty_pcd() {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\n"
         "COUNT 1 1 1\nWIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
}

}  // namespace

void write_pcd(const std::string& path, const PointCloud& cloud) {
  if (cloud.empty()) {
    write_file_atomic(path, empty_pcd());
    return;
  }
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
    rc = pcl::io::savePCDFileBinary(tmp, pts);
  } else {
    pcl::PointCloud<pcl::PointXYZ> pts;
    pts.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) pts[i] = pcl::PointXYZ(cloud.p_m[i].x(), cloud.p_m[i].y(), cloud.p_m[i].z());
    pts.width = static_cast<std::uint32_t>(pts.size());
    pts.height = 1;
    rc = pcl::io::savePCDFileBinary(tmp, pts);
  }
  if (rc < 0) {
    std::filesystem::remove(tmp);
    throw RuntimeError(path + ": cannot write PCD");
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace pcavr::cloud
