#include "sensor/model_textures.hpp"

#include <GL/osmesa.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <deque>
#include <memory>
#include <mutex>
#include <vector>

namespace pcavr::sensor {

namespace {

// A texture's levels as GL generated them, level 0 first. Level 0 read back is the model's own
// bytes (RGB8 is stored as given), and it is the key a model's texture is compared with.
struct MipLevels {
  struct Level {
    int w = 0, h = 0;
    std::vector<unsigned char> rgb;  // rows packed (alignment 1)
  };
  std::vector<Level> level;
};

std::atomic<bool> reuse{true};
std::atomic<long> reused_uploads{0};
std::mutex cache_mutex;
// A dataset's episodes each bring their own table texture: the newest few are kept.
constexpr std::size_t kCacheEntries = 16;
std::deque<std::shared_ptr<const MipLevels>> cache;

std::shared_ptr<const MipLevels> find(int w, int h, const unsigned char* rgb) {
  const std::lock_guard<std::mutex> lock(cache_mutex);
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3;
  for (const auto& e : cache) {
    const MipLevels::Level& base = e->level.front();
    if (base.w == w && base.h == h && std::memcmp(base.rgb.data(), rgb, n) == 0) return e;
  }
  return nullptr;
}

void keep(std::shared_ptr<const MipLevels> e) {
  if (e->level.empty()) return;  // GL reported no level: nothing to reuse
  const std::lock_guard<std::mutex> lock(cache_mutex);
  cache.push_back(std::move(e));
  if (cache.size() > kCacheEntries) cache.pop_front();
}

// The texture object's sampling and the unit's texture coordinate generation, call for call as
// mjr_uploadTexture sets them for a 2-D texture (MuJoCo 2.2, render_context.c).
void set_2d_state() {
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
  const float s_plane[4] = {1, 0, 0, 0}, t_plane[4] = {0, 1, 0, 0};
  glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
  glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
}

// The levels GL generated for the bound 2-D texture.
std::shared_ptr<const MipLevels> read_levels() {
  auto e = std::make_shared<MipLevels>();
  GLint pack = 4;
  glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  for (int l = 0;; ++l) {
    GLint lw = 0, lh = 0;
    glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &lw);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_HEIGHT, &lh);
    if (lw <= 0 || lh <= 0) break;
    MipLevels::Level lv{lw, lh, std::vector<unsigned char>(static_cast<std::size_t>(lw) * static_cast<std::size_t>(lh) * 3)};
    glGetTexImage(GL_TEXTURE_2D, l, GL_RGB, GL_UNSIGNED_BYTE, lv.rgb.data());
    e->level.push_back(std::move(lv));
  }
  glPixelStorei(GL_PACK_ALIGNMENT, pack);
  return e;
}

void upload_levels(const MipLevels& e) {
  GLint unpack = 4;
  glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  for (std::size_t l = 0; l < e.level.size(); ++l)
    glTexImage2D(GL_TEXTURE_2D, static_cast<GLint>(l), GL_RGB, e.level[l].w, e.level[l].h, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 e.level[l].rgb.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, unpack);
}

}  // namespace

void set_mip_level_reuse(bool on) { reuse = on; }
long textures_uploaded_from_reused_levels() { return reused_uploads; }

void upload_model_textures(const mjModel* m, mjrContext* con) {
  con->ntexture = m->ntex;
  if (m->ntex <= 0) return;
  glGenTextures(m->ntex, con->texture);
  for (int i = 0; i < m->ntex; ++i) {
    con->textureType[i] = m->tex_type[i];
    const int w = m->tex_width[i], h = m->tex_height[i];
    const unsigned char* rgb = m->tex_rgb + m->tex_adr[i];
    std::shared_ptr<const MipLevels> cached = m->tex_type[i] == mjTEXTURE_2D && reuse ? find(w, h, rgb) : nullptr;
    if (!cached) {
      mjr_uploadTexture(m, con, i);  // MuJoCo's own: level 0, then glGenerateMipmap
      if (m->tex_type[i] == mjTEXTURE_2D && reuse) {
        glBindTexture(GL_TEXTURE_2D, con->texture[i]);
        keep(read_levels());
      }
      continue;
    }
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, con->texture[i]);
    set_2d_state();
    upload_levels(*cached);
    glDisable(GL_TEXTURE_2D);
    ++reused_uploads;
  }
}

}  // namespace pcavr::sensor
