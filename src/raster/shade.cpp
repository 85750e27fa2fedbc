// Lazy Gouraud, flat and per-pixel shading of a chunk (sections 4.4, 4.5 and 1.12.1).
#include "raster/shade.h"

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

ShadeCounters shade_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                          const ShadingContext& ctx, const glm::vec4& background, ColourChunk& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t shaded = 0, lit = 0;
    FastPhongState fast;
    for (int y = 0; y < r.h; ++y) {
        // Neighbouring pixels mostly show the same primitive: its row bases are computed once
        // per run of equal IDs along the row.
        std::uint32_t current = kNoPrimitive;
        const Primitive* p = nullptr;
        float inv_w_row = 0, colour_row[4] = {};
        for (int x = 0; x < r.w; ++x) {
            const int i = y * r.w + x;
            const std::uint32_t id = dc.id[i];
            if (id == kNoPrimitive) {
                out.colour[i] = background;
                continue;
            }
            ++shaded;
            if (id != current) {
                current = id;
                p = &primitives[id];
                if (!p->flat) {
                    const float fy = static_cast<float>(r.y0 + y - p->oy);
                    inv_w_row = p->inv_w.row(fy);
                    for (int k = 0; k < 4; ++k) colour_row[k] = p->colour_w[k].row(fy);
                }
            }
            if (p->flat) {
                out.colour[i] = p->flat_colour;
                continue;
            }
            if (p->lit == PixelLit::FastPhong) {
                // The state carries over while the same primitive continues along the row.
                if (x == 0 || dc.id[i - 1] != id) fast.y = -1;
                fast_phong_advance(ctx.fast[id], r.x0 + x, r.y0 + y, fast);
                out.colour[i] = fast_phong_colour(*p, ctx.fast[id], ctx.tables[p->material], fast);
                ++lit;
                continue;
            }
            if (p->lit == PixelLit::Phong) {
                out.colour[i] = phong_pixel(*p, ctx.planes[id], r.x0 + x, r.y0 + y,
                                            ctx.materials[p->material], *ctx.lighting);
                ++lit;
                continue;
            }
            const float fx = static_cast<float>(r.x0 + x - p->ox);
            const float w = 1.0f / p->inv_w.at(inv_w_row, fx);
            glm::vec4 c;
            for (int k = 0; k < 4; ++k) c[k] = p->colour_w[k].at(colour_row[k], fx) * w;
            out.colour[i] = glm::clamp(c, 0.0f, 1.0f);
        }
    }
    return {shaded, lit};
}

}  // namespace tessera
