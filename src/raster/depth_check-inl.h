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

// The per-sample depth check (anti-aliasing) of a small primitive: lanes over a row's samples,
// pixel after pixel (the depth chunk keeps a pixel's samples together), each lane's edge values
// and depth at its own sample position, in 32-bit lanes where they fit. The same coverage (the
// edge values at the samples, exact) and depths as depth_check_samples_scalar.
constexpr int kSampleBlockMaxPixels = 32;

template <DepthFunc F>
HWY_NOINLINE bool DepthCheckSampleRows(const Primitive& p, std::uint32_t id, bool depth_clip,
                                       const SamplePattern& pattern, DepthChunk& dc,
                                       DepthCheckCounters& counters) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const int n = dc.samples;  // 8 or 16
    const ChunkRect& r = dc.rect;
    const PixelBox box = overlap(p, r);
    if (box.x1 < box.x0 || box.y1 < box.y0) return true;
    // A period: the lanes of one or more vectors covering whole pixels (per_period of them).
    const int period = n > lanes ? n : lanes;
    const int per_period = period / n;
    const int width = box.x1 - box.x0 + 1;
    if (width > kSampleBlockMaxPixels) return false;
    // The last pixel a period can reach: a row's periods start where its samples may be inside.
    const int xe = box.x1 + per_period - 1;
    // 32-bit lanes are exact when every edge value at a sample of the box's pixels fits.
    constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min() / 2;
    constexpr std::int64_t hi = std::numeric_limits<std::int32_t>::max() / 2;
    for (const EdgeFunction& e :
         p.small ? std::span<const EdgeFunction>() : std::span<const EdgeFunction>(p.edge)) {
        const std::int64_t reach = e.reach(pattern.margin);
        for (const std::int64_t v :
             {e.at(box.x0, box.y0), e.at(xe, box.y0), e.at(box.x0, box.y1), e.at(xe, box.y1)})
            if (v - reach < lo || v + reach > hi) return false;
        if (e.dx * per_period < lo || e.dx * per_period > hi) return false;
    }
    // Per lane of a period: its sample, its pixel within the period, and the sample's offsets.
    HWY_ALIGN std::int32_t pix[16], off[3][16];
    HWY_ALIGN float pfx[16], zr[16];
    int samp[16];
    for (int i = 0; i < period; ++i) {
        samp[i] = i % n;
        pix[i] = i / n;
        pfx[i] = pattern.fx[samp[i]];
        for (int k = 0; k < 3; ++k) {
            const std::int64_t ax = p.edge[k].dx >> kSubpixelBits,
                               ay = p.edge[k].dy >> kSubpixelBits;
            off[k][i] =
                static_cast<std::int32_t>(ax * pattern.dx[samp[i]] + ay * pattern.dy[samp[i]]);
        }
    }
    // Each lane's part of the edge values that no row or period changes: its pixel's step and
    // its sample's offset (loaded once here; stores to the chunk's IDs may alias `pix`, so the
    // compiler would load them again every period).
    constexpr int kMaxVectors = 16;
    const int vectors = period / lanes;
    if (vectors > kMaxVectors) return false;
    hn::Vec<decltype(di)> lane_edge[3][kMaxVectors], lane_pix[kMaxVectors];
    hn::Vec<decltype(df)> lane_fx[kMaxVectors];
    for (int v = 0; v < vectors; ++v) {
        lane_pix[v] = hn::Load(di, pix + v * lanes);
        lane_fx[v] = hn::Load(df, pfx + v * lanes);
        for (int k = 0; k < 3; ++k)
            lane_edge[k][v] =
                hn::Add(hn::Mul(lane_pix[v], hn::Set(di, static_cast<std::int32_t>(p.edge[k].dx))),
                        hn::Load(di, off[k] + v * lanes));
    }
    const auto zero_i = hn::Zero(di), minus_one = hn::Set(di, -1);
    const auto a = hn::Set(df, p.z.a);
    const auto id_v = hn::Set(du, id);
    std::uint64_t rasterized = 0, passed = 0;
    std::int64_t whole_shift[3], maybe_shift[3];
    sample_reach_shifts(p, pattern, whole_shift, maybe_shift);
    for (int y = box.y0; y <= box.y1; ++y) {
        // Only the pixels of the row that may have a sample inside: the rest of the box, about
        // half of it, would be vectors of samples all outside. Not in a box of two periods or
        // less, where the span's divisions cost more than the vectors they save.
        const Span maybe = width <= 2 * per_period
                               ? Span{0, width}
                               : row_span(p, box.x0, y, box.x1 - box.x0, maybe_shift);
        if (maybe.first >= maybe.end) continue;
        const int xs = box.x0 + static_cast<int>(maybe.first);
        const int periods = static_cast<int>(maybe.end - maybe.first + per_period - 1) / per_period;
        const float fy = static_cast<float>(y - p.oy);
        float zrow[16];
        for (int s = 0; s < n; ++s) zrow[s] = p.z.row(fy + pattern.fy[s]);
        for (int i = 0; i < period; ++i) zr[i] = zrow[samp[i]];
        std::int32_t e_row[3];
        for (int k = 0; k < 3; ++k) e_row[k] = static_cast<std::int32_t>(p.edge[k].at(box.x0, y));
        const int row = (y - r.y0) * r.w - r.x0;
        for (int q = 0; q < periods; ++q) {
            const int xp = xs + q * per_period;  // the period's first pixel
            float* depth = dc.depth + static_cast<std::ptrdiff_t>(row + xp) * n;
            std::uint32_t* ids = dc.id + static_cast<std::ptrdiff_t>(row + xp) * n;
            std::uint32_t any_inside = 0, any_pass = 0;  // bit per lane of the period
            for (int v = 0; v < period; v += lanes) {
                const int vi = v / lanes;
                const auto pv = lane_pix[vi];
                auto all = zero_i;
                for (int k = 0; k < 3; ++k) {
                    const auto e =
                        hn::Add(hn::Set(di, e_row[k] + static_cast<std::int32_t>(p.edge[k].dx) *
                                                           (xp - box.x0)),
                                lane_edge[k][vi]);
                    all = hn::Or(all, e);
                }
                const auto in_box = hn::Lt(hn::Add(pv, hn::Set(di, xp)), hn::Set(di, box.x1 + 1));
                const auto inside = hn::RebindMask(df, hn::And(hn::Gt(all, minus_one), in_box));
                if (hn::AllFalse(df, inside)) continue;  // half a small primitive's box, about
                const auto fx =
                    hn::Add(hn::ConvertTo(df, hn::Add(pv, hn::Set(di, xp - p.ox))), lane_fx[vi]);
                const auto z = hn::Add(hn::Load(df, zr + v), hn::Mul(a, fx));
                const auto stored = hn::LoadU(df, depth + v);
                auto pass = hn::And(inside, DepthPasses<F>(df, z, stored));
                if (depth_clip)
                    pass = hn::And(pass,
                                   hn::And(hn::Ge(z, hn::Zero(df)), hn::Le(z, hn::Set(df, 1.0f))));
                hn::StoreU(hn::IfThenElse(pass, z, stored), df, depth + v);
                hn::StoreU(hn::IfThenElse(hn::RebindMask(du, pass), id_v, hn::LoadU(du, ids + v)),
                           du, ids + v);
                std::uint8_t bits[8] = {};
                hn::StoreMaskBits(df, inside, bits);
                const std::uint32_t in_bits =
                    static_cast<std::uint32_t>(bits[0]) | static_cast<std::uint32_t>(bits[1]) << 8;
                hn::StoreMaskBits(df, pass, bits);
                const std::uint32_t pass_bits =
                    static_cast<std::uint32_t>(bits[0]) | static_cast<std::uint32_t>(bits[1]) << 8;
                any_inside |= in_bits << v;
                any_pass |= pass_bits << v;
            }
            // A pixel is rasterized when a sample of it is covered, passed when one passes.
            const std::uint32_t group = n >= 32 ? ~0u : (1u << n) - 1u;
            for (int k = 0; k < per_period; ++k) {
                rasterized += ((any_inside >> (k * n)) & group) != 0;
                passed += ((any_pass >> (k * n)) & group) != 0;
            }
        }
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
    return true;
}

// True when the primitive was done here; false leaves it to the scalar walk (a wide box, or edge
// values past 32 bits).
bool DepthCheckSamplesSmall(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                            const SamplePattern& pattern, DepthChunk& dc,
                            DepthCheckCounters& counters) {
    if (dc.samples != 8 && dc.samples != 16) return false;
    return with_depth_func(func, [&](auto f) {
        return DepthCheckSampleRows<decltype(f)::value>(p, id, depth_clip, pattern, dc, counters);
    });
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_DEPTH_CHECK_INL_H_
