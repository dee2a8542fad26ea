#pragma once
// Procedural clouds for tests and benchmarks: analytic shapes sampled at Kinect-like spacing,
// and a ray-cast "Kinect" view of a table with boxes and cylinders (every pixel hits, so a
// W x H image gives exactly W*H points). Header-only; seeded.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "cloud/point_cloud.hpp"
#include "core/math.hpp"
#include "core/rng.hpp"

namespace pcavr::testing {

using cloud::PointCloud;

inline void add_point(PointCloud& c, const Vec3& p, std::int32_t label) {
  c.p_m.emplace_back(p.cast<float>());
  c.label.push_back(label);
}

// Square grid on z = z0 (spacing s), |x|,|y| <= half.
inline PointCloud plane_cloud(double s, double half, double z0 = 0.0, std::int32_t label = 1) {
  PointCloud c;
  const int n = static_cast<int>(std::floor(half / s));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) add_point(c, Vec3(i * s, j * s, z0), label);
  return c;
}

// Surface of an axis-aligned box sampled on each face at spacing s.
inline PointCloud box_cloud(const Vec3& lo, const Vec3& hi, double s, std::int32_t label = 1) {
  PointCloud c;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const int nu = std::max(1, static_cast<int>(std::round((hi[u] - lo[u]) / s)));
    const int nv = std::max(1, static_cast<int>(std::round((hi[v] - lo[v]) / s)));
    for (int side = 0; side < 2; ++side)
      for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) {
          Vec3 p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / nu;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / nv;
          add_point(c, p, label);
        }
  }
  return c;
}

// Sphere surface, Fibonacci lattice with about spacing s.
inline PointCloud sphere_cloud(const Vec3& centre, double radius, double s, std::int32_t label = 1) {
  PointCloud c;
  const int n = static_cast<int>(4 * M_PI * radius * radius / (s * s));
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double r = std::sqrt(1 - z * z);
    const double phi = golden * i;
    add_point(c, centre + radius * Vec3(r * std::cos(phi), r * std::sin(phi), z), label);
  }
  return c;
}

inline double box_sdf(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  const Vec3 c = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  const Vec3 q = (p - c).cwiseAbs() - h;
  return q.cwiseMax(0.0).norm() + std::min(0.0, q.maxCoeff());
}

// Gaussian noise on every coordinate (sigma_m), seeded.
inline void add_noise(PointCloud& c, double sigma_m, std::uint64_t seed) {
  Rng rng = make_rng(seed, 7);
  std::normal_distribution<float> n(0.0f, static_cast<float>(sigma_m));
  for (auto& p : c.p_m) p += Eigen::Vector3f(n(rng), n(rng), n(rng));
}

// Removes points within hole_radius of each centre (holes in the cloud).
inline void punch_holes(PointCloud& c, const std::vector<Vec3>& centres, double hole_radius) {
  PointCloud out;
  for (std::size_t i = 0; i < c.size(); ++i) {
    bool keep = true;
    for (const auto& h : centres) keep &= (c.p_m[i].cast<double>() - h).norm() > hole_radius;
    if (keep) add_point(out, c.p_m[i].cast<double>(), c.label[i]);
  }
  c = out;
}

inline PointCloud merge(std::vector<PointCloud> parts) {
  PointCloud out;
  for (auto& p : parts) {
    out.p_m.insert(out.p_m.end(), p.p_m.begin(), p.p_m.end());
    out.label.insert(out.label.end(), p.label.begin(), p.label.end());
  }
  return out;
}

// ---- Kinect-like view of a work table -------------------------------------------------------

struct SceneBox {
  Vec3 lo, hi;
  std::int32_t label;
};
struct SceneCylinder {  // vertical, standing on the table
  Vec3 base;
  double radius, height;
  std::int32_t label;
};

struct TableScene {
  std::vector<SceneBox> boxes = {
      {Vec3(-0.25, 0.05, 0.0), Vec3(-0.13, 0.17, 0.15), 1},   // obstacle
      {Vec3(0.05, -0.10, 0.0), Vec3(0.20, 0.02, 0.10), 2},    // obstacle
      {Vec3(0.22, 0.18, 0.0), Vec3(0.28, 0.24, 0.06), 4},     // target
      {Vec3(-0.06, 0.06, 0.0), Vec3(0.0, 0.14, 0.12), 5},     // obstacle
  };
  std::vector<SceneCylinder> cylinders = {{Vec3(-0.05, 0.22, 0.0), 0.04, 0.20, 3}};
  Vec3 camera_m = Vec3(0.0, -0.75, 0.95);  // looking at the table centre from the front, above
  Vec3 look_at_m = Vec3(0.0, 0.05, 0.0);
};

inline bool ray_box(const Vec3& o, const Vec3& d, const Vec3& lo, const Vec3& hi, double* t_out) {
  double t0 = 0, t1 = 1e30;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (o[a] < lo[a] || o[a] > hi[a]) return false;
      continue;
    }
    double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  *t_out = t0;
  return true;
}

inline bool ray_cylinder(const Vec3& o, const Vec3& d, const SceneCylinder& c, double* t_out) {
  double best = 1e30;
  const double ox = o.x() - c.base.x(), oy = o.y() - c.base.y();
  const double a = d.x() * d.x() + d.y() * d.y(), b = ox * d.x() + oy * d.y(), cc = ox * ox + oy * oy - c.radius * c.radius;
  const double disc = b * b - a * cc;
  if (a > 1e-15 && disc >= 0) {
    const double t = (-b - std::sqrt(disc)) / a;
    const double z = o.z() + t * d.z();
    if (t > 0 && z >= c.base.z() && z <= c.base.z() + c.height) best = t;
  }
  if (std::abs(d.z()) > 1e-15) {  // top cap
    const double t = (c.base.z() + c.height - o.z()) / d.z();
    const double x = o.x() + t * d.x() - c.base.x(), y = o.y() + t * d.y() - c.base.y();
    if (t > 0 && x * x + y * y <= c.radius * c.radius) best = std::min(best, t);
  }
  if (best >= 1e30) return false;
  *t_out = best;
  return true;
}

// width x height pixels (640x480 -> 307,200 points; 320x240 -> 76,800), focal 525 px at 640 wide,
// axial noise sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 when noisy. Table (label 0) is z = 0.
inline PointCloud kinect_table_cloud(int width, int height, bool noisy = false, std::uint64_t seed = 1,
                                     const TableScene& scene = TableScene()) {
  PointCloud c;
  c.p_m.reserve(static_cast<std::size_t>(width) * height);
  c.label.reserve(static_cast<std::size_t>(width) * height);
  const double f = 525.0 * width / 640.0, cx = 0.5 * (width - 1), cy = 0.5 * (height - 1);
  const Vec3 fwd = (scene.look_at_m - scene.camera_m).normalized();
  const Vec3 right = fwd.cross(Vec3::UnitZ()).normalized();
  const Vec3 down = fwd.cross(right);
  Rng rng = make_rng(seed, 11);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const Vec3 d = (fwd + ((u - cx) / f) * right + ((v - cy) / f) * down);
      const Vec3& o = scene.camera_m;
      double best = d.z() < 0 ? -o.z() / d.z() : 1e30;
      std::int32_t label = 0;
      for (const auto& b : scene.boxes) {
        double t;
        if (ray_box(o, d, b.lo, b.hi, &t) && t > 0 && t < best) best = t, label = b.label;
      }
      for (const auto& cy_ : scene.cylinders) {
        double t;
        if (ray_cylinder(o, d, cy_, &t) && t < best) best = t, label = cy_.label;
      }
      if (best >= 1e30) continue;
      double depth = best;  // d has unit forward component: t is the depth along the optical axis
      if (noisy) depth += (0.0012 + 0.0019 * (depth - 0.4) * (depth - 0.4)) * gauss(rng);
      add_point(c, o + depth * d, label);
    }
  return c;
}

}  // namespace pcavr::testing
