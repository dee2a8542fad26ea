#include "teleop/scene_cloud.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <mutex>
#include <utility>

#include "sim/model_cache.hpp"

#include "sim/urdf_to_mjcf.hpp"

namespace pcavr::teleop {

namespace {

struct Sampler {
  const SceneCloudSettings& s;
  cloud::PointCloud& out;
  std::int32_t label;
  Vec3 sum = Vec3::Zero();
  std::size_t n = 0;

  void add(const Vec3& p) {
    if ((p.array() < s.workspace_min_m.array()).any() || (p.array() > s.workspace_max_m.array()).any()) return;
    out.p_m.push_back(p.cast<float>());
    out.label.push_back(label);
    sum += p;
    ++n;
  }
  // A rectangle centred at c with half extents a, b along unit vectors u, v.
  void rect(const Vec3& c, const Vec3& u, double a, const Vec3& v, double b) {
    const int nu = std::max(1, static_cast<int>(std::ceil(2 * a / s.spacing_m)));
    const int nv = std::max(1, static_cast<int>(std::ceil(2 * b / s.spacing_m)));
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) add(c + (-a + 2 * a * i / nu) * u + (-b + 2 * b * j / nv) * v);
  }
  // The side of a cylinder (axis w, half height h): rings at most `spacing` apart, both ways.
  void tube(const Vec3& c, const Vec3& u, const Vec3& v, const Vec3& w, double r, double h, int min_ring) {
    const int k = std::max(min_ring, static_cast<int>(std::ceil(2 * M_PI * r / s.spacing_m)));
    const int nz = std::max(1, static_cast<int>(std::ceil(2 * h / s.spacing_m)));
    for (int j = 0; j <= nz; ++j)
      for (int i = 0; i < k; ++i) {
        const double phi = 2 * M_PI * i / k;
        add(c + (-h + 2 * h * j / nz) * w + r * (std::cos(phi) * u + std::sin(phi) * v));
      }
  }
  // The half sphere of radius r about c on the side of w: a Fibonacci spiral, one point per
  // spacing^2 of area as on a sphere.
  void dome(const Vec3& c, const Vec3& u, const Vec3& v, const Vec3& w, double r) {
    const int n = std::max(6, static_cast<int>(2 * M_PI * r * r / (s.spacing_m * s.spacing_m)));
    for (int i = 0; i < n; ++i) {
      const double z = 1 - (i + 0.5) / n, rho = std::sqrt(1 - z * z), phi = M_PI * (3 - std::sqrt(5.0)) * i;
      add(c + r * (rho * std::cos(phi) * u + rho * std::sin(phi) * v + z * w));
    }
  }
  void disc(const Vec3& c, const Vec3& u, const Vec3& v, double r) {
    add(c);
    for (double rho = s.spacing_m; rho <= r + 1e-9; rho += s.spacing_m) {
      const int k = std::max(6, static_cast<int>(std::ceil(2 * M_PI * rho / s.spacing_m)));
      for (int i = 0; i < k; ++i) {
        const double phi = 2 * M_PI * i / k;
        add(c + rho * (std::cos(phi) * u + std::sin(phi) * v));
      }
    }
  }
};

template <class T>
void append_bytes(std::string& key, const T* p, std::size_t n) {
  key.append(reinterpret_cast<const char*>(p), n * sizeof(T));
}

// Every input of the sampling, as bytes: equal keys give equal clouds.
std::string cloud_key(const sim::World& world, const SceneCloudSettings& s, const std::string& target_body,
                      const std::vector<std::string>& exclude) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  std::string key = world.scene_path();
  key += '\0' + target_body + '\0';
  for (const auto& e : exclude) key += e + '\0';
  append_bytes(key, &s.spacing_m, 1);
  append_bytes(key, s.workspace_min_m.data(), 3);
  append_bytes(key, s.workspace_max_m.data(), 3);
  for (int b = 0; b < m->nbody; ++b) key += world.body_name(b) + '\0';
  const std::vector<bool>& arm = world.arm().is_arm_body;
  for (int b = 0; b < m->nbody; ++b) key += arm[static_cast<std::size_t>(b)] ? '1' : '0';
  append_bytes(key, m->geom_bodyid, static_cast<std::size_t>(m->ngeom));
  append_bytes(key, m->geom_type, static_cast<std::size_t>(m->ngeom));
  append_bytes(key, m->geom_contype, static_cast<std::size_t>(m->ngeom));
  append_bytes(key, m->geom_size, 3 * static_cast<std::size_t>(m->ngeom));
  append_bytes(key, d->geom_xpos, 3 * static_cast<std::size_t>(m->ngeom));
  append_bytes(key, d->geom_xmat, 9 * static_cast<std::size_t>(m->ngeom));
  return key;
}

struct CloudMemo {
  std::mutex mu;
  std::deque<std::pair<std::string, SceneCloud>> entries;  // newest first
  static constexpr std::size_t kMax = 8;
};

CloudMemo& memo() {
  static CloudMemo* c = new CloudMemo;
  return *c;
}

SceneCloud sample_uncached(const sim::World& world, const SceneCloudSettings& s, const std::string& target_body,
                           const std::vector<std::string>& exclude);

}  // namespace

SceneCloud sample_scene_cloud(const sim::World& world, const SceneCloudSettings& s, const std::string& target_body,
                              const std::vector<std::string>& exclude) {
  if (!sim::model_cache_enabled()) return sample_uncached(world, s, target_body, exclude);
  std::string key = cloud_key(world, s, target_body, exclude);
  CloudMemo& c = memo();
  {
    std::lock_guard<std::mutex> lock(c.mu);
    for (const auto& [k, cloud] : c.entries)
      if (k == key) return cloud;
  }
  SceneCloud fresh = sample_uncached(world, s, target_body, exclude);
  std::lock_guard<std::mutex> lock(c.mu);
  c.entries.emplace_front(std::move(key), fresh);
  if (c.entries.size() > CloudMemo::kMax) c.entries.pop_back();
  return fresh;
}

namespace {

SceneCloud sample_uncached(const sim::World& world, const SceneCloudSettings& s, const std::string& target_body,
                           const std::vector<std::string>& exclude) {
  const mjModel* m = world.model();
  const mjData* d = world.data();
  SceneCloud sc;
  std::int32_t next_label = 1;
  for (int b = 1; b < m->nbody; ++b) {
    if (world.arm().is_arm_body[static_cast<std::size_t>(b)]) continue;
    const std::string name = world.body_name(b);
    if (std::find(exclude.begin(), exclude.end(), name) != exclude.end()) continue;
    const bool object = name.rfind("obstacle_", 0) == 0 || name.rfind("target_", 0) == 0;
    Sampler smp{s, sc.cloud, object ? next_label : cloud::kLabelNone};
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != b || (m->geom_contype[g] & sim::kEnvContype) == 0) continue;
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->geom_xmat + 9 * g);
      const Vec3 c(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
      const mjtNum* size = m->geom_size + 3 * g;
      const Vec3 ax = R.col(0), ay = R.col(1), az = R.col(2);
      switch (m->geom_type[g]) {
        case mjGEOM_BOX:
          for (int sign : {-1, 1}) {
            smp.rect(c + sign * size[2] * az, ax, size[0], ay, size[1]);
            smp.rect(c + sign * size[0] * ax, ay, size[1], az, size[2]);
            smp.rect(c + sign * size[1] * ay, ax, size[0], az, size[2]);
          }
          break;
        case mjGEOM_CYLINDER: {
          const double r = size[0], h = size[1];
          for (int sign : {-1, 1}) smp.disc(c + sign * h * az, ax, ay, r);
          smp.tube(c, ax, ay, az, r, h, 8);
          break;
        }
        case mjGEOM_CAPSULE: {  // the cylinder's side between two half spheres
          const double r = size[0], h = size[1];
          smp.tube(c, ax, ay, az, r, h, 8);
          for (int sign : {-1, 1}) smp.dome(c + sign * h * az, ax, sign * ay, sign * az, r);
          break;
        }
        case mjGEOM_SPHERE: {
          const double r = size[0];
          const int n = std::max(12, static_cast<int>(4 * M_PI * r * r / (s.spacing_m * s.spacing_m)));
          for (int i = 0; i < n; ++i) {  // Fibonacci sphere
            const double z = 1 - 2 * (i + 0.5) / n, rho = std::sqrt(1 - z * z), phi = M_PI * (3 - std::sqrt(5.0)) * i;
            smp.add(c + r * (rho * std::cos(phi) * ax + rho * std::sin(phi) * ay + z * az));
          }
          break;
        }
        default:
          break;  // planes (the floor) and meshes are not sampled
      }
    }
    if (object && smp.n > 0) {
      cloud::Cluster cl;
      cl.label = next_label++;
      cl.name = name;
      cl.is_target = name == target_body;
      cl.centroid_m = smp.sum / static_cast<double>(smp.n);
      cl.points = smp.n;
      sc.clusters.push_back(cl);
    }
  }
  return sc;
}

}  // namespace

}  // namespace pcavr::teleop
