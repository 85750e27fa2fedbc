// Frame buffer (section 4.9): finished chunks -> the image. The frame buffer's format is RGBA8,
// colours quantized with rounding and stored as computed (no gamma), as fixed-function OpenGL
// stores them; depth is 32-bit float.
#pragma once

#include <cstdint>

#include "raster/types.h"

namespace tessera {

// A colour channel in [0,1] to 8 bits, rounding to nearest; NaN (which shading can make from
// finite but extreme input) is 0, as below zero.
inline std::uint32_t quantize(float c) {
    c = c > 0.0f ? (c > 1.0f ? 1.0f : c) : 0.0f;
    return static_cast<std::uint32_t>(c * 255.0f + 0.5f);
}

inline std::uint32_t pack_rgba8(const glm::vec4& c) {
    return quantize(c.r) | quantize(c.g) << 8 | quantize(c.b) << 16 | quantize(c.a) << 24;
}

// A finished chunk: its colours quantized, its depths (one per pixel, laid out as the chunk is)
// copied.
void write_chunk(const ColourChunk& colour, const float* depth, const FrameTarget& fb);

// A chunk no primitive touches: the background colour and the cleared depth (1), directly.
void write_empty_chunk(const ChunkRect& rect, const glm::vec4& background, const FrameTarget& fb);

}  // namespace tessera
