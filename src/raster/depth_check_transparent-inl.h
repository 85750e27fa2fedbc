// Depth check (section 4.2), transparent primitives with one sample a pixel: the vector kernel,
// compiled once per SIMD target (tessera/simd.h). Lanes run along a row's span; each vector's
// pixels that pass become fragments at once, appended to the pool in the order the scalar loop
// (depth_check.h) appends them, with the same records, heads and counts.
#if defined(TESSERA_RASTER_DEPTH_CHECK_TRANSPARENT_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_DEPTH_CHECK_TRANSPARENT_INL_H_
#undef TESSERA_RASTER_DEPTH_CHECK_TRANSPARENT_INL_H_
#else
#define TESSERA_RASTER_DEPTH_CHECK_TRANSPARENT_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include <hwy/highway.h>

#include "raster/depth_check-inl.h"
#include "raster/depth_check.h"
#include "raster/fragment.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

// A fragment record as four 32-bit words, the layout StoreInterleaved4 writes.
static_assert(offsetof(Fragment, prim) == 0 && offsetof(Fragment, next) == 4 &&
                  offsetof(Fragment, depth) == 8 && offsetof(Fragment, mask) == 12 &&
                  offsetof(Fragment, pixel) == 14 && sizeof(Fragment) == 16,
              "a fragment is the words prim, next, depth, mask | pixel << 16");

template <DepthFunc F>
HWY_NOINLINE TransparentStop TransparentCentreRows(const Primitive& p, std::uint32_t id,
                                                   bool depth_clip, const DepthChunk& dc,
                                                   const PixelBox& box, int y_from,
                                                   FragmentPool& pool, DepthCheckCounters& counters,
                                                   FragmentCounters& fragments) {
    const hn::ScalableTag<float> df;
    const hn::RebindToSigned<decltype(df)> di;
    const hn::RebindToUnsigned<decltype(df)> du;
    const hn::Rebind<std::uint16_t, decltype(di)> d16;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const ChunkRect& r = dc.rect;
    FragmentRows rows = pool.rows();
    const auto lane = hn::Iota(di, 0);
    const auto lane_u = hn::BitCast(du, lane);
    // Lane i's bits below it: with the passing lanes' bits, each passing lane's rank among them.
    const auto below = hn::Sub(hn::Set(du, 1u) << lane_u, hn::Set(du, 1u));
    const auto one = hn::Set(du, 1u);
    // Integer lanes compare only by Gt: count >= kMaxFragmentsPerPixel as count > one fewer.
    const auto full_less_one = hn::Set(di, kMaxFragmentsPerPixel - 1);
    const auto prim = hn::Set(du, id);
    const float a = p.z.a;
    const std::int64_t none[3] = {0, 0, 0};
    std::uint64_t rasterized = 0, passed = 0;
    TransparentStop stop{box.y1 + 1, 0};
    for (int y = y_from; y <= box.y1; ++y) {
        const Span span = row_span(p, box.x0, y, box.x1 - box.x0, none);
        if (span.first >= span.end) continue;
        const int xs = box.x0 + static_cast<int>(span.first),
                  xend = box.x0 + static_cast<int>(span.end);
        const int row = (y - r.y0) * r.w - r.x0;
        const float z_row = p.z.row(static_cast<float>(y - p.oy));
        int x = xs;
        for (; x < xend; x += lanes) {
            const auto inside = hn::FirstN(df, static_cast<std::size_t>(xend - x));
            // The same operations as the scalar loop: exact pixel offsets, multiply then add.
            const auto fx = hn::ConvertTo(df, hn::Add(hn::Set(di, x - p.ox), lane));
            const auto z = hn::Add(hn::Set(df, z_row), hn::Mul(hn::Set(df, a), fx));
            auto pass = hn::And(inside, DepthPasses<F>(df, z, hn::LoadU(df, dc.depth + row + x)));
            if (depth_clip)
                pass =
                    hn::And(pass, hn::And(hn::Ge(z, hn::Zero(df)), hn::Le(z, hn::Set(df, 1.0f))));
            const auto pass_u = hn::RebindMask(du, pass);
            const auto count = hn::PromoteTo(di, hn::LoadU(d16, rows.count + row + x));
            const int n = static_cast<int>(hn::CountTrue(df, pass));
            // A pixel that must merge, or a pool that would run out: the scalar loop takes the
            // rest of the row.
            if (rows.used + n > rows.capacity ||
                !hn::AllFalse(di,
                              hn::And(hn::RebindMask(di, pass), hn::Gt(count, full_less_one)))) {
                stop = {y, x};
                break;
            }
            rasterized += hn::CountTrue(df, inside);
            passed += static_cast<std::uint64_t>(n);
            if (n == 0) continue;
            std::uint64_t bits = 0;
            hn::StoreMaskBits(df, pass, reinterpret_cast<std::uint8_t*>(&bits));
            const auto rank =
                hn::PopulationCount(hn::And(hn::Set(du, static_cast<std::uint32_t>(bits)), below));
            const auto slot = hn::Add(hn::Set(du, static_cast<std::uint32_t>(rows.used)), rank);
            std::uint32_t* const head = rows.head + row + x;
            const auto old_head = hn::LoadU(du, head);
            hn::StoreU(hn::IfThenElse(pass_u, slot, old_head), du, head);
            const auto new_count =
                hn::Add(count, hn::IfThenElseZero(hn::RebindMask(di, pass), hn::Set(di, 1)));
            hn::StoreU(hn::DemoteTo(d16, new_count), d16, rows.count + row + x);
            // The records of the passing lanes, in lane order; the stores past the n-th record
            // land in the pool's padding or in slots later records overwrite.
            const auto pixel = hn::BitCast(du, hn::Add(hn::Set(di, row + x), lane));
            const auto mask_pixel = hn::Or(one, hn::ShiftLeft<16>(pixel));
            hn::StoreInterleaved4(prim, hn::Compress(old_head, pass_u),
                                  hn::BitCast(du, hn::Compress(z, pass)),
                                  hn::Compress(mask_pixel, pass_u), du,
                                  reinterpret_cast<std::uint32_t*>(rows.frags + rows.used));
            rows.used += n;
        }
        if (x < xend) break;
    }
    pool.commit(rows);
    counters.rasterized += rasterized;
    counters.passed += passed;
    fragments.made += passed;
    fragments.discarded_early += rasterized - passed;
    return stop;
}

// TransparentCentreRows with the depth function known at run time. A target whose vectors are
// wider than the pool's padding stops at once, at the row's start, so the scalar loop does each
// row (calling back here for the next).
HWY_INLINE TransparentStop DepthCheckTransparentCentre(const Primitive& p, std::uint32_t id,
                                                       DepthFunc func, bool depth_clip,
                                                       const DepthChunk& dc, const PixelBox& box,
                                                       int y_from, FragmentPool& pool,
                                                       DepthCheckCounters& counters,
                                                       FragmentCounters& fragments) {
    if (hn::Lanes(hn::ScalableTag<float>()) > static_cast<std::size_t>(kMaxSimdLanes))
        return {y_from, INT32_MIN};
    return with_depth_func(func, [&](auto f) {
        return TransparentCentreRows<decltype(f)::value>(p, id, depth_clip, dc, box, y_from, pool,
                                                         counters, fragments);
    });
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_DEPTH_CHECK_TRANSPARENT_INL_H_
