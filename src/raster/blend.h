// Alpha blending (section 4.8, figure 4.12), the resolve of an anti-aliased or transparent chunk:
// per pixel and per sample, the fragments covering the sample in depth order, front to back,
// accumulating colour and opacity and stopping once the sample is opaque, then over the opaque
// surface's colour at that sample; the pixel is the mean of its samples. Colours come from the
// shading passes (surface.h) that run between the two steps here: classify, then composite.
#pragma once

#include <cstdint>

#include "raster/coverage.h"
#include "raster/fragment.h"
#include "raster/types.h"

namespace tessera {

// Step one, before shading: for each pixel of `region` (a part of dc.rect, or all of it), the
// primitive all its samples name (kNoPrimitive for none, kMixedSurface where they differ) into
// `surface`, and the nearest sample depth into `depth_out`, both laid out as the chunk is.
void classify_pixels(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                     float* depth_out);
// The per-pixel reference: one pixel's n sample IDs and depths, the nearest by std::min in
// sample order; and classify_pixels by it alone, for the tests of the vector kernel.
void classify_pixel(const std::uint32_t* sid, const float* sdepth, int n, std::uint32_t& surface,
                    float& depth);
void classify_pixels_reference(const DepthChunk& dc, const ChunkRect& region,
                               std::uint32_t* surface, float* depth_out);

// Step two, after shading: every pixel of `region` into `out`. A pixel of one surface and no
// fragment is that surface's colour (`colour`, opaque); the rest composite their fragments
// (shaded: surface.h's shade_fragments) over the opaque colour at each sample (`colour`, or
// `mixed` at mixed pixels), sample by sample; `pool` laid out by pixel
// (FragmentPool::order_by_pixel) where dc.samples > 1 (one sample a pixel follows the pixels'
// lists). `out` may be `colour`.
void composite(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
               const SamplePattern& pattern, const Primitive* primitives,
               const std::uint32_t* surface, const glm::vec4* colour, const MixedColours& mixed,
               const glm::vec4& background, glm::vec4* out);
// composite in scalar code alone, for the tests of the vector kernel that does the pixels without
// fragments of chunks with several samples a pixel.
void composite_reference(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                         const SamplePattern& pattern, const Primitive* primitives,
                         const std::uint32_t* surface, const glm::vec4* colour,
                         const MixedColours& mixed, const glm::vec4& background, glm::vec4* out);

}  // namespace tessera
