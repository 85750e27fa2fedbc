// The on-chip buffers of one raster unit of an organisation (docs/three-machines.md): per pixel
// of the unit's rectangle (a band, a chunk, the frame) a depth, a primitive ID, a colour and a
// texel footprint, the same types tessera's chunk uses, so only the unit's shape differs.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/limits.h"
#include "raster/types.h"

namespace tessera {

struct RegionBuffers {
    std::vector<float> depth;             // pixels + kMaxSimdLanes: the kernels may read past a row
    std::vector<std::uint32_t> id;        // likewise
    std::vector<glm::vec4> colour;        // pixels
    std::vector<float> footprint_fields;  // Footprints::in
    std::vector<std::int32_t> footprint_taps;

    // Grows the buffers to hold `pixels` (never shrinks them).
    void ensure(std::size_t pixels) {
        if (colour.size() >= pixels) return;
        depth.resize(pixels + kMaxSimdLanes);
        id.resize(pixels + kMaxSimdLanes);
        colour.resize(pixels);
        footprint_fields.resize(5 * pixels);
        footprint_taps.resize(pixels);
    }
    // Bytes of the depth, ID and colour buffers, as allocated: what the unit holds on chip.
    std::uint64_t bytes() const {
        return colour.size() * (sizeof(float) + sizeof(std::uint32_t) + sizeof(glm::vec4));
    }
    DepthChunk depth_chunk(const ChunkRect& r) { return {r, depth.data(), id.data(), 1}; }
    ColourChunk colour_chunk(const ChunkRect& r) { return {r, colour.data()}; }
    FootprintChunk footprint_chunk(const ChunkRect& r) {
        return {r, Footprints::in(footprint_fields.data(), footprint_taps.data(),
                                  footprint_taps.size())};
    }
};

}  // namespace tessera
