// Lazy Gouraud, flat and per-pixel shading of a chunk (sections 4.4, 4.5 and 1.12.1).
#include "raster/shade.h"

#include <algorithm>

namespace tessera {

namespace {

// Pixels fx0 .. fx0 + n - 1 (relative to the primitive's reference pixel) of one row, RGBA
// floats to `out`, clamped to [0, 1].
void gouraud_run(const Primitive& p, float inv_w_row, const float colour_row[4], int fx0, int n,
                 float* out) {
    for (int j = 0; j < n; ++j) {
        const float fx = static_cast<float>(fx0 + j);  // exact: integers below 2^24
        const float w = 1.0f / p.inv_w.at(inv_w_row, fx);
        for (int k = 0; k < 4; ++k) {
            const float c = p.colour_w[k].at(colour_row[k], fx) * w;
            out[4 * j + k] = std::min(std::max(c, 0.0f), 1.0f);
        }
    }
}

}  // namespace

glm::vec4 shade_pixel(const Primitive& p, int px, int py) {
    return glm::clamp(p.flat ? p.flat_colour : p.colour_at(px, py), 0.0f, 1.0f);
}

void shade_run(const Primitive& p, int px0, int py, int n, glm::vec4* out) {
    if (p.flat) {
        for (int j = 0; j < n; ++j) out[j] = shade_pixel(p, px0 + j, py);
        return;
    }
    const float fy = static_cast<float>(py - p.oy);
    float colour_row[4];
    for (int k = 0; k < 4; ++k) colour_row[k] = p.colour_w[k].row(fy);
    gouraud_run(p, p.inv_w.row(fy), colour_row, px0 - p.ox, n, &out[0].x);
}

ShadeCounters shade_chunk(const DepthChunk& dc, std::span<const Primitive> primitives,
                          const ShadingContext& ctx, const glm::vec4& background,
                          ColourChunk& out) {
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
                                            ctx.materials[p->material].lighting, *ctx.lighting);
                ++lit;
                continue;
            }
            // Gouraud: the whole run of this primitive along the row at once, in a loop the
            // compiler can run four pixels at a time (the same arithmetic as shade_pixel).
            int end = x + 1;
            while (end < r.w && dc.id[y * r.w + end] == id) ++end;
            gouraud_run(*p, inv_w_row, colour_row, r.x0 + x - p->ox, end - x, &out.colour[i].x);
            shaded += static_cast<std::uint64_t>(end - x - 1);
            x = end - 1;
        }
    }
    return {shaded, 0, lit};
}

}  // namespace tessera
