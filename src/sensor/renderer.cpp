#include "sensor/renderer.hpp"

#define GL_GLEXT_PROTOTYPES
#include <GL/osmesa.h>
#include <GL/glext.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "core/error.hpp"
#include "sensor/model_textures.hpp"

#if defined(__SANITIZE_ADDRESS__)
// libOSMesa (Mesa 22) keeps the framebuffer it creates in OSMesaMakeCurrent on a process-wide
// list that is never freed (a few hundred bytes per context). LeakSanitizer would fail every
// rendering test under PCAVR_SANITIZE for a leak that is not ours; only that library is excused.
extern "C" __attribute__((weak)) const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

namespace pcavr::sensor {

namespace {
std::atomic<bool> planes_last{true};
std::atomic<bool> rgba_read{true};

// llvmpipe rasterises on the thread that draws unless LP_NUM_THREADS says otherwise (read once,
// when the process's first context is made). Its own rasteriser threads cost about 2 CPU-ms of
// hand-offs per 640 x 480 render on this machine, and the frames' parallelism already comes from
// the frames in flight and the worker processes. A value set by the user is kept (2 gives back
// llvmpipe's default on two cores).
void rasterise_on_drawing_thread() {
  static std::once_flag once;
  std::call_once(once, [] { ::setenv("LP_NUM_THREADS", "0", 0); });
}
}  // namespace

struct OffscreenRenderer::Gl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // OSMesa's own framebuffer (MuJoCo renders to its FBO)
  mjvScene scn;
  mjrContext con;
  mjvCamera cam;
  mjvOption opt;
  std::vector<unsigned char> rgba_up;  // bottom-up rows, as glReadPixels gives them
  std::vector<float> depth_up;
};

OffscreenRenderer::OffscreenRenderer(const mjModel* m, const std::string& camera, int width, int height)
    : gl_(std::make_unique<Gl>()), width_(width), height_(height) {
  cam_id_ = mj_name2id(m, mjOBJ_CAMERA, camera.c_str());
  if (cam_id_ < 0) throw InputError("scene has no camera named '" + camera + "'");
  if (m->vis.global.offwidth < width || m->vis.global.offheight < height)
    throw InputError("scene's <visual><global offwidth offheight> (" + std::to_string(m->vis.global.offwidth) + "x" +
                     std::to_string(m->vis.global.offheight) + ") is smaller than the image " + std::to_string(width) +
                     "x" + std::to_string(height));
  if (m->ntex > mjMAXTEXTURE)
    throw InputError("scene has " + std::to_string(m->ntex) + " textures; MuJoCo renders at most " + std::to_string(mjMAXTEXTURE));
  rasterise_on_drawing_thread();
  gl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!gl_->ctx) throw RuntimeError("OSMesaCreateContextExt failed: no offscreen rendering context");
  gl_->buffer.resize(static_cast<std::size_t>(width) * height * 4);
  make_current();
  mjv_defaultScene(&gl_->scn);
  mjr_defaultContext(&gl_->con);
  mjv_defaultOption(&gl_->opt);
  mjv_defaultCamera(&gl_->cam);
  mjv_makeScene(m, &gl_->scn, 2000);
  // The context is made from a shallow copy of the model: without a shadow map (no pass of this
  // renderer draws shadows; a 2048^2 map is 16 MB to allocate and clear) and without textures,
  // which upload_model_textures then adds as mjr_makeContext would, their mip levels reused.
  mjModel context_model = *m;
  context_model.vis.quality.shadowsize = 0;
  context_model.ntex = 0;
  mjr_makeContext(&context_model, &gl_->con, mjFONTSCALE_100);
  upload_model_textures(m, &gl_->con);
  mjr_setBuffer(mjFB_OFFSCREEN, &gl_->con);
  if (gl_->con.currentBuffer != mjFB_OFFSCREEN) throw RuntimeError("MuJoCo offscreen buffer not available");
  gl_->cam.type = mjCAMERA_FIXED;
  gl_->cam.fixedcamid = cam_id_;
  gl_->scn.flags[mjRND_SHADOW] = 0;
  gl_->scn.flags[mjRND_REFLECTION] = 0;
  gl_->scn.flags[mjRND_SKYBOX] = 0;
  gl_->rgba_up.resize(static_cast<std::size_t>(width) * height * 4);
  gl_->depth_up.resize(static_cast<std::size_t>(width) * height);

  znear_m_ = m->vis.map.znear * m->stat.extent;
  zfar_m_ = m->vis.map.zfar * m->stat.extent;
  const double fovy_rad = m->cam_fovy[cam_id_] * M_PI / 180.0;
  K_.width = width;
  K_.height = height;
  K_.fy_px = 0.5 * height / std::tan(0.5 * fovy_rad);
  K_.fx_px = K_.fy_px;
  K_.cx_px = 0.5 * (width - 1);
  K_.cy_px = 0.5 * (height - 1);
}

OffscreenRenderer::~OffscreenRenderer() {
  if (!gl_) return;
  if (gl_->ctx) {
    make_current();
    mjr_freeContext(&gl_->con);
    mjv_freeScene(&gl_->scn);
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);  // release before destroying
    OSMesaDestroyContext(gl_->ctx);
  }
}

void OffscreenRenderer::make_current() {
  if (!OSMesaMakeCurrent(gl_->ctx, gl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RuntimeError("OSMesaMakeCurrent failed");
}

// The colour buffer as RGBA, its own layout: read as RGB (mjr_readPixels), Mesa repacked every
// pixel through a slow generic path (about 0.3 ms of a 640 x 480 render). The read framebuffer
// is MuJoCo's offscreen buffer as mjr_readPixels binds it; a multisampled one is resolved by
// mjr_readPixels first, so it is read through MuJoCo (as it is with set_colour_read_as_rgba(false)).
void OffscreenRenderer::read_rgba() {
  const mjrRect vp{0, 0, width_, height_};
  if (gl_->con.offSamples > 0 || !rgba_read) {
    std::vector<unsigned char> rgb(static_cast<std::size_t>(width_) * height_ * 3);
    mjr_readPixels(rgb.data(), nullptr, vp, &gl_->con);
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
      std::copy_n(rgb.data() + 3 * i, 3, gl_->rgba_up.data() + 4 * i);
      gl_->rgba_up[4 * i + 3] = 255;
    }
    return;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->con.offFBO);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, gl_->rgba_up.data());
}

void rgba_rows_to_rgb(const unsigned char* rgba_bottom_up, int width, int height, std::uint8_t* rgb) {
  for (int v = 0; v < height; ++v) {
    const unsigned char* src = rgba_bottom_up + static_cast<std::size_t>(height - 1 - v) * width * 4;
    std::uint8_t* dst = rgb + static_cast<std::size_t>(v) * width * 3;
    for (int u = 0; u < width; ++u) {
      dst[3 * u] = src[4 * u];
      dst[3 * u + 1] = src[4 * u + 1];
      dst[3 * u + 2] = src[4 * u + 2];
    }
  }
}

void OffscreenRenderer::update_scene(const mjModel* m, mjData* d) {
  make_current();
  mjv_updateScene(m, d, &gl_->opt, nullptr, &gl_->cam, mjCAT_ALL, &gl_->scn);
  if (planes_last) draw_planes_last(gl_->scn);
}

void set_planes_drawn_last(bool on) { planes_last = on; }

void set_colour_read_as_rgba(bool on) { rgba_read = on; }

void draw_planes_last(mjvScene& scn) {
  const auto opaque_plane = [](const mjvGeom& g) { return g.type == mjGEOM_PLANE && g.rgba[3] >= 1.0f; };
  std::stable_partition(scn.geoms, scn.geoms + scn.ngeom, [&](const mjvGeom& g) { return !opaque_plane(g); });
}

void OffscreenRenderer::render(const mjModel* m, mjData* d, RenderedFrame& out) {
  gl_->scn.flags[mjRND_SEGMENT] = 0;
  gl_->scn.flags[mjRND_IDCOLOR] = 0;
  update_scene(m, d);
  const mjrRect vp{0, 0, width_, height_};
  mjr_render(vp, &gl_->scn, &gl_->con);
  mjr_readPixels(nullptr, gl_->depth_up.data(), vp, &gl_->con);
  read_rgba();

  out.rgb.width = width_;
  out.rgb.height = height_;
  out.rgb.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  rgba_rows_to_rgb(gl_->rgba_up.data(), width_, height_, out.rgb.rgb.data());
  depth_buffer_to_metric(gl_->depth_up.data(), width_, height_, znear_m_, zfar_m_, out.depth);
}

void depth_buffer_to_metric(const float* bottom_up, int width, int height, double znear_m, double zfar_m,
                            cloud::DepthImage& out) {
  out.width = width;
  out.height = height;
  out.z_m.resize(static_cast<std::size_t>(width) * height);
  const double n = znear_m, k = 1.0 - znear_m / zfar_m;
  const auto metric = [n, k](double d) { return d >= 1.0 ? 0.0f : static_cast<float>(n / (1.0 - d * k)); };
  for (int v = 0; v < height; ++v) {
    const float* src = bottom_up + static_cast<std::size_t>(height - 1 - v) * width;
    float* dst = out.z_m.data() + static_cast<std::size_t>(v) * width;
    int u = 0;
#if defined(__SSE2__)
    // Four pixels at a time in SSE2's two double lanes, the same operations (the compiler kept
    // the loop scalar: a division per pixel, about 0.3 ms a frame).
    const __m128d vn = _mm_set1_pd(n), vk = _mm_set1_pd(k), one = _mm_set1_pd(1.0);
    const auto two = [&](__m128 d2) {  // lanes 0, 1 of d2
      const __m128d d = _mm_cvtps_pd(d2);
      const __m128d z = _mm_div_pd(vn, _mm_sub_pd(one, _mm_mul_pd(d, vk)));
      return _mm_cvtpd_ps(_mm_andnot_pd(_mm_cmpge_pd(d, one), z));  // d >= 1: 0
    };
    for (; u + 4 <= width; u += 4) {
      const __m128 d = _mm_loadu_ps(src + u);
      _mm_storeu_ps(dst + u, _mm_movelh_ps(two(d), two(_mm_movehl_ps(d, d))));
    }
#endif
    for (; u < width; ++u) dst[u] = metric(src[u]);
  }
}

void OffscreenRenderer::render_segmentation(const mjModel* m, mjData* d, cloud::LabelImage& geom_id) {
  gl_->scn.flags[mjRND_SEGMENT] = 1;
  gl_->scn.flags[mjRND_IDCOLOR] = 1;
  update_scene(m, d);
  const mjrRect vp{0, 0, width_, height_};
  mjr_render(vp, &gl_->scn, &gl_->con);
  read_rgba();
  gl_->scn.flags[mjRND_SEGMENT] = 0;
  gl_->scn.flags[mjRND_IDCOLOR] = 0;

  // segid + 1 -> MuJoCo geom id (or -1 for decor / non-geom objects).
  std::vector<int> seg_to_geom(static_cast<std::size_t>(gl_->scn.ngeom) + 1, -1);
  for (int i = 0; i < gl_->scn.ngeom; ++i) {
    const mjvGeom& g = gl_->scn.geoms[i];
    if (g.segid >= 0 && g.segid + 1 < static_cast<int>(seg_to_geom.size()) && g.objtype == mjOBJ_GEOM)
      seg_to_geom[g.segid + 1] = g.objid;
  }
  geom_id.width = width_;
  geom_id.height = height_;
  geom_id.id.resize(static_cast<std::size_t>(width_) * height_);
  for (int v = 0; v < height_; ++v) {
    const unsigned char* src = gl_->rgba_up.data() + static_cast<std::size_t>(height_ - 1 - v) * width_ * 4;
    for (int u = 0; u < width_; ++u) {
      const int code = src[4 * u] | (src[4 * u + 1] << 8) | (src[4 * u + 2] << 16);
      geom_id.id[static_cast<std::size_t>(v) * width_ + u] =
          code < static_cast<int>(seg_to_geom.size()) ? seg_to_geom[code] : -1;
    }
  }
}

Iso3 camera_pose_base(const mjModel* m, const mjData* d, int camera_id) {
  (void)m;
  Mat3 R_mj;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_mj(r, c) = d->cam_xmat[9 * camera_id + 3 * r + c];
  Iso3 T = Iso3::Identity();
  T.linear() = R_mj * Vec3(1, -1, -1).asDiagonal();
  T.translation() = Vec3(d->cam_xpos[3 * camera_id], d->cam_xpos[3 * camera_id + 1], d->cam_xpos[3 * camera_id + 2]);
  return T;
}

}  // namespace pcavr::sensor
