// Texture sampling, the inner part of texture mapping (section 4.7): a texture, its sampler, a
// texture coordinate and a level of detail -> a filtered texel colour. The level of detail comes
// from the texture level determination stage (section 4.3, raster/texture_level.h).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "raster/texture_block.h"
#include "raster/types.h"
#include "tessera/texture.h"

namespace tessera {

// GL's wrap of a texel index into [0, size): repeat = fmod(i, size), clamp-to-edge =
// clamp(i, 0, size - 1), mirrored repeat = (size - 1) - mirror(fmod(i, 2 size) - size) with
// mirror(a) = a >= 0 ? a : -(1 + a).
// A power-of-two size (most textures, every level of one) takes a mask instead of the division:
// the same residue, for negative i too (two's complement).
inline int wrap(TextureWrap mode, int i, int size) {
    const bool pow2 = (size & (size - 1)) == 0;
    switch (mode) {
        case TextureWrap::Repeat: {
            if (pow2) return i & (size - 1);
            const int r = i % size;
            return r < 0 ? r + size : r;
        }
        case TextureWrap::Clamp: return i < 0 ? 0 : (i >= size ? size - 1 : i);
        case TextureWrap::Mirror: {
            int r = pow2 ? i & (2 * size - 1) : i % (2 * size);
            if (r < 0) r += 2 * size;
            r -= size;
            return size - 1 - (r >= 0 ? r : -(1 + r));
        }
    }
    return 0;
}

// The texture environment of texture mapping (section 4.7): shaded colour `cf` and texel `ct` ->
// the pixel's colour. Beside the sampler because sample_run combines in the same pass.
inline glm::vec4 combine(TextureMode mode, const glm::vec4& cf, const glm::vec4& ct) {
    switch (mode) {
        case TextureMode::Off: return cf;
        case TextureMode::Replace: return ct;
        case TextureMode::Blend: return {glm::vec3(cf) * glm::vec3(ct), cf.a};
        case TextureMode::Decal: return {glm::mix(glm::vec3(cf), glm::vec3(ct), ct.a), cf.a};
    }
    return cf;
}

struct SampleCounters {
    std::uint64_t texels = 0;                       // texel reads, every probe of every filter
    std::uint64_t level_reads[kMaxMipLevels] = {};  // texel reads per mip level
    std::uint64_t compressed_texels = 0;            // of `texels`, those of compressed textures
    // Compressed textures' texels come through the decoded-block cache. It lives here because
    // these counters already are what is made once per chunk and thread and handed to every
    // sampling call: each chunk starts with an empty cache, as it starts with zero counts.
    DecodedBlockCache blocks;
};

// One filtered sample. (u, v) in texture coordinates (1.0 = the texture's width or height);
// lambda = log2 of texels per pixel, already biased and clamped by the caller. Level selection
// follows OpenGL (section 8.14 of the 4.6 core spec) with the magnification threshold c = 0:
// lambda <= 0 magnifies from level 0 (nearest: GL_NEAREST, others GL_LINEAR); above it,
// nearest and bilinear take level ceil(lambda + 0.5) - 1, trilinear blends floor(lambda) and
// floor(lambda) + 1 by frac(lambda); levels past the last clamp to it. Texel colours are RGBA8 /
// 255. A sampler whose filter is anisotropic samples as trilinear here: one probe.
glm::vec4 sample(const Texture& texture, const Sampler& sampler, float u, float v, float lambda,
                 SampleCounters& counters);

// Anisotropic filtering: `taps` trilinear probes (1..16) spaced evenly along `axis` (the major
// axis of the pixel's footprint in texture coordinates, one pixel long), centred on (u, v), each
// at `lambda` (the caller's log2(rho_max / taps)), averaged.
glm::vec4 sample_anisotropic(const Texture& texture, const Sampler& sampler, float u, float v,
                             float lambda, glm::vec2 axis, int taps, SampleCounters& counters);

// sample, or under the anisotropic filter sample_anisotropic where a footprint has more than one
// tap (only that filter's footprints have, texture_level.h), for `n` pixels of one material (one
// texture, one sampler), each texel combined by `mode` with colour[j] into colour[j]
// (TextureMode::Replace: the texels themselves). The same values as calling them one by one and
// combine() after; the filter is chosen once for the run.
void sample_run(const Texture& texture, const Sampler& sampler, const Footprints& footprints, int n,
                TextureMode mode, glm::vec4* colour, SampleCounters& counters);

}  // namespace tessera
