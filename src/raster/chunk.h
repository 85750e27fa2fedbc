// Chapter 4 for one chunk: the rasterization half of figure 2.1 from the chunk's bins to its
// pixels in the frame buffer. Without anti-aliasing or transparency: depth check, then lazily
// texture level, shading, texture mapping; with either: the per-sample depth chunk, the
// transparent fragments and the resolve. Any thread may raster any chunk: a chunk reads the
// frame's primitives and bins and writes only its own pixels.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/frame_heap.h"
#include "core/limits.h"
#include "model/texture_trace.h"
#include "raster/bin.h"
#include "raster/fragment.h"
#include "raster/raster_params.h"
#include "raster/types.h"

namespace tessera {

struct Stats;

// Per-worker scratch of the rasterization half: one chunk's buffers, for the largest chunk.
struct ChunkScratch {
    explicit ChunkScratch(FrameHeap* heap = nullptr)
        : depth(kPixels + kMaxSimdLanes, FrameAllocator<float>(heap)),
          id(kPixels + kMaxSimdLanes, FrameAllocator<std::uint32_t>(heap)),
          colour(kPixels, FrameAllocator<glm::vec4>(heap)),
          footprint_fields(5 * kPixels, FrameAllocator<float>(heap)),
          footprint_taps(kPixels, FrameAllocator<std::int32_t>(heap)),
          sample_depth(FrameAllocator<float>(heap)),
          sample_id(FrameAllocator<std::uint32_t>(heap)),
          mixed_slot(kPixels, FrameAllocator<std::uint16_t>(heap)),
          mixed_colour(FrameAllocator<glm::vec4>(heap)),
          mixed_entry(FrameAllocator<std::uint8_t>(heap)),
          surface(kPixels, FrameAllocator<std::uint32_t>(heap)),
          resolved_depth(kPixels, FrameAllocator<float>(heap)),
          stencil(FrameAllocator<std::uint8_t>(heap)) {}

    static constexpr std::size_t kPixels = std::size_t{kMaxChunkSize} * kMaxChunkSize;
    FrameVector<float> depth;
    FrameVector<std::uint32_t> id;
    FrameVector<glm::vec4> colour;
    FrameVector<float> footprint_fields;  // Footprints::in
    FrameVector<std::int32_t> footprint_taps;
    Footprints footprints() {
        return Footprints::in(footprint_fields.data(), footprint_taps.data(), kPixels);
    }
    // The anti-aliased and transparent path, sized when first needed: per-sample depth and IDs;
    // the mixed pixels' opaque colours (MixedColours); the fragment pool; per pixel the surface
    // its samples show and the resolved depth.
    FrameVector<float> sample_depth;
    FrameVector<std::uint32_t> sample_id;
    FrameVector<std::uint16_t> mixed_slot;
    FrameVector<glm::vec4> mixed_colour;
    FrameVector<std::uint8_t> mixed_entry;
    MixedColours mixed() { return {mixed_slot.data(), mixed_colour.data(), mixed_entry.data()}; }
    FragmentPool pool;
    FrameVector<std::uint32_t> surface;
    FrameVector<float> resolved_depth;
    FrameVector<std::uint8_t> stencil;  // per sample, sized when a frame has stencil or passes
    TextureTrace trace;                 // the instrumented model's, used only with counters
};

// What setup and binning made of the frame, as a chunk reads it.
struct BinnedFrame {
    std::span<const Primitive> primitives;  // the frame's; the bins' IDs index them
    std::span<const SliceBins> slices;      // bins, one set per slice, in submission order
};

// Rasterizes chunk `chunk` of `params.grid` into `fb`, counting into `st`.
void raster_chunk(const BinnedFrame& frame, const RasterParams& params, int chunk, ChunkScratch& cs,
                  const FrameTarget& fb, Stats& st);

// The stages after texture mapping on a unit's visible pixels, the same in every organisation:
// environment mapping, then fog (each only in frames that have it).
void reflect_and_fog(const DepthChunk& dc, std::span<const Primitive> primitives,
                     const RasterParams& params, ColourChunk& cc, Stats& st);

}  // namespace tessera
