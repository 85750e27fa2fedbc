// Depth check (section 4.2), opaque path: a chunk's primitives -> the depth chunk, holding per
// pixel the nearest depth and the ID of the primitive that won it. Nothing is shaded here: only
// the survivors are, afterwards (lazy shading).
#pragma once

#include <cstdint>

#include "raster/types.h"
#include "tessera/options.h"

namespace tessera {

struct DepthCheckCounters {
    std::uint64_t rasterized = 0;  // pixel centres inside the primitive, depth-tested
    std::uint64_t passed = 0;      // of those, that passed the test
};

// Clears the chunk to depth 1 (the far plane) and no primitive.
void clear_depth_chunk(DepthChunk& dc);

// Rasterizes primitive `id` over the chunk: every pixel centre inside its three edge functions is
// depth-tested against the chunk with `func` and, if it passes, takes the primitive's depth and
// ID. `depth_clip` discards depths outside [0,1] (scissor mode does not clip the back plane).
void depth_check(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                 DepthChunk& dc, DepthCheckCounters& counters);

}  // namespace tessera
