// The instrumented model's trip counts on the raster side (docs/architecture-model.md): the
// loops' bounds the stages run over, taken from the same boxes the stages use, so that the SIMD
// kernels carry no counting of their own. Called only with Options::counters.
#pragma once

#include <span>

#include "geometry/types.h"
#include "raster/bin.h"
#include "raster/fragment.h"
#include "raster/types.h"
#include "tessera/operation_counts.h"
#include "tessera/scene.h"

namespace tessera {

// The geometry half of one object: its normals transformed, the vertices of kept triangles
// (viewing and viewport run on those) and the lighting evaluations, per face (`flat`) or per
// kept vertex (`per_vertex`), each once per light.
void count_geometry_work(const Mesh& mesh, std::span<const std::uint8_t> used,
                         std::span<const TriangleClass> classes, bool flat, bool per_vertex,
                         std::size_t lights, WorkUnits& w);

// Setup and binning of one primitive that was binned: its plane equations, the chunk rows it
// crosses and the chunks its box spans (tested one by one when more than one).
void count_binning_work(const Primitive& p, const ChunkGrid& grid, WorkUnits& w);

// The depth check over one chunk: each listed primitive's box inside the chunk (its scan lines
// and pixels, the kernels' trip counts), with anti-aliasing the samples at those pixels and the
// partially covered pixels (the thesis's edge pixels, 4.6.2) and, when `pixels` is set, each
// pixel's boxes and covering primitives.
void count_depth_check_work(std::span<const Primitive> primitives,
                            std::span<const SliceBins> slices, int chunk, const ChunkRect& rect,
                            const SamplePattern& pattern, PixelFigures* pixels, WorkUnits& w);

// One chunk's figures from its own Stats (`ms` its wall time); the texture fields are
// record_texture_work's.
void record_chunk_figures(const Stats& chunk, double ms, ChunkFigures& out);

// The frame's chunks' texture lines shared with the chunk to the left and the one above.
void share_chunk_lines(const ChunkGrid& grid, std::span<const std::vector<std::uint64_t>> lines,
                       std::span<ChunkFigures> figures);

// Blending of one resolved region: each fragment left in the pool at the samples it covers
// (the popcount of its mask), the composite's trip count.
void count_blend_work(const FragmentPool& pool, int pixels, WorkUnits& w);

}  // namespace tessera
