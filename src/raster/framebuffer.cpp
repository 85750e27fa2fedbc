// Frame buffer (section 4.9): chunk colours to RGBA8, chunk depths to the depth image.
#include "raster/framebuffer.h"

#include <cstring>

namespace tessera {

void write_chunk(const ColourChunk& colour, const DepthChunk& depth, FrameBuffer& fb) {
    const ChunkRect& r = colour.rect;
    for (int y = 0; y < r.h; ++y) {
        const std::size_t row = static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        std::memcpy(fb.rgba.data() + row * 4, colour.colour + y * r.w, sizeof(std::uint32_t) * r.w);
        std::memcpy(fb.depth.data() + row, depth.depth + y * r.w, sizeof(float) * r.w);
    }
}

}  // namespace tessera
