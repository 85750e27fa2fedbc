// The instrumented model's texture working set (docs/architecture-model.md): the texel addresses
// a chunk's texture mapping reads, as the filters define them (OpenGL's nearest, linear and
// trilinear, Talisman's anisotropic probes), in tessera's layout of 4x4-texel 64-byte tiles, fed
// to the chunk's cache model and reduced to distinct texels and lines.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "raster/fragment.h"
#include "raster/pixel_lighting.h"
#include "raster/types.h"
#include "tessera/operation_counts.h"

namespace tessera {

// The model's per-worker scratch: one chunk's addresses.
struct TextureTrace {
    std::vector<std::uint64_t> texels;  // byte addresses (texture << 48 | level << 40 | offset)
    std::vector<std::uint64_t> lines;   // the chunk's distinct lines, sorted (kept for neighbours)
};

// The opaque chunk's textured visible pixels (dc, footprints as texture mapping read them),
// appended to `texels` in the chunk's pixel order: the same texels, in the same number, as
// sample() and sample_anisotropic() of texture_sample.h read.
void trace_opaque_texels(const DepthChunk& dc, const FootprintChunk& footprints,
                         std::span<const Primitive> primitives,
                         std::span<const RasterMaterial> materials,
                         std::vector<std::uint64_t>& texels);

// The opaque chunk's reflective visible pixels' environment lookups (raster/environment_map.h),
// appended to `texels` in the chunk's pixel order, as environment_chunk reads them after
// texture mapping.
void trace_environment_texels(const DepthChunk& dc, std::span<const Primitive> primitives,
                              const ShadingContext& ctx, std::vector<std::uint64_t>& texels);

// The fragment path's textured or reflective (primitive, pixel) pairs of `region` after its
// resolve, in shading's order (for_each_shaded of pixel_figures.h), each pixel's texture reads
// and then its environment's, appended to `texels`.
void trace_fragment_texels(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                           const std::uint32_t* surface, std::span<const Primitive> primitives,
                           const ShadingContext& ctx, std::vector<std::uint64_t>& texels);

// A chunk's listed texels (trace.texels, in reading order) through a cold cache: texel reads,
// distinct texels and lines, hits and misses into `out`; the sorted distinct lines into
// trace.lines. trace.texels is left sorted and distinct.
void summarize_texture_chunk(int cache_size, int cache_line, int cache_ways, TextureTrace& trace,
                             ChunkFigures& out);

// trace_opaque_texels and summarize_texture_chunk of one chunk.
void trace_texture_chunk(const DepthChunk& dc, const FootprintChunk& footprints,
                         std::span<const Primitive> primitives,
                         std::span<const RasterMaterial> materials, int cache_size, int cache_line,
                         int cache_ways, TextureTrace& trace, ChunkFigures& out);

// summarize_texture_chunk of chunk `chunk` with the frame's cache, into params.figures[chunk];
// its lines kept in params.chunk_lines[chunk] and its reads, as the cache's lines with
// consecutive repeats dropped (a repeat hits any cache), in params.chunk_reads[chunk] for the
// shared cache.
struct RasterParams;
void record_texture_work(const RasterParams& params, int chunk, TextureTrace& trace);

// The frame's chunks' reads (chunk_reads) through one cache that persists from chunk to chunk
// in chunk order: each chunk's shared_cache_hits and shared_cache_misses.
void share_texture_cache(int cache_size, int cache_line, int cache_ways,
                         std::span<const std::vector<std::uint64_t>> chunk_reads,
                         std::span<ChunkFigures> figures);

// How many of `a`'s lines are in `b` (both sorted, distinct).
std::uint64_t shared_lines(std::span<const std::uint64_t> a, std::span<const std::uint64_t> b);

}  // namespace tessera
