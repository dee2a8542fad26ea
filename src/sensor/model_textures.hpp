#pragma once
// A model's textures into a MuJoCo render context, as mjr_makeContext uploads them, with the mip
// levels of each 2-D texture generated once per process. llvmpipe compiles the shaders of
// glGenerateMipmap's blits anew in every GL context (about 45 ms a texture on this machine, most of
// a renderer's set-up); the first context to upload a texture generates its levels and reads them
// back, and later contexts upload those bytes level by level: the same texture, bit for bit.
#include <mujoco/mujoco.h>

namespace pcavr::sensor {

// Uploads every texture of `m` into `con` (whose GL context is current and which was made from a
// copy of `m` with ntex = 0), setting con->ntexture, textureType and texture[] as
// mjr_makeContext would. Cube and skybox textures go through mjr_uploadTexture. The model has at
// most mjMAXTEXTURE textures (mjr_makeContext's limit; OffscreenRenderer checks it first).
void upload_model_textures(const mjModel* m, mjrContext* con);

// Off: every upload generates its mip levels (mjr_uploadTexture); for A/B runs and tests.
void set_mip_level_reuse(bool on);
// How many textures this process uploaded from reused levels (for tests and reports).
long textures_uploaded_from_reused_levels();

}  // namespace pcavr::sensor
