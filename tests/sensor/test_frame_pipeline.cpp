// The per-frame pipeline on the shipped work cell, against MuJoCo's ground truth.
#include <gtest/gtest.h>

#include <cstdio>

#include "sensor/frame_pipeline.hpp"

namespace pcavr::sensor {
namespace {

void print(const FrameResult& r) {
  std::printf("reg %.3f mm %.4f deg; valid %zu pass %zu median %zu cloud %zu; robot %zu ids %zu model %zu left %zu\n",
              r.registration_error.translation_mm, r.registration_error.rotation_deg, r.points_valid,
              r.removed_pass_through, r.removed_median, r.cloud.size(), r.robot_points_true, r.removed_self_ids,
              r.removed_self_model, r.robot_points_left);
  for (const auto& o : r.objects) std::printf("  %-16s iou %.3f true %zu cluster %d\n", o.name.c_str(), o.iou, o.true_pixels, o.cluster);
  for (const auto& c : r.clusters) std::printf("  cluster %-16s %zu pts centroid %.3f %.3f %.3f target %d\n", c.name.c_str(), c.points, c.centroid_m.x(), c.centroid_m.y(), c.centroid_m.z(), c.is_target);
  std::printf("  times render %.1f seg %.1f noise %.1f reg %.1f cloud %.1f filt %.1f segm %.1f tf %.1f self %.1f ms\n",
              1e3 * r.times.render, 1e3 * r.times.segmentation_render, 1e3 * r.times.noise, 1e3 * r.times.registration,
              1e3 * r.times.cloud, 1e3 * r.times.filters, 1e3 * r.times.segmentation, 1e3 * r.times.transform, 1e3 * r.times.self_filter);
}

TEST(FramePipeline, Probe) {
  sim::World w = sim::World::load("scenes/workcell.xml");
  w.reset();
  mj_forward(w.model(), w.data());
  for (int variant : {0, 1, 2, 3, 4}) {
    PipelineSettings s;
    s.kinect.noise.enabled = variant > 0;
    if (variant == 2) s.kinect.noise.lateral_sigma_px = 0;
    if (variant == 3) s.kinect.noise.quantise = false;
    if (variant == 4) s.refine_marker_with_depth = false;
    FramePipeline p(w, s);
    Rng rng = make_rng(7);
    FrameResult r;
    p.process(w, rng, r);
    print(r);
  }
}

}  // namespace
}  // namespace pcavr::sensor
