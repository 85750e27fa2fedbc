// Texture level determination (section 4.3, figure 4.4): between the depth check and shading,
// for the visible pixels of textured primitives only (lazy, like shading): the texture
// coordinates at the pixel centre and the level of detail, lambda = log2 of texels per pixel.
// Per pixel from the screen-space derivatives of the texture coordinates (OpenGL's rule), or once
// per primitive from its texel-to-pixel area ratio (the thesis's rule, section 4.3.1).
#pragma once

#include <cstdint>
#include <span>

#include "raster/types.h"

namespace tessera {

// The footprint of primitive p at pixel (px, py), for `sampler` on a texture of level-0 size
// `size` (texels).
TexelFootprint texel_footprint(const Primitive& p, int px, int py, const Sampler& sampler,
                               glm::vec2 size);

// OpenGL's isotropic level of detail from the derivatives of (u, v) per pixel along x and y
// (texture coordinates): log2 of the longer footprint side in level-0 texels, biased and clamped
// by `sampler`. What texel_footprint's pixel rule takes for isotropic filters.
float isotropic_lambda(float du_dx, float dv_dx, float du_dy, float dv_dy, glm::vec2 size,
                       const Sampler& sampler);

// texel_footprint for pixels px0 .. px0 + n - 1 of row py (n <= 64), into out[0 .. n-1]: the same
// values, in vector code for the per-pixel rule with an isotropic filter.
void footprint_run(const Primitive& p, int px0, int py, int n, const Sampler& sampler,
                   glm::vec2 size, TexelFootprint* out);

// Fills `out` for every pixel of the chunk whose primitive is textured; returns their number.
std::uint64_t texture_level(const DepthChunk& dc, std::span<const Primitive> primitives,
                            std::span<const RasterMaterial> materials, FootprintChunk& out);

}  // namespace tessera
