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
HWY_INLINE void TestAndWrite(DF df, VI lane, hn::Mask<DF> inside, float z_row, float a, int fx, bool depth_clip,
                             std::uint32_t id, float* HWY_RESTRICT depth, std::uint32_t* HWY_RESTRICT ids,
                             std::uint64_t& rasterized, std::uint64_t& passed) {
    const hn::RebindToSigned<DF> di;
    const hn::RebindToUnsigned<DF> du;
    // Exact: pixel offsets are integers below 2^24.
    const auto fxv = hn::ConvertTo(df, hn::Add(hn::Set(di, fx), lane));
    const auto z = hn::Add(hn::Set(df, z_row), hn::Mul(hn::Set(df, a), fxv));
    const auto stored = hn::LoadU(df, depth);
    auto pass = hn::And(inside, DepthPasses<F>(df, z, stored));
    if (depth_clip) pass = hn::And(pass, hn::And(hn::Ge(z, hn::Zero(df)), hn::Le(z, hn::Set(df, 1.0f))));
    hn::StoreU(hn::IfThenElse(pass, z, stored), df, depth);
    const auto old_ids = hn::LoadU(du, ids);
    hn::StoreU(hn::IfThenElse(hn::RebindMask(du, pass), hn::Set(du, id), old_ids), du, ids);
    rasterized += hn::CountTrue(df, inside);
    passed += hn::CountTrue(df, pass);
}

// Whether every edge value over columns [x0, xe] and rows [y0, y1] fits in 32 bits, and so does
// a vector's step along a row: then the edge functions can be evaluated in 32-bit lanes exactly.
// Edge functions are linear, so their extremes over the rectangle are at its corners.
HWY_INLINE bool EdgesFitInt32(const Primitive& p, int x0, int xe, int y0, int y1, std::int64_t lanes) {
    constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min();
    constexpr std::int64_t hi = std::numeric_limits<std::int32_t>::max();
    for (const EdgeFunction& e : p.edge) {
        for (const std::int64_t v : {e.at(x0, y0), e.at(xe, y0), e.at(x0, y1), e.at(xe, y1), e.dx * lanes})
            if (v < lo || v > hi) return false;
    }
    return true;
}

// Rows of at most this many vectors are tested pixel by pixel (edge functions in lanes); longer
// rows find their span first (edge_span.h), whose divisions pay off only over a long row.
constexpr int kBlockMaxVectors = 2;

template <DepthFunc F>
HWY_NOINLINE void DepthCheckRows(const Primitive& p, std::uint32_t id, bool depth_clip, DepthChunk& dc,
                                 DepthCheckCounters& counters) {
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
    if (vectors <= kBlockMaxVectors && EdgesFitInt32(p, box.x0, xe, box.y0, box.y1, lanes)) {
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
                e[k] = hn::Add(hn::Set(di, static_cast<std::int32_t>(p.edge[k].at(box.x0, y))), offset[k]);
            for (int x = box.x0; x <= box.x1; x += lanes) {
                // Inside all three edges: no sign bit in their OR.
                const auto all = hn::Or(hn::Or(e[0], e[1]), e[2]);
                const auto inside = hn::And(hn::Gt(all, hn::Set(di, -1)), hn::FirstN(di, box.x1 - x + 1));
                TestAndWrite<F>(df, lane, hn::RebindMask(df, inside), z_row, a, x - p.ox, depth_clip, id, depth + x,
                                ids + x, rasterized, passed);
                for (int k = 0; k < 3; ++k) e[k] = hn::Add(e[k], step[k]);
            }
        }
    } else {
        const auto lane = hn::Iota(di, 0);
        const std::int64_t none[3] = {0, 0, 0};
        for (int y = box.y0; y <= box.y1; ++y) {
            const Span span = row_span(p, box.x0, y, box.x1 - box.x0, none);
            if (span.first >= span.end) continue;
            const int xs = box.x0 + static_cast<int>(span.first), xend = box.x0 + static_cast<int>(span.end);
            float* depth = dc.depth + (y - r.y0) * r.w - r.x0;
            std::uint32_t* ids = dc.id + (y - r.y0) * r.w - r.x0;
            const float z_row = p.z.row(static_cast<float>(y - p.oy));
            for (int x = xs; x < xend; x += lanes)
                TestAndWrite<F>(df, lane, hn::FirstN(df, static_cast<std::size_t>(xend - x)), z_row, a, x - p.ox,
                                depth_clip, id, depth + x, ids + x, rasterized, passed);
        }
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
}

void DepthCheckOpaque(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                                 DepthChunk& dc, DepthCheckCounters& counters) {
    with_depth_func(func, [&](auto f) { DepthCheckRows<decltype(f)::value>(p, id, depth_clip, dc, counters); });
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_DEPTH_CHECK_INL_H_
