// Frame buffer (section 4.9): chunk colours to RGBA8, chunk depths to the depth image.
#include "raster/framebuffer.h"

#include <algorithm>

namespace tessera {

std::uint8_t quantize(float c) {
    return static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f);
}

void write_chunk(const ColourChunk& colour, const DepthChunk& depth, FrameBuffer& fb) {
    const ChunkRect& r = colour.rect;
    for (int y = 0; y < r.h; ++y) {
        std::uint8_t* rgba = fb.rgba.data() + (static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0) * 4;
        float* z = fb.depth.data() + static_cast<std::size_t>(r.y0 + y) * fb.width + r.x0;
        for (int x = 0; x < r.w; ++x) {
            const glm::vec4& c = colour.colour[y * r.w + x];
            rgba[4 * x + 0] = quantize(c.r);
            rgba[4 * x + 1] = quantize(c.g);
            rgba[4 * x + 2] = quantize(c.b);
            rgba[4 * x + 3] = quantize(c.a);
            z[x] = depth.depth[y * r.w + x];
        }
    }
}

}  // namespace tessera
