// Gouraud shading (section 4.4): the vector kernels, compiled once per SIMD target
// (tessera/simd.h). Lanes run along a row of one primitive's pixels; each is shade_pixel's
// arithmetic (colour/w and 1/w from their planes, one IEEE division, the clamp of std::min and
// std::max), so every target gives its bits.
#if defined(TESSERA_RASTER_SHADE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_SHADE_INL_H_
#undef TESSERA_RASTER_SHADE_INL_H_
#else
#define TESSERA_RASTER_SHADE_INL_H_
#endif

#include <algorithm>

#include <hwy/highway.h>

#include "raster/shade.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// One pixel's RGBA, float by float: in a function compiled for a SIMD target GCC will not inline
// glm's or the standard library's copies, which would become calls to memcpy.
HWY_INLINE void Put(float* HWY_RESTRICT dst, const float* HWY_RESTRICT src) {
    dst[0] = src[0];
    dst[1] = src[1];
    dst[2] = src[2];
    dst[3] = src[3];
}

// std::min(std::max(c, 0), 1), NaN kept as the scalar code keeps it.
template <class D, class V>
HWY_INLINE V ClampUnit(D d, V c) {
    c = hn::IfThenElse(hn::Lt(c, hn::Zero(d)), hn::Zero(d), c);
    return hn::IfThenElse(hn::Lt(hn::Set(d, 1.0f), c), hn::Set(d, 1.0f), c);
}

// Pixels fx0 .. fx0 + n - 1 (relative to p's reference pixel) of one row whose plane bases are
// inv_w_row and colour_row: clamped RGBA floats to out[0 .. 4n).
HWY_INLINE void GouraudRunRow(const Primitive& p, float inv_w_row, const float colour_row[4],
                              int fx0, int n, float* HWY_RESTRICT out) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const auto lane = hn::Iota(di, 0);
    const auto one = hn::Set(df, 1.0f);
    const auto q_row = hn::Set(df, inv_w_row), q_a = hn::Set(df, p.inv_w.a);
    hn::Vec<decltype(df)> c_row[4], c_a[4];
    for (int k = 0; k < 4; ++k) {
        c_row[k] = hn::Set(df, colour_row[k]);
        c_a[k] = hn::Set(df, p.colour_w[k].a);
    }
    HWY_ALIGN float tail[4 * 16];
    for (int j = 0; j < n; j += lanes) {
        const auto fx = hn::ConvertTo(df, hn::Add(hn::Set(di, fx0 + j), lane));  // exact below 2^24
        const auto w = hn::Div(one, hn::Add(q_row, hn::Mul(q_a, fx)));
        hn::Vec<decltype(df)> c[4];
        for (int k = 0; k < 4; ++k)
            c[k] = ClampUnit(df, hn::Mul(hn::Add(c_row[k], hn::Mul(c_a[k], fx)), w));
        if (j + lanes <= n) {
            hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, out + 4 * j);
        } else {
            // The run's last pixels: one 16-byte copy each (a vector past the run would overwrite
            // pixels that are not the run's).
            hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, tail);
            for (int t = 0; t < n - j; ++t) Put(out + 4 * (j + t), tail + 4 * t);
        }
    }
}

void ShadeRunGouraud(const Primitive& p, int px0, int py, int n, glm::vec4* out) {
    const float fy = static_cast<float>(py - p.oy);
    float colour_row[4];
    for (int k = 0; k < 4; ++k) colour_row[k] = p.colour_w[k].row(fy);
    GouraudRunRow(p, p.inv_w.row(fy), colour_row, px0 - p.ox, n, &out[0].x);
}

ShadeCounters ShadeChunk(const DepthChunk& dc, const Primitive* primitives,
                         const ShadingContext& ctx, const glm::vec4& background, ColourChunk& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t shaded = 0, lit = 0, fast_lit = 0;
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
                Put(&out.colour[i].x, &background.x);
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
                Put(&out.colour[i].x, &p->flat_colour.x);
                continue;
            }
            if (p->lit == PixelLit::FastPhong) {
                // The state carries over while the same primitive continues along the row.
                if (x == 0 || dc.id[i - 1] != id) fast.y = -1;
                fast_phong_advance(ctx.fast[id], r.x0 + x, r.y0 + y, fast);
                out.colour[i] = fast_phong_colour(*p, ctx.fast[id], ctx.tables[p->material], fast);
                ++lit;
                ++fast_lit;
                continue;
            }
            if (p->lit == PixelLit::Phong) {
                out.colour[i] = phong_pixel(*p, ctx.planes[id], r.x0 + x, r.y0 + y,
                                            ctx.materials[p->material].lighting, *ctx.lighting);
                ++lit;
                continue;
            }
            // Gouraud: the whole run of this primitive along the row at once.
            int end = x + 1;
            while (end < r.w && dc.id[y * r.w + end] == id) ++end;
            GouraudRunRow(*p, inv_w_row, colour_row, r.x0 + x - p->ox, end - x, &out.colour[i].x);
            shaded += static_cast<std::uint64_t>(end - x - 1);
            x = end - 1;
        }
    }
    return {shaded, 0, lit, fast_lit};
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_SHADE_INL_H_
