// Texture level determination (section 4.3, figure 4.4): between the depth check and shading,
// for the visible pixels of textured primitives only (lazy, like shading): the texture
// coordinates at the pixel centre and the level of detail, lambda = log2 of texels per pixel.
// Per pixel from the screen-space derivatives of the texture coordinates (OpenGL's rule), or once
// per primitive from its texel-to-pixel area ratio (the thesis's rule, section 4.3.1).
#pragma once

#include <bit>
#include <cstdint>
#include <limits>
#include <span>

#include "raster/types.h"

namespace tessera {

// log2(x) for lambda, written so that a vector lane computes the same bits (texture_level-inl.h):
// x = 2^e m with m in [sqrt(1/2), sqrt(2)), log2 m = 2/ln 2 atanh t for t = (m - 1) / (m + 1),
// |t| <= 0.172, by the series to t^9 (the first term left out, 2/ln 2 t^11 / 11, is below 1e-9);
// each operation rounds in float, so the result is within about 5e-7 of log2 x plus the rounding
// of e + log2 m. For normal x > 0; infinity and NaN are returned as they are (as std::log2's).
inline float level_log2(float x) {
    if (!(x < std::numeric_limits<float>::infinity())) return x;
    const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
    int e = static_cast<int>(bits >> 23) - 127;
    float m = std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u);
    if (m > 1.41421356f) {
        m *= 0.5f;
        ++e;
    }
    const float t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
    float s = t2 * (1.0f / 9.0f) + (1.0f / 7.0f);
    s = s * t2 + (1.0f / 5.0f);
    s = s * t2 + (1.0f / 3.0f);
    s = s * t2 + 1.0f;
    return static_cast<float>(e) + t * s * 2.88539008f;  // 2 / ln 2
}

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
                   glm::vec2 size, const Footprints& out);

// A run of one primitive's pixels along a row under the per-pixel isotropic rule: footprint_run's
// arguments. texture_level lists a chunk's runs and hands them to the vector kernel together, so
// that one run's arithmetic overlaps the next's (a run alone is 64 pixels at most, a few vectors).
struct LevelRun {
    const Primitive* p;
    const Sampler* sampler;
    glm::vec2 size;
    int px0, py, n;
    Footprints out;
};

// Fills `out` for every pixel of the chunk whose primitive is textured; returns their number.
std::uint64_t texture_level(const DepthChunk& dc, std::span<const Primitive> primitives,
                            std::span<const RasterMaterial> materials, FootprintChunk& out);

}  // namespace tessera
