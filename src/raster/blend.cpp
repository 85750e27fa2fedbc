// Alpha blending (section 4.8): the per-sample, front-to-back resolve; the dispatch of classify,
// and of composite's pixels without fragments, to the vector kernels of blend-inl.h.
#include "raster/blend.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "raster/blend.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

#include "raster/blend-inl.h"

#if HWY_ONCE
#include <algorithm>
#include <bit>

#include "raster/surface.h"

namespace tessera {

HWY_EXPORT(ClassifyPixels);
HWY_EXPORT(CompositeOpaque);
HWY_EXPORT(CompositeCentre);
namespace {

// Fragments meet at a sample in depth order; equal depths are ordered by colour, never by
// submission, so that the result does not depend on the order primitives arrive in.
bool before(float da, const glm::vec4& ca, float db, const glm::vec4& cb) {
    if (da != db) return da < db;
    for (int k = 0; k < 4; ++k)
        if (ca[k] != cb[k]) return ca[k] < cb[k];
    return false;
}

// Inserts fragment `f` at depth z into the first m of (depth, order), kept sorted by
// (depth, colour).
inline void insert_by_depth(const FragmentPool& pool, std::uint32_t f, float z, float* depth,
                            std::uint32_t* order, int m) {
    const glm::vec4& colour = pool.colour(f);
    int j = m;
    while (j > 0 &&
           (z < depth[j - 1] ||
            (z == depth[j - 1] && before(z, colour, depth[j - 1], pool.colour(order[j - 1]))))) {
        depth[j] = depth[j - 1];
        order[j] = order[j - 1];
        --j;
    }
    depth[j] = z;
    order[j] = f;
}

// The opacity of fragments of accumulated opacity `a` over what lies below them: exactly 1 over
// an opaque surface (its interpolated alpha may sit a rounding below 1) or an opaque background;
// over a layer's transparent background (alpha 0, docs/layers.md) the fragments' own. Only a
// frame with a transparent background (kLayer) can have the latter: the others' composites are
// opaque without a test per sample.
template <bool kLayer>
float under(float a, float below) {
    return kLayer && below == 0.0f ? a : 1.0f;
}

// composite_pixel with one sample, at the pixel centre: every fragment covers it, at the depth it
// was made with, so no primitive (a scattered read per fragment) is fetched to evaluate it again.
template <bool kLayer>
glm::vec4 composite_centre(const FragmentPool& pool, const std::uint32_t* frag, int nf,
                           const glm::vec4& opaque) {
    float depth[kMaxFragmentsPerPixel];
    std::uint32_t order[kMaxFragmentsPerPixel];
    for (int i = 0; i < nf; ++i)
        insert_by_depth(pool, frag[i], pool.at(frag[i]).depth, depth, order, i);
    glm::vec3 c(0.0f);
    float a = 0.0f;
    for (int i = 0; i < nf && a < 1.0f; ++i) {
        const glm::vec4& fragment = pool.colour(order[i]);
        c += (1.0f - a) * fragment.a * glm::vec3(fragment);
        a += (1.0f - a) * fragment.a;
    }
    c += (1.0f - a) * glm::vec3(opaque);
    return glm::clamp(glm::vec4(c, under<kLayer>(a, opaque.a)), 0.0f, 1.0f);
}

// One pixel's samples: its fragments (at most kMaxFragmentsPerPixel, `frag`) in depth order at
// each sample, composited front to back over the opaque colour there.
template <bool kLayer>
glm::vec4 composite_pixel(const FragmentPool& pool, const std::uint32_t* frag, int nf,
                          const SamplePattern& pattern, const Primitive* primitives, int px, int py,
                          const glm::vec4* opaque, int n) {
    // Each fragment's depth at every sample, a primitive's plane evaluated sample after sample in
    // one loop (which the compiler gives vector lanes), before the samples sort them.
    float at_sample[kMaxFragmentsPerPixel][16];
    for (int i = 0; i < nf; ++i) {
        const Fragment& f = pool.at(frag[i]);
        float* z = at_sample[i];
        if (f.prim == kNoPrimitive) {
            std::fill_n(z, n, f.depth);
            continue;
        }
        const PlaneEquation plane = primitives[f.prim].z;
        const float fx = static_cast<float>(px - primitives[f.prim].ox),
                    fy = static_cast<float>(py - primitives[f.prim].oy);
        for (int s = 0; s < n; ++s)
            z[s] = plane.at(plane.row(fy + pattern.fy[s]), fx + pattern.fx[s]);
    }
    glm::vec4 sum(0.0f);
    glm::vec3 first(0.0f);
    float first_alpha = 1.0f;
    bool uniform = true;  // every sample the same colour: the pixel is that colour, exactly
    for (int s = 0; s < n; ++s) {
        glm::vec3 c(0.0f);
        float a = 0.0f;
        if (nf > 0) {
            // This sample's fragments by depth at the sample position.
            float depth[kMaxFragmentsPerPixel];
            std::uint32_t order[kMaxFragmentsPerPixel];
            int m = 0;
            for (int i = 0; i < nf; ++i)
                if (pool.at(frag[i]).mask & (1u << s))
                    insert_by_depth(pool, frag[i], at_sample[i][s], depth, order, m++);
            for (int i = 0; i < m && a < 1.0f; ++i) {
                const glm::vec4& fragment = pool.colour(order[i]);
                c += (1.0f - a) * fragment.a * glm::vec3(fragment);
                a += (1.0f - a) * fragment.a;
            }
        }
        c += (1.0f - a) * glm::vec3(opaque[s]);
        const float alpha = under<kLayer>(a, opaque[s].a);
        if (s == 0) first = c, first_alpha = alpha;
        uniform = uniform && c == first && alpha == first_alpha;
        sum += glm::vec4(c, alpha);
    }
    return glm::clamp(uniform ? glm::vec4(first, first_alpha) : sum / static_cast<float>(n), 0.0f,
                      1.0f);
}

}  // namespace

void classify_pixel(const std::uint32_t* sid, const float* sdepth, int n, std::uint32_t& surface,
                    float& depth) {
    std::uint32_t differ = 0;  // branch-free: any bit set where an ID differs from the first
    float nearest = sdepth[0];
    for (int s = 1; s < n; ++s) {
        differ |= sid[s] ^ sid[0];
        nearest = std::min(nearest, sdepth[s]);
    }
    surface = differ == 0 ? sid[0] : kMixedSurface;
    depth = nearest;
}

void classify_pixels_reference(const DepthChunk& dc, const ChunkRect& region,
                               std::uint32_t* surface, float* depth_out) {
    const ChunkRect& r = dc.rect;
    const int n = dc.samples;
    const int xa = region.x0 - r.x0, xb = xa + region.w;
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y)
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            classify_pixel(dc.id + pixel * n, dc.depth + pixel * n, n, surface[pixel],
                           depth_out[pixel]);
        }
}

void classify_pixels(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                     float* depth_out) {
    if (dc.samples == 1) {  // a pixel is its one sample: classify_pixel's answer is a copy
        const ChunkRect& r = dc.rect;
        for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
            const int first = y * r.w + (region.x0 - r.x0);
            std::copy_n(dc.id + first, region.w, surface + first);
            std::copy_n(dc.depth + first, region.w, depth_out + first);
        }
        return;
    }
    if (!HWY_DYNAMIC_DISPATCH(ClassifyPixels)(dc, region, surface, depth_out))
        classify_pixels_reference(dc, region, surface, depth_out);
}

namespace {

// A pixel's fragments from its list, newest first, into `frag`. With one sample a pixel the
// list's order is as good as any (the sort's ties are fragments of one depth and one colour),
// and following it is cheaper than laying the pool out by pixel first.
inline const std::uint32_t* pixel_fragments(const FragmentPool& pool, int pixel,
                                            std::uint32_t* frag) {
    int m = 0;
    for (std::uint32_t f = pool.head(pixel); f != kNoFragment; f = pool.at(f).next) frag[m++] = f;
    return frag;
}

// composite with one sample a pixel: never a mixed pixel.
template <bool kLayer>
void composite_one_sample(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                          const std::uint32_t* surface, const glm::vec4* colour,
                          const glm::vec4& background, glm::vec4* out) {
    std::uint32_t frag[kMaxFragmentsPerPixel];
    const ChunkRect& r = dc.rect;
    const int xa = region.x0 - r.x0, xb = xa + region.w;
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            const int nf = pool.count(pixel);
            if (nf == 0)
                out[pixel] =
                    surface[pixel] == kNoPrimitive
                        ? background
                        : glm::clamp(glm::vec4(glm::vec3(colour[pixel]), 1.0f), 0.0f, 1.0f);
            else
                out[pixel] = composite_centre<kLayer>(pool, pixel_fragments(pool, pixel, frag), nf,
                                                      colour[pixel]);
        }
    }
}

// composite_centre for the pixels whose bits are set in redo[0 .. words): those the vector
// kernel left, whose fragments tie in depth.
template <bool kLayer>
void composite_left(const FragmentPool& pool, const std::uint64_t* redo, int words,
                    const glm::vec4* colour, glm::vec4* out) {
    std::uint32_t frag[kMaxFragmentsPerPixel];
    for (int word = 0; word < words; ++word)
        for (std::uint64_t bits = redo[word]; bits != 0; bits &= bits - 1) {
            const int pixel = word * 64 + std::countr_zero(bits);
            out[pixel] = composite_centre<kLayer>(pool, pixel_fragments(pool, pixel, frag),
                                                  pool.count(pixel), colour[pixel]);
        }
}

// composite with several samples a pixel; with `fragments_only`, the pixels with fragments alone
// (CompositeOpaque has done the rest).
template <bool kLayer>
void composite_samples(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                       const SamplePattern& pattern, const Primitive* primitives,
                       const std::uint32_t* surface, const glm::vec4* colour,
                       const MixedColours& mixed, const glm::vec4& background, bool fragments_only,
                       glm::vec4* out) {
    const ChunkRect& r = dc.rect;
    const int n = dc.samples;
    const int xa = region.x0 - r.x0, xb = xa + region.w;
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            const std::uint32_t id = surface[pixel];
            const int nf = pool.count(pixel);
            if (fragments_only && nf == 0) continue;
            if (id != kMixedSurface && nf == 0) {  // most pixels
                out[pixel] =
                    id == kNoPrimitive
                        ? background
                        : glm::clamp(glm::vec4(glm::vec3(colour[pixel]), 1.0f), 0.0f, 1.0f);
                continue;
            }
            glm::vec4 opaque[16];
            if (id == kMixedSurface)
                for (int s = 0; s < n; ++s) opaque[s] = mixed.at(pixel, n, s);
            else
                std::fill_n(opaque, n, colour[pixel]);
            out[pixel] =
                composite_pixel<kLayer>(pool, nf ? pool.of_pixel(pixel) : nullptr, nf, pattern,
                                        primitives, r.x0 + x, r.y0 + y, opaque, n);
        }
    }
}

}  // namespace

void composite_reference(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                         const SamplePattern& pattern, const Primitive* primitives,
                         const std::uint32_t* surface, const glm::vec4* colour,
                         const MixedColours& mixed, const glm::vec4& background, glm::vec4* out) {
    const bool layer = background.a == 0.0f;
    if (dc.samples == 1) {
        if (layer)
            return composite_one_sample<true>(dc, region, pool, surface, colour, background, out);
        return composite_one_sample<false>(dc, region, pool, surface, colour, background, out);
    }
    if (layer)
        return composite_samples<true>(dc, region, pool, pattern, primitives, surface, colour,
                                       mixed, background, false, out);
    composite_samples<false>(dc, region, pool, pattern, primitives, surface, colour, mixed,
                             background, false, out);
}

void composite(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
               const SamplePattern& pattern, const Primitive* primitives,
               const std::uint32_t* surface, const glm::vec4* colour, const MixedColours& mixed,
               const glm::vec4& background, glm::vec4* out) {
    if (dc.samples == 1) {
        // The kernel leaves the pixels whose fragments tie in depth to composite_centre.
        constexpr int kWords = kMaxChunkSize * kMaxChunkSize / 64;
        std::uint64_t redo[kWords] = {};
        if (!HWY_DYNAMIC_DISPATCH(CompositeCentre)(dc, region, pool, surface, colour, background,
                                                   out, redo))
            return composite_reference(dc, region, pool, pattern, primitives, surface, colour,
                                       mixed, background, out);
        const int words = (dc.rect.w * dc.rect.h + 63) / 64;
        if (background.a == 0.0f) return composite_left<true>(pool, redo, words, colour, out);
        return composite_left<false>(pool, redo, words, colour, out);
    }
    if (!HWY_DYNAMIC_DISPATCH(CompositeOpaque)(dc, region, pool, surface, colour, mixed, background,
                                               out))
        return composite_reference(dc, region, pool, pattern, primitives, surface, colour, mixed,
                                   background, out);
    if (pool.used() == 0) return;  // no pixel has a fragment
    if (background.a == 0.0f)
        return composite_samples<true>(dc, region, pool, pattern, primitives, surface, colour,
                                       mixed, background, true, out);
    composite_samples<false>(dc, region, pool, pattern, primitives, surface, colour, mixed,
                             background, true, out);
}

}  // namespace tessera
#endif  // HWY_ONCE
