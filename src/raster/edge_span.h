// Row spans of a triangle: where along a row of pixels its edge functions are non-negative.
// Computed by a division per edge and settled exactly in integers, so a span holds the same
// pixels as testing each pixel's edge values; the depth check's loops then walk spans instead
// of testing every pixel of the bounding box.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdlib>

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
inline Span row_span(const Primitive& p, int x0, int y, std::int64_t last, const std::int64_t shift[3]) {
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
inline void sample_reach_shifts(const Primitive& p, const SamplePattern& pattern, std::int64_t whole[3],
                                std::int64_t maybe[3]) {
    const int reach = sample_margin_of(pattern);
    for (int k = 0; k < 3; ++k) {
        maybe[k] = (std::abs(p.edge[k].dx) + std::abs(p.edge[k].dy)) / kSubpixelOne * reach;
        whole[k] = -maybe[k];
    }
}

}  // namespace tessera
