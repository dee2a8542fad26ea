#pragma once
// Headless offscreen renderer of one MuJoCo camera: RGB, metric depth and per-pixel geom ids,
// through an OSMesa context owned by the renderer (no display, no window). One renderer per
// thread; the GL context is made current on construction and on every render call.
#include <cstdint>
#include <memory>
#include <string>

#include <mujoco/mujoco.h>

#include "cloud/rgbd.hpp"
#include "core/math.hpp"

namespace pcavr::sensor {

struct RenderedFrame {
  cloud::RgbImage rgb;        // top row first
  cloud::DepthImage depth;    // clean metric z (m) along the optical axis; 0 where nothing is hit
};

class OffscreenRenderer {
 public:
  // Builds the GL context for model `m` and camera `camera` (by name), image width x height.
  // The model's <visual><global offwidth offheight> must be at least that large (InputError
  // otherwise); a missing camera is an InputError; no OSMesa context is a RuntimeError.
  OffscreenRenderer(const mjModel* m, const std::string& camera, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Intrinsics from the camera's fovy and the resolution: fy = (h/2) / tan(fovy/2), fx = fy
  // (square pixels), principal point at the image centre.
  const cloud::Intrinsics& intrinsics() const { return K_; }
  int camera_id() const { return cam_id_; }

  // RGB and clean depth of the current state of `d` (kinematics must be up to date).
  // Shadows, reflections and skybox are off: a sensor image needs none of them.
  void render(const mjModel* m, mjData* d, RenderedFrame& out);
  // Per-pixel MuJoCo geom id (-1: background) by a segmentation render (mjRND_SEGMENT +
  // mjRND_IDCOLOR, the colour encodes the scene geom's segid + 1).
  void render_segmentation(const mjModel* m, mjData* d, cloud::LabelImage& geom_id);

 private:
  void update_scene(const mjModel* m, mjData* d);
  void read_rgba();  // the rendered colour buffer into the bottom-up RGBA rows
  void make_current();

  struct Gl;
  std::unique_ptr<Gl> gl_;
  int cam_id_ = -1;
  int width_ = 0, height_ = 0;
  double znear_m_ = 0, zfar_m_ = 0;
  cloud::Intrinsics K_;
};

// The scene's opaque planes moved behind every other geom in drawing order, the rest in their
// order. Drawn first, the floor's textured fragments were shaded under everything in front of
// it (about 1.7 of a render's 8.4 CPU-ms); drawn last, the depth test rejects them. The image is
// the same unless a fragment of another geom has the plane's depth value exactly at a pixel
// (MuJoCo tests depth with GL_LEQUAL, so the later of two equal fragments wins): the work cell's
// and the randomised worlds' frames compare byte for byte (tests/sensor/test_renderer.cpp).
void draw_planes_last(mjvScene& scn);
// Off: the renderers draw in mjv_updateScene's order (for A/B runs and the tests).
void set_planes_drawn_last(bool on);

// The colour buffer is read as RGBA, its own layout, and repacked here: Mesa's RGB read repacked
// every pixel through a generic path (about 0.2 ms a render). Off: read as RGB by mjr_readPixels
// (for A/B runs and the tests: the same bytes, tests/sensor/test_renderer.cpp).
void set_colour_read_as_rgba(bool on);

// Depth buffer (bottom-up rows, values in [0, 1]) to metric z along the optical axis (top row
// first): z = n / (1 - d (1 - n/f)) with n = znear x extent, f = zfar x extent; d = 1 (far plane,
// nothing hit) gives 0 = no reading.
void depth_buffer_to_metric(const float* bottom_up, int width, int height, double znear_m, double zfar_m,
                            cloud::DepthImage& out);

// Bottom-up RGBA rows (glReadPixels) to top-down RGB rows.
void rgba_rows_to_rgb(const unsigned char* rgba_bottom_up, int width, int height, std::uint8_t* rgb);

// The camera's true pose in the base (MuJoCo world) frame as the optical frame: x right, y down,
// z forward (MuJoCo's camera frame looks along -z with y up: R_optical = R_mj diag(1, -1, -1)).
Iso3 camera_pose_base(const mjModel* m, const mjData* d, int camera_id);

}  // namespace pcavr::sensor
