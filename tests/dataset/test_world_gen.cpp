// Domain randomisation: one seed gives one world, two seeds two; every drawn value lies in its
// range; infeasible draws are recognised; a generated world loads in MuJoCo and the camera's hue
// segmentation still finds every obstacle and the target in it. Capsule obstacles stand on the
// table within their ranges, are segmented, and the scene cloud samples them on their surface.
#include <gtest/gtest.h>

#include <map>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "core/files.hpp"
#include "core/rng.hpp"
#include "dataset/model_dir.hpp"
#include "dataset/spec.hpp"
#include "dataset/world_gen.hpp"
#include "sensor/frame_pipeline.hpp"
#include "sensor/model_textures.hpp"
#include "sensor/renderer.hpp"
#include "sim/contact_free_steps.hpp"
#include "sim/world.hpp"
#include "teleop/scene_cloud.hpp"

namespace pcavr::dataset {
namespace {

namespace fs = std::filesystem;

const std::string kScene = (source_root() / "scenes" / "workcell.xml").string();

std::string work(const std::string& name) {
  return (fs::temp_directory_path() / ("pcavr_test_world_" + std::to_string(::getpid()) + "_" + name)).string();
}

bool in(double x, const Interval& r) { return x >= r.min - 1e-12 && x <= r.max + 1e-12; }

TEST(WorldGen, OneSeedGivesOneWorldTwoSeedsTwo) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml");
  const GeneratedWorld a = generate_world(spec, kScene, 11, work("a"));
  const GeneratedWorld b = generate_world(spec, kScene, 11, work("b"));
  const GeneratedWorld c = generate_world(spec, kScene, 12, work("c"));
  EXPECT_EQ(a.mjcf, b.mjcf);
  EXPECT_EQ(draw_json(a.draw).dump(), draw_json(b.draw).dump());
  EXPECT_NE(a.mjcf, c.mjcf);
  EXPECT_NE(a.draw.table_hsv.x(), c.draw.table_hsv.x());
}

TEST(WorldGen, EveryDrawnValueLiesInItsRange) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml");
  const Randomization& r = spec.randomize;
  const WorldDraw nominal = nominal_world(kScene);
  int shapes_changed = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const WorldDraw w = draw_world(r, nominal, seed, 0);
    int kept = 0;
    for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
      const ObstacleDraw& o = w.obstacles[k];
      const ObstacleDraw& n = nominal.obstacles[k];
      kept += o.kept ? 1 : 0;
      EXPECT_TRUE(in(o.pos_m.x() - n.pos_m.x(), r.obstacle_offset_m)) << seed;
      EXPECT_TRUE(in(o.pos_m.y() - n.pos_m.y(), r.obstacle_offset_m)) << seed;
      EXPECT_TRUE(in(o.yaw_rad, r.obstacle_yaw_rad)) << seed;
      EXPECT_TRUE(in(o.size_scale, r.obstacle_size_scale)) << seed;
      double dh = std::fmod(o.hsv.x() - o.class_hue_deg + 540.0, 360.0) - 180.0;  // signed hue offset
      EXPECT_TRUE(in(dh, r.hue_jitter_deg)) << seed << " " << o.body << " hue " << o.hsv.x();
      EXPECT_TRUE(in(o.hsv.y(), r.saturation)) << seed;
      EXPECT_TRUE(in(o.hsv.z(), r.value)) << seed;
      EXPECT_NEAR(o.pos_m.z() - o.size_scale * (o.type == "cylinder" ? o.size_m.y() : o.size_m.z()), -0.10, 1e-12);  // on the table
      // Same height whatever the shape; a swapped shape keeps the footprint's size.
      EXPECT_DOUBLE_EQ(o.type == "cylinder" ? o.size_m.y() : o.size_m.z(), n.type == "cylinder" ? n.size_m.y() : n.size_m.z());
      shapes_changed += o.type != n.type ? 1 : 0;
    }
    EXPECT_TRUE(kept >= r.obstacle_count.min && kept <= r.obstacle_count.max) << seed;
    for (std::size_t k = 0; k < w.targets_m.size(); ++k) {
      EXPECT_TRUE(in(w.targets_m[k].second.x() - nominal.targets_m[k].second.x(), r.target_offset_m));
      EXPECT_TRUE(in(w.targets_m[k].second.y() - nominal.targets_m[k].second.y(), r.target_offset_m));
      EXPECT_DOUBLE_EQ(w.targets_m[k].second.z(), nominal.targets_m[k].second.z());
    }
    EXPECT_TRUE(in(w.table_hsv.x(), r.table_hue_deg) && in(w.table_hsv.y(), r.table_saturation) && in(w.table_hsv.z(), r.table_value));
    EXPECT_TRUE(in(w.light_pos_m.x() - nominal.light_pos_m.x(), r.light_offset_m));
    EXPECT_TRUE(in(w.light_diffuse, r.light_diffuse));
    for (int a = 0; a < 3; ++a) {
      EXPECT_TRUE(in(w.camera_pos_m[a] - nominal.camera_pos_m[a], r.camera_offset_m));
      EXPECT_TRUE(in(w.start_m[a] - nominal.start_m[a], r.start_offset_m));
    }
    EXPECT_TRUE(in(w.kinect_noise_scale, r.kinect_noise_scale));
    EXPECT_TRUE(in(w.camera_tilt_rad, r.camera_rot_rad) && in(w.camera_pan_rad, r.camera_rot_rad));
    EXPECT_TRUE(in(w.table_contrast, r.table_texture_contrast));
  }
  // 600 obstacles at probability 0.3: about 180 swapped shapes.
  EXPECT_GT(shapes_changed, 120);
  EXPECT_LT(shapes_changed, 240);
}

TEST(WorldGen, InfeasibleDrawsAreRecognisedAndRedrawn) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml");
  WorldDraw w = nominal_world(kScene);
  EXPECT_EQ(infeasibility(spec.randomize, w), "");
  WorldDraw under = w;
  under.obstacles[0].pos_m.x() = under.targets_m[0].second.x();
  under.obstacles[0].pos_m.y() = under.targets_m[0].second.y();
  EXPECT_NE(infeasibility(spec.randomize, under), "");
  WorldDraw far = w;
  far.targets_m[1].second = Vec3(0.2, -0.95, -0.085);
  EXPECT_NE(infeasibility(spec.randomize, far).find("out of reach"), std::string::npos);
  // Over many episodes some draws are redrawn, and every world returned is feasible.
  int redraws = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const GeneratedWorld g = generate_world(spec, kScene, seed, work("r"));
    EXPECT_EQ(infeasibility(spec.randomize, g.draw), "");
    redraws += g.draw.redraws;
  }
  EXPECT_GT(redraws, 0);
}

TEST(WorldGen, DisabledRandomisationGivesTheSceneAsItIs) {
  DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml", {"randomize.enabled=false"});
  const GeneratedWorld g = generate_world(spec, kScene, 5, work("n"));
  const WorldDraw n = nominal_world(kScene);
  EXPECT_EQ(g.draw.redraws, 0);
  for (std::size_t k = 0; k < n.obstacles.size(); ++k) EXPECT_TRUE(g.draw.obstacles[k].kept);
  EXPECT_EQ(draw_json(g.draw).dump(), draw_json(n).dump());
}

// The generated world in MuJoCo: removed obstacles are gone, moved ones are where they were drawn,
// and the Kinect pipeline's hue segmentation finds every kept obstacle and every target. Returns
// how many kept obstacles had each shape.
std::map<std::string, int> check_segmentation(const DatasetSpec& spec, std::initializer_list<std::uint64_t> seeds) {
  sensor::PipelineSettings ps = sensor::load_pipeline_settings(resolve_data_path("config/sensor/kinect_v1.yaml").string());
  ps.ground_truth = true;
  std::map<std::string, int> shapes;
  for (std::uint64_t seed : seeds) {
    const GeneratedWorld g = generate_world(spec, kScene, seed, work("s"));
    for (const auto& o : g.draw.obstacles) shapes[o.type] += o.kept ? 1 : 0;
    const ModelDir dir(work("seg"), g.mjcf, scene_textures_dir());
    sim::World world = sim::World::load(dir.xml().string());
    world.reset("home");
    mj_forward(world.model(), world.data());
    for (const auto& o : g.draw.obstacles) {
      const int id = world.body_id(o.body);
      if (!o.kept) {
        EXPECT_LT(id, 0) << o.body;
        continue;
      }
      EXPECT_GE(id, 0) << o.body;
      if (id < 0) continue;
      EXPECT_NEAR(world.data()->xpos[3 * id], o.pos_m.x(), 1e-6);
      EXPECT_NEAR(world.data()->xpos[3 * id + 1], o.pos_m.y(), 1e-6);
      EXPECT_NEAR(world.data()->xpos[3 * id + 2] - o.half_height_m(), -0.10, 1e-9) << o.body << " does not rest on the table";
    }
    sensor::FramePipeline pipeline(world, ps);
    Rng rng = make_rng(seed, 3);
    sensor::FrameResult r;
    pipeline.process(world, rng, r);
    EXPECT_TRUE(r.marker_found) << "seed " << seed;
    EXPECT_LT(r.registration_error.translation_mm, 10.0) << "seed " << seed;
    int kept = 0;
    for (const auto& o : g.draw.obstacles) kept += o.kept ? 1 : 0;
    int found_obstacles = 0, found_targets = 0;
    for (const auto& obj : r.objects) {
      EXPECT_GE(obj.cluster, 0) << "seed " << seed << ": " << obj.name << " not segmented";
      EXPECT_GT(obj.iou, 0.5) << "seed " << seed << ": " << obj.name;
      if (obj.cluster >= 0) (obj.is_target ? found_targets : found_obstacles) += 1;
    }
    EXPECT_EQ(found_obstacles, kept) << "seed " << seed;
    EXPECT_EQ(found_targets, 3) << "seed " << seed;
  }
  return shapes;
}

TEST(WorldGen, SegmentationFindsEveryObstacleAndTheTargetsInRandomisedWorlds) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml");
  const WorldDraw nominal = nominal_world(kScene);
  int swapped = 0;
  for (std::uint64_t seed : {3u, 8u, 21u, 34u, 55u}) {
    const GeneratedWorld g = generate_world(spec, kScene, seed, work("s"));
    for (std::size_t k = 0; k < g.draw.obstacles.size(); ++k)
      swapped += g.draw.obstacles[k].kept && g.draw.obstacles[k].type != nominal.obstacles[k].type ? 1 : 0;
  }
  EXPECT_GT(swapped, 0);  // the worlds checked include obstacles of the other shape
  const auto shapes = check_segmentation(spec, {3u, 8u, 21u, 34u, 55u});
  EXPECT_EQ(shapes.count("sphere"), 0u);  // spheres only when asked for
}

TEST(WorldGen, SegmentationFindsSphereObstaclesToo) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml", {"randomize.sphere_probability=0.5"});
  const auto shapes = check_segmentation(spec, {3u, 8u, 21u, 34u, 55u});
  ASSERT_TRUE(shapes.count("sphere"));
  EXPECT_GT(shapes.at("sphere"), 0);
}

TEST(WorldGen, SegmentationFindsCapsuleObstaclesToo) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml", {"randomize.capsule_probability=0.5"});
  const auto shapes = check_segmentation(spec, {3u, 8u, 21u, 34u, 55u});
  ASSERT_TRUE(shapes.count("capsule"));
  EXPECT_GT(shapes.at("capsule"), 0);
}

// At 0.5 about half the obstacles that are no sphere become capsules: standing, as tall as the
// obstacle was (resting on the table, top where it was), radius the footprint's larger half side
// but at most 3/4 of the half height. Every other drawn value is the draw without capsules.
TEST(WorldGen, CapsuleDrawsStandOnTheTableWithinTheirRanges) {
  const DatasetSpec base = load_dataset_spec("config/dataset/example.yaml", {"randomize.sphere_probability=0.2"});
  const DatasetSpec spec =
      load_dataset_spec("config/dataset/example.yaml", {"randomize.sphere_probability=0.2", "randomize.capsule_probability=0.5"});
  const Randomization& r = spec.randomize;
  const WorldDraw nominal = nominal_world(kScene);
  int capsules = 0, spheres = 0, others = 0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const WorldDraw w = draw_world(r, nominal, seed, 0);
    const WorldDraw without = draw_world(base.randomize, nominal, seed, 0);
    for (std::size_t k = 0; k < w.obstacles.size(); ++k) {
      const ObstacleDraw& o = w.obstacles[k];
      const ObstacleDraw& b = without.obstacles[k];
      EXPECT_EQ(o.kept, b.kept);
      EXPECT_EQ(o.pos_m.x(), b.pos_m.x());
      EXPECT_EQ(o.pos_m.y(), b.pos_m.y());
      EXPECT_EQ(o.yaw_rad, b.yaw_rad);
      EXPECT_EQ(o.size_scale, b.size_scale);
      EXPECT_EQ(o.hsv, b.hsv);
      EXPECT_TRUE(in(o.size_scale, r.obstacle_size_scale));
      EXPECT_TRUE(in(o.pos_m.x() - nominal.obstacles[k].pos_m.x(), r.obstacle_offset_m));
      if (o.type != "capsule") {
        EXPECT_EQ(o.type, b.type);
        (o.type == "sphere" ? spheres : others) += 1;
        continue;
      }
      ++capsules;
      EXPECT_NE(b.type, "sphere") << seed;  // spheres stay spheres
      const double half_h = b.type == "cylinder" ? b.size_m.y() : b.size_m.z();
      const double side = b.type == "box" ? std::max(b.size_m.x(), b.size_m.y()) : b.size_m.x();
      EXPECT_DOUBLE_EQ(o.size_m.x(), std::min(side, 0.75 * half_h)) << seed;
      EXPECT_GT(o.size_m.y(), 0.0) << seed;
      EXPECT_NEAR(o.half_height_m(), b.half_height_m(), 1e-12) << seed;  // as tall
      EXPECT_NEAR(o.pos_m.z() - o.half_height_m(), -0.10, 1e-12) << seed;  // on the table
      EXPECT_NEAR(o.top_m(), b.top_m(), 1e-12) << seed;
      EXPECT_LE(o.footprint_m(), b.footprint_m() + 1e-12) << seed;
    }
    // The rest of the world is the draw without capsules.
    EXPECT_EQ(w.targets_m, without.targets_m);
    EXPECT_EQ(w.table_hsv, without.table_hsv);
    EXPECT_EQ(w.camera_pos_m, without.camera_pos_m);
    EXPECT_EQ(w.start_m, without.start_m);
    EXPECT_EQ(w.table_contrast, without.table_contrast);
  }
  // 600 obstacles, about 20 % spheres, half of the rest capsules.
  EXPECT_GT(capsules, 160);
  EXPECT_LT(capsules, 320);
  EXPECT_GT(spheres, 60);
  EXPECT_GT(others, 160);
}

// In randomised worlds (capsules, spheres), a posture the contact-free steps certify, from budgets
// taken at a random reference posture, has no contact by MuJoCo's own detector.
TEST(WorldGen, ContactFreeStepsCertifyOnlyPosturesWithoutContactInRandomWorlds) {
  const DatasetSpec spec =
      load_dataset_spec("config/dataset/example.yaml", {"randomize.sphere_probability=0.3", "randomize.capsule_probability=0.5"});
  int certified = 0, in_contact = 0;
  for (std::uint64_t seed : {4u, 9u, 17u, 30u}) {
    const GeneratedWorld g = generate_world(spec, kScene, seed, work("cf"));
    const ModelDir dir(work("cf_model"), g.mjcf, scene_textures_dir());
    sim::World world = sim::World::load(dir.xml().string());
    const mjModel* m = world.model();
    ASSERT_TRUE(world.contact_free_steps().enabled());
    std::mt19937_64 rng(seed);
    for (int k = 0; k < 300; ++k) {
      VecX q_ref(sim::kArmDof), q(sim::kArmDof);
      const double scale = std::pow(10.0, std::uniform_real_distribution<double>(-4.0, -1.3)(rng));  // rad
      for (int i = 0; i < sim::kArmDof; ++i) {
        const int j = world.arm().joint[i];
        q_ref[i] = std::uniform_real_distribution<double>(m->jnt_range[2 * j], m->jnt_range[2 * j + 1])(rng);
        q[i] = q_ref[i] + scale * std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      }
      sim::ContactFreeSteps steps(m, world.arm());
      world.set_arm_q(q_ref);
      steps.after_detection(m, world.data());
      for (int i = 0; i < sim::kArmDof; ++i) world.data()->qpos[world.arm().qpos_adr[i]] = q[i];
      const bool free = steps.before_step(m, world.data());
      world.set_arm_q(q);
      if (free) {
        ++certified;
        ASSERT_EQ(world.data()->ncon, 0) << "seed " << seed << ", posture " << k;
      }
      in_contact += world.data()->ncon > 0;
    }
  }
  EXPECT_GT(certified, 300);
  EXPECT_GT(in_contact, 30);
}

// The renderer's two set-up and drawing shortcuts in randomised worlds (table textures, lights,
// camera poses, shapes): textures from reused mip levels and planes drawn last give the bytes of
// MuJoCo's own upload and drawing order (RGB, depth, geom ids).
TEST(WorldGen, RandomisedWorldsRenderTheSameBytesWithReusedMipLevelsAndPlanesLast) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml", {"randomize.capsule_probability=0.3"});
  for (std::uint64_t seed : {5u, 12u, 27u}) {
    const GeneratedWorld g = generate_world(spec, kScene, seed, work("rb"));
    const ModelDir dir(work("rb_model"), g.mjcf, scene_textures_dir());
    sim::World world = sim::World::load(dir.xml().string());
    world.reset();
    mj_forward(world.model(), world.data());
    const auto frame = [&world](bool shortcuts, sensor::RenderedFrame& f, cloud::LabelImage& ids) {
      sensor::set_mip_level_reuse(shortcuts);
      sensor::set_planes_drawn_last(shortcuts);
      sensor::OffscreenRenderer r(world.model(), "kinect", 640, 480);
      r.render(world.model(), world.data(), f);
      r.render_segmentation(world.model(), world.data(), ids);
    };
    sensor::RenderedFrame own, warm, reused;
    cloud::LabelImage own_ids, warm_ids, reused_ids;
    frame(false, own, own_ids);
    frame(true, warm, warm_ids);  // the levels generated and kept
    const long before = sensor::textures_uploaded_from_reused_levels();
    frame(true, reused, reused_ids);
    EXPECT_EQ(sensor::textures_uploaded_from_reused_levels() - before, world.model()->ntex) << "seed " << seed;
    EXPECT_TRUE(reused.rgb.rgb == own.rgb.rgb) << "seed " << seed;
    EXPECT_TRUE(reused.depth.z_m == own.depth.z_m) << "seed " << seed;
    EXPECT_TRUE(reused_ids.id == own_ids.id) << "seed " << seed;
  }
  sensor::set_mip_level_reuse(true);
  sensor::set_planes_drawn_last(true);
}

// The scene cloud of a capsule world: every point of a capsule's cluster lies on the analytic
// capsule (its axis segment grown by the radius, from the MuJoCo model) within 0.1 mm, and every
// part of that surface has a sample within the spacing.
TEST(WorldGen, SceneCloudSamplesCapsulesOnTheirSurface) {
  const DatasetSpec spec = load_dataset_spec("config/dataset/example.yaml", {"randomize.capsule_probability=0.5"});
  const teleop::SceneCloudSettings s;
  int checked = 0;
  for (std::uint64_t seed : {3u, 8u, 21u}) {
    const GeneratedWorld g = generate_world(spec, kScene, seed, work("c"));
    const ModelDir dir(work("cloud"), g.mjcf, scene_textures_dir());
    sim::World world = sim::World::load(dir.xml().string());
    world.reset("home");
    mj_forward(world.model(), world.data());
    const teleop::SceneCloud sc = teleop::sample_scene_cloud(world, s, "target_T2");
    for (const auto& o : g.draw.obstacles) {
      if (!o.kept || o.type != "capsule") continue;
      const int geom = mj_name2id(world.model(), mjOBJ_GEOM, o.body.c_str());
      ASSERT_GE(geom, 0);
      ASSERT_EQ(world.model()->geom_type[geom], mjGEOM_CAPSULE);
      const mjtNum* size = world.model()->geom_size + 3 * geom;
      const double r = size[0], h = size[1];
      const Vec3 c(world.data()->geom_xpos[3 * geom], world.data()->geom_xpos[3 * geom + 1], world.data()->geom_xpos[3 * geom + 2]);
      const Vec3 axis(world.data()->geom_xmat[9 * geom + 2], world.data()->geom_xmat[9 * geom + 5], world.data()->geom_xmat[9 * geom + 8]);
      EXPECT_NEAR(axis.z(), 1.0, 1e-9) << o.body << " stands";
      const auto surface_distance = [&](const Vec3& p) {
        const double t = std::clamp((p - c).dot(axis), -h, h);
        return std::abs((p - (c + t * axis)).norm() - r);
      };
      std::int32_t label = -1;
      for (const auto& cl : sc.clusters)
        if (cl.name == o.body) label = cl.label;
      ASSERT_GE(label, 0) << o.body;
      std::vector<Vec3> pts;
      for (std::size_t i = 0; i < sc.cloud.size(); ++i)
        if (sc.cloud.label[i] == label) pts.push_back(sc.cloud.p_m[i].cast<double>());
      ASSERT_GT(pts.size(), 500u) << o.body;
      for (const Vec3& p : pts) ASSERT_LT(surface_distance(p), 1e-4) << o.body;
      // Coverage: points spread over the surface (both caps, the side all round) each have a
      // sample within one spacing.
      Rng rng = make_rng(seed, 7);
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      const Vec3 ex = axis.unitOrthogonal(), ey = axis.cross(ex);
      for (int k = 0; k < 400; ++k) {
        Vec3 d(u(rng), u(rng), u(rng));
        if (d.norm() < 1e-3) continue;
        d.normalize();
        const double t = k % 2 ? u(rng) * h : (d.dot(axis) > 0 ? h : -h);  // side or cap
        const Vec3 radial = k % 2 ? (d.dot(ex) * ex + d.dot(ey) * ey).normalized() : d;
        const Vec3 q = c + t * axis + r * radial;
        ASSERT_LT(surface_distance(q), 1e-9);
        double nearest = 1e9;
        for (const Vec3& p : pts) nearest = std::min(nearest, (p - q).norm());
        EXPECT_LT(nearest, s.spacing_m) << o.body << " uncovered at " << q.transpose();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace pcavr::dataset
