// Frame buffer (section 4.9): chunk colours to RGBA8, chunk depths to the depth image.
#include "raster/framebuffer.h"

#include <algorithm>
#include <bit>
#include <cstring>

namespace tessera {

static_assert(std::endian::native == std::endian::little, "pack_rgba8 puts R in the low byte");

void write_chunk(const ColourChunk& colour, const DepthChunk& depth, FrameBuffer& fb) {
    const ChunkRect& r = colour.rect;
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        std::uint8_t* rgba = fb.rgba.data() + row * 4;
        for (int x = 0; x < r.w; ++x) {
            const std::uint32_t packed = pack_rgba8(colour.colour[y * r.w + x]);
            std::memcpy(rgba + 4 * x, &packed, 4);  // R, G, B, A in memory order
        }
        std::memcpy(fb.depth.data() + row, depth.depth + y * r.w, sizeof(float) * r.w);
    }
}

void write_empty_chunk(const ChunkRect& r, const glm::vec4& background, FrameBuffer& fb) {
    const std::uint32_t packed = pack_rgba8(background);
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        std::uint8_t* rgba = fb.rgba.data() + row * 4;
        for (int x = 0; x < r.w; ++x) std::memcpy(rgba + 4 * x, &packed, 4);
        std::fill_n(fb.depth.data() + row, r.w, 1.0f);
    }
}

}  // namespace tessera
