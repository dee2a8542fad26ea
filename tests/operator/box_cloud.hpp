#pragma once
// A displayed scene for the operator tests: points on the faces of axis-aligned boxes.
#include <cstdint>

#include "cloud/point_cloud.hpp"
#include "core/math.hpp"

namespace pcavr::op {

// Points on the faces of the box [lo, hi] (base frame, m), 3 mm apart, all of `label`.
inline void add_box(cloud::PointCloud& c, const Vec3& lo, const Vec3& hi, std::int32_t label) {
  const double step = 0.003;
  for (double x = lo.x(); x <= hi.x() + 1e-9; x += step)
    for (double y = lo.y(); y <= hi.y() + 1e-9; y += step)
      for (double z = lo.z(); z <= hi.z() + 1e-9; z += step) {
        const bool face = x - lo.x() < step || hi.x() - x < step || y - lo.y() < step || hi.y() - y < step ||
                          z - lo.z() < step || hi.z() - z < step;
        if (!face) continue;
        c.p_m.emplace_back(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
        c.label.push_back(label);
      }
}

}  // namespace pcavr::op
