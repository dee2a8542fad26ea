// One 640x480 Kinect frame of the shipped work cell through the per-frame pipeline: render +
// depth conversion + noise + cloud + filters + registration transform (target: median <= 33 ms,
// the 30 Hz live rate), and each stage on its own. Run from the source root:
//   build/tests/bench/bench_sensor_pipeline --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "bench/bench_main.hpp"

#include <memory>

#include "cloud/hole_fill.hpp"
#include "cloud/marker_registration.hpp"
#include "cloud/organized_cloud.hpp"
#include "sensor/kinect_noise.hpp"
#include "sensor/frame_pipeline.hpp"
#include "sensor/ground_truth.hpp"
#include "sensor/renderer.hpp"
#include "sim/world.hpp"

namespace pcavr::sensor {
namespace {

struct Fixture {
  sim::World world = sim::World::load("scenes/workcell.xml");
  std::unique_ptr<OffscreenRenderer> renderer;
  RenderedFrame frame;
  cloud::DepthImage noisy;
  cloud::OrganizedCloud org, filt;
  Iso3 T_base_cam = Iso3::Identity();
  KinectNoiseSettings noise;
  cloud::WorkspaceBox box;
  std::vector<float> depth_buffer;  // bottom-up, for the conversion alone
  Rng rng = make_rng(1);

  Fixture() {
    world.reset();
    mj_forward(world.model(), world.data());
    renderer = std::make_unique<OffscreenRenderer>(world.model(), "kinect", 640, 480);
    renderer->render(world.model(), world.data(), frame);
    const auto det = cloud::detect_marker(frame.rgb, renderer->intrinsics(), {});
    T_base_cam = det ? cloud::register_camera(det->T_cam_marker, true_marker_pose_base(world.model(), world.data()))
                     : camera_pose_base(world.model(), world.data(), renderer->camera_id());
    apply_kinect_noise(frame.depth, renderer->intrinsics(), noise, rng, noisy);
    cloud::depth_to_organized(noisy, &frame.rgb, renderer->intrinsics(), org);
    depth_buffer.assign(640 * 480, 0.5f);
  }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

void BM_FullFrame(benchmark::State& st) {  // Arg: threads of the noise and the median
  Fixture& f = fx();
  const int threads = static_cast<int>(st.range(0));
  for (auto _ : st) {
    f.renderer->render(f.world.model(), f.world.data(), f.frame);
    apply_kinect_noise(f.frame.depth, f.renderer->intrinsics(), f.noise, f.rng, f.noisy, nullptr, threads);
    cloud::depth_to_organized(f.noisy, &f.frame.rgb, f.renderer->intrinsics(), f.org);
    cloud::pass_through(f.org, f.T_base_cam, f.box);
    cloud::median_filter_5x5x5(f.org, f.filt, 0.01, 5, threads);
    const cloud::PointCloud pc = cloud::to_base_cloud(f.filt, f.T_base_cam);
    benchmark::DoNotOptimize(pc.p_m.data());
  }
}

void BM_Render(benchmark::State& st) {  // GL render + readback + flip + depth conversion
  Fixture& f = fx();
  for (auto _ : st) f.renderer->render(f.world.model(), f.world.data(), f.frame);
}

void BM_DepthConversion(benchmark::State& st) {
  Fixture& f = fx();
  cloud::DepthImage out;
  for (auto _ : st) {
    depth_buffer_to_metric(f.depth_buffer.data(), 640, 480, 0.024, 48.0, out);
    benchmark::DoNotOptimize(out.z_m.data());
  }
}

void BM_Noise(benchmark::State& st) {
  Fixture& f = fx();
  for (auto _ : st)
    apply_kinect_noise(f.frame.depth, f.renderer->intrinsics(), f.noise, f.rng, f.noisy, nullptr, static_cast<int>(st.range(0)));
}

void BM_Cloud(benchmark::State& st) {
  Fixture& f = fx();
  for (auto _ : st) cloud::depth_to_organized(f.noisy, &f.frame.rgb, f.renderer->intrinsics(), f.org);
}

void BM_PassThrough(benchmark::State& st) {
  Fixture& f = fx();
  cloud::OrganizedCloud c;
  for (auto _ : st) {
    st.PauseTiming();
    cloud::depth_to_organized(f.noisy, &f.frame.rgb, f.renderer->intrinsics(), c);
    st.ResumeTiming();
    cloud::pass_through(c, f.T_base_cam, f.box);
  }
}

void BM_Median5x5x5(benchmark::State& st) {
  Fixture& f = fx();
  cloud::OrganizedCloud c;
  cloud::depth_to_organized(f.noisy, &f.frame.rgb, f.renderer->intrinsics(), c);
  cloud::pass_through(c, f.T_base_cam, f.box);
  for (auto _ : st) cloud::median_filter_5x5x5(c, f.filt, 0.01, 5, static_cast<int>(st.range(0)));
}

// The small holes of a noisy frame filled as the pipeline fills them (with the frame's copy).
void BM_HoleFill(benchmark::State& st) {
  Fixture& f = fx();
  const PipelineSettings s = load_pipeline_settings("config/sensor/kinect_v1.yaml");
  cloud::DepthImage d;
  std::vector<std::uint8_t> filled;
  for (auto _ : st) {
    d = f.noisy;
    benchmark::DoNotOptimize(cloud::fill_holes(d, s.hole_fill, &filled, nullptr, false).filled_px);
  }
}

void BM_RegistrationTransform(benchmark::State& st) {
  Fixture& f = fx();
  for (auto _ : st) {
    const cloud::PointCloud pc = cloud::to_base_cloud(f.filt, f.T_base_cam);
    benchmark::DoNotOptimize(pc.p_m.data());
  }
}

// The two llvmpipe renders with the process's CPU time (llvmpipe rasterises on its own threads).
void BM_RenderRgbd(benchmark::State& st) {
  Fixture& f = fx();
  for (auto _ : st) f.renderer->render(f.world.model(), f.world.data(), f.frame);
}

void BM_RenderSegmentation(benchmark::State& st) {
  Fixture& f = fx();
  cloud::LabelImage geom_id;
  for (auto _ : st) f.renderer->render_segmentation(f.world.model(), f.world.data(), geom_id);
}

// A whole FramePipeline frame as a dataset records it (Arg 1: true labels, the segmentation
// render and the marker registration every frame) and as the live loop runs it (Arg 0: no
// truth, the camera registered once, the seen-free view), process CPU time.
void BM_PipelineFrame(benchmark::State& st) {
  Fixture& f = fx();
  PipelineSettings s = load_pipeline_settings("config/sensor/kinect_v1.yaml");
  const bool dataset = st.range(0) == 1;
  s.ground_truth = dataset;
  s.seen_free_view = !dataset;
  s.truth_checks = false;
  FramePipeline pipeline(f.world, s);
  FrameResult out;
  Rng rng = make_rng(7);
  for (auto _ : st) pipeline.process(f.world, rng, out);
  st.counters["points"] = static_cast<double>(out.cloud.size());
}

void BM_MarkerDetection(benchmark::State& st) {  // not per frame for a fixed camera; for reference
  Fixture& f = fx();
  for (auto _ : st) benchmark::DoNotOptimize(cloud::detect_marker(f.frame.rgb, f.renderer->intrinsics(), {}));
}

BENCHMARK(BM_FullFrame)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Render)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DepthConversion)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Noise)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Cloud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PassThrough)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Median5x5x5)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HoleFill)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RegistrationTransform)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MarkerDetection)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderRgbd)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderSegmentation)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PipelineFrame)->Arg(1)->Arg(0)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pcavr::sensor

PCAVR_BENCHMARK_MAIN()
