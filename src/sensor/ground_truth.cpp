#include "sensor/ground_truth.hpp"

#include <random>

#include "core/error.hpp"

namespace pcavr::sensor {

Mat3 aruco_in_marker_body() {
  // The plane's texture is drawn with the image's top row towards the body's +y and its left
  // column towards -x: the ArUco frame coincides with the marker body frame.
  return Mat3::Identity();
}

Iso3 true_marker_pose_base(const mjModel* m, const mjData* d) {
  const int site = mj_name2id(m, mjOBJ_SITE, "marker_centre");
  if (site < 0) throw InputError("scene has no site 'marker_centre' (the marker's top centre)");
  Iso3 T = Iso3::Identity();
  Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = d->site_xmat[9 * site + 3 * r + c];
  T.linear() = R * aruco_in_marker_body();
  T.translation() = Vec3(d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]);
  return T;
}

Iso3 measured_marker_pose_base(const mjModel* m, const mjData* d, const TouchError& err, Rng& rng) {
  Iso3 T = true_marker_pose_base(m, d);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Vec3 dp(n01(rng), n01(rng), n01(rng));
  const double dyaw = n01(rng);
  T.translation() += err.position_sigma_m * dp;
  T.linear() = T.linear() * Eigen::AngleAxisd(err.yaw_sigma_rad * dyaw, Vec3::UnitZ()).toRotationMatrix();
  return T;
}

void geom_ids_to_bodies(const mjModel* m, cloud::LabelImage& ids) {
  for (auto& id : ids.id) id = (id >= 0 && id < m->ngeom) ? m->geom_bodyid[id] : -1;
}

cloud::LabelImage geom_to_body(const mjModel* m, const cloud::LabelImage& geom_id) {
  cloud::LabelImage out = geom_id;
  geom_ids_to_bodies(m, out);
  return out;
}

std::vector<cloud::Primitive> arm_primitives(const mjModel* m, const mjData* d, const std::vector<bool>& is_arm_body,
                                             double margin_m) {
  std::vector<cloud::Primitive> out;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b < 0 || static_cast<std::size_t>(b) >= is_arm_body.size() || !is_arm_body[b]) continue;
    cloud::Primitive p;
    p.padding_m = margin_m;
    p.size = Vec3(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2]);
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE: p.type = cloud::Primitive::Type::kSphere; break;
      case mjGEOM_CAPSULE: p.type = cloud::Primitive::Type::kCapsule; break;
      case mjGEOM_CYLINDER: p.type = cloud::Primitive::Type::kCylinder; break;
      case mjGEOM_BOX: p.type = cloud::Primitive::Type::kBox; break;
      case mjGEOM_ELLIPSOID: p.type = cloud::Primitive::Type::kEllipsoid; break;
      default:
        // Meshes and others: a bounding sphere of radius geom_rbound.
        p.type = cloud::Primitive::Type::kSphere;
        p.size = Vec3(m->geom_rbound[g], 0, 0);
        break;
    }
    Mat3 R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) R(r, c) = d->geom_xmat[9 * g + 3 * r + c];
    p.T_base_shape.linear() = R;
    p.T_base_shape.translation() = Vec3(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    out.push_back(p);
  }
  return out;
}

}  // namespace pcavr::sensor
