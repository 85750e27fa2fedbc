// Anti-aliasing coverage (section 4.6, figure 4.10): which of a pixel's sub-pixel samples lie
// inside a primitive, as a 4x4 coverage mask. The sample positions are defined here once and used
// by both coverage and the per-sample depth test, so the two can never disagree (the
// misalignment the thesis's figures 5.2 and 5.4 show).
#pragma once

#include <array>
#include <cstdint>

#include "raster/types.h"
#include "tessera/options.h"

namespace tessera {

// Bit i of a mask is sample i. With abuffer16 all 16 positions of the 4x4 grid are used; with
// abuffer8 the 8 of Winner et al.'s modified A-buffer (a checkerboard of the grid: every row and
// column sampled twice); with none, one sample at the pixel centre.
using CoverageMask = std::uint16_t;

struct SamplePattern {
    int count;                        // 1, 8 or 16
    std::array<std::int32_t, 16> dx;  // offset from the pixel centre, 1/256 pixel
    std::array<std::int32_t, 16> dy;
    std::array<float, 16> fx;  // the same in pixels
    std::array<float, 16> fy;
    int margin;  // the farthest |dx| or |dy|, 1/256 pixel
    CoverageMask all() const { return static_cast<CoverageMask>((1u << count) - 1u); }
};

const SamplePattern& sample_pattern(Antialias mode);

// The farthest a sample of the mode lies from its pixel centre along x or y, 1/256 pixel.
int sample_margin(Antialias mode);

// The coverage mask of a primitive with edges `edge` at a pixel, given the edge values at its
// centre.
inline CoverageMask coverage(const EdgeFunction edge[3], const SamplePattern& s, std::int64_t e0,
                             std::int64_t e1, std::int64_t e2) {
    // E at a sample = E at the centre + the edge's gradient times the offset. The gradients
    // (dx, dy per pixel) are multiples of 256, so the sums are exact.
    const std::int64_t ax0 = edge[0].dx >> kSubpixelBits, ay0 = edge[0].dy >> kSubpixelBits;
    const std::int64_t ax1 = edge[1].dx >> kSubpixelBits, ay1 = edge[1].dy >> kSubpixelBits;
    const std::int64_t ax2 = edge[2].dx >> kSubpixelBits, ay2 = edge[2].dy >> kSubpixelBits;
    CoverageMask mask = 0;
    for (int i = 0; i < s.count; ++i) {
        const std::int64_t s0 = e0 + ax0 * s.dx[i] + ay0 * s.dy[i];
        const std::int64_t s1 = e1 + ax1 * s.dx[i] + ay1 * s.dy[i];
        const std::int64_t s2 = e2 + ax2 * s.dx[i] + ay2 * s.dy[i];
        if ((s0 | s1 | s2) >= 0) mask = static_cast<CoverageMask>(mask | (1u << i));
    }
    return mask;
}

inline CoverageMask coverage(const Primitive& p, const SamplePattern& s, std::int64_t e0,
                             std::int64_t e1, std::int64_t e2) {
    return coverage(p.edge, s, e0, e1, e2);
}

}  // namespace tessera
