// Alpha blending (section 4.8): the vector kernels of the resolve, compiled once per SIMD target
// (tessera/simd.h). Classify: a pixel's samples are lanes, their IDs compared with the first's,
// their depths' minimum. A minimum of lanes can differ from classify_pixel's running minimum only
// in which of +0 and -0 it keeps, or around NaN; a pixel with either among its depths is left to
// classify_pixel, so every target gives its bits. Composite of the pixels without fragments: a
// sample's RGBA are four lanes, the samples added one after another in sample order as
// composite_pixel adds them, so the sums round as its do.
#if defined(TESSERA_RASTER_BLEND_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef TESSERA_RASTER_BLEND_INL_H_
#undef TESSERA_RASTER_BLEND_INL_H_
#else
#define TESSERA_RASTER_BLEND_INL_H_
#endif

#include <cstdint>

#include <hwy/highway.h>

#include "raster/blend.h"
#include "raster/fragment.h"
#include "raster/surface.h"

HWY_BEFORE_NAMESPACE();
namespace tessera {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

template <int N>
void ClassifyRows(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                  float* depth_out) {
    const hn::CappedTag<float, N> df;
    const hn::RebindToUnsigned<decltype(df)> du;
    const int lanes = static_cast<int>(hn::Lanes(df));
    const ChunkRect& r = dc.rect;
    const int xa = region.x0 - r.x0, xb = xa + region.w;
    for (int y = region.y0 - r.y0; y < region.y0 - r.y0 + region.h; ++y) {
        for (int x = xa; x < xb; ++x) {
            const int pixel = y * r.w + x;
            const std::uint32_t* sid = dc.id + pixel * N;
            const float* sdepth = dc.depth + pixel * N;
            const auto first = hn::Set(du, sid[0]);
            auto same = hn::Eq(hn::LoadU(du, sid), first);
            auto nearest = hn::LoadU(df, sdepth);
            // +0 and -0 both equal 0.
            auto special = hn::Or(hn::IsNaN(nearest), hn::Eq(nearest, hn::Zero(df)));
            for (int s = lanes; s < N; s += lanes) {
                same = hn::And(same, hn::Eq(hn::LoadU(du, sid + s), first));
                const auto d = hn::LoadU(df, sdepth + s);
                special = hn::Or(special, hn::Or(hn::IsNaN(d), hn::Eq(d, hn::Zero(df))));
                nearest = hn::Min(nearest, d);
            }
            if (!hn::AllFalse(df, special)) {
                classify_pixel(sid, sdepth, N, surface[pixel], depth_out[pixel]);
                continue;
            }
            surface[pixel] = hn::AllTrue(du, same) ? sid[0] : kMixedSurface;
            depth_out[pixel] = hn::GetLane(hn::MinOfLanes(df, nearest));
        }
    }
}

#if HWY_TARGET != HWY_SCALAR  // the composite kernel's lanes are a pixel's four channels
// glm::clamp(v, 0, 1) as glm computes it, (v < 0 ? 0 : v), then (1 < v ? 1 : v): NaN and -0 pass
// through, where a vector Max or Min may give 0 for either.
template <class D, class V>
HWY_INLINE V Clamp01(D d, V v) {
    v = hn::IfThenElse(hn::Lt(v, hn::Zero(d)), hn::Zero(d), v);
    return hn::IfThenElse(hn::Lt(hn::Set(d, 1.0f), v), hn::Set(d, 1.0f), v);
}

// One sample as composite_pixel resolves it with no fragment in front: 0 + its colour (which
// makes -0 +0, as there), opaque, or (kLayer) transparent where the sample's opacity is 0.
template <bool kLayer, class D, class M>
HWY_INLINE hn::Vec<D> OpaqueSample(D d, M rgb, const glm::vec4& sample) {
    const auto c = hn::LoadU(d, &sample.x);
    const auto one = hn::Set(d, 1.0f);
    return hn::IfThenElse(rgb, hn::Add(hn::Zero(d), c),
                          kLayer ? hn::IfThenZeroElse(hn::Eq(c, hn::Zero(d)), one) : one);
}

// A mixed pixel without fragments: the first sample itself where every sample equals it (NaN
// equals nothing), else the samples' sum, from 0 in sample order, over N; clamped.
template <bool kLayer, int N, class D, class M>
HWY_INLINE hn::Vec<D> MixedPixel(D d, M rgb, const glm::vec4* samples) {
    const auto first = OpaqueSample<kLayer>(d, rgb, samples[0]);
    const auto second = OpaqueSample<kLayer>(d, rgb, samples[1]);
    auto sum = hn::Add(hn::Add(hn::Zero(d), first), second);
    auto same = hn::Eq(second, first);
    for (int s = 2; s < N; ++s) {
        const auto v = OpaqueSample<kLayer>(d, rgb, samples[s]);
        sum = hn::Add(sum, v);
        same = hn::And(same, hn::Eq(v, first));
    }
    if (hn::AllTrue(d, same)) return Clamp01(d, first);
    return Clamp01(d, hn::Div(sum, hn::Set(d, static_cast<float>(N))));
}

// Every pixel of the region without fragments; those with some (kFragments: the pool holds any)
// are left as they are.
template <bool kLayer, int N, bool kFragments>
void CompositeOpaqueRows(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                         const std::uint32_t* surface, const glm::vec4* colour,
                         const glm::vec4* sample_colour, const glm::vec4& background,
                         glm::vec4* out) {
    const hn::FixedTag<float, 4> d;
    const auto rgb = hn::Lt(hn::Iota(d, 0.0f), hn::Set(d, 3.0f));
    const auto one = hn::Set(d, 1.0f);
    const auto back = hn::LoadU(d, &background.x);
    // Locals: the stores below may alias anything, which would reload members at every pixel.
    const int w = dc.rect.w, xa = region.x0 - dc.rect.x0, xb = xa + region.w;
    const int ya = region.y0 - dc.rect.y0, yb = ya + region.h;
    for (int y = ya; y < yb; ++y) {
        for (int pixel = y * w + xa; pixel < y * w + xb; ++pixel) {
            if (kFragments && pool.count(pixel) != 0) continue;
            const std::uint32_t id = surface[pixel];
            float* o = &out[pixel].x;
            if (id == kMixedSurface)
                hn::StoreU(MixedPixel<kLayer, N>(d, rgb, sample_colour + pixel * N), d, o);
            else if (id == kNoPrimitive)
                hn::StoreU(back, d, o);
            else
                hn::StoreU(Clamp01(d, hn::IfThenElse(rgb, hn::LoadU(d, &colour[pixel].x), one)), d,
                           o);
        }
    }
}

// A pool without fragments (every anti-aliased chunk without transparency) has no count to read.
template <bool kLayer, int N>
void CompositeOpaqueChunk(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                          const std::uint32_t* surface, const glm::vec4* colour,
                          const glm::vec4* sample_colour, const glm::vec4& background,
                          glm::vec4* out) {
    if (pool.used() == 0)
        return CompositeOpaqueRows<kLayer, N, false>(dc, region, pool, surface, colour,
                                                     sample_colour, background, out);
    CompositeOpaqueRows<kLayer, N, true>(dc, region, pool, surface, colour, sample_colour,
                                         background, out);
}
#endif

// False where the kernel has no lanes for the sample count or the target (one sample a pixel has
// no mixed pixel; the scalar target has no four lanes): composite then runs its reference alone.
bool CompositeOpaque(const DepthChunk& dc, const ChunkRect& region, const FragmentPool& pool,
                     const std::uint32_t* surface, const glm::vec4* colour,
                     const glm::vec4* sample_colour, const glm::vec4& background, glm::vec4* out) {
#if HWY_TARGET == HWY_SCALAR
    (void)dc, (void)region, (void)pool, (void)surface, (void)colour, (void)sample_colour,
        (void)background, (void)out;
    return false;
#else
    const bool layer = background.a == 0.0f;
    switch (dc.samples) {
        case 8:
            (layer ? CompositeOpaqueChunk<true, 8>
                   : CompositeOpaqueChunk<false, 8>)(dc, region, pool, surface, colour,
                                                     sample_colour, background, out);
            return true;
        case 16:
            (layer ? CompositeOpaqueChunk<true, 16>
                   : CompositeOpaqueChunk<false, 16>)(dc, region, pool, surface, colour,
                                                      sample_colour, background, out);
            return true;
        default: return false;
    }
#endif
}

// False for a sample count the kernel has no lanes for; classify_pixels then runs the reference.
bool ClassifyPixels(const DepthChunk& dc, const ChunkRect& region, std::uint32_t* surface,
                    float* depth_out) {
    switch (dc.samples) {
        case 8: ClassifyRows<8>(dc, region, surface, depth_out); return true;
        case 16: ClassifyRows<16>(dc, region, surface, depth_out); return true;
        default: return false;
    }
}

}  // namespace HWY_NAMESPACE
}  // namespace tessera
HWY_AFTER_NAMESPACE();

#endif  // TESSERA_RASTER_BLEND_INL_H_
