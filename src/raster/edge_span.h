// Row spans of a triangle: where along a row of pixels its edge functions are non-negative.
// Computed by a division per edge and settled exactly in integers, so a span holds the same
// pixels as testing each pixel's edge values; the depth check's loops then walk spans instead
// of testing every pixel of the bounding box.
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/limits.h"
#include "raster/coverage.h"
#include "raster/types.h"

namespace tessera {

// Offsets [first, end) from a row's first pixel; empty when end <= first.
struct Span {
    std::int64_t first, end;
};

// The offsets n in [0, last] where e + n dx >= 0. The edge values are integers below 2^53, so
// the double quotient is within one of the true one; the loops settle it.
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

// The span of row y, pixels x0 .. x0 + last, where every edge value plus shift[k] is >= 0 (one
// span: a triangle is convex).
inline Span row_span(const Primitive& p, int x0, int y, std::int64_t last,
                     const std::int64_t shift[3]) {
    Span span{0, last + 1};
    for (int k = 0; k < 3 && span.first < span.end; ++k) {
        const Span s = inside_span(p.edge[k].at(x0, y) + shift[k], p.edge[k].dx, last);
        span.first = std::max(span.first, s.first);
        span.end = std::min(span.end, s.end);
    }
    return span;
}

// Shifts for row_span with a sample pattern: `whole` (pixels whose every sample is inside: the
// centre that far inside each edge, the edge's change over the samples' reach) and `maybe`
// (pixels that may have a sample inside: not farther than that outside any edge).
inline void sample_reach_shifts(const Primitive& p, const SamplePattern& pattern,
                                std::int64_t whole[3], std::int64_t maybe[3]) {
    for (int k = 0; k < 3; ++k) {
        maybe[k] = p.edge[k].reach(pattern.margin);
        whole[k] = -maybe[k];
    }
}

// Visits the pixels of `box` where primitive p covers at least one sample
// of `pattern`: row(y) once before each row that has any, then pixel(x, y, mask) with the covered
// samples' mask, computed only where an edge crosses the pixel (the maybe span less the whole
// span). pixel returns false to stop the walk, and the walk then returns false.
template <typename Row, typename Pixel>
bool for_each_covered(const Primitive& p, const SamplePattern& pattern, const PixelBox& box,
                      Row&& row, Pixel&& pixel) {
    const int x0 = box.x0, x1 = box.x1;
    if (x1 < x0) return true;
    const CoverageMask all = pattern.all();
    std::int64_t whole_shift[3], maybe_shift[3];
    sample_reach_shifts(p, pattern, whole_shift, maybe_shift);
    const std::int64_t last = x1 - x0;
    for (int y = box.y0; y <= box.y1; ++y) {
        // Pixels that may have a covered sample, and those with every sample covered: two spans,
        // since a triangle is convex.
        const Span maybe = row_span(p, x0, y, last, maybe_shift);
        if (maybe.first >= maybe.end) continue;
        const Span whole = row_span(p, x0, y, last, whole_shift);
        row(y);
        for (std::int64_t o = maybe.first; o < maybe.end; ++o) {
            const int x = x0 + static_cast<int>(o);
            CoverageMask mask = all;
            if (o < whole.first || o >= whole.end) {
                mask = coverage(p, pattern, p.edge[0].at(x, y), p.edge[1].at(x, y),
                                p.edge[2].at(x, y));
                if (!mask) continue;
            }
            if (!pixel(x, y, mask)) return false;
        }
    }
    return true;
}

}  // namespace tessera
