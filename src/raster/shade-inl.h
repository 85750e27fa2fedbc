// Gouraud shading (section 4.4): the vector kernels, compiled once per SIMD target
// (tessera/simd.h). Lanes run along a row of one primitive's pixels; each is shade_pixel's
// arithmetic (colour/w and 1/w from their planes, one IEEE division, the clamp of std::min and
// std::max), so every target gives its bits; where shading is the chunk's last stage, followed by
// the frame buffer's quantization (quantize-inl.h).
#if defined(TESSERA_RASTER_SHADE_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_SHADE_INL_H_
#undef TESSERA_RASTER_SHADE_INL_H_
#else
#define TESSERA_RASTER_SHADE_INL_H_
#endif

#include <algorithm>
#include <cstring>

#include <hwy/highway.h>

#include "raster/fragment.h"
#include "raster/framebuffer.h"
#include "raster/quantize-inl.h"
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

// The planes of a Gouraud run along one row: colour/w and 1/w at fx, as vectors of lanes.
template <class DF>
struct GouraudPlanes {
    hn::Vec<DF> q_row, q_a, c_row[4], c_a[4];

    GouraudPlanes(DF df, const Primitive& p, float inv_w_row, const float colour_row[4])
        : q_row(hn::Set(df, inv_w_row)), q_a(hn::Set(df, p.inv_w.a)) {
        for (int k = 0; k < 4; ++k) {
            c_row[k] = hn::Set(df, colour_row[k]);
            c_a[k] = hn::Set(df, p.colour_w[k].a);
        }
    }
    // RGBA at the lanes' pixels fx, not yet clamped.
    HWY_INLINE void at(DF df, hn::Vec<DF> fx, hn::Vec<DF> c[4]) const {
        const auto w = hn::Div(hn::Set(df, 1.0f), hn::Add(q_row, hn::Mul(q_a, fx)));
        for (int k = 0; k < 4; ++k) c[k] = hn::Mul(hn::Add(c_row[k], hn::Mul(c_a[k], fx)), w);
    }
};

// Pixels fx0 .. fx0 + n - 1 (relative to p's reference pixel) of one row whose plane bases are
// inv_w_row and colour_row: clamped RGBA floats to out[0 .. 4n).
HWY_INLINE void GouraudRunRow(const Primitive& p, float inv_w_row, const float colour_row[4],
                              int fx0, int n, float* HWY_RESTRICT out) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const auto lane = hn::Iota(di, 0);
    const GouraudPlanes<decltype(df)> planes(df, p, inv_w_row, colour_row);
    HWY_ALIGN float tail[4 * 16];
    for (int j = 0; j < n; j += lanes) {
        const auto fx = hn::ConvertTo(df, hn::Add(hn::Set(di, fx0 + j), lane));  // exact below 2^24
        hn::Vec<decltype(df)> c[4];
        planes.at(df, fx, c);
        for (int k = 0; k < 4; ++k) c[k] = ClampUnit(df, c[k]);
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

// GouraudRunRow's pixels as the frame buffer stores them: pack_rgba8 of each, to out[0 .. n).
// Its clamp is quantize()'s, which gives the clamped colour's bytes (NaN: 0 either way).
HWY_INLINE void GouraudRunRowPacked(const Primitive& p, float inv_w_row, const float colour_row[4],
                                    int fx0, int n, std::uint32_t* HWY_RESTRICT out) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const auto lane = hn::Iota(di, 0);
    const GouraudPlanes<decltype(df)> planes(df, p, inv_w_row, colour_row);
    for (int j = 0; j < n; j += lanes) {
        const auto fx = hn::ConvertTo(df, hn::Add(hn::Set(di, fx0 + j), lane));
        hn::Vec<decltype(df)> c[4];
        planes.at(df, fx, c);
        const auto packed = PackRgba8(df, c[0], c[1], c[2], c[3]);
        if (j + lanes <= n)
            hn::StoreU(packed, du, out + j);
        else  // past the run are other primitives' pixels, or another chunk's
            hn::BlendedStore(packed, hn::FirstN(du, static_cast<std::size_t>(n - j)), du, out + j);
    }
}

void ShadeRunGouraud(const Primitive& p, int px0, int py, int n, glm::vec4* out) {
    const float fy = static_cast<float>(py - p.oy);
    float colour_row[4];
    for (int k = 0; k < 4; ++k) colour_row[k] = p.colour_w[k].row(fy);
    GouraudRunRow(p, p.inv_w.row(fy), colour_row, px0 - p.ox, n, &out[0].x);
}

// A run of one Gouraud primitive's fragments (consecutive records, any pixels of the chunk
// `rect`): each fragment's colour as shade_pixel gives it at its pixel, into out[0 .. n). A
// lane's pixel comes from its record; the planes are evaluated with its row's term and its column,
// the operations shade_pixel makes.
void ShadeFragmentsGouraud(const Primitive& p, const Fragment* fragments, int n,
                           const ChunkRect& rect, glm::vec4* out) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const auto width = hn::Set(di, rect.w);
    const auto width_f = hn::Set(df, static_cast<float>(rect.w));
    const auto x0 = hn::Set(di, rect.x0 - p.ox), y0 = hn::Set(di, rect.y0 - p.oy);
    const auto a_q = hn::Set(df, p.inv_w.a), b_q = hn::Set(df, p.inv_w.b),
               c_q = hn::Set(df, p.inv_w.c);
    hn::Vec<decltype(df)> a_c[4], b_c[4], c_c[4];
    for (int k = 0; k < 4; ++k) {
        a_c[k] = hn::Set(df, p.colour_w[k].a);
        b_c[k] = hn::Set(df, p.colour_w[k].b);
        c_c[k] = hn::Set(df, p.colour_w[k].c);
    }
    HWY_ALIGN float tail[4 * kMaxSimdLanes];
    const auto* words = reinterpret_cast<const std::uint32_t*>(fragments);
    for (int j = 0; j < n; j += lanes) {
        // The records' fourth words (mask | pixel << 16); records past the run are read, not
        // used (the pool is padded by a vector).
        hn::Vec<decltype(du)> prim, next, depth, mask_pixel;
        hn::LoadInterleaved4(du, words + 4 * j, prim, next, depth, mask_pixel);
        const auto pixel = hn::BitCast(di, hn::ShiftRight<16>(mask_pixel));
        // pixel / w by a float division, exact: a remainder moves the quotient at least 1/w
        // (>= 1/128) from the next whole number, far more than the rounding below 2^14.
        const auto row = hn::ConvertTo(di, hn::Floor(hn::Div(hn::ConvertTo(df, pixel), width_f)));
        const auto column = hn::Sub(pixel, hn::Mul(row, width));
        const auto fx = hn::ConvertTo(df, hn::Add(column, x0));
        const auto fy = hn::ConvertTo(df, hn::Add(row, y0));
        const auto w =
            hn::Div(hn::Set(df, 1.0f), hn::Add(hn::Add(c_q, hn::Mul(b_q, fy)), hn::Mul(a_q, fx)));
        hn::Vec<decltype(df)> c[4];
        for (int k = 0; k < 4; ++k)
            c[k] = ClampUnit(
                df, hn::Mul(hn::Add(hn::Add(c_c[k], hn::Mul(b_c[k], fy)), hn::Mul(a_c[k], fx)), w));
        if (j + lanes <= n) {
            hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, &out[j].x);
        } else {
            // Past the run are other fragments' colours, a merge's among them.
            hn::StoreInterleaved4(c[0], c[1], c[2], c[3], df, tail);
            for (int t = 0; t < n - j; ++t) Put(&out[j + t].x, tail + 4 * t);
        }
    }
}

// Where ShadeChunk puts a row's colours: the chunk's float colours, for the stages after
// shading...
struct IntoColourChunk {
    ColourChunk& cc;
    const glm::vec4& background;
    float* row = nullptr;

    void start_row(int y) { row = &cc.colour[y * cc.rect.w].x; }
    void put_background(int x, int n) {
        for (int k = x; k < x + n; ++k) Put(row + 4 * k, &background.x);
    }
    void put(int x, const glm::vec4& c) { Put(row + 4 * x, &c.x); }
    void gouraud(int x, const Primitive& p, float inv_w_row, const float colour_row[4], int fx0,
                 int n) {
        GouraudRunRow(p, inv_w_row, colour_row, fx0, n, row + 4 * x);
    }
};

// ... or, where none follows, the frame buffer's RGBA8 pixels of the row, quantized as
// write_chunk quantizes, without the float colours between.
struct IntoFrame {
    const FrameTarget& fb;
    const ChunkRect& rect;
    std::uint32_t background;
    std::uint8_t* row = nullptr;

    void start_row(int y) {
        row = fb.rgba + (static_cast<std::size_t>(rect.y0 + y) * fb.width + rect.x0) * 4;
    }
    void put_background(int x, int n) {
        const hn::ScalableTag<std::uint32_t> du;
        const int lanes = static_cast<int>(hn::Lanes(du));
        auto* out = reinterpret_cast<std::uint32_t*>(row) + x;
        const auto b = hn::Set(du, background);
        int k = 0;
        for (; k + lanes <= n; k += lanes) hn::StoreU(b, du, out + k);
        if (k < n)
            hn::BlendedStore(b, hn::FirstN(du, static_cast<std::size_t>(n - k)), du, out + k);
    }
    void put(int x, const glm::vec4& c) {
        const std::uint32_t packed = pack_rgba8(c);
        std::memcpy(row + 4 * x, &packed, 4);
    }
    void gouraud(int x, const Primitive& p, float inv_w_row, const float colour_row[4], int fx0,
                 int n) {
        // The frame's rows are 4-byte aligned (its RGBA8 pixels are stored whole).
        GouraudRunRowPacked(p, inv_w_row, colour_row, fx0, n,
                            reinterpret_cast<std::uint32_t*>(row) + x);
    }
};

// The end of the run of `id` along a row of `w` IDs that starts at x, a vector of IDs at a time
// (the depth chunk is padded by a vector past its last row, so the last load stays inside it).
HWY_INLINE int RunEnd(const std::uint32_t* row, int x, int w, std::uint32_t id) {
    const hn::ScalableTag<std::uint32_t> du;
    const int lanes = static_cast<int>(hn::Lanes(du));
    const auto same = hn::Set(du, id);
    for (int e = x + 1; e < w; e += lanes) {
        const std::intptr_t first = hn::FindFirstTrue(du, hn::Ne(hn::LoadU(du, row + e), same));
        if (first >= 0) return std::min(e + static_cast<int>(first), w);
    }
    return w;
}

template <class Into>
ShadeCounters ShadeChunkInto(const DepthChunk& dc, const Primitive* primitives,
                             const ShadingContext& ctx, Into& out) {
    const ChunkRect& r = dc.rect;
    std::uint64_t shaded = 0, lit = 0, fast_lit = 0;
    FastPhongState fast;
    for (int y = 0; y < r.h; ++y) {
        out.start_row(y);
        // Neighbouring pixels mostly show the same primitive: its row bases are computed once
        // per run of equal IDs along the row.
        std::uint32_t current = kNoPrimitive;
        const Primitive* p = nullptr;
        float inv_w_row = 0, colour_row[4] = {};
        for (int x = 0; x < r.w; ++x) {
            const int i = y * r.w + x;
            const std::uint32_t id = dc.id[i];
            if (id == kNoPrimitive) {
                const int end = RunEnd(dc.id + y * r.w, x, r.w, id);
                out.put_background(x, end - x);
                x = end - 1;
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
                out.put(x, p->flat_colour);
                continue;
            }
            if (p->lit == PixelLit::FastPhong) {
                // The state carries over while the same primitive continues along the row.
                if (x == 0 || dc.id[i - 1] != id) fast.y = -1;
                fast_phong_advance(ctx.fast[id], r.x0 + x, r.y0 + y, fast);
                out.put(x, fast_phong_colour(*p, ctx.fast[id], ctx.tables[p->material], fast));
                ++lit;
                ++fast_lit;
                continue;
            }
            if (p->lit == PixelLit::Phong) {
                // The run of this primitive along the row, lit together (phong_run).
                constexpr int kRun = 64;
                const int end = std::min(RunEnd(dc.id + y * r.w, x, r.w, id), x + kRun);
                glm::vec4 colours[kRun];
                phong_run(*p, ctx.planes[id], r.x0 + x, r.y0 + y, end - x,
                          ctx.materials[p->material].lighting, *ctx.lighting, colours);
                for (int k = x; k < end; ++k) out.put(k, colours[k - x]);
                lit += static_cast<std::uint64_t>(end - x);
                shaded += static_cast<std::uint64_t>(end - x - 1);
                x = end - 1;
                continue;
            }
            // Gouraud: the whole run of this primitive along the row at once.
            const int end = RunEnd(dc.id + y * r.w, x, r.w, id);
            out.gouraud(x, *p, inv_w_row, colour_row, r.x0 + x - p->ox, end - x);
            shaded += static_cast<std::uint64_t>(end - x - 1);
            x = end - 1;
        }
    }
    return {shaded, 0, lit, fast_lit};
}

ShadeCounters ShadeChunk(const DepthChunk& dc, const Primitive* primitives,
                         const ShadingContext& ctx, const glm::vec4& background, ColourChunk& out) {
    IntoColourChunk into{out, background};
    return ShadeChunkInto(dc, primitives, ctx, into);
}

ShadeCounters ShadeChunkToFrame(const DepthChunk& dc, const Primitive* primitives,
                                const ShadingContext& ctx, const glm::vec4& background,
                                const FrameTarget& fb) {
    IntoFrame into{fb, dc.rect, pack_rgba8(background)};
    return ShadeChunkInto(dc, primitives, ctx, into);
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_SHADE_INL_H_
