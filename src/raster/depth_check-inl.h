// Depth check (section 4.2), opaque path: the vector kernels, compiled once per SIMD target
// (tessera/simd.h). Lanes run along a row of the chunk; the depth plane is evaluated with the same
// operations as depth_check_scalar (one multiply and one add per pixel, never fused), so every
// target writes the same depths and IDs as the scalar reference.
#if defined(TESSERA_RASTER_DEPTH_CHECK_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_DEPTH_CHECK_INL_H_
#undef TESSERA_RASTER_DEPTH_CHECK_INL_H_
#else
#define TESSERA_RASTER_DEPTH_CHECK_INL_H_
#endif

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>

#include <hwy/highway.h>

#include "raster/depth_check.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// The depth test on a vector of lanes. NotEqual is the negation of Equal so that NaN compares as
// the scalar `!=` does.
template <DepthFunc F, class D, class V>
HWY_INLINE hn::Mask<D> DepthPasses(D d, V z, V stored) {
    if constexpr (F == DepthFunc::Never) return hn::FirstN(d, 0);
    if constexpr (F == DepthFunc::Less) return hn::Lt(z, stored);
    if constexpr (F == DepthFunc::Equal) return hn::Eq(z, stored);
    if constexpr (F == DepthFunc::LessEqual) return hn::Le(z, stored);
    if constexpr (F == DepthFunc::Greater) return hn::Gt(z, stored);
    if constexpr (F == DepthFunc::NotEqual) return hn::Not(hn::Eq(z, stored));
    if constexpr (F == DepthFunc::GreaterEqual) return hn::Ge(z, stored);
    return hn::FirstN(d, hn::Lanes(d));
}

// Pixels [x, x + lanes) of one row whose lanes are set in `inside`: depth-tested, and where they
// pass, the depth and ID written. Lanes past the row's end are never in `inside`; their memory is
// read and written back unchanged (the chunk's buffers are padded for the last row).
// `lane` is Iota(0): made once, since Iota itself goes through memory.
template <DepthFunc F, class DF, class VI>
HWY_INLINE void TestAndWrite(DF df, VI lane, hn::Mask<DF> inside, float z_row, float a, int fx,
                             bool depth_clip, std::uint32_t id, float* HWY_RESTRICT depth,
                             std::uint32_t* HWY_RESTRICT ids, std::uint64_t& rasterized,
                             std::uint64_t& passed) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    // Exact: pixel offsets are integers below 2^24.
    const auto fxv = hn::ConvertTo(df, hn::Add(hn::Set(di, fx), lane));
    const auto z = hn::Add(hn::Set(df, z_row), hn::Mul(hn::Set(df, a), fxv));
    const auto stored = hn::LoadU(df, depth);
    auto pass = hn::And(inside, DepthPasses<F>(df, z, stored));
    if (depth_clip)
        pass = hn::And(pass, hn::And(hn::Ge(z, hn::Zero(df)), hn::Le(z, hn::Set(df, 1.0f))));
    hn::StoreU(hn::IfThenElse(pass, z, stored), df, depth);
    const auto old_ids = hn::LoadU(du, ids);
    hn::StoreU(hn::IfThenElse(hn::RebindMask(du, pass), hn::Set(du, id), old_ids), du, ids);
    rasterized += hn::CountTrue(df, inside);
    passed += hn::CountTrue(df, pass);
}

// Whether every edge value over columns [x0, xe] and rows [y0, y1] fits in 32 bits, and so does
// a vector's step along a row: then the edge functions can be evaluated in 32-bit lanes exactly.
// Edge functions are linear, so their extremes over the rectangle are at its corners.
HWY_INLINE bool EdgesFitInt32(const Primitive& p, int x0, int xe, int y0, int y1,
                              std::int64_t lanes) {
    constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min();
    constexpr std::int64_t hi = std::numeric_limits<std::int32_t>::max();
    for (const EdgeFunction& e : p.edge) {
        for (const std::int64_t v :
             {e.at(x0, y0), e.at(xe, y0), e.at(x0, y1), e.at(xe, y1), e.dx * lanes})
            if (v < lo || v > hi) return false;
    }
    return true;
}

// Rows of at most this many vectors are tested pixel by pixel (edge functions in lanes); longer
// rows find their span first (edge_span.h), whose divisions pay off only over a long row.
constexpr int kBlockMaxVectors = 2;

template <DepthFunc F>
HWY_NOINLINE void DepthCheckRows(const Primitive& p, std::uint32_t id, bool depth_clip,
                                 DepthChunk& dc, DepthCheckCounters& counters) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const ChunkRect& r = dc.rect;
    const PixelBox box = overlap(p, r);
    if (box.x1 < box.x0 || box.y1 < box.y0) return;
    const int vectors = (box.x1 - box.x0 + lanes) / lanes;
    const int xe = box.x0 + vectors * lanes - 1;
    std::uint64_t rasterized = 0, passed = 0;
    const float a = p.z.a;
    if (vectors <= kBlockMaxVectors &&
        (p.small || EdgesFitInt32(p, box.x0, xe, box.y0, box.y1, lanes))) {
        const auto lane = hn::Iota(di, 0);
        hn::Vec<decltype(di)> step[3], offset[3];
        for (int k = 0; k < 3; ++k) {
            step[k] = hn::Set(di, static_cast<std::int32_t>(p.edge[k].dx * lanes));
            offset[k] = hn::Mul(lane, hn::Set(di, static_cast<std::int32_t>(p.edge[k].dx)));
        }
        for (int y = box.y0; y <= box.y1; ++y) {
            float* depth = dc.depth + (y - r.y0) * r.w - r.x0;
            std::uint32_t* ids = dc.id + (y - r.y0) * r.w - r.x0;
            const float z_row = p.z.row(static_cast<float>(y - p.oy));
            hn::Vec<decltype(di)> e[3];
            for (int k = 0; k < 3; ++k)
                e[k] = hn::Add(hn::Set(di, static_cast<std::int32_t>(p.edge[k].at(box.x0, y))),
                               offset[k]);
            for (int x = box.x0; x <= box.x1; x += lanes) {
                // Inside all three edges: no sign bit in their OR.
                const auto all = hn::Or(hn::Or(e[0], e[1]), e[2]);
                const auto inside =
                    hn::And(hn::Gt(all, hn::Set(di, -1)), hn::FirstN(di, box.x1 - x + 1));
                TestAndWrite<F>(df, lane, hn::RebindMask(df, inside), z_row, a, x - p.ox,
                                depth_clip, id, depth + x, ids + x, rasterized, passed);
                for (int k = 0; k < 3; ++k) e[k] = hn::Add(e[k], step[k]);
            }
        }
    } else {
        const auto lane = hn::Iota(di, 0);
        const std::int64_t none[3] = {0, 0, 0};
        for (int y = box.y0; y <= box.y1; ++y) {
            const Span span = row_span(p, box.x0, y, box.x1 - box.x0, none);
            if (span.first >= span.end) continue;
            const int xs = box.x0 + static_cast<int>(span.first),
                      xend = box.x0 + static_cast<int>(span.end);
            float* depth = dc.depth + (y - r.y0) * r.w - r.x0;
            std::uint32_t* ids = dc.id + (y - r.y0) * r.w - r.x0;
            const float z_row = p.z.row(static_cast<float>(y - p.oy));
            for (int x = xs; x < xend; x += lanes)
                TestAndWrite<F>(df, lane, hn::FirstN(df, static_cast<std::size_t>(xend - x)), z_row,
                                a, x - p.ox, depth_clip, id, depth + x, ids + x, rasterized,
                                passed);
        }
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
}

// A chunk's list of primitives in order, the depth function chosen once.
void DepthCheckList(const Primitive* primitives, const std::uint32_t* ids, std::size_t count,
                    DepthFunc func, bool depth_clip, DepthChunk& dc, DepthCheckCounters& counters) {
    with_depth_func(func, [&](auto f) {
        for (std::size_t i = 0; i < count; ++i)
            DepthCheckRows<decltype(f)::value>(primitives[ids[i]], ids[i], depth_clip, dc,
                                               counters);
    });
}

void DepthCheckOpaque(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                      DepthChunk& dc, DepthCheckCounters& counters) {
    with_depth_func(
        func, [&](auto f) { DepthCheckRows<decltype(f)::value>(p, id, depth_clip, dc, counters); });
}

// In the per-sample depth check, boxes narrower than this test whole rows: a row's span costs more
// there than the vectors it saves (at 1M triangles a third of the depth check's time).
constexpr int kSpanMinPixels = 17;

// The kernel's vectors, whose lane count it knows at compile time (its loops over a period then
// unroll); scalable vectors take a 128-bit part.
#if HWY_HAVE_SCALABLE
using SampleTag = hn::FixedTag<float, 4>;
#else
using SampleTag = hn::ScalableTag<float>;
#endif

// Vector v of a period: lane i holds table[i % N], the per-sample value of its sample.
template <int N, class D, typename T>
HWY_INLINE hn::Vec<D> SampleLanes(D d, const T* table, int v) {
    constexpr int kLanes = static_cast<int>(hn::MaxLanes(D()));
#if HWY_TARGET != HWY_SCALAR  // one lane: never more lanes than samples
    if constexpr (kLanes > N) {
        static_assert(kLanes == 2 * N, "a period of two pixels");
        const hn::Half<D> dh;
        const auto half = hn::LoadU(dh, table);
        return hn::Combine(d, half, half);
    }
#endif
    return hn::LoadU(d, table + v * kLanes);
}

// Vector v of a period: lane i holds i / N, its pixel's offset from the period's first pixel.
template <int N, class D>
HWY_INLINE hn::Vec<D> PixelLanes(D d, int v) {
    constexpr int kLanes = static_cast<int>(hn::MaxLanes(D()));
#if HWY_TARGET != HWY_SCALAR
    if constexpr (kLanes > N) {
        const hn::Half<D> dh;
        return hn::Combine(d, hn::Set(dh, 1), hn::Zero(dh));
    }
#endif
    return hn::Set(d, v * kLanes / N);
}

// The pixels of a row that may have a sample inside all three edges, as offsets [first, end) from
// the box's first column: a superset (the vectors test each sample exactly), found by a multiply
// per edge and no branch. Edge k bounds the offset o by e + o dx >= 0, e its value at the row's
// first pixel plus the samples' reach: from below at -e/dx when it enters (dx > 0), from above
// when it leaves; along the row (dx = 0) it lets all of it through or none, as the sign of e
// gives: a bound from below at -e 2^100. The quotients are within 2^-20 of -e/dx (|e| < 2^31),
// so a pixel's margin each side covers their error.
struct MaybeSpans {
    double first_scale[3];  // -1/dx for an entering edge, -2^100 along the row, else 0
    double end_scale[3];    // -1/dx for a leaving edge, else 0
    double end_bias[3];     // 2 for a leaving edge (the margin and the span's open end), else width
    double width;

    MaybeSpans() = default;
    MaybeSpans(const Primitive& p, int w) : width(w) {
        for (int k = 0; k < 3; ++k) {
            const std::int64_t dx = p.edge[k].dx;
            const double inv = dx != 0 ? -1.0 / static_cast<double>(dx) : 0.0;
            first_scale[k] = dx > 0 ? inv : dx == 0 ? -0x1p100 : 0.0;
            end_scale[k] = dx < 0 ? inv : 0.0;
            end_bias[k] = dx < 0 ? 2.0 : width;
        }
    }
    Span at(const std::int64_t e[3]) const {
        double first = 0.0, end = width;
        for (int k = 0; k < 3; ++k) {
            const double ek = static_cast<double>(e[k]);
            first = std::max(first, ek * first_scale[k]);
            end = std::min(end, ek * end_scale[k] + end_bias[k]);
        }
        return {static_cast<std::int64_t>(std::min(first, width)),
                static_cast<std::int64_t>(std::max(end, 0.0))};
    }
};

// The per-sample depth check of a primitive over the chunk, N samples a pixel: lanes over a row's
// samples, pixel after pixel (the depth chunk keeps a pixel's samples together), each lane's edge
// values and depth at its own sample position, in 32-bit lanes (false when the edge values do
// not fit). The same coverage (the edge values at the samples, exact), depths and counts as
// depth_check_samples_scalar. The sample count and lane count are constants, so that the loop
// over a period's vectors unrolls; edge values are stepped from period to period (exact
// integers), depths evaluated at each sample as the scalar reference does. kSpans: each row's
// pixels by their maybe span (MaybeSpans), else the whole row of the box.
template <DepthFunc F, int N, bool kSpans>
HWY_NOINLINE bool DepthCheckSampleRows(const Primitive& p, std::uint32_t id, bool depth_clip,
                                       const SamplePattern& pattern, DepthChunk& dc,
                                       DepthCheckCounters& counters) {
    const SampleTag df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    constexpr int kLanes = static_cast<int>(hn::MaxLanes(SampleTag()));
    // A period: the lanes of one or more vectors covering whole pixels (kPerPeriod of them).
    constexpr int kPeriod = N > kLanes ? N : kLanes;
    constexpr int kPerPeriod = kPeriod / N;
    constexpr int kVectors = kPeriod / kLanes;
    const ChunkRect& r = dc.rect;
    const PixelBox box = overlap(p, r);
    if (box.x1 < box.x0 || box.y1 < box.y0) return true;
    const int width = box.x1 - box.x0 + 1;
    std::int64_t reach[3];
    for (int k = 0; k < 3; ++k) reach[k] = p.edge[k].reach(pattern.margin);
    if (!p.small) {
        // 32-bit lanes are exact when every edge value at a sample of the pixels a period can
        // reach fits, with room for one more step.
        const int xe = box.x1 + kPerPeriod - 1;
        constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min() / 2;
        constexpr std::int64_t hi = std::numeric_limits<std::int32_t>::max() / 2;
        for (int k = 0; k < 3; ++k) {
            const EdgeFunction& e = p.edge[k];
            for (const std::int64_t v :
                 {e.at(box.x0, box.y0), e.at(xe, box.y0), e.at(box.x0, box.y1), e.at(xe, box.y1)})
                if (v - reach[k] < lo || v + reach[k] > hi) return false;
            if (e.dx * kPerPeriod < lo || e.dx * kPerPeriod > hi) return false;
        }
    }
    // Each lane's part of the edge values that no row or period changes: its pixel's step and its
    // sample's offset (exact in 32 bits: each product is at most the reach).
    hn::Vec<decltype(di)> lane_edge[3][kVectors], lane_pix[kVectors], step[3];
    hn::Vec<decltype(df)> lane_fx[kVectors], lane_fy[kVectors];
    for (int v = 0; v < kVectors; ++v) {
        lane_pix[v] = PixelLanes<N>(di, v);
        lane_fx[v] = SampleLanes<N>(df, pattern.fx.data(), v);
        lane_fy[v] = SampleLanes<N>(df, pattern.fy.data(), v);
        const auto sdx = SampleLanes<N>(di, pattern.dx.data(), v);
        const auto sdy = SampleLanes<N>(di, pattern.dy.data(), v);
        for (int k = 0; k < 3; ++k) {
            const auto ax = hn::Set(di, static_cast<std::int32_t>(p.edge[k].dx >> kSubpixelBits));
            const auto ay = hn::Set(di, static_cast<std::int32_t>(p.edge[k].dy >> kSubpixelBits));
            const auto offset = hn::Add(hn::Mul(ax, sdx), hn::Mul(ay, sdy));
            lane_edge[k][v] =
                kPerPeriod == 1
                    ? offset
                    : hn::Add(hn::Mul(lane_pix[v],
                                      hn::Set(di, static_cast<std::int32_t>(p.edge[k].dx))),
                              offset);
        }
    }
    // Only the pixels of a row that may have a sample inside: the rest of the box, about half of
    // it, would be vectors of samples all outside.
    MaybeSpans spans;
    if constexpr (kSpans) spans = MaybeSpans(p, width);
    std::int64_t e_x0[3];  // at (box.x0, y), the row's
    for (int k = 0; k < 3; ++k) {
        step[k] = hn::Set(di, static_cast<std::int32_t>(p.edge[k].dx * kPerPeriod));
        e_x0[k] = p.edge[k].at(box.x0, box.y0);
    }
    const auto minus_one = hn::Set(di, -1);
    const auto a = hn::Set(df, p.z.a), b = hn::Set(df, p.z.b), c = hn::Set(df, p.z.c);
    const auto id_v = hn::Set(du, id);
    const auto x_limit = hn::Set(df, static_cast<float>(box.x1 + 1 - p.ox));
    std::uint64_t rasterized = 0, passed = 0;
    for (int y = box.y0; y <= box.y1; ++y) {
        Span maybe{0, width};
        std::int64_t e_first[3] = {e_x0[0], e_x0[1], e_x0[2]};
        if constexpr (kSpans) {
            std::int64_t e_reach[3];
            for (int k = 0; k < 3; ++k) e_reach[k] = e_x0[k] + reach[k];
            maybe = spans.at(e_reach);
            for (int k = 0; k < 3; ++k) e_first[k] += p.edge[k].dx * maybe.first;
        }
        for (int k = 0; k < 3; ++k) e_x0[k] += p.edge[k].dy;
        if (maybe.first >= maybe.end) continue;
        const int xs = box.x0 + static_cast<int>(maybe.first);
        const int periods = static_cast<int>(maybe.end - maybe.first + kPerPeriod - 1) / kPerPeriod;
        const auto fy = hn::Set(df, static_cast<float>(y - p.oy));
        hn::Vec<decltype(di)> e[3][kVectors];
        hn::Vec<decltype(df)> x[kVectors];  // exact: integers below 2^24
        hn::Vec<decltype(df)> zr[kVectors];
        for (int v = 0; v < kVectors; ++v) {
            for (int k = 0; k < 3; ++k)
                e[k][v] =
                    hn::Add(hn::Set(di, static_cast<std::int32_t>(e_first[k])), lane_edge[k][v]);
            x[v] = hn::ConvertTo(df, hn::Add(hn::Set(di, xs - p.ox), lane_pix[v]));
            zr[v] = hn::Add(c, hn::Mul(b, hn::Add(fy, lane_fy[v])));
        }
        float* depth = dc.depth + (static_cast<std::ptrdiff_t>((y - r.y0) * r.w) + xs - r.x0) * N;
        std::uint32_t* ids = dc.id + (depth - dc.depth);
        for (int q = 0; q < periods; ++q, depth += kPeriod, ids += kPeriod) {
            std::uint32_t any_inside = 0, any_pass = 0;  // bit per lane of the period
            for (int v = 0; v < kVectors; ++v) {
                auto inside_i = hn::Gt(hn::Or(hn::Or(e[0][v], e[1][v]), e[2][v]), minus_one);
                auto inside = hn::RebindMask(df, inside_i);
                if constexpr (kPerPeriod > 1) inside = hn::And(inside, hn::Lt(x[v], x_limit));
                // Not skipped when no sample is inside: that branch would be mispredicted
                // more often than the work it saves costs.
                const auto fx = hn::Add(x[v], lane_fx[v]);
                const auto z = hn::Add(zr[v], hn::Mul(a, fx));
                float* const dv = depth + v * kLanes;
                std::uint32_t* const iv = ids + v * kLanes;
                const auto stored = hn::LoadU(df, dv);
                auto pass = hn::And(inside, DepthPasses<F>(df, z, stored));
                if (depth_clip)
                    pass = hn::And(pass,
                                   hn::And(hn::Ge(z, hn::Zero(df)), hn::Le(z, hn::Set(df, 1.0f))));
#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3
                hn::BlendedStore(z, pass, df, dv);
                hn::BlendedStore(id_v, hn::RebindMask(du, pass), du, iv);
#else
                hn::StoreU(hn::IfThenElse(pass, z, stored), df, dv);
                hn::StoreU(hn::IfThenElse(hn::RebindMask(du, pass), id_v, hn::LoadU(du, iv)), du,
                           iv);
#endif
                std::uint8_t bits[8] = {};
                hn::StoreMaskBits(df, inside, bits);
                const std::uint32_t in_bits =
                    static_cast<std::uint32_t>(bits[0]) | static_cast<std::uint32_t>(bits[1]) << 8;
                hn::StoreMaskBits(df, pass, bits);
                const std::uint32_t pass_bits =
                    static_cast<std::uint32_t>(bits[0]) | static_cast<std::uint32_t>(bits[1]) << 8;
                any_inside |= in_bits << (v * kLanes);
                any_pass |= pass_bits << (v * kLanes);
                for (int k = 0; k < 3; ++k) e[k][v] = hn::Add(e[k][v], step[k]);
                x[v] = hn::Add(x[v], hn::Set(df, static_cast<float>(kPerPeriod)));
            }
            // A pixel is rasterized when a sample of it is covered, passed when one passes.
            constexpr std::uint32_t kGroup = N >= 32 ? ~0u : (1u << N) - 1u;
            for (int k = 0; k < kPerPeriod; ++k) {
                rasterized += ((any_inside >> (k * N)) & kGroup) != 0;
                passed += ((any_pass >> (k * N)) & kGroup) != 0;
            }
        }
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
    return true;
}

// True when the primitive was done here; false leaves it to the scalar walk (edge values past 32
// bits).
bool DepthCheckSamplesInLanes(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                              const SamplePattern& pattern, DepthChunk& dc,
                              DepthCheckCounters& counters) {
    if (dc.samples != 8 && dc.samples != 16) return false;
    return with_depth_func(func, [&](auto f) {
        constexpr DepthFunc F = decltype(f)::value;
        const PixelBox box = overlap(p, dc.rect);
        if (box.x1 - box.x0 + 1 >= kSpanMinPixels)
            return dc.samples == 8
                       ? DepthCheckSampleRows<F, 8, true>(p, id, depth_clip, pattern, dc, counters)
                       : DepthCheckSampleRows<F, 16, true>(p, id, depth_clip, pattern, dc,
                                                           counters);
        return dc.samples == 8
                   ? DepthCheckSampleRows<F, 8, false>(p, id, depth_clip, pattern, dc, counters)
                   : DepthCheckSampleRows<F, 16, false>(p, id, depth_clip, pattern, dc, counters);
    });
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_DEPTH_CHECK_INL_H_
