// Depth check (section 4.2.1) by edge functions and a depth plane equation.
#include "raster/depth_check.h"

#include <algorithm>
#include <type_traits>
#include <cstdlib>

namespace tessera {

void clear_depth_chunk(DepthChunk& dc) {
    const int n = dc.rect.w * dc.rect.h * dc.samples;
    std::fill(dc.depth, dc.depth + n, 1.0f);
    std::fill(dc.id, dc.id + n, kNoPrimitive);
}

namespace {

template <DepthFunc F>
bool passes(float z, float stored) {
    if constexpr (F == DepthFunc::Never) return false;
    if constexpr (F == DepthFunc::Less) return z < stored;
    if constexpr (F == DepthFunc::Equal) return z == stored;
    if constexpr (F == DepthFunc::LessEqual) return z <= stored;
    if constexpr (F == DepthFunc::Greater) return z > stored;
    if constexpr (F == DepthFunc::NotEqual) return z != stored;
    if constexpr (F == DepthFunc::GreaterEqual) return z >= stored;
    return true;
}

// Calls fn with the depth function as a compile-time constant, so that each inner loop is
// compiled once per function with the comparison inlined.
template <typename Fn>
decltype(auto) with_depth_func(DepthFunc func, Fn&& fn) {
    using F = DepthFunc;
    switch (func) {
        case F::Never: return fn(std::integral_constant<F, F::Never>{});
        case F::Less: return fn(std::integral_constant<F, F::Less>{});
        case F::Equal: return fn(std::integral_constant<F, F::Equal>{});
        case F::LessEqual: return fn(std::integral_constant<F, F::LessEqual>{});
        case F::Greater: return fn(std::integral_constant<F, F::Greater>{});
        case F::NotEqual: return fn(std::integral_constant<F, F::NotEqual>{});
        case F::GreaterEqual: return fn(std::integral_constant<F, F::GreaterEqual>{});
        case F::Always: break;
    }
    return fn(std::integral_constant<F, F::Always>{});
}

// The offsets n in [0, last] along a row where an edge function e + n dx is >= 0 (inside), as
// [first, end) with end <= first when there are none. Found by a division in double (the edge
// values are integers below 2^53, so the quotient is within one of the true one) and settled
// exactly in integers: the span holds the same pixels as testing every one of them.
struct Span {
    std::int64_t first, end;
};

inline Span inside_span(std::int64_t e, std::int64_t dx, std::int64_t last) {
    if (dx == 0) return e >= 0 ? Span{0, last + 1} : Span{0, 0};
    if (dx > 0) {  // entering: the first n with e + n dx >= 0
        if (e >= 0) return {0, last + 1};
        const double q = static_cast<double>(-e) / static_cast<double>(dx);
        if (q > static_cast<double>(last) + 1.0) return {0, 0};
        std::int64_t n = static_cast<std::int64_t>(q);
        while (e + n * dx < 0) ++n;
        while (n > 0 && e + (n - 1) * dx >= 0) --n;
        return {n, last + 1};
    }
    // leaving: the last n with e + n dx >= 0
    if (e < 0) return {0, 0};
    const double q = static_cast<double>(e) / static_cast<double>(-dx);
    if (q >= static_cast<double>(last)) return {0, last + 1};
    std::int64_t n = static_cast<std::int64_t>(q);
    while (e + n * dx < 0) --n;
    while (e + (n + 1) * dx >= 0) ++n;
    return {0, n + 1};
}

template <DepthFunc F>
void rasterize(const Primitive& p, std::uint32_t id, bool depth_clip, DepthChunk& dc,
               DepthCheckCounters& counters) {
    const ChunkRect& r = dc.rect;
    const int x0 = std::max(r.x0, p.xmin), x1 = std::min(r.x0 + r.w - 1, p.xmax);
    const int y0 = std::max(r.y0, p.ymin), y1 = std::min(r.y0 + r.h - 1, p.ymax);
    if (x1 < x0) return;
    std::uint64_t rasterized = 0, passed = 0;
    for (int y = y0; y <= y1; ++y) {
        // The row's pixels inside all three edges, one span (a triangle is convex).
        std::int64_t first = 0, end = x1 - x0 + 1;
        for (int k = 0; k < 3 && first < end; ++k) {
            const Span s = inside_span(p.edge[k].at(x0, y), p.edge[k].dx, x1 - x0);
            first = std::max(first, s.first);
            end = std::min(end, s.end);
        }
        if (first >= end) continue;
        const int xs = x0 + static_cast<int>(first), xe = x0 + static_cast<int>(end);
        rasterized += static_cast<std::uint64_t>(xe - xs);
        float* depth = dc.depth + (y - r.y0) * r.w - r.x0;
        std::uint32_t* ids = dc.id + (y - r.y0) * r.w - r.x0;
        const float z_row = p.z.row(static_cast<float>(y - p.oy));
        // Branch-free, so that the compiler can run it four pixels at a time.
        unsigned row_passed = 0;
        for (int x = xs; x < xe; ++x) {
            const float z = p.z.at(z_row, static_cast<float>(x - p.ox));  // exact: integers < 2^24
            const bool in_range = !depth_clip || ((z >= 0.0f) & (z <= 1.0f));
            const bool pass = in_range & passes<F>(z, depth[x]);
            depth[x] = pass ? z : depth[x];
            ids[x] = pass ? id : ids[x];
            row_passed += pass;
        }
        passed += row_passed;
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
}

}  // namespace

bool depth_passes(DepthFunc func, float z, float stored) {
    return with_depth_func(func, [&](auto f) { return passes<decltype(f)::value>(z, stored); });
}

namespace {

// The row's span [first, end) of offsets from x0 where all three edge values plus `shift[k]`
// are >= 0.
inline Span row_span(const Primitive& p, int x0, int y, std::int64_t last, const std::int64_t shift[3]) {
    Span span{0, last + 1};
    for (int k = 0; k < 3 && span.first < span.end; ++k) {
        const Span s = inside_span(p.edge[k].at(x0, y) + shift[k], p.edge[k].dx, last);
        span.first = std::max(span.first, s.first);
        span.end = std::min(span.end, s.end);
    }
    return span;
}

template <DepthFunc F>
void rasterize_samples(const Primitive& p, std::uint32_t id, bool depth_clip, const SamplePattern& pattern,
                       DepthChunk& dc, DepthCheckCounters& counters) {
    const ChunkRect& r = dc.rect;
    const int x0 = std::max(r.x0, p.xmin), x1 = std::min(r.x0 + r.w - 1, p.xmax);
    const int y0 = std::max(r.y0, p.ymin), y1 = std::min(r.y0 + r.h - 1, p.ymax);
    if (x1 < x0) return;
    const int n = dc.samples;
    const CoverageMask all = pattern.all();
    // A pixel whose centre lies this far inside every edge has all its samples inside: the
    // edge's change over the samples' reach (|dE/dx| + |dE/dy| per 1/256 pixel, times the reach);
    // one farther than that outside any edge has none.
    std::int64_t inner[3], outer[3];
    const int reach = sample_margin_of(pattern);
    for (int k = 0; k < 3; ++k) {
        inner[k] = (std::abs(p.edge[k].dx) + std::abs(p.edge[k].dy)) / kSubpixelOne * reach;
        outer[k] = inner[k];
        inner[k] = -inner[k];
    }
    const std::int64_t last = x1 - x0;
    std::uint32_t bit[16];  // sample s's bit of a mask, as data (vector code has no per-lane shift)
    for (int s = 0; s < 16; ++s) bit[s] = 1u << s;
    std::uint64_t rasterized = 0, passed = 0;
    for (int y = y0; y <= y1; ++y) {
        // Pixels that may have a sample inside (centre not farther than the reach outside any
        // edge), and among them those wholly inside: two spans, since a triangle is convex.
        const Span maybe = row_span(p, x0, y, last, outer);
        if (maybe.first >= maybe.end) continue;
        const Span whole = row_span(p, x0, y, last, inner);
        const float fy = static_cast<float>(y - p.oy);
        float z_rows[16];
        for (int s = 0; s < n; ++s) z_rows[s] = p.z.row(fy + pattern.fy[s]);
        for (std::int64_t o = maybe.first; o < maybe.end; ++o) {
            const int x = x0 + static_cast<int>(o);
            CoverageMask mask = all;
            if (o < whole.first || o >= whole.end) {
                mask = coverage(p, pattern, p.edge[0].at(x, y), p.edge[1].at(x, y), p.edge[2].at(x, y));
                if (!mask) continue;
            }
            ++rasterized;
            const int base = ((y - r.y0) * r.w + (x - r.x0)) * n;
            float* depth = dc.depth + base;
            std::uint32_t* ids = dc.id + base;
            const float fx = static_cast<float>(x - p.ox);
            // Branch-free over the samples, so that the compiler can take four at a time.
            unsigned any = 0;
            for (int s = 0; s < n; ++s) {
                const float z = p.z.at(z_rows[s], fx + pattern.fx[s]);
                const bool in_range = !depth_clip || ((z >= 0.0f) & (z <= 1.0f));
                const bool pass = ((mask & bit[s]) != 0) & in_range & passes<F>(z, depth[s]);
                depth[s] = pass ? z : depth[s];
                ids[s] = pass ? id : ids[s];
                any |= pass;
            }
            passed += any;
        }
    }
    counters.rasterized += rasterized;
    counters.passed += passed;
}

}  // namespace

void depth_check_samples(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                         const SamplePattern& pattern, DepthChunk& dc, DepthCheckCounters& counters) {
    with_depth_func(func, [&](auto f) {
        rasterize_samples<decltype(f)::value>(p, id, depth_clip, pattern, dc, counters);
    });
}

void depth_check(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                 DepthChunk& dc, DepthCheckCounters& counters) {
    with_depth_func(func, [&](auto f) { rasterize<decltype(f)::value>(p, id, depth_clip, dc, counters); });
}

}  // namespace tessera
