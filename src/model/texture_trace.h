// The instrumented model's texture working set (docs/architecture-model.md): the texel addresses
// a chunk's texture mapping reads, as the filters define them (OpenGL's nearest, linear and
// trilinear, Talisman's anisotropic probes), in tessera's layout of 4x4-texel 64-byte tiles, fed
// to the chunk's cache model and reduced to distinct texels and lines.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "raster/types.h"
#include "tessera/operation_counts.h"

namespace tessera {

// The model's per-worker scratch: one chunk's addresses.
struct TextureTrace {
    std::vector<std::uint64_t> texels;  // byte addresses (texture << 48 | level << 40 | offset)
    std::vector<std::uint64_t> lines;   // the chunk's distinct lines, sorted (kept for neighbours)
};

// The opaque chunk's textured visible pixels (dc, footprints as texture mapping read them):
// texel reads (the same texels, in the same number, as sample() and sample_anisotropic() of
// texture_sample.h read), distinct texels and lines, and the cache's hits and misses into `out`;
// the sorted distinct lines into trace.lines.
void trace_texture_chunk(const DepthChunk& dc, const FootprintChunk& footprints,
                         std::span<const Primitive> primitives,
                         std::span<const RasterMaterial> materials, int cache_size, int cache_line,
                         int cache_ways, TextureTrace& trace, ChunkFigures& out);

// trace_texture_chunk for chunk `chunk` with the frame's cache, into params.figures[chunk], its
// lines kept in params.chunk_lines[chunk].
struct RasterParams;
void record_texture_work(const DepthChunk& dc, const FootprintChunk& footprints,
                         std::span<const Primitive> primitives, const RasterParams& params,
                         int chunk, TextureTrace& trace);

// How many of `a`'s lines are in `b` (both sorted, distinct).
std::uint64_t shared_lines(std::span<const std::uint64_t> a, std::span<const std::uint64_t> b);

}  // namespace tessera
