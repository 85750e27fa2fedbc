// Chapter 4 for one chunk: the rasterization half of figure 2.1 from the chunk's bins to its
// pixels in the frame buffer. Without anti-aliasing or transparency: depth check, then lazily
// texture level, shading, texture mapping; with either: the per-sample depth chunk, the
// transparent fragments and the resolve. Any thread may raster any chunk: a chunk reads the
// frame's primitives and bins and writes only its own pixels.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/limits.h"
#include "raster/bin.h"
#include "raster/fragment.h"
#include "raster/pixel_lighting.h"
#include "raster/types.h"
#include "tessera/renderer.h"
#include "tessera/scene.h"
#include "tessera/stats.h"

namespace tessera {

// Per-worker scratch of the rasterization half: one chunk's buffers, for the largest chunk.
struct ChunkScratch {
    std::vector<float> depth = std::vector<float>(kMaxChunkSize * kMaxChunkSize);
    std::vector<std::uint32_t> id = std::vector<std::uint32_t>(kMaxChunkSize * kMaxChunkSize);
    std::vector<glm::vec4> colour = std::vector<glm::vec4>(kMaxChunkSize * kMaxChunkSize);
    std::vector<TexelFootprint> footprint = std::vector<TexelFootprint>(kMaxChunkSize * kMaxChunkSize);
    // The anti-aliased and transparent path: per-sample depth and IDs, the fragment pool, and
    // the resolved depth per pixel. Sized when first needed.
    std::vector<float> sample_depth;
    std::vector<std::uint32_t> sample_id;
    std::vector<float> resolved_depth = std::vector<float>(kMaxChunkSize * kMaxChunkSize);
    FragmentPool pool;
};

// What a chunk reads of the frame.
struct ChunkInputs {
    std::span<const Primitive> primitives;  // the frame's; the bins' IDs index them
    std::span<const SliceBins> slices;      // bins, one set per slice, in submission order
    bool any_texture;                       // a textured material: else the texture stages are skipped
};

// Rasterizes chunk `chunk` of `grid` into `fb`, counting into `st`.
void raster_chunk(const ChunkInputs& m, const Scene& scene, const ShadingContext& shading,
                  const ChunkGrid& grid, int chunk, ChunkScratch& cs, FrameBuffer& fb, Stats& st);

}  // namespace tessera
