// Frame buffer (section 4.9): chunk colours to RGBA8, chunk depths to the depth image.
#include "raster/framebuffer.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace tessera {

static_assert(std::endian::native == std::endian::little, "pack_rgba8 puts R in the low byte");

namespace {

// quantize() over a run of channels, written so that the compiler turns it into vector code:
// the same clamp, scale and rounding, to int32 first (c * 255 + 1/2 lies in [0.5, 255.5], where
// the signed and the unsigned conversions agree).
void quantize_run(const float* c, int n, std::uint8_t* out) {
    for (int i = 0; i < n; ++i) {
        const float v = std::min(std::max(c[i], 0.0f), 1.0f);
        out[i] = static_cast<std::uint8_t>(static_cast<std::int32_t>(v * 255.0f + 0.5f));
    }
}

}  // namespace

void write_chunk(const ColourChunk& colour, const float* depth, const FrameTarget& fb) {
    const ChunkRect& r = colour.rect;
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        // R, G, B, A of each pixel in memory order, as pack_rgba8 lays them out.
        quantize_run(&colour.colour[y * r.w].x, 4 * r.w, fb.rgba + row * 4);
        std::memcpy(fb.depth + row, depth + y * r.w, sizeof(float) * r.w);
    }
}

void write_empty_chunk(const ChunkRect& r, const glm::vec4& background, const FrameTarget& fb) {
    const std::uint32_t packed = pack_rgba8(background);
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        std::uint8_t* rgba = fb.rgba + row * 4;
        for (int x = 0; x < r.w; ++x) std::memcpy(rgba + 4 * x, &packed, 4);
        std::fill_n(fb.depth + row, r.w, 1.0f);
    }
}

}  // namespace tessera
