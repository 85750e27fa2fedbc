// Depth check (section 4.2), opaque path: a chunk's primitives -> the depth chunk, holding per
// pixel the nearest depth and the ID of the primitive that won it. Nothing is shaded here: only
// the survivors are, afterwards (lazy shading).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <type_traits>

#include "raster/coverage.h"
#include "raster/edge_span.h"
#include "raster/fragment.h"
#include "raster/types.h"
#include "tessera/options.h"

namespace tessera {

struct DepthCheckCounters {
    std::uint64_t rasterized = 0;  // pixel centres inside the primitive, depth-tested
    std::uint64_t passed = 0;      // of those, that passed the test
};

// Clears the chunk to depth 1 (the far plane) and no primitive.
void clear_depth_chunk(DepthChunk& dc);

// Rasterizes primitive `id` over the chunk: every pixel centre inside its three edge functions is
// depth-tested against the chunk with `func` and, if it passes, takes the primitive's depth and
// ID. `depth_clip` discards depths outside [0,1] (scissor mode does not clip the back plane).
void depth_check(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                 DepthChunk& dc, DepthCheckCounters& counters);

// depth_check for the primitives `ids` (indices into `primitives`), in that order.
void depth_check_list(std::span<const Primitive> primitives, std::span<const std::uint32_t> ids,
                      DepthFunc func, bool depth_clip, DepthChunk& dc,
                      DepthCheckCounters& counters);

// depth_check's scalar reference: the same bits, pixel by pixel along each row's span (the
// vector kernels are tested against it on every SIMD target).
void depth_check_scalar(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                        DepthChunk& dc, DepthCheckCounters& counters);

// With anti-aliasing (dc.samples > 1): the opaque primitive's coverage mask at each pixel, and the
// depth test per covered sample, with the depth plane evaluated at the sample's own position.
void depth_check_samples(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                         const SamplePattern& pattern, DepthChunk& dc,
                         DepthCheckCounters& counters);

// depth_check_samples' scalar reference (and its path for primitives whose edge values over the
// chunk do not fit 32 bits).
void depth_check_samples_scalar(const Primitive& p, std::uint32_t id, DepthFunc func,
                                bool depth_clip, const SamplePattern& pattern, DepthChunk& dc,
                                DepthCheckCounters& counters);

// A transparent primitive, after every opaque one: the samples it covers that pass the depth test
// against the opaque surface become one fragment per pixel; a pixel where none pass is discarded
// early. Only the pixels of `region` (a part of dc.rect, or all of it) are visited. Returns false
// when the fragment pool runs out. `shade` colours fragments a merge needs.
template <typename Shade>
bool depth_check_transparent(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                             const SamplePattern& pattern, const DepthChunk& dc,
                             const ChunkRect& region, FragmentPool& pool, Shade&& shade,
                             DepthCheckCounters& counters, FragmentCounters& fragments);

// The depth test, with the depth function known at compile time (the loops' form) ...
template <DepthFunc F>
inline bool depth_passes(float z, float stored) {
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

// ... and known only at run time.
inline bool depth_passes(DepthFunc func, float z, float stored) {
    return with_depth_func(func,
                           [&](auto f) { return depth_passes<decltype(f)::value>(z, stored); });
}

// Where the vector depth check of a transparent primitive stopped (depth_check_transparent_rows):
// rows before y are done; row y's pixels from x on (from its span's start, if x lies before it)
// are left to the scalar loop. y past the primitive's box: every row is done.
struct TransparentStop {
    int y, x;
};

// depth_check_transparent_centre's rows of `box` from y_from on, in vector lanes, as far as they
// go without a merge or the pool running out: the same fragments, in the same order, and the
// same counts as the scalar loop.
TransparentStop depth_check_transparent_rows(const Primitive& p, std::uint32_t id, DepthFunc func,
                                             bool depth_clip, const DepthChunk& dc,
                                             const PixelBox& box, int y_from, FragmentPool& pool,
                                             DepthCheckCounters& counters,
                                             FragmentCounters& fragments);

// depth_check_transparent with one sample at the pixel centre (no anti-aliasing): a pixel is
// covered exactly when its centre is inside, so each row is one span and each pixel one test, and
// the fragment's depth is the sample's. Rows go to the vector kernel, and the rest of a row where
// a pixel must merge or the pool runs out to the scalar loop; `in_lanes` false gives every row to
// the scalar loop, the kernel's reference.
template <typename Shade>
bool depth_check_transparent_centre(const Primitive& p, std::uint32_t id, DepthFunc func,
                                    bool depth_clip, const DepthChunk& dc, const ChunkRect& region,
                                    FragmentPool& pool, Shade&& shade, DepthCheckCounters& counters,
                                    FragmentCounters& fragments, bool in_lanes = true) {
    const ChunkRect& r = dc.rect;
    const PixelBox box = overlap(p, region);
    if (box.x1 < box.x0) return true;
    const std::int64_t none[3] = {0, 0, 0};
    const std::int64_t last = box.x1 - box.x0;
    // The loop's values in locals: the pool's rare merges are calls after which anything
    // reached through a reference would be loaded again.
    const float* const stored = dc.depth;
    const int ox = p.ox;
    const bool clip = depth_clip;
    return with_depth_func(func, [&](auto f) {
        constexpr DepthFunc F = decltype(f)::value;
        // Each row's pixels that pass, then their fragments: the test loop has no call in it.
        // A merge shades the pixel's fragments, found from the fragment's own pixel.
        const auto shade_at = [&](const Fragment& fr, glm::vec4& colour) {
            shade(fr, colour, r.x0 + fr.pixel % r.w, r.y0 + fr.pixel / r.w);
        };
        int pass_pixel[kMaxChunkSize];
        float pass_z[kMaxChunkSize];
        // Row y from pixel x_from on; false when the pool ran out.
        const auto scalar_row = [&](int y, int x_from) {
            const Span span = row_span(p, box.x0, y, last, none);
            const int xs = std::max(box.x0 + static_cast<int>(span.first), x_from);
            const int xend = box.x0 + static_cast<int>(span.end);
            if (xs >= xend) return true;
            counters.rasterized += static_cast<std::uint64_t>(xend - xs);
            const float z_row = p.z.row(static_cast<float>(y - p.oy));
            const int row = (y - r.y0) * r.w - r.x0;
            int n = 0;
            for (int x = xs; x < xend; ++x) {
                const float z = p.z.at(z_row, static_cast<float>(x - ox));
                const bool pass =
                    (!clip || (z >= 0.0f && z <= 1.0f)) && depth_passes<F>(z, stored[row + x]);
                pass_pixel[n] = row + x;
                pass_z[n] = z;
                n += pass ? 1 : 0;
            }
            fragments.discarded_early += static_cast<std::uint64_t>(xend - xs - n);
            counters.passed += static_cast<std::uint64_t>(n);
            if (n == 0) return true;
            const int added =
                pool.add_row(pass_pixel, pass_z, n, id, CoverageMask{1}, shade_at, fragments);
            if (added < n) {
                // The counts stop at this pixel, as a walk that stopped here would.
                const int x = pass_pixel[added] - row;
                const int beyond = xend - 1 - x, passing_beyond = n - 1 - added;
                counters.rasterized -= static_cast<std::uint64_t>(beyond);
                counters.passed -= static_cast<std::uint64_t>(passing_beyond);
                fragments.discarded_early -= static_cast<std::uint64_t>(beyond - passing_beyond);
                return false;
            }
            return true;
        };
        int y = box.y0;
        while (in_lanes && y <= box.y1) {
            const TransparentStop stop =
                depth_check_transparent_rows(p, id, F, clip, dc, box, y, pool, counters, fragments);
            if (stop.y > box.y1) return true;
            if (!scalar_row(stop.y, stop.x)) return false;
            y = stop.y + 1;
        }
        for (; y <= box.y1; ++y)
            if (!scalar_row(y, box.x0)) return false;
        return true;
    });
}

template <typename Shade>
bool depth_check_transparent(const Primitive& p, std::uint32_t id, DepthFunc func, bool depth_clip,
                             const SamplePattern& pattern, const DepthChunk& dc,
                             const ChunkRect& region, FragmentPool& pool, Shade&& shade,
                             DepthCheckCounters& counters, FragmentCounters& fragments) {
    if (pattern.count == 1)  // the pixel centre
        return depth_check_transparent_centre(p, id, func, depth_clip, dc, region, pool, shade,
                                              counters, fragments);
    const ChunkRect& r = dc.rect;
    const PixelBox box = overlap(p, region);
    const int n = dc.samples;
    // The depth plane's row terms, once a row: the centre's and each sample's (the same
    // operations as evaluating the plane at each pixel, so the same bits).
    float centre_row = 0.0f, sample_rows[16];
    const auto row = [&](int y) {
        const float fy = static_cast<float>(y - p.oy);
        centre_row = p.z.row(fy);
        for (int s = 0; s < n; ++s) sample_rows[s] = p.z.row(fy + pattern.fy[s]);
    };
    return with_depth_func(func, [&](auto f) {
        constexpr DepthFunc F = decltype(f)::value;
        return for_each_covered(p, pattern, box, row, [&](int x, int y, CoverageMask mask) {
            ++counters.rasterized;
            const int pixel = (y - r.y0) * r.w + (x - r.x0);
            const float fx = static_cast<float>(x - p.ox);
            const float* stored = dc.depth + pixel * n;
            CoverageMask visible = 0;
            for (int s = 0; s < n; ++s) {
                if (!(mask & (1u << s))) continue;
                const float z = p.z.at(sample_rows[s], fx + pattern.fx[s]);
                if ((!depth_clip || (z >= 0.0f && z <= 1.0f)) && depth_passes<F>(z, stored[s]))
                    visible = static_cast<CoverageMask>(visible | (1u << s));
            }
            if (!visible) {
                ++fragments.discarded_early;
                return true;
            }
            ++counters.passed;
            return pool.add(
                pixel, id, p.z.at(centre_row, fx), visible,
                [&](const Fragment& fr, glm::vec4& colour) { shade(fr, colour, x, y); }, fragments);
        });
    });
}

}  // namespace tessera
