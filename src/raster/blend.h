// Alpha blending (section 4.8, figure 4.12), the resolve of an anti-aliased or transparent chunk:
// per pixel and per sample, the fragments covering the sample in depth order, front to back,
// accumulating colour and opacity and stopping once the sample is opaque, then over the opaque
// surface's colour at that sample; the pixel is the mean of its samples. Colours are computed
// lazily: once per primitive a pixel shows, and only for fragments the walk reaches.
#pragma once

#include <cstdint>
#include <span>

#include "raster/coverage.h"
#include "raster/fragment.h"
#include "raster/pixel_lighting.h"
#include "raster/texture_sample.h"
#include "raster/types.h"
#include "tessera/scene.h"

namespace tessera {

struct BlendCounters {
    std::uint64_t surfaces_shaded = 0;   // (primitive, pixel) colours computed
    std::uint64_t fragments_shaded = 0;  // of those, transparent fragments
    std::uint64_t lit_per_pixel = 0;     // of those, lit per pixel (Phong, Fast Phong)
};

// Resolves every pixel of `region` (a part of dc.rect, or all of it) into `out`; writes each
// pixel's nearest opaque sample depth into `depth_out`. `out` and `depth_out` are laid out as the
// chunk is (dc.rect.w a row).
void blend_chunk(const DepthChunk& dc, const ChunkRect& region, FragmentPool& pool, const SamplePattern& pattern,
                 std::span<const Primitive> primitives, const ShadingContext& shading,
                 const glm::vec4& background, ColourChunk& out, float* depth_out,
                 SampleCounters& samples, BlendCounters& counters);

}  // namespace tessera
