#include "haptics/seen_free_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcavr::haptics {
namespace {

constexpr double kNear_m = 1e-3;  // a sphere reaching this close to the camera centre sees the whole image
constexpr float kInf = std::numeric_limits<float>::infinity();

// Sphere (centre, radius) -> the pixel columns/rows its rays can meet, as [lo, hi] of X/Z (or Y/Z).
void ratio_bounds(double x, double z, double R, double* lo, double* hi) {
  *lo = (x - R) / (x - R >= 0 ? z + R : z - R);
  *hi = (x + R) / (x + R >= 0 ? z - R : z + R);
}

// Time of impact of a sphere moving p0 -> p0 + d with a ball of radius r at the origin of m = p0 - P.
double ball_impact(const Vec3& m, const Vec3& d, double r) {
  const double a = d.squaredNorm(), b = d.dot(m), c = m.squaredNorm() - r * r;
  if (b >= 0) return 2.0;  // moving away (or already touching and leaving)
  if (c <= 0) return 0.0;
  const double disc = b * b - a * c;
  if (disc < 0) return 2.0;
  return (-b - std::sqrt(disc)) / a;
}

}  // namespace

double half_line_impact(const HalfLine& h, const Vec3& p0, const Vec3& d, double r) {
  const Vec3 m = p0 - h.start_m;
  double t = h.cap ? ball_impact(m, d, r) : 2.0;  // the start's cap (also every entry through the disc at the start)
  // The cylinder side, axial coordinate >= 0.
  const double mu = m.dot(h.dir), du = d.dot(h.dir);
  const Vec3 mp = m - mu * h.dir, dp = d - du * h.dir;
  const double a = dp.squaredNorm(), b = mp.dot(dp), c = mp.squaredNorm() - r * r;
  if (b < 0 && a > 1e-300) {
    double tc = 2.0;
    if (c <= 0) {
      if (mu >= 0) tc = 0.0;
    } else {
      const double disc = b * b - a * c;
      if (disc >= 0) {
        tc = (-b - std::sqrt(disc)) / a;
        if (mu + tc * du < 0) tc = 2.0;  // enters the infinite cylinder before the start: the cap's case
      }
    }
    t = std::min(t, tc);
  }
  return t <= 1.0 ? t : 2.0;
}

Vec3 closest_on_half_line(const HalfLine& h, const Vec3& q) {
  return h.start_m + std::max(0.0, (q - h.start_m).dot(h.dir)) * h.dir;
}

namespace {

// forbidden_label() asked only when the label changes: neighbouring pixels and points mostly
// share one, and the question costs a map look-up behind a std::function.
class LabelRule {
 public:
  explicit LabelRule(const std::function<bool(std::int32_t)>& rule) : rule_(rule), forbidden_(rule(label_)) {}
  bool forbidden(std::int32_t label) {
    if (label != label_) {
      label_ = label;
      forbidden_ = rule_(label);
    }
    return forbidden_;
  }

 private:
  const std::function<bool(std::int32_t)>& rule_;
  std::int32_t label_ = cloud::kLabelNone;
  bool forbidden_;
};

}  // namespace

void SeenFreeSpace::build(const SeenFreeSpaceSettings& s, const cloud::DepthView* view, const cloud::PointCloud& cloud,
                          const std::function<bool(std::int32_t)>& forbidden_label) {
  const bool want_depth = s.mode == SeenFreeMode::kDepthMap || s.mode == SeenFreeMode::kBoth;
  const bool want_support = s.mode == SeenFreeMode::kSupport || s.mode == SeenFreeMode::kBoth;
  depth_active_ = want_depth && view && !view->empty();
  frustum_ = depth_active_ && s.outside_frustum_forbidden;
  if (depth_active_) {
    const bool same_camera = K_.width == view->K.width && K_.height == view->K.height && K_.fx_px == view->K.fx_px &&
                             K_.fy_px == view->K.fy_px && K_.cx_px == view->K.cx_px && K_.cy_px == view->K.cy_px;
    K_ = view->K;
    if (!same_camera || ray_.empty()) {
      // Unit ray of every pixel centre, camera frame (once per camera, not per frame).
      ray_.resize(static_cast<std::size_t>(K_.width) * K_.height);
      for (int v = 0; v < K_.height; ++v)
        for (int u = 0; u < K_.width; ++u)
          ray_[static_cast<std::size_t>(v) * K_.width + u] =
              Vec3((u - K_.cx_px) / K_.fx_px, (v - K_.cy_px) / K_.fy_px, 1.0).normalized().cast<float>();
    }
    T_cloud_cam_ = view->T_cloud_cam;
    T_cam_cloud_ = view->T_cloud_cam.inverse();
    const std::size_t N = view->range_m.size();
    range_m_.resize(N);
    covered_.resize(N);
    const float cap = s.max_range_m > 0 ? static_cast<float>(s.max_range_m) : kInf;
    LabelRule rule(forbidden_label);
    for (std::size_t i = 0; i < N; ++i) {
      // A pixel of a label that is no forbidden region (the target) imposes nothing; a hole, when
      // holes are allowed, and a pixel without constraint (the arm's own) only the range limit.
      const float r = view->range_m[i];
      const bool constrains = rule.forbidden(i < view->label.size() ? view->label[i] : cloud::kLabelNone);
      const bool open = !(r >= 0) || r == kInf || (r == cloud::DepthView::kHole && !s.holes_forbidden);
      range_m_[i] = !constrains ? kInf : open ? cap : std::min(r, cap);
      // Its start is a point of the cloud: the point constraint keeps the tool off it already.
      covered_[i] = i < view->in_cloud.size() && view->in_cloud[i] && range_m_[i] == r;
    }
    tiles_x_ = (K_.width + kTile - 1) / kTile;
    tiles_y_ = (K_.height + kTile - 1) / kTile;
    tile_min_m_.assign(static_cast<std::size_t>(tiles_x_) * tiles_y_, kInf);
    for (int v = 0; v < K_.height; ++v)
      for (int u = 0; u < K_.width; ++u) {
        float& t = tile_min_m_[static_cast<std::size_t>(v / kTile) * tiles_x_ + u / kTile];
        t = std::min(t, range_m_[static_cast<std::size_t>(v) * K_.width + u]);
      }
    // Side planes through the outer edges of the border pixels, normals pointing inwards.
    const double xl = (-0.5 - K_.cx_px) / K_.fx_px, xr = (K_.width - 0.5 - K_.cx_px) / K_.fx_px;
    const double yt = (-0.5 - K_.cy_px) / K_.fy_px, yb = (K_.height - 0.5 - K_.cy_px) / K_.fy_px;
    frustum_n_ = {Vec3(1, 0, -xl).normalized(), Vec3(-1, 0, xr).normalized(), Vec3(0, 1, -yt).normalized(),
                  Vec3(0, -1, yb).normalized()};
  }
  // The support assumption is about what a camera saw, in a z-up (robot base) frame: a scene
  // cloud samples every face exactly and has nothing unseen.
  support_active_ = false;
  if (!want_support || !view || view->empty() || cloud.frame != "base") return;
  cell_m_ = s.support_cell_m;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  const bool labelled = cloud.has_labels();
  LabelRule rule(forbidden_label);
  auto is_object = [&](std::size_t i) {
    const std::int32_t l = labelled ? cloud.label[i] : 1;
    return l != cloud::kLabelNone && rule.forbidden(l) && cloud.p_m[i].allFinite();
  };
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (is_object(i)) {
      lo = lo.cwiseMin(cloud.p_m[i].head<2>().cast<double>());
      hi = hi.cwiseMax(cloud.p_m[i].head<2>().cast<double>());
    }
  if (lo.x() > hi.x()) return;
  grid_min_m_ = lo;
  nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) / cell_m_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) / cell_m_)) + 1;
  top_m_.assign(static_cast<std::size_t>(nx_) * ny_, Eigen::Vector3f(0, 0, -kInf));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!is_object(i)) continue;
    const int ix = std::min(nx_ - 1, static_cast<int>((cloud.p_m[i].x() - lo.x()) / cell_m_));
    const int iy = std::min(ny_ - 1, static_cast<int>((cloud.p_m[i].y() - lo.y()) / cell_m_));
    Eigen::Vector3f& top = top_m_[static_cast<std::size_t>(iy) * nx_ + ix];
    if (cloud.p_m[i].z() > top.z()) top = cloud.p_m[i];
  }
  support_active_ = true;
}

// Every pixel half-line that can come within R of the segment c0-c1 (camera frame).
template <class F>
void SeenFreeSpace::for_each_pixel_line(const Vec3& c0, const Vec3& c1, double R, F&& f) const {
  // The capsule's image is inside the union of its end spheres' boxes (projection keeps convexity).
  double ulo = 1e300, uhi = -1e300, vlo = 1e300, vhi = -1e300;
  bool whole = false;
  for (const Vec3* c : {&c0, &c1}) {
    if (c->z() - R <= kNear_m) {
      whole = true;
      break;
    }
    double lo, hi;
    ratio_bounds(c->x(), c->z(), R, &lo, &hi);
    ulo = std::min(ulo, K_.fx_px * lo + K_.cx_px);
    uhi = std::max(uhi, K_.fx_px * hi + K_.cx_px);
    ratio_bounds(c->y(), c->z(), R, &lo, &hi);
    vlo = std::min(vlo, K_.fy_px * lo + K_.cy_px);
    vhi = std::max(vhi, K_.fy_px * hi + K_.cy_px);
  }
  const int u0 = whole ? 0 : std::max(0, static_cast<int>(std::floor(ulo)));
  const int u1 = whole ? K_.width - 1 : std::min(K_.width - 1, static_cast<int>(std::ceil(uhi)));
  const int v0 = whole ? 0 : std::max(0, static_cast<int>(std::floor(vlo)));
  const int v1 = whole ? K_.height - 1 : std::min(K_.height - 1, static_cast<int>(std::ceil(vhi)));
  if (u0 > u1 || v0 > v1) return;
  // No half-line point is nearer the camera than its start: a start beyond the capsule's
  // farthest range + R cannot touch it (whole tiles first, then per pixel along its own ray).
  const double reach = std::max(c0.norm(), c1.norm()) + R;
  for (int ty = v0 / kTile; ty <= v1 / kTile; ++ty)
    for (int tx = u0 / kTile; tx <= u1 / kTile; ++tx) {
      if (tile_min_m_[static_cast<std::size_t>(ty) * tiles_x_ + tx] > reach) continue;
      const int ya = std::max(v0, ty * kTile), yb = std::min(v1, ty * kTile + kTile - 1);
      const int xa = std::max(u0, tx * kTile), xb = std::min(u1, tx * kTile + kTile - 1);
      for (int v = ya; v <= yb; ++v) {
        const std::size_t row = static_cast<std::size_t>(v) * K_.width;
        for (int u = xa; u <= xb; ++u) {
          const double s0 = range_m_[row + u];
          if (s0 > reach) continue;
          const Vec3 dir = ray_[row + u].cast<double>();
          // The segment's nearest half-line point is the start when the whole segment projects
          // in front of it: then a covered start (a cloud point) adds nothing to the points.
          const double ahead = s0 - std::max(dir.dot(c0), dir.dot(c1));
          if (ahead >= R || (ahead > 0 && covered_[row + u])) continue;
          f(HalfLine{s0 * dir, dir, !covered_[row + u]});
        }
      }
    }
}

// Every support column that can come within R of the segment c0-c1 (cloud frame).
template <class F>
void SeenFreeSpace::for_each_column(const Vec3& c0, const Vec3& c1, double R, F&& f) const {
  const Vec3 lo = c0.cwiseMin(c1).array() - R, hi = c0.cwiseMax(c1).array() + R;
  const int ix0 = std::max(0, static_cast<int>(std::floor((lo.x() - grid_min_m_.x()) / cell_m_)));
  const int ix1 = std::min(nx_ - 1, static_cast<int>(std::floor((hi.x() - grid_min_m_.x()) / cell_m_)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((lo.y() - grid_min_m_.y()) / cell_m_)));
  const int iy1 = std::min(ny_ - 1, static_cast<int>(std::floor((hi.y() - grid_min_m_.y()) / cell_m_)));
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) {
      const Eigen::Vector3f& top = top_m_[static_cast<std::size_t>(iy) * nx_ + ix];
      if (top.z() < lo.z()) continue;  // the column lies wholly below the capsule
      f(HalfLine{top.cast<double>(), -Vec3::UnitZ(), false});  // its top is a cloud point
    }
}

// Every unseen half-line near the segment c0-c1 (cloud frame), handed over in the cloud frame.
template <class F>
void SeenFreeSpace::for_each_element(const Vec3& c0, const Vec3& c1, double R, F&& on_line) const {
  if (depth_active_) {
    for_each_pixel_line(T_cam_cloud_ * c0, T_cam_cloud_ * c1, R, [&](const HalfLine& h) {
      on_line(HalfLine{T_cloud_cam_ * h.start_m, T_cloud_cam_.linear() * h.dir, h.cap});
    });
  }
  if (support_active_) for_each_column(c0, c1, R, on_line);
}

UnseenHit SeenFreeSpace::sweep(const Vec3& p0, const Vec3& d, double r, bool want_clearance) const {
  UnseenHit hit;
  hit.start_clearance_m = r + 1;
  if (!active()) return hit;
  const double L = d.norm();
  HalfLine first{};
  // Chunks of 2 r in order, as for the points: the first chunk holding a contact before its own
  // end holds the sweep's first contact, so a goal far behind the boundary costs one chunk.
  const double n_chunks = r > 0 ? std::ceil(L / (2 * r)) : 1.0;
  const int chunks = n_chunks <= 64 ? std::max(1, static_cast<int>(n_chunks)) : 1;
  for (int k = 0; k < chunks && hit.t > static_cast<double>(k) / chunks; ++k) {
    const double t0 = static_cast<double>(k) / chunks, t1 = static_cast<double>(k + 1) / chunks;
    for_each_element(p0 + t0 * d, p0 + t1 * d, r + 1e-6, [&](const HalfLine& h) {
      if (want_clearance) hit.start_clearance_m = std::min(hit.start_clearance_m, (p0 - closest_on_half_line(h, p0)).norm());
      const double t = L > 0 ? half_line_impact(h, p0, d, r) : 2.0;
      if (t < hit.t) {
        hit.t = t;
        first = h;
      }
    });
  }
  if (frustum_) {
    const Vec3 c = T_cam_cloud_ * p0, dc = T_cam_cloud_.linear() * d;
    for (int i = 0; i < 4; ++i) {
      const Vec3& n = frustum_n_[static_cast<std::size_t>(i)];
      const double s = n.dot(c), ds = n.dot(dc);
      hit.start_clearance_m = std::min(hit.start_clearance_m, s);
      if (!(ds < 0)) continue;
      const double t = s <= r ? 0.0 : (s - r) / -ds;
      if (t < hit.t && t <= 1.0) {
        hit.t = t;
        first = HalfLine{Vec3::Constant(std::numeric_limits<double>::quiet_NaN()), n};  // marks a plane
      }
    }
  }
  if (hit.t > 1.0) return hit;
  const Vec3 at = p0 + hit.t * d;
  if (first.start_m.allFinite()) {
    hit.point_m = closest_on_half_line(first, at);
  } else {
    const Vec3 n_cloud = T_cloud_cam_.linear() * first.dir;
    hit.point_m = at - n_cloud.dot(at - T_cloud_cam_.translation()) * n_cloud;
  }
  return hit;
}

double SeenFreeSpace::nearest(const Vec3& q, double max_m, Vec3* closest, Vec3* push_dir) const {
  double best = max_m + 1;
  if (!active()) return best;
  for_each_element(q, q, max_m, [&](const HalfLine& h) {
    const Vec3 x = closest_on_half_line(h, q);
    const double dist = (q - x).norm();
    if (dist >= best) return;
    best = dist;
    if (closest) *closest = x;
    // On the half-line itself the way out is back towards the seen side.
    if (push_dir) *push_dir = dist > 1e-12 ? Vec3((q - x) / dist) : Vec3(-h.dir);
  });
  if (frustum_) {
    const Vec3 c = T_cam_cloud_ * q;
    for (const Vec3& n : frustum_n_) {
      const double s = n.dot(c);
      if (s >= best) continue;
      best = s;
      const Vec3 n_cloud = T_cloud_cam_.linear() * n;
      if (closest) *closest = q - s * n_cloud;
      if (push_dir) *push_dir = n_cloud;
    }
  }
  return best;
}

double behind_measured_m(const cloud::DepthView& view, const Vec3& q_m) {
  if (view.empty()) return 0;
  const Vec3 c = view.T_cloud_cam.inverse() * q_m;
  if (!(c.z() > 0)) return 0;
  const int u = static_cast<int>(std::lround(view.K.fx_px * c.x() / c.z() + view.K.cx_px));
  const int v = static_cast<int>(std::lround(view.K.fy_px * c.y() / c.z() + view.K.cy_px));
  if (u < 0 || v < 0 || u >= view.K.width || v >= view.K.height) return 0;
  const float r = view.range_m[view.pixel(u, v)];
  if (!(r > 0) || !std::isfinite(r)) return 0;
  return c.norm() - r;
}

}  // namespace pcavr::haptics
