// Lazy Gouraud and flat shading of a chunk (sections 4.4 and 1.12.1).
#include "raster/shade.h"

#include "raster/framebuffer.h"

namespace tessera {

namespace {

inline glm::vec4 gouraud(const Primitive& p, int px, int py) {
    if (p.flat) return p.flat_colour;
    const float w = 1.0f / p.eval(p.inv_w, px, py);
    glm::vec4 c;
    for (int k = 0; k < 4; ++k) c[k] = p.eval(p.colour_w[k], px, py) * w;
    return c;
}

}  // namespace

glm::vec4 shade_pixel(const Primitive& p, int px, int py) {
    return glm::clamp(gouraud(p, px, py), 0.0f, 1.0f);
}

std::uint64_t shade_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                          std::uint32_t background, ColourChunk& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t shaded = 0;
    for (int y = 0; y < r.h; ++y) {
        for (int x = 0; x < r.w; ++x) {
            const int i = y * r.w + x;
            const std::uint32_t id = dc.id[i];
            if (id == kNoPrimitive) {
                out.colour[i] = background;
            } else {
                out.colour[i] = pack_rgba8(gouraud(primitives[id], r.x0 + x, r.y0 + y));
                ++shaded;
            }
        }
    }
    return shaded;
}

}  // namespace tessera
