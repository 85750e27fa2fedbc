// Depth check (section 4.2.1) by edge functions and a depth plane equation: the scalar
// reference, and the dispatch to the vector kernels of depth_check-inl.h and
// depth_check_transparent-inl.h.
#include "raster/depth_check.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/depth_check.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "raster/depth_check-inl.h"
#include "raster/depth_check_transparent-inl.h"

#if HWY_ONCE
#include <algorithm>

namespace tessera {

void clear_depth_chunk(DepthChunk& dc) {
    const int n = dc.rect.w * dc.rect.h * dc.samples;
    std::fill(dc.depth, dc.depth + n, 1.0f);
    std::fill(dc.id, dc.id + n, kNoPrimitive);
}

namespace {

template <DepthFunc F>
void rasterize(const Primitive& p, std::uint32_t id, bool depth_clip, DepthChunk& dc,
               DepthCheckCounters& counters) {
    const ChunkRect& r = dc.rect;
    const PixelBox box = overlap(p, r);
    const int x0 = box.x0, x1 = box.x1;
    if (x1 < x0) return;
    const std::int64_t none[3] = {0, 0, 0};
    std::uint64_t rasterized = 0, passed = 0;
    for (int y = box.y0; y <= box.y1; ++y) {
        // The row's pixels inside all three edges.
        const Span span = row_span(p, x0, y, x1 - x0, none);
        if (span.first >= span.end) continue;
        const int xs = x0 + static_cast<int>(span.first), xe = x0 + static_cast<int>(span.end);
        rasterized += static_cast<std::uint64_t>(xe - xs);
        float* __restrict depth = dc.depth + (y - r.y0) * r.w - r.x0;
        std::uint32_t* __restrict ids = dc.id + (y - r.y0) * r.w - r.x0;
        const float z_row = p.z.row(static_cast<float>(y - p.oy));
        // Branch-free, so that the compiler can run it four pixels at a time.
        unsigned row_passed = 0;
        for (int x = xs; x < xe; ++x) {
            const float z = p.z.at(z_row, static_cast<float>(x - p.ox));  // exact: integers < 2^24
            const bool in_range = !depth_clip || ((z >= 0.0f) & (z <= 1.0f));
            const bool pass = in_range & depth_passes<F>(z, depth[x]);
            depth[x] = pass ? z : depth[x];
            ids[x] = pass ? id : ids[x];
            row_passed += pass;
        }
        passed += row_passed;
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
}

template <DepthFunc F>
void rasterize_samples(const Primitive& p, std::uint32_t id, bool depth_clip,
                       const SamplePattern& pattern, DepthChunk& dc, DepthCheckCounters& counters) {
    const ChunkRect& r = dc.rect;
    const int n = dc.samples;
    std::uint32_t bit[16];  // sample s's bit of a mask, as data (vector code has no per-lane shift)
    for (int s = 0; s < 16; ++s) bit[s] = 1u << s;
    std::uint64_t rasterized = 0, passed = 0;
    float z_rows[16];
    const auto row = [&](int y) {
        const float fy = static_cast<float>(y - p.oy);
        for (int s = 0; s < n; ++s) z_rows[s] = p.z.row(fy + pattern.fy[s]);
    };
    const auto pixel = [&](int x, int y, CoverageMask mask) {
        ++rasterized;
        const int base = ((y - r.y0) * r.w + (x - r.x0)) * n;
        float* __restrict depth = dc.depth + base;
        std::uint32_t* __restrict ids = dc.id + base;
        const float fx = static_cast<float>(x - p.ox);
        // Branch-free over the samples, so that the compiler can take four at a time.
        unsigned any = 0;
        for (int s = 0; s < n; ++s) {
            const float z = p.z.at(z_rows[s], fx + pattern.fx[s]);
            const bool in_range = !depth_clip || ((z >= 0.0f) & (z <= 1.0f));
            const bool pass = ((mask & bit[s]) != 0) & in_range & depth_passes<F>(z, depth[s]);
            depth[s] = pass ? z : depth[s];
            ids[s] = pass ? id : ids[s];
            any |= pass;
        }
        passed += any;
        return true;
    };
    for_each_covered(p, pattern, overlap(p, r), row, pixel);
    counters.rasterized += rasterized;
    counters.passed += passed;
}

}  // namespace

HWY_EXPORT(DepthCheckSamplesInLanes);

void depth_check_samples(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                         const SamplePattern& pattern, DepthChunk& dc,
                         DepthCheckCounters& counters) {
    if (HWY_DYNAMIC_DISPATCH(DepthCheckSamplesInLanes)(p, id, func, depth_clip, pattern, dc,
                                                       counters))
        return;
    depth_check_samples_scalar(p, id, func, depth_clip, pattern, dc, counters);
}

void depth_check_samples_scalar(const Primitive& p, std::uint32_t id, DepthFunc func,
                                bool depth_clip, const SamplePattern& pattern, DepthChunk& dc,
                                DepthCheckCounters& counters) {
    with_depth_func(func, [&](auto f) {
        rasterize_samples<decltype(f)::value>(p, id, depth_clip, pattern, dc, counters);
    });
}

HWY_EXPORT(DepthCheckTransparentCentre);

TransparentStop depth_check_transparent_rows(const Primitive& p, std::uint32_t id, DepthFunc func,
                                             bool depth_clip, const DepthChunk& dc,
                                             const PixelBox& box, int y_from, FragmentPool& pool,
                                             DepthCheckCounters& counters,
                                             FragmentCounters& fragments) {
    return HWY_DYNAMIC_DISPATCH(DepthCheckTransparentCentre)(p, id, func, depth_clip, dc, box,
                                                             y_from, pool, counters, fragments);
}

HWY_EXPORT(DepthCheckOpaque);
HWY_EXPORT(DepthCheckList);

void depth_check_list(std::span<const Primitive> primitives, std::span<const std::uint32_t> ids,
                      DepthFunc func, bool depth_clip, DepthChunk& dc,
                      DepthCheckCounters& counters) {
    HWY_DYNAMIC_DISPATCH(DepthCheckList)
    (primitives.data(), ids.data(), ids.size(), func, depth_clip, dc, counters);
}

void depth_check(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                 DepthChunk& dc, DepthCheckCounters& counters) {
    HWY_DYNAMIC_DISPATCH(DepthCheckOpaque)(p, id, func, depth_clip, dc, counters);
}

void depth_check_scalar(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                        DepthChunk& dc, DepthCheckCounters& counters) {
    with_depth_func(
        func, [&](auto f) { rasterize<decltype(f)::value>(p, id, depth_clip, dc, counters); });
}

}  // namespace tessera
#endif  // HWY_ONCE
